# Integrator steps and error against tolerance (Dormand–Prince 5(4) against analytic Kepler).
add_executable(integrator_tolerance integrator_tolerance.cpp)
target_link_libraries(integrator_tolerance PRIVATE srpctl::astro)
srpctl_host_target(integrator_tolerance)
# The own Dormand–Prince 5(4) against Boost.Odeint's at equal accuracy: evaluations, steps, time (Google Benchmark).
find_package(Boost REQUIRED)
add_executable(dopri5_bench dopri5_bench.cpp)
target_link_libraries(dopri5_bench PRIVATE srpctl::astro Boost::headers benchmark::benchmark)
srpctl_host_target(dopri5_bench)
