# Optional C++ micro-benchmarks (Google Benchmark). Skipped, with a note, when the library is
# missing: nothing else depends on them.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(broad_phase_bench broad_phase_bench.cc)
  target_link_libraries(broad_phase_bench PRIVATE compax_contact benchmark::benchmark)
  add_executable(random_bed_bench random_bed_bench.cc)
  target_link_libraries(random_bed_bench PRIVATE compax_solver benchmark::benchmark)
else()
  message(STATUS "Google Benchmark not found: bench/broad_phase_bench is not built")
endif()
