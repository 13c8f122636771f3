# Time per Lambert solve (Izzo 2015): single revolution, and up to two revolutions (five solutions).
add_executable(lambert_bench lambert_bench.cpp)
target_link_libraries(lambert_bench PRIVATE srpctl::astro benchmark::benchmark_main)
srpctl_host_target(lambert_bench)
