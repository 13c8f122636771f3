# Pole placement: against scipy.signal.place_poles (tests/reference/placement) and identities.
add_executable(placement_tests place_test.cpp)
target_link_libraries(placement_tests PRIVATE srpctl_catch_main srpctl::placement Catch2::Catch2)
# The reference tables, and the internal header for the update-order test.
target_include_directories(placement_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/reference/placement"
  "${PROJECT_SOURCE_DIR}/gaingen/placement/src")
srpctl_host_target(placement_tests)
srpctl_catch_tests(placement_tests "placement.")
