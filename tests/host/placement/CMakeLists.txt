# Pole placement: against scipy.signal.place_poles (tests/reference/placement) and identities.
srpctl_catch_test(placement_tests DESIGN_NUMERICS PREFIX "placement." SOURCES place_test.cpp LIBRARIES srpctl::placement)
# The reference tables, and the internal header for the update-order test.
target_include_directories(placement_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/reference/placement"
  "${PROJECT_SOURCE_DIR}/gaingen/placement/src")
