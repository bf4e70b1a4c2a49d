// A profile file (sim/profile.h) and its [learning] table
// (learning/agents/learning_params.h), from text.
#include "core/error.h"
#include "core/toml_reader.h"
#include "fuzz_support.h"
#include "learning/agents/learning_params.h"
#include "sim/profile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tooluse;
  try {
    auto doc = core::TableReader::parse_text(fuzz::text(data, size), "fuzz.toml");
    auto profile = sim::parse_profile(doc, "fuzz.toml", "fuzz");
    learning::read_learning_params(*profile);
  } catch (const core::InputError&) {
  }
  return 0;
}
