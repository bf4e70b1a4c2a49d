// The renderer's costs (docs/benchmarks.md, "Renderer"): one 800x800 frame
// drawn and encoded as PNG, its parts, a snapshot, a 50-frame sequence to
// files, and the one-off cost of a context and its first frame.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <sstream>

#include "render/gl_context.h"
#include "render/painter.h"
#include "render/png_writer.h"
#include "render/scene_builder.h"
#include "sim/environment.h"

namespace {

using namespace tooluse;

// docs/model.md §8, paper profile: stick 1 grasped and the sphere moved.
const std::vector<double> kMovement = {0.553673,  0.525472,  0.075942,  0.920128,
                                       -0.269087, -0.038070, -0.377085, -0.703693,
                                       -0.730274, 0.434418,  -0.070703, -0.767364};

struct Setup {
  std::shared_ptr<const sim::Profile> profile = sim::load_profile("paper");
  render::Style style = render::load_style(render::default_style_path());
  render::View view{style.default_view, 800, 800};
  render::SceneBuilder builder{profile->environment, style};
  std::vector<sim::SceneState> states =
      sim::Environment(profile, sim::EngineKind::analytic).execute(kMovement, true).states;
  render::Painter painter{render::process_context(), style};
  std::vector<std::string> caption{"paper profile \u00b7 analytic engine \u00b7 step 49",
                                   "holding the long stick"};
};

Setup& setup() {
  static Setup s;  // one context and painter per process, as in `tooluse render`
  return s;
}

void BM_RenderFramePng800(benchmark::State& state) {
  Setup& s = setup();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const render::DrawList list = s.builder.frame(s.states.back(), s.view.box(), s.caption);
    const render::Image image = s.painter.paint(list, s.view);
    std::ostringstream png;
    render::write_png(image, png, "memory");
    bytes = png.str().size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["png_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_RenderFramePng800)->Unit(benchmark::kMillisecond);

void BM_BuildDrawList(benchmark::State& state) {
  Setup& s = setup();
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.builder.frame(s.states.back(), s.view.box(), s.caption));
  }
}
BENCHMARK(BM_BuildDrawList)->Unit(benchmark::kMicrosecond);

void BM_Paint800(benchmark::State& state) {
  Setup& s = setup();
  const render::DrawList list = s.builder.frame(s.states.back(), s.view.box(), s.caption);
  for (auto _ : state) benchmark::DoNotOptimize(s.painter.paint(list, s.view));
}
BENCHMARK(BM_Paint800)->Unit(benchmark::kMillisecond);

void BM_Paint800Antialias(benchmark::State& state) {
  // What the anti-aliasing fringes cost: width 0 (none) against 1 pixel.
  Setup& s = setup();
  render::Style style = s.style;
  style.antialias = static_cast<double>(state.range(0));
  render::Painter painter(render::process_context(), style);
  const render::DrawList list = s.builder.frame(s.states.back(), s.view.box(), s.caption);
  for (auto _ : state) benchmark::DoNotOptimize(painter.paint(list, s.view));
}
BENCHMARK(BM_Paint800Antialias)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_EncodePng800(benchmark::State& state) {
  Setup& s = setup();
  const render::Image image =
      s.painter.paint(s.builder.frame(s.states.back(), s.view.box(), s.caption), s.view);
  const render::PngOptions options{static_cast<int>(state.range(0)), state.range(1) != 0, ""};
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::ostringstream png;
    render::write_png(image, png, "memory", options);
    bytes = png.str().size();
  }
  state.counters["png_bytes"] = static_cast<double>(bytes);
}
// (level, filter): the default (1, none) against zlib's default level with filtering.
BENCHMARK(BM_EncodePng800)->Args({1, 0})->Args({6, 1})->Unit(benchmark::kMillisecond);

void BM_SnapshotPng800(benchmark::State& state) {
  Setup& s = setup();
  for (auto _ : state) {
    const render::DrawList list = s.builder.snapshot(s.states, 8, s.view.box(), s.caption);
    std::ostringstream png;
    render::write_png(s.painter.paint(list, s.view), png, "memory");
    benchmark::DoNotOptimize(png.str().size());
  }
}
BENCHMARK(BM_SnapshotPng800)->Unit(benchmark::kMillisecond);

void BM_FrameSequence50(benchmark::State& state) {
  // As `tooluse render --frames`: 50 frames of 800x800 to PNG files.
  Setup& s = setup();
  const auto dir = std::filesystem::temp_directory_path() / "tooluse_render_bench";
  std::filesystem::create_directories(dir);
  for (auto _ : state) {
    for (int t = 0; t < 50; ++t) {
      const render::DrawList list = s.builder.frame(s.states[t + 1], s.view.box(), s.caption);
      render::save_png(s.painter.paint(list, s.view),
                       dir / ("frame_" + std::to_string(t) + ".png"));
    }
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_FrameSequence50)->Unit(benchmark::kMillisecond);

void BM_NewContextAndFirstFrame(benchmark::State& state) {
  // The one-off cost a `tooluse render` process pays: a context, the
  // painter's framebuffers, and the first frame (Mesa compiles its shaders).
  Setup& s = setup();
  const render::DrawList list = s.builder.frame(s.states.back(), s.view.box(), s.caption);
  for (auto _ : state) {
    auto context = render::create_osmesa_context();
    render::Painter painter(*context, s.style);
    benchmark::DoNotOptimize(painter.paint(list, s.view));
  }
  render::process_context();  // current again for whatever runs next
}
BENCHMARK(BM_NewContextAndFirstFrame)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
