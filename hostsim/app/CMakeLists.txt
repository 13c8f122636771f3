# The hostsim executable: a thin CLI over srpctl::astro and srpctl::hostsim_sim.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(hostsim main.cpp)
target_link_libraries(hostsim PRIVATE srpctl::astro srpctl::hostsim_sim CLI11::CLI11 nlohmann_json::nlohmann_json)
srpctl_host_target(hostsim)
