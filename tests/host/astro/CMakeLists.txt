# Tests of srpctl::astro against published vectors, identities and the values printed by
# tests/reference/astro/make_reference.py (scipy), and of the own Dormand–Prince against Boost.Odeint.
find_package(Boost REQUIRED)
add_executable(astro_tests kepler_test.cpp lambert_test.cpp dopri5_test.cpp encke_test.cpp srp_test.cpp)
target_include_directories(astro_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/reference/astro")
target_link_libraries(astro_tests PRIVATE srpctl_catch_main srpctl::astro Catch2::Catch2 Boost::headers)
srpctl_host_target(astro_tests)
srpctl_catch_tests(astro_tests "astro.")
