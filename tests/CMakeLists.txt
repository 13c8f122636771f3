# Host unit tests (Catch2 v2 from Debian) run on the host presets; target tests run on every preset,
# through CMAKE_CROSSCOMPILING_EMULATOR when cross-compiling.
# Test-only code shared by host and target tests (tests/support): the matrix-vector kernels.
add_library(srpctl_test_support INTERFACE)
target_include_directories(srpctl_test_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_link_libraries(srpctl_test_support INTERFACE srpctl::firmware)

if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(host)
  add_subdirectory(install)  # the installed package, built against natively and cross
  add_subdirectory(cluster)  # a one-node Slurm cluster runs a Monte Carlo job array
  add_subdirectory(fuzz)     # the mission loader's and hostsim merge's inputs, fuzzed for a bounded time
endif()
add_subdirectory(target)
add_subdirectory(link)
add_subdirectory(c_entry)
add_subdirectory(hil)
add_subdirectory(soak)
