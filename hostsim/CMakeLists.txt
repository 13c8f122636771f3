# hostsim — the double-precision truth model and every way to run the firmware against it (host only).
# astro (two-body dynamics, Lambert, Kepler, integration, forces, time) is added by the top level, before gaingen,
# whose mission loader uses it. sim: scenario, firmware in the loop, methods and metrics; app: the hostsim executable.
add_subdirectory(sim)
add_subdirectory(app)
