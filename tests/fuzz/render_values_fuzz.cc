// The values of `tooluse render --size` and `--view` (apps/render_values.h).
#include "apps/render_values.h"
#include "core/error.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tooluse;
  const std::string t = fuzz::text(data, size);
  try {
    apps::parse_size(t);
  } catch (const core::InputError&) {
  }
  try {
    apps::parse_view(t);
  } catch (const core::InputError&) {
  }
  return 0;
}
