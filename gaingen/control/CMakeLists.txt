# srpctl::control — control-design numerics of gaingen: matrix exponential and zero-order hold,
# controllability/observability, Lyapunov/Stein equations, CARE/DARE (LQR) and the general
# Hamiltonian Riccati solver reused by the H-infinity design (hinf.cpp).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(srpctl_control
  src/expm.cpp
  src/discretize.cpp
  src/structure.cpp
  src/schur.cpp
  src/lyapunov.cpp
  src/riccati.cpp
  src/hinf.cpp
  src/format.cpp)
add_library(srpctl::control ALIAS srpctl_control)
target_include_directories(srpctl_control PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(srpctl_control PUBLIC Eigen3::Eigen)
srpctl_host_target(srpctl_control DESIGN_NUMERICS)
