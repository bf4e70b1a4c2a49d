// The renderer's style file (render/style.h).
#include "core/error.h"
#include "fuzz_support.h"
#include "render/style.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tooluse;
  const std::string path = fuzz::write_file("style.toml", data, size);
  try {
    render::load_style(path);
  } catch (const core::InputError&) {
  }
  return 0;
}
