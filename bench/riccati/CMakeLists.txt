# CARE/DARE solve time on random stabilizable systems (Google Benchmark).
add_executable(bench_riccati riccati_bench.cpp)
target_link_libraries(bench_riccati PRIVATE srpctl::control benchmark::benchmark_main)
srpctl_host_target(bench_riccati)
