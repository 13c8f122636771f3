# The hostsim executable: a thin CLI over srpctl::astro and srpctl::hostsim_sim.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(hostsim main.cpp hil_command.cpp)
target_link_libraries(hostsim PRIVATE srpctl::astro srpctl::hostsim_sim CLI11::CLI11 nlohmann_json::nlohmann_json)
srpctl_host_target(hostsim)
# `hostsim report` runs the matplotlib report script with Debian's Python (numpy, matplotlib).
set(SRPCTL_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with matplotlib, for hostsim report")
target_compile_definitions(hostsim PRIVATE "SRPCTL_PYTHON=\"${SRPCTL_PYTHON}\""
                           "SRPCTL_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\""
                           "SRPCTL_REPORT_SCRIPT=\"${PROJECT_SOURCE_DIR}/hostsim/report/make_report.py\"")
