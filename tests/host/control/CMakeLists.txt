# Tests of srpctl::control against Octave references (tests/reference/control/*.inc) and identities.
add_executable(control_tests
  expm_test.cpp
  discretize_test.cpp
  structure_test.cpp
  lyapunov_test.cpp
  schur_test.cpp
  riccati_test.cpp
  hinf_test.cpp)
target_include_directories(control_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/reference/control")
target_link_libraries(control_tests PRIVATE srpctl_catch_main srpctl::control Catch2::Catch2)
srpctl_host_target(control_tests)
srpctl_catch_tests(control_tests "control.")
