# Integrator steps and error against tolerance (Dormand–Prince 5(4) against analytic Kepler).
add_executable(integrator_tolerance integrator_tolerance.cpp)
target_link_libraries(integrator_tolerance PRIVATE srpctl::astro)
srpctl_host_target(integrator_tolerance)
