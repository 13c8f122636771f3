# The hostsim executable: a thin CLI over srpctl::astro and srpctl::hostsim_sim.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(hostsim main.cpp hil_command.cpp ephemeris_command.cpp atmosphere_command.cpp shadow_command.cpp
               propagate_command.cpp cli_input.cpp)
target_link_libraries(hostsim PRIVATE srpctl::astro srpctl::hostsim_sim srpctl::firmware CLI11::CLI11
                      nlohmann_json::nlohmann_json)
srpctl_host_target(hostsim)
# `hostsim report` runs the matplotlib report script with Debian's Python (numpy, matplotlib).
set(SRPCTL_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with matplotlib, for hostsim report")
target_compile_definitions(hostsim PRIVATE "SRPCTL_PYTHON=\"${SRPCTL_PYTHON}\"")

# The build tree's share/srpctl, staged at build time (edits to the script are copied on the next build).
set(report_script "${PROJECT_SOURCE_DIR}/hostsim/report/make_report.py")
set(staged_report_script "${CMAKE_BINARY_DIR}/${SRPCTL_INSTALL_DATADIR}/report/make_report.py")
add_custom_command(OUTPUT "${staged_report_script}"
  COMMAND "${CMAKE_COMMAND}" -E copy "${report_script}" "${staged_report_script}"
  DEPENDS "${report_script}"
  COMMENT "staging ${SRPCTL_INSTALL_DATADIR}/report/make_report.py"
  VERBATIM)
add_custom_target(hostsim_data DEPENDS "${staged_report_script}")
add_dependencies(hostsim hostsim_data)
