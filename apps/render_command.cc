// `tooluse render`: pictures of the scene and of movements (PNG), drawn off
// screen: a frame at one step, a snapshot of a whole movement, or every
// step as a frame sequence for ffmpeg.
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "apps/commands.h"
#include "apps/environment_options.h"
#include "apps/motor_csv.h"
#include "apps/render_values.h"
#include "core/error.h"
#include "core/output_file.h"
#include "core/output_folder.h"
#include "render/caption.h"
#include "render/gl_context.h"
#include "render/painter.h"
#include "render/picture.h"
#include "render/png_reader.h"
#include "render/png_writer.h"
#include "render/scene_builder.h"
#include "render/scene_drawing.h"
#include "sim/scene_engine.h"
#include "render/style.h"
#include "render/view.h"

namespace tooluse::apps {

namespace {

namespace fs = std::filesystem;

struct RenderOptions {
  EnvironmentOptions environment;
  std::string motor;   // "v1,...,v12"
  std::string input;   // a motor CSV file
  int line = 0;        // the line-th motor vector of `input`, 1-based; 0: not given
  std::string step;    // "rest" or 0..steps-1; empty: the last step
  int snapshots = -1;  // given: a snapshot with this many ghosted poses; -1: not given
  std::string frames;  // a folder: every step as a frame
  std::string size = "800x800";
  std::string view;   // "xmin,xmax,ymin,ymax"; empty: the style's default
  std::string style;  // empty: assets/render/style.toml
  std::string output;
  bool no_caption = false;
};

// The index into Outcome::states (0 = rest, t + 1 = after step t).
int parse_step(const std::string& text, int steps) {
  if (text == "rest") return 0;
  int t = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), t);
  if (ec != std::errc() || end != text.data() + text.size()) t = -1;
  return render::step_state_index(t, steps, "--step '" + text + "'");
}

std::optional<std::vector<double>> read_motor(const RenderOptions& o, int dims) {
  if (!o.motor.empty()) return parse_motor_line(o.motor, "--motor", 1, dims);
  if (o.input.empty()) return std::nullopt;
  std::ifstream in(o.input);
  if (!in) throw core::InputError("cannot read '" + o.input + "'");
  const std::vector<MotorRow> rows = read_motor_rows(in, o.input, dims);
  const int n = o.line == 0 ? 1 : o.line;
  if (n < 1 || n > static_cast<int>(rows.size())) {
    throw core::InputError("--line " + std::to_string(n) + ": '" + o.input + "' holds " +
                           std::to_string(rows.size()) + " motor vector(s)");
  }
  return rows[n - 1].values;
}

// The "Software" text of every PNG this command writes: what lets --output
// and --frames tell a picture of theirs, which they may replace, from a
// user's file of the same name.
constexpr const char* kSoftware = "tooluse render";

bool written_by_render(const fs::path& path) {
  return render::png_software(path).rfind(kSoftware, 0) == 0;
}

render::PngOptions png_options() {
  render::PngOptions options;
  options.software = kSoftware;
  return options;
}

// frame_0000.png, frame_0001.png, ...: a name frame_name gives.
bool is_frame_name(const std::string& name) {
  if (name.size() < 14 || name.rfind("frame_", 0) != 0 ||
      name.compare(name.size() - 4, 4, ".png") != 0) {
    return false;
  }
  const std::string digits = name.substr(6, name.size() - 10);
  return digits.find_first_not_of("0123456789") == std::string::npos;
}

// Frames are written whole into a staging folder inside DIR (same file
// system), then renamed into place only once every frame is encoded: a
// failure on the way leaves DIR as it was (and removes DIR if this command
// created it). DIR must be new, empty, or hold nothing but the frames of an
// earlier --frames (regular files frame_NNNN.png whose PNG names tooluse
// render): those are replaced, and those the new sequence does not have
// (after a profile with more steps) removed, so that DIR holds one movement.
class FrameStaging {
 public:
  explicit FrameStaging(fs::path dir) : dir_(std::move(dir)) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(dir_, ec)) && !fs::is_directory(dir_, ec)) {
      throw core::InputError("--frames '" + dir_.string() + "' exists and is not a folder");
    }
    core::refuse_inside_run_or_report(dir_, "--frames");
    if (fs::exists(dir_, ec)) {
      for (auto it = fs::directory_iterator(dir_, ec); !ec && it != fs::directory_iterator();
           it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::error_code e;
        if (!is_frame_name(name) || it->is_symlink(e) || !it->is_regular_file(e) ||
            !written_by_render(it->path())) {
          throw core::InputError("--frames '" + dir_.string() + "' holds '" + name +
                                 "', which is not a frame of an earlier --frames; frames go "
                                 "into a new or empty folder, or one holding only such frames");
        }
        old_frames_.push_back(name);
      }
      if (ec) throw core::InputError("cannot read '" + dir_.string() + "': " + ec.message());
    }
    created_dir_ = fs::create_directories(dir_, ec);
    if (ec) throw core::InputError("cannot create '" + dir_.string() + "': " + ec.message());
    // A fresh name (mkdtemp): never a folder that was there.
    std::string staging = (dir_ / ".tooluse-frames.tmp-XXXXXX").string();
    if (::mkdtemp(staging.data()) == nullptr) {
      const int error = errno;
      cleanup();
      throw core::InputError("cannot write into '" + dir_.string() + "': " +
                             std::strerror(error));
    }
    staging_ = staging;
  }
  ~FrameStaging() {
    if (!committed_) cleanup();
  }
  FrameStaging(const FrameStaging&) = delete;
  FrameStaging& operator=(const FrameStaging&) = delete;

  fs::path stage(const std::string& name) {
    names_.push_back(name);
    return staging_ / name;
  }
  void commit() {
    for (const std::string& name : names_) {
      std::error_code ec;
      fs::rename(staging_ / name, dir_ / name, ec);
      if (ec) throw core::InputError("cannot rename onto '" + (dir_ / name).string() + "'");
    }
    for (const std::string& name : old_frames_) {
      if (std::find(names_.begin(), names_.end(), name) == names_.end()) {
        std::error_code ignored;
        fs::remove(dir_ / name, ignored);
      }
    }
    std::error_code ignored;
    fs::remove(staging_, ignored);
    committed_ = true;
  }

 private:
  void cleanup() {
    std::error_code ignored;
    if (!staging_.empty()) fs::remove_all(staging_, ignored);
    if (created_dir_) fs::remove(dir_, ignored);  // only removes it if empty
  }
  fs::path dir_;
  fs::path staging_;
  std::vector<std::string> names_;
  std::vector<std::string> old_frames_;  // checked: frames an earlier --frames wrote
  bool created_dir_ = false;
  bool committed_ = false;
};

std::string frame_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", index);
  return name;
}

// The picture is a PNG whatever it is called: a file whose name says
// another format (x.jpg) would lie to whatever opens it by its extension,
// so only .png is written. In any case (.PNG too): the name is then true,
// and cameras and other systems write upper-case extensions. A pipe or a
// device (/dev/stdout, a FIFO) is not a file that a name describes: any.
void check_png_name(const std::string& output) {
  std::error_code ec;
  const fs::file_status st = fs::status(output, ec);
  if (fs::is_fifo(st) || fs::is_character_file(st)) return;
  std::string ext = fs::path(output).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".png") {
    throw core::InputError("--output '" + output +
                           "': tooluse render writes PNG pictures; name the file .png");
  }
}

void run_render(const RenderOptions& o) {
  // Every option is checked before anything is computed or written.
  const bool snapshot = o.snapshots != -1;
  const int modes = (!o.step.empty()) + snapshot + (!o.frames.empty());
  if (modes > 1) throw core::InputError("choose one of --step, --snapshots and --frames");
  if (!o.frames.empty() && !o.output.empty()) {
    throw core::InputError("--frames writes a folder of frames: --output is not used with it");
  }
  if (o.frames.empty() && o.output.empty()) {
    throw core::InputError("--output FILE is required (or --frames DIR for a frame sequence)");
  }
  if (!o.output.empty()) check_png_name(o.output);
  if (o.line != 0 && o.input.empty()) throw core::InputError("--line needs --input FILE");
  const auto [width, height] = parse_size(o.size);
  const render::Style style =
      render::load_style(o.style.empty() ? render::default_style_path() : o.style);
  const render::View view(o.view.empty() ? style.default_view : parse_view(o.view), width, height);

  sim::Environment env = o.environment.make();
  const sim::EnvironmentDef& def = env.profile().environment;
  const int steps = def.dmp.steps;
  const std::optional<std::vector<double>> motor = read_motor(o, env.motor_dims());
  std::optional<int> shown;  // index into the states of a frame
  if (!o.step.empty()) shown = parse_step(o.step, steps);
  if (snapshot) {
    render::check_snapshots(o.snapshots, steps, "--snapshots " + std::to_string(o.snapshots));
  }
  if (!motor && ((shown && *shown != 0) || snapshot || !o.frames.empty())) {
    throw core::InputError(
        "no movement given: --motor or --input is needed for a step, a snapshot or frames "
        "(without them the picture is the scene at rest)");
  }

  // Where the pictures go is checked before they are drawn.
  std::unique_ptr<FrameStaging> staging;
  std::unique_ptr<core::OutputFile> output;
  if (!o.frames.empty()) {
    staging = std::make_unique<FrameStaging>(o.frames);
  } else {
    output = std::make_unique<core::OutputFile>(o.output, "--output", written_by_render,
                                                "a PNG written by tooluse render");
  }

  const std::string head = render::caption_head(env.profile().name, env.engine(), env.contact());
  if (!env.profile().scene.classic) {
    // Any other scene: its frames, drawn by SceneDrawing.
    const sim::SceneDef& scene = env.profile().scene;
    const std::vector<sim::SceneFrame> frames =
        motor ? env.execute(*motor, /*record_states=*/true).frames
              : std::vector<sim::SceneFrame>{sim::scene_rest_frame(scene)};
    render::PictureSpec spec;
    spec.caption = !o.no_caption;
    const render::SceneDrawing drawing(scene, style);
    render::Painter painter(render::process_context(), style);
    if (!o.frames.empty()) {
      for (int t = 0; t < steps; ++t) {
        spec.state = t + 1;
        const render::DrawList list = render::scene_picture(drawing, frames, spec, view.box(), head);
        render::save_png(painter.paint(list, view), staging->stage(frame_name(t)), png_options());
      }
      staging->commit();
      return;
    }
    if (snapshot) spec.snapshots = o.snapshots;
    spec.state = shown;
    const render::DrawList list = render::scene_picture(drawing, frames, spec, view.box(), head);
    render::write_png(painter.paint(list, view), output->stream(), o.output, png_options());
    output->commit();
    return;
  }
  std::vector<sim::SceneState> states;
  if (motor) {
    states = env.execute(*motor, /*record_states=*/true).states;
  } else {
    states = {sim::rest_state(def)};
  }
  render::PictureSpec spec;
  spec.caption = !o.no_caption;
  const render::SceneBuilder builder(def, style);
  render::Painter painter(render::process_context(), style);
  if (!o.frames.empty()) {
    for (int t = 0; t < steps; ++t) {
      spec.state = t + 1;
      const render::DrawList list = render::picture(builder, def, states, spec, view.box(), head);
      render::save_png(painter.paint(list, view), staging->stage(frame_name(t)), png_options());
    }
    staging->commit();
    return;
  }
  if (snapshot) spec.snapshots = o.snapshots;
  spec.state = shown;
  const render::DrawList list = render::picture(builder, def, states, spec, view.box(), head);
  render::write_png(painter.paint(list, view), output->stream(), o.output, png_options());
  output->commit();
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Draw the scene, or a movement, as PNG (off screen: no display, no GPU)");
  cmd->footer(
      "Three kinds of picture:\n"
      "  a frame      the scene at one step (--step T, T in 0..49 or 'rest'; default: the last)\n"
      "  a snapshot   the whole movement in one image: K earlier poses of the arm, fainter the\n"
      "               older, the paths of the hand, of the far ends of the sticks that moved\n"
      "               and of the sphere (--snapshots K)\n"
      "  frames       every step as DIR/frame_0000.png ... DIR/frame_0049.png (--frames DIR),\n"
      "               e.g. then: ffmpeg -framerate 25 -i DIR/frame_%04d.png movement.mp4\n"
      "The movement is one motor vector (--motor, or --input and --line); the picture shows\n"
      "what the chosen engine did with it. Without a movement: the scene at rest.\n"
      "Colours, sizes and the default view: assets/render/style.toml (--style to use another).");
  options->environment.add_to(*cmd);
  cmd->add_option("--motor", options->motor,
                  "the motor vector, comma-separated (\"v1,...,v12\", each in [-1,1])")
      ->type_name("V,...");
  CLI::Option* input =
      cmd->add_option("--input", options->input, "a motor-vector CSV file (as for execute)")
          ->type_name("FILE");
  cmd->add_option("--line", options->line,
                  "with --input: take the N-th motor vector of the file (1-based; comment and "
                  "blank lines not counted; default 1)")
      ->type_name("N")
      ->needs(input);
  CLI::Option* step = cmd->add_option(
      "--step", options->step, "a frame at step T (0..49) or 'rest' (default: the last step)");
  step->type_name("T");
  CLI::Option* snapshots = cmd->add_option(
      "--snapshots", options->snapshots, "a snapshot of the movement with K ghosted poses (1..50)");
  snapshots->type_name("K");
  CLI::Option* frames = cmd->add_option(
      "--frames", options->frames,
      "write every step as a frame into DIR: new, empty, or holding only the frames of an "
      "earlier --frames (replaced)");
  frames->type_name("DIR");
  step->excludes(snapshots)->excludes(frames);
  snapshots->excludes(frames);
  cmd->add_option("--size", options->size, "image size in pixels, 16..4096 per side")
      ->type_name("WxH")
      ->capture_default_str();
  cmd->add_option("--view", options->view,
                  "the scene rectangle shown (default: the style's, every box visible); it grows "
                  "to the image's aspect, keeping discs round. Write --view=-1,1,0,1.5 when it "
                  "starts with a minus sign")
      ->type_name("XMIN,XMAX,YMIN,YMAX");
  cmd->add_option("--output", options->output,
                  "the PNG file (frame or snapshot), named .png (or .PNG): new, or one tooluse "
                  "render wrote (replaced)")
      ->type_name("FILE");
  cmd->add_option("--style", options->style, "a style file (default: assets/render/style.toml)")
      ->type_name("FILE");
  cmd->add_flag("--no-caption", options->no_caption,
                "leave out the caption (profile, engine, step, what is held, where the sphere is)");
  cmd->callback([options] { run_render(*options); });
}

}  // namespace tooluse::apps
