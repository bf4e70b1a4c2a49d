// A profile file (sim/profile.h) and its [learning] table
// (learning/agents/learning_params.h), from text; and the canonical text of
// any parsed document (core/toml_canonical.h, what a resume snapshot
// compares), which must equal itself line by line.
#include <string>

#include "core/error.h"
#include "core/toml_canonical.h"
#include "core/toml_reader.h"
#include "fuzz_support.h"
#include "learning/agents/learning_params.h"
#include "sim/profile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tooluse;
  try {
    auto doc = core::TableReader::parse_text(fuzz::text(data, size), "fuzz.toml");
    const std::string canonical = core::canonical_toml(*doc);
    if (!core::canonical_differences(canonical, canonical).empty()) __builtin_trap();
    auto profile = sim::parse_profile(doc, "fuzz.toml", "fuzz");
    learning::read_learning_params(*profile);
  } catch (const core::InputError&) {
  }
  return 0;
}
