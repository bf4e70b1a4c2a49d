// An architecture file (learning/agents/module_graph.h), checked against the
// paper profile's sensory layout and resolved as config.json records it.
#include "core/error.h"
#include "fuzz_support.h"
#include "learning/agents/module_graph.h"
#include "sim/profile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tooluse;
  static const auto profile = sim::load_profile("paper");
  static const sim::SensoryLayout layout(profile->environment);
  const std::string path = fuzz::write_file("architecture.toml", data, size);
  try {
    auto g = learning::load_module_graph(path);
    learning::check_against(*g, layout, 12);
    learning::to_json(*g, layout, 12).dump();
  } catch (const core::InputError&) {
  }
  return 0;
}
