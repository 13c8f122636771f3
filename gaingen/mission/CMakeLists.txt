# srpctl::mission — mission files (TOML, validated key by key), the linear plant models, atomic output files,
# the CLIs' exit statuses.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus 3 REQUIRED)

add_library(srpctl_mission
  src/input_error.cpp
  src/exit_status.cpp
  src/toml_section.cpp
  src/validate.cpp
  src/sections/plant.cpp
  src/sections/controller.cpp
  src/sections/observer.cpp
  src/sections/srp.cpp
  src/sections/trajectory.cpp
  src/sections/devices.cpp
  src/sections/firmware.cpp
  src/sections/montecarlo.cpp
  src/load_mission.cpp
  src/plant.cpp
  src/atomic_file.cpp)
add_library(srpctl::mission ALIAS srpctl_mission)
target_include_directories(srpctl_mission PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
                           PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")  # the internal headers, not installed
target_link_libraries(srpctl_mission PUBLIC Eigen3::Eigen PRIVATE tomlplusplus::tomlplusplus srpctl::firmware srpctl::link)
srpctl_host_target(srpctl_mission)
