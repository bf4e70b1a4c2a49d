// A condition file (learning/agents/condition.h): its keys, its architecture
// (a built-in name, or "arch.toml" beside it: a fixed small module graph),
// and a trial built from it, as `tooluse run` builds one before it writes.
#include "core/error.h"
#include "fuzz_support.h"
#include "learning/agents/condition.h"
#include "learning/experiment/trial.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tooluse;
  static const std::string arch = [] {
    const std::string a =
        "description = \"two\"\n[spaces]\nends = \"1, 4, 22-23\"\n"
        "[[module]]\nname = \"m1\"\ninput = \"motor\"\noutput = \"ends\"\n"
        "[[module]]\nname = \"m2\"\ninput = \"ends\"\noutput = \"boxes\"\n";
    return fuzz::write_file("arch.toml", reinterpret_cast<const std::uint8_t*>(a.data()),
                            a.size());
  }();
  const std::string path = fuzz::write_file("Condition.toml", data, size);
  try {
    learning::load_condition(path);
    learning::TrialConfig c;
    c.condition = path;
    c.iterations = 5;
    learning::Trial trial(c);
    trial.resolved_json().dump();
  } catch (const core::InputError&) {
  }
  return 0;
}
