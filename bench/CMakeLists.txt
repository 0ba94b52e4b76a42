# Google Benchmark of one contact update (issue 3).  Not a test: run it by hand,
#   bench/bench_vepd --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(bench_vepd bench_vepd.cpp)
target_link_libraries(bench_vepd PRIVATE vepd_core benchmark::benchmark)
