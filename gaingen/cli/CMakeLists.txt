# The gaingen executable: a thin CLI over srpctl::gaingen.
find_package(CLI11 REQUIRED)
add_executable(gaingen main.cpp)
target_link_libraries(gaingen PRIVATE srpctl::gaingen CLI11::CLI11)
srpctl_host_target(gaingen)
# The C++ runtime and toml++ linked statically where no sanitizer needs the shared runtime: a design is
# a few tens of milliseconds of process, and the dynamic loader's symbol lookups were 2 M instructions
# of them. The C library stays shared: with a fully static glibc the first exception (the H-infinity
# search throws at each infeasible gamma) sorts every unwind entry of the binary, 22 M instructions.
if(NOT SRPCTL_SANITIZE AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(gaingen PRIVATE -static-libstdc++ -static-libgcc)
endif()
