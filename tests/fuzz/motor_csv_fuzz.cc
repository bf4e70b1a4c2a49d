// Motor vectors as CSV (`tooluse execute`/`render --input`) and one line of
// them (`render --motor`): apps/motor_csv.h.
#include <sstream>

#include "apps/motor_csv.h"
#include "core/error.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tooluse;
  const std::string t = fuzz::text(data, size);
  try {
    std::istringstream in(t);
    apps::read_motor_rows(in, "fuzz.csv", 12);
  } catch (const core::InputError&) {
  }
  try {
    apps::parse_motor_line(t, "--motor", 1, 12);
  } catch (const core::InputError&) {
  }
  return 0;
}
