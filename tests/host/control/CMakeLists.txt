# Tests of srpctl::control against Octave references (tests/reference/control/*.inc) and identities.
srpctl_catch_test(control_tests DESIGN_NUMERICS PREFIX "control."
  SOURCES expm_test.cpp discretize_test.cpp structure_test.cpp lyapunov_test.cpp schur_test.cpp riccati_test.cpp
          hinf_test.cpp
  LIBRARIES srpctl::control)
target_include_directories(control_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/reference/control")
