#pragma once
// What every fuzz target shares (scripts/fuzz, docs/reliability.md). A
// target feeds its input to one parser of outside input; the parser must
// either accept it or throw core::InputError. Anything else (a crash, a
// sanitizer report, a leak, a hang, any other exception escaping) is a
// finding: libFuzzer stops and saves the input.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace tooluse::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A scratch folder of this process (the parsers that read files read it).
inline std::filesystem::path scratch() {
  static const std::filesystem::path dir = [] {
    auto p = std::filesystem::temp_directory_path() /
             ("tooluse-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    return p;
  }();
  return dir;
}

inline std::string write_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = scratch() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p.string();
}

}  // namespace tooluse::fuzz
