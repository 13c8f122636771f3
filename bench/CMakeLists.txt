# Benchmarks (Google Benchmark from Debian); run by `make bench`, never by the tests.
find_package(benchmark REQUIRED)
add_subdirectory(riccati)
add_subdirectory(lambert)
add_subdirectory(astro)
# The firmware step on the host, for its callgrind instruction count (bench/firmware/count-instructions.sh).
add_subdirectory(firmware)
add_subdirectory(hostsim)
