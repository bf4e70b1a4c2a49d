# libFuzzer targets, one per parser of outside input (docs/reliability.md).
# Built only with -DTOOLUSE_FUZZ=ON by clang, the whole tree then compiled
# with -fsanitize=fuzzer-no-link,address,undefined (scripts/fuzz does it).
set(TOOLUSE_FUZZ_TARGETS
  profile_toml style_toml architecture condition motor_csv render_values checkpoint sweep_json goal_set
  CACHE INTERNAL "the fuzz targets")
foreach(target ${TOOLUSE_FUZZ_TARGETS})
  add_executable(${target}_fuzz ${target}_fuzz.cc)
  target_link_libraries(${target}_fuzz PRIVATE cli)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
