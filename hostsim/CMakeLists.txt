# hostsim — the double-precision truth model and every way to run the firmware against it (host only).
# astro: two-body dynamics, Lambert, Kepler, integration, SRP; app: the hostsim executable.
add_subdirectory(astro)
add_subdirectory(app)
