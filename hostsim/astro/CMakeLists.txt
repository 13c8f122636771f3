# srpctl::astro — the astrodynamics of the truth model: Lambert (Izzo 2015), universal-variable Kepler
# propagation, Dormand–Prince 5(4) integration of the Encke deviation, SRP models and shadow (cylindrical,
# conical); time scales and Earth rotation, low-precision Sun and Moon, third-body perturbations, the
# spherical-harmonic gravity field, atmospheres and drag; the composed force model and the differential correction
# of a transfer arc under it.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(srpctl_astro
  src/kepler.cpp
  src/lambert.cpp
  src/dopri5.cpp
  src/encke.cpp
  src/gravity_field.cpp
  src/srp.cpp
  src/time.cpp
  src/earth_orientation.cpp
  src/sun_moon.cpp
  src/third_body.cpp
  src/atmosphere.cpp
  src/shadow.cpp
  src/force_model.cpp
  src/differential_correction.cpp)
add_library(srpctl::astro ALIAS srpctl_astro)
target_include_directories(srpctl_astro PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(srpctl_astro PUBLIC Eigen3::Eigen)
srpctl_host_target(srpctl_astro)
