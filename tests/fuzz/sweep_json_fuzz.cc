// A sweep folder's manifest (sweep.json) as `tooluse sweep` reads it to
// resume or refuse (apps/sweep_plan.h).
#include <filesystem>

#include "apps/sweep_plan.h"
#include "core/error.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tooluse;
  const std::filesystem::path dir = fuzz::scratch() / "sweep";
  std::filesystem::create_directories(dir);
  fuzz::write_file("sweep/sweep.json", data, size);
  apps::SweepSettings s;
  s.conditions_text = "H0-MB";
  s.trials = 1;
  s.iterations = 10;
  s.out = dir;
  try {
    apps::plan_sweep(s);
  } catch (const core::InputError&) {
  }
  return 0;
}
