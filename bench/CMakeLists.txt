# Google Benchmark suite: `build/bin/tooluse_bench`. Figures go to docs/benchmarks.md.
add_executable(tooluse_bench
  sim_bench.cc
  box2d_engine_bench.cc
  render_bench.cc
  learning_bench.cc
)
target_link_libraries(tooluse_bench PRIVATE sim render learning benchmark::benchmark_main)
