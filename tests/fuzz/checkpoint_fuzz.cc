// The resume snapshot's parts that read outside bytes
// (learning/experiment/checkpoint.h): the dataset log's records, and the
// trial state a snapshot holds (whose checksum a damaged file fails first;
// here the parser behind it gets the bytes directly).
#include <sstream>

#include "core/error.h"
#include "fuzz_support.h"
#include "learning/experiment/checkpoint.h"
#include "learning/experiment/trial.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tooluse;
  const std::string t = fuzz::text(data, size);
  try {
    const char* at = t.data();
    learning::IterationRecord r;
    for (int k = 0; k < 1000 && learning::decode_record(at, t.data() + t.size(), r); ++k) {
    }
  } catch (const core::InputError&) {
  }
  for (const char* condition : {"H1", "H0-TR"}) {
    learning::TrialConfig c;
    c.condition = condition;
    c.iterations = 5;
    learning::Trial trial(c);
    try {
      std::istringstream in(t);
      trial.load_state(in);
    } catch (const core::InputError&) {
    }
  }
  return 0;
}
