find_package(Catch2 2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
include(Catch)

# The Catch2 cases of a test binary as CTests: one per TEST_CASE, so each failure mode is its own
# named test. The sanitized build runs each binary once instead: its expensive shared fixtures (a
# whole design with its loop analysis, computed once per process) and ASan's start-up are paid once,
# not once per case; Catch2 still names every failing case in the log.
function(srpctl_catch_tests target prefix)
  if(SRPCTL_SANITIZE)
    add_test(NAME "${prefix}all-cases" COMMAND ${target})
  else()
    catch_discover_tests(${target} TEST_PREFIX "${prefix}")
  endif()
endfunction()

add_library(srpctl_catch_main OBJECT catch_main.cpp)
target_link_libraries(srpctl_catch_main PUBLIC Catch2::Catch2)
srpctl_host_target(srpctl_catch_main)

# Firmware on the host: arithmetic against exact integer and extended-precision references, the
# control step against an Eigen double-precision implementation of the same equations.
add_executable(firmware_tests fixed_point_test.cpp linalg_test.cpp controller_test.cpp controller_fault_test.cpp
  controller_replay_test.cpp)
target_link_libraries(firmware_tests PRIVATE srpctl_catch_main srpctl::firmware Catch2::Catch2 Eigen3::Eigen)
# The committed fault trace that every target replays (docs/trace-format.md).
target_compile_definitions(firmware_tests PRIVATE
  "SRPCTL_FAULT_TRACE=\"${PROJECT_SOURCE_DIR}/tests/target/traces/faults.trace\"")
srpctl_host_target(firmware_tests)
srpctl_catch_tests(firmware_tests "firmware.")
# Host tests of gaingen and hostsim parts, one folder each.
foreach(part mission control placement analysis astro gaingen hostsim link)
  add_subdirectory(${part})
endforeach()
