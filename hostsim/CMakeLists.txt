# hostsim — the double-precision truth model and every way to run the firmware against it (host only).
# astro: two-body dynamics, Lambert, Kepler, integration, SRP; sim: scenario, firmware in the loop,
# methods and metrics; app: the hostsim executable.
add_subdirectory(astro)
add_subdirectory(sim)
add_subdirectory(app)
