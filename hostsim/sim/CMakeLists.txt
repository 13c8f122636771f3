# srpctl::hostsim_sim — the scenario (truth model, sensors, thrusters), the firmware in the loop, the
# methods and their metrics, and the outputs of `hostsim run`.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
add_library(srpctl_hostsim_sim STATIC
  src/random.cpp
  src/scenario.cpp
  src/simulate.cpp
  src/q31_tables.cpp
  src/output.cpp
  src/golden.cpp
  src/montecarlo.cpp
  src/link_faults.cpp
  src/peer_process.cpp
  src/hil.cpp)
add_library(srpctl::hostsim_sim ALIAS srpctl_hostsim_sim)
target_include_directories(srpctl_hostsim_sim PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(srpctl_hostsim_sim PUBLIC srpctl::astro srpctl::gaingen srpctl::control srpctl::firmware srpctl::link Eigen3::Eigen
                      PRIVATE nlohmann_json::nlohmann_json)
srpctl_host_target(srpctl_hostsim_sim)

# q31 software in the loop flies the shipped missions' generated tables (src/q31_tables.hpp), matched by
# the mission file's SHA-256; editing a mission reconfigures, so the hashes follow the files. The
# processor-in-the-loop saturation mission is compiled in too: its q31 golden traces come from hostsim.
foreach(path IN ITEMS missions/paper.toml missions/leo-cubesat.toml missions/explicit-example.toml
                      tests/target/missions/pil-saturation.toml)
  get_filename_component(mission "${path}" NAME_WE)
  string(REPLACE "-" "_" name "${mission}")
  string(TOUPPER "${name}" upper)
  set(file "${PROJECT_SOURCE_DIR}/${path}")
  srpctl_add_gains(TARGET srpctl_hostsim_sim MISSION "${file}" NAME ${name})
  file(SHA256 "${file}" sha)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
  target_compile_definitions(srpctl_hostsim_sim PRIVATE "SRPCTL_SHA256_${upper}=\"${sha}\"")
endforeach()
