# srpctl::analysis — loop analysis of a design: modes (damping, natural frequency), loops broken at the
# plant input (state feedback, continuous observer, the firmware's current-form observer), classical and
# disk margins, sensitivity singular values, disturbance step responses.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(srpctl_analysis src/state_space.cpp src/frequency_response.cpp src/margins.cpp src/modes.cpp)
add_library(srpctl::analysis ALIAS srpctl_analysis)
target_include_directories(srpctl_analysis PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(srpctl_analysis PUBLIC srpctl::control Eigen3::Eigen)
srpctl_host_target(srpctl_analysis DESIGN_NUMERICS)
