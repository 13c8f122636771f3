# srpctl::hostsim_sim — the scenario (truth model, sensors, thrusters), the firmware in the loop, the
# methods and their metrics, the outputs of `hostsim run`, and Monte Carlo campaigns and their merge.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
add_library(srpctl_hostsim_sim STATIC
  src/random.cpp
  src/scenario.cpp
  src/simulate.cpp
  src/method_names.cpp
  src/firmware_module.cpp
  src/output.cpp
  src/number_format.cpp
  src/golden.cpp
  src/dispersion.cpp
  src/campaign_json.cpp
  src/runs_csv.cpp
  src/statistics.cpp
  src/montecarlo.cpp
  src/merge_shards.cpp
  src/link_faults.cpp
  src/sample_span.cpp
  src/peer_link.cpp
  src/peer_process.cpp
  src/hil.cpp
  src/range_proposal.cpp
  src/range_fragment.cpp
  src/fixed_point.cpp)
add_library(srpctl::hostsim_sim ALIAS srpctl_hostsim_sim)
target_include_directories(srpctl_hostsim_sim PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(srpctl_hostsim_sim PUBLIC srpctl::astro srpctl::gaingen srpctl::control srpctl::firmware srpctl::link Eigen3::Eigen
                      PRIVATE nlohmann_json::nlohmann_json)
srpctl_host_target(srpctl_hostsim_sim)

target_link_libraries(srpctl_hostsim_sim PRIVATE ${CMAKE_DL_LIBS})
# The firmware step is compiled at run time (firmware_module.hpp) by the compiler srpctl is built with,
# against the firmware headers at <bin>/../include: staged here in the build tree, installed next to bin.
target_compile_definitions(srpctl_hostsim_sim PRIVATE "SRPCTL_HOST_CXX=\"${CMAKE_CXX_COMPILER}\""
                           "SRPCTL_HOST_CXX_ID=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\"")
set(staged "${CMAKE_BINARY_DIR}/include/srpctl")
file(GLOB_RECURSE firmware_headers CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/firmware/include/srpctl/*")
set(staged_headers)
foreach(header IN LISTS firmware_headers)
  file(RELATIVE_PATH rel "${PROJECT_SOURCE_DIR}/firmware/include/srpctl" "${header}")
  add_custom_command(OUTPUT "${staged}/${rel}" COMMAND "${CMAKE_COMMAND}" -E copy "${header}" "${staged}/${rel}"
                     DEPENDS "${header}" VERBATIM)
  list(APPEND staged_headers "${staged}/${rel}")
endforeach()
add_custom_target(srpctl_stage_firmware_headers DEPENDS ${staged_headers})
add_dependencies(srpctl_hostsim_sim srpctl_stage_firmware_headers)
