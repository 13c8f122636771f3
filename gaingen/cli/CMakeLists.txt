# The gaingen executable: a thin CLI over srpctl::gaingen.
find_package(CLI11 REQUIRED)

# gaingen init's templates (init.hpp): NAME=file, the file relative to the source tree, in the order --help lists
# them. The shipped missions are their own templates, embedded as they are when gaingen is built (one fact in one
# place); geo is a template only (templates/geo.toml: not a shipped mission, so no PIL tests).
set(init_templates
  paper=missions/paper.toml
  leo=missions/leo-cubesat.toml
  geo=gaingen/cli/templates/geo.toml
  explicit=missions/explicit-example.toml)
set(init_template_files "")
foreach(entry IN LISTS init_templates)
  string(REGEX REPLACE "^[^=]*=" "" file "${entry}")
  list(APPEND init_template_files "${PROJECT_SOURCE_DIR}/${file}")
endforeach()
list(JOIN init_templates "|" init_templates_arg)
set(init_templates_header "${CMAKE_CURRENT_BINARY_DIR}/generated/init_templates.hpp")
add_custom_command(OUTPUT "${init_templates_header}"
  COMMAND "${CMAKE_COMMAND}" "-DIN=${CMAKE_CURRENT_SOURCE_DIR}/init_templates.hpp.in" "-DOUT=${init_templates_header}"
          "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DTEMPLATES=${init_templates_arg}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake"
  DEPENDS ${init_template_files} "${CMAKE_CURRENT_SOURCE_DIR}/init_templates.hpp.in"
          "${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake"
  COMMENT "Embedding gaingen init's mission templates"
  VERBATIM)

add_executable(gaingen main.cpp init.cpp "${init_templates_header}")
target_include_directories(gaingen PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(gaingen PRIVATE srpctl::gaingen CLI11::CLI11)
srpctl_host_target(gaingen)
# The C++ runtime and toml++ linked statically where no sanitizer needs the shared runtime: a design is
# a few tens of milliseconds of process, and the dynamic loader's symbol lookups were 2 M instructions
# of them. The C library stays shared: with a fully static glibc the first exception (the H-infinity
# search throws at each infeasible gamma) sorts every unwind entry of the binary, 22 M instructions.
if(NOT SRPCTL_SANITIZE AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(gaingen PRIVATE -static-libstdc++ -static-libgcc)
endif()
