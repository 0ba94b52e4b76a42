# Benchmarks, not tests: run them by hand (docs/performance.md).
# Google Benchmark of one contact update (issue 3):
#   bench/bench_vepd --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
if(benchmark_FOUND)
  add_executable(bench_vepd bench_vepd.cpp)
  target_link_libraries(bench_vepd PRIVATE vepd_core benchmark::benchmark)
endif()
# The production step's floor (issue 18): the bond list on a packing, without LAMMPS
#   bench/floor_vepd SAMPLE.data potentials/AC10.vepd --steps 4000 --dt 4e-6
add_executable(floor_vepd floor_vepd.cpp)
target_link_libraries(floor_vepd PRIVATE vepd_core)
