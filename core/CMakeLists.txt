# tooluse::core — what every layer shares: typed input errors, atomic file
# output, the validating TOML reader.
add_library(core STATIC
  atomic_file.cc
  fingerprint.cc
  folder_lock.cc
  output_file.cc
  output_folder.cc
  huge_block.cc
  host.cc
  nearest_name.cc
  number_text.cc
  subprocess.cc
  toml_canonical.cc
  toml_reader.cc
)
target_include_directories(core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(core PUBLIC tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
