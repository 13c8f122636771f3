# Tests of srpctl::astro against published vectors, identities and the values printed by
# tests/reference/astro/make_reference.py (scipy), and of the own Dormand–Prince against Boost.Odeint.
find_package(Boost REQUIRED)
# srpctl::mission: the classical elements of force_model_test (COE2RV, orbital_elements.hpp).
srpctl_catch_test(astro_tests PREFIX "astro."
  SOURCES kepler_test.cpp lambert_test.cpp dopri5_test.cpp encke_test.cpp srp_test.cpp time_test.cpp
  sun_moon_test.cpp third_body_test.cpp atmosphere_test.cpp shadow_test.cpp gravity_field_test.cpp
  earth_orientation_test.cpp force_model_test.cpp differential_correction_test.cpp
  LIBRARIES srpctl::astro srpctl::mission Boost::headers)
target_include_directories(astro_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/reference/astro")
# gravity_field_test reads data/gravity/ through SRPCTL_SOURCE_DIR.
target_compile_definitions(astro_tests PRIVATE "SRPCTL_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
