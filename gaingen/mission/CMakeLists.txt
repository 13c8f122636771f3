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
  src/sections/forces.cpp
  src/sections/trajectory.cpp
  src/sections/devices.cpp
  src/sections/firmware.cpp
  src/sections/montecarlo.cpp
  src/guidance_arc.cpp
  src/shipped_data.cpp
  src/load_mission.cpp
  src/plant.cpp
  src/orbital_elements.cpp
  src/atomic_file.cpp
  src/toml_implementation.cpp)
add_library(srpctl::mission ALIAS srpctl_mission)
target_include_directories(srpctl_mission PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
                           PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")  # the internal headers, not installed
# toml++ as headers with its implementation compiled here (src/toml_implementation.cpp), not its shared
# library: the imported target would link libtomlplusplus.so and define TOML_SHARED_LIB.
target_include_directories(srpctl_mission SYSTEM PRIVATE
                           $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(srpctl_mission PRIVATE TOML_HEADER_ONLY=0)
target_link_libraries(srpctl_mission PUBLIC Eigen3::Eigen srpctl::astro PRIVATE srpctl::firmware srpctl::link)
# The tools find their data relative to their executable (shipped_data.hpp): <bin>/../share/srpctl, installed and in
# the build tree alike, so neither tree's path is compiled in.
file(RELATIVE_PATH data_from_bin "/${SRPCTL_INSTALL_BINDIR}" "/${SRPCTL_INSTALL_DATADIR}")
target_compile_definitions(srpctl_mission PRIVATE "SRPCTL_DATA_DIR_FROM_BIN=\"${data_from_bin}\"")
# The gravity field (docs/gravity.md: gaingen's corrected guidance arcs, hostsim's truth and propagate), staged where
# the install rules put it.
set(gravity_file "${PROJECT_SOURCE_DIR}/data/gravity/GGM03S-degree20.txt")
set(staged_gravity_file "${CMAKE_BINARY_DIR}/${SRPCTL_INSTALL_DATADIR}/gravity/GGM03S-degree20.txt")
add_custom_command(OUTPUT "${staged_gravity_file}"
  COMMAND "${CMAKE_COMMAND}" -E copy "${gravity_file}" "${staged_gravity_file}"
  DEPENDS "${gravity_file}"
  COMMENT "staging ${SRPCTL_INSTALL_DATADIR}/gravity/GGM03S-degree20.txt"
  VERBATIM)
add_custom_target(srpctl_gravity_data DEPENDS "${staged_gravity_file}")
add_dependencies(srpctl_mission srpctl_gravity_data)
set_source_files_properties(src/toml_implementation.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
srpctl_host_target(srpctl_mission)
# make test's mission fuzzer links this library (tests/fuzz/CMakeLists.txt): in the sanitized clang build it carries
# libFuzzer's coverage instrumentation (the callbacks are the sanitizer runtime's: other programs link it unchanged).
if(SRPCTL_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND NOT CMAKE_CROSSCOMPILING)
  target_compile_options(srpctl_mission PRIVATE -fsanitize=fuzzer-no-link)
endif()
