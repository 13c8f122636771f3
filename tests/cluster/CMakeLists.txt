# The Slurm path of docs/montecarlo.md on a real one-node Slurm (Debian's slurm-wlm and munge), started and
# stopped by the test: the shipped docs/examples/montecarlo-submit.sh (the job array and the dependent merge),
# merged == unsharded byte for byte (its time: docs/montecarlo.md). It needs root and those packages, which
# make test installs (toolchains/install-debian-packages.sh), so without them it fails rather than skipping.
# Its own deadline (300 s) ends it, with its clean-up, before CTest's timeout would kill it.
add_test(NAME cluster.slurm COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh" "$<TARGET_FILE:hostsim>" 300)
set_tests_properties(cluster.slurm PROPERTIES LABELS cluster TIMEOUT 360)
