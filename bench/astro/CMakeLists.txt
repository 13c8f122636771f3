# Integrator steps and error against tolerance (Dormand–Prince 5(4) against analytic Kepler).
add_executable(integrator_tolerance integrator_tolerance.cpp)
target_link_libraries(integrator_tolerance PRIVATE srpctl::astro)
srpctl_host_target(integrator_tolerance)
# The own Dormand–Prince 5(4) against Boost.Odeint's at equal accuracy: evaluations, steps, time (Google Benchmark).
find_package(Boost REQUIRED)
add_executable(dopri5_bench dopri5_bench.cpp)
target_link_libraries(dopri5_bench PRIVATE srpctl::astro Boost::headers benchmark::benchmark)
srpctl_host_target(dopri5_bench)
# The truth model's forces: acceleration_N per model and all together, one 1 s truth step of each, the shared parts
# (rotation N → F, Sun, Moon) and the differential correction of the leo-cubesat arc (Google Benchmark).
add_executable(force_model_bench force_model_bench.cpp)
target_link_libraries(force_model_bench PRIVATE srpctl::astro benchmark::benchmark)
target_compile_definitions(force_model_bench PRIVATE
  "SRPCTL_GRAVITY_FILE=\"${PROJECT_SOURCE_DIR}/data/gravity/GGM03S-degree20.txt\"")
srpctl_host_target(force_model_bench)
