# The seam between hostsim and the firmware it compiles (seam_bench.cpp; module_bench.py runs it).
add_executable(seam_bench seam_bench.cpp)
target_link_libraries(seam_bench PRIVATE benchmark::benchmark srpctl::hostsim_sim srpctl_paper_gains)
srpctl_host_target(seam_bench)
add_dependencies(seam_bench srpctl_paper_sil)
