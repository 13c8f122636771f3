# The gaingen executable: a thin CLI over srpctl::gaingen.
find_package(CLI11 REQUIRED)
add_executable(gaingen main.cpp)
target_link_libraries(gaingen PRIVATE srpctl::gaingen CLI11::CLI11)
srpctl_host_target(gaingen)
