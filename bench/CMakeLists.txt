# Google Benchmark suite: `build/bin/tooluse_bench`. Figures go to docs/benchmarks.md.
add_executable(tooluse_bench
  sim_bench.cc
  box2d_engine_bench.cc
  render_bench.cc
  learning_bench.cc
  evaluation_bench.cc
  memory_bench.cc
  lwlr_bench.cc
  nanoflann_bench.cc
)
# nanoflann: the yardstick that nanoflann_bench.cc times the index against.
target_link_libraries(tooluse_bench PRIVATE sim render learning nanoflann::nanoflann
                                            benchmark::benchmark_main)

# The numerical soak (docs/reliability.md): a plain program, not a benchmark.
add_executable(numerical_soak numerical_soak.cc)
target_link_libraries(numerical_soak PRIVATE sim CLI11::CLI11)
