# Google Benchmark suite: `build/bin/tooluse_bench`. Figures go to docs/benchmarks.md.
add_executable(tooluse_bench
  sim_bench.cc
  box2d_engine_bench.cc
)
target_link_libraries(tooluse_bench PRIVATE sim benchmark::benchmark_main)

# The renderer's benchmarks, when the render layer is built.
if(TARGET render)
  target_sources(tooluse_bench PRIVATE render_bench.cc)
  target_link_libraries(tooluse_bench PRIVATE render)
endif()
# The learning layer's benchmarks (whole trials).
target_sources(tooluse_bench PRIVATE learning_bench.cc)
target_link_libraries(tooluse_bench PRIVATE learning)
