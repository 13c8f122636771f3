# Loop analysis: analytic margins, Kalman's inequality for LQR, separation, disturbance rejection.
add_executable(analysis_tests analysis_test.cpp)
target_link_libraries(analysis_tests PRIVATE srpctl_catch_main srpctl::analysis srpctl::control Catch2::Catch2)
target_include_directories(analysis_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/host/control")
srpctl_host_target(analysis_tests)
srpctl_catch_tests(analysis_tests "analysis.")
