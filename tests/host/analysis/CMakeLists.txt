# Loop analysis: analytic margins, Kalman's inequality for LQR, separation, disturbance rejection.
srpctl_catch_test(analysis_tests DESIGN_NUMERICS PREFIX "analysis." SOURCES analysis_test.cpp LIBRARIES srpctl::analysis srpctl::control)
target_include_directories(analysis_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/host/control")
