// tooluse.Environment's C++ half: the CLI's Environment (apps::
// EnvironmentOptions::make, so the same names and errors), executed one
// vector or a whole array at a time, and rendered into a NumPy array.
//
// It also gives a movement's positions at every step (python/trajectory.h),
// runs command trajectories directly (the step-by-step gym environment
// drives the arm so), the scene at rest, the scene's random stream as text
// (pickling) and the test goal sets resolved against its layout.
//
// Threads: an Environment keeps scratch state (one per thread: sim/environment.h),
// so each is guarded by its own mutex; a caller that has to wait for it
// waits with the GIL released. Batch execution releases the GIL for the
// whole loop, so other Python threads run meanwhile. Rendering uses the
// process's single GL context, behind one more mutex.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "apps/environment_options.h"
#include "apps/motor_csv.h"
#include "core/error.h"
#include "learning/agents/module_graph.h"
#include "learning/evaluation/test_goal_set.h"
#include "python/bindings.h"
#include "python/python_terms.h"
#include "python/trajectory.h"
#include "render/caption.h"
#include "render/gl_context.h"
#include "render/painter.h"
#include "render/picture.h"
#include "render/rgb_array.h"
#include "render/scene_builder.h"
#include "render/scene_drawing.h"
#include "sim/scene_engine.h"
#include "render/style.h"
#include "render/view.h"
#include "sim/classic_frame.h"
#include "sim/dmp.h"
#include "sim/environment.h"
#include "sim/motor_columns.h"
#include "sim/outcome.h"
#include "sim/rest_outcome.h"

namespace tooluse::python {

namespace py = pybind11;

namespace {

// Lists, tuples and integer arrays are converted; a C-contiguous float64
// array is used as it is, without a copy.
using Motors = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    s += (i ? ", " : "") + std::to_string(a.shape(i));
  }
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// The process's painter and style. Created on first use and never
// destroyed: the GL context it draws with is a function-local static that
// may be destroyed first at exit, and a painter must not outlive it.
class Renderer {
 public:
  static Renderer& get() {
    static Renderer* renderer = new Renderer;
    return *renderer;
  }
  std::mutex mutex;  // held while drawing

  // The style file's contents and a painter for it (caller holds `mutex`).
  // Read again when the file changed, as the CLI would read it each time: a
  // user editing a style in a notebook session sees the edit.
  const render::Style& style(const std::string& path) {
    std::error_code ec;
    const auto modified = std::filesystem::last_write_time(path, ec);
    if (!style_ || path != path_ || ec || modified != modified_) {
      painter_.reset();
      style_ = std::make_unique<render::Style>(render::load_style(path));
      path_ = path;
      modified_ = modified;
    }
    return *style_;
  }
  render::Painter& painter() {
    if (!painter_) painter_ = std::make_unique<render::Painter>(render::process_context(), *style_);
    return *painter_;
  }

 private:
  std::string path_;
  std::filesystem::file_time_type modified_{};
  std::unique_ptr<render::Style> style_;
  std::unique_ptr<render::Painter> painter_;
};

class PyEnvironment {
 public:
  PyEnvironment(std::string profile, std::string engine, std::optional<std::string> contact)
      : env_(make(std::move(profile), std::move(engine), contact.value_or(""))),
        dmp_(env_.profile().environment.dmp) {}

  // (sensory (S,), final (10,)) for one motor vector.
  py::tuple execute(const Motors& m) {
    const int dims = env_.motor_dims();
    if (m.ndim() != 1) {
      throw core::InputError("m: expected a vector of " + std::to_string(dims) +
                             " motor values, got an array of shape " + shape_text(m));
    }
    const std::span<const double> motor(m.data(), static_cast<std::size_t>(m.size()));
    apps::check_motor_values(motor, "m", dims);
    py::array_t<double> sensory(env_.layout().dims());
    py::array_t<double> final(final_dims());
    double* sp = sensory.mutable_data();
    double* fp = final.mutable_data();
    {
      auto lock = lock_environment();
      // A Box2D movement (~0.3 ms) is worth letting other threads run; an
      // analytic one (~3 us) is not: getting the GIL back could cost more.
      std::optional<py::gil_scoped_release> release;
      if (env_.engine() == sim::EngineKind::box2d) release.emplace();
      env_.execute(motor, false, outcome_);
      copy_outcome(outcome_, sp, fp);
    }
    return py::make_tuple(std::move(sensory), std::move(final));
  }

  // (sensory (N, S), final (N, 10)) for N motor vectors, the GIL released
  // for the loop. Every row is checked before any is executed, so a bad
  // row leaves nothing half done.
  py::tuple execute_batch(const Motors& motors) {
    const int dims = env_.motor_dims();
    if (motors.ndim() != 2 || motors.shape(1) != dims) {
      throw core::InputError("M: expected an N x " + std::to_string(dims) +
                             " array of motor vectors, got shape " + shape_text(motors));
    }
    const py::ssize_t n = motors.shape(0);
    const double* in = motors.data();
    for (py::ssize_t i = 0; i < n; ++i) {
      const std::span<const double> row(in + i * dims, static_cast<std::size_t>(dims));
      for (double v : row) {
        if (!std::isfinite(v)) apps::check_motor_values(row, "M[" + std::to_string(i) + "]", dims);
      }
    }
    const py::ssize_t s = env_.layout().dims();
    py::array_t<double> sensory({n, s});
    const py::ssize_t f = final_dims();
    py::array_t<double> final({n, f});
    double* sp = sensory.mutable_data();
    double* fp = final.mutable_data();
    {
      auto lock = lock_environment();
      py::gil_scoped_release release;
      for (py::ssize_t i = 0; i < n; ++i) {
        env_.execute(std::span<const double>(in + i * dims, static_cast<std::size_t>(dims)), false,
                     outcome_);
        copy_outcome(outcome_, sp + i * s, fp + i * f);
      }
    }
    return py::make_tuple(std::move(sensory), std::move(final));
  }

  // An H x W x 3 uint8 picture (rows from the top): the scene at rest
  // without a movement, else a frame at `step` (None: the last; "rest") or
  // a snapshot with `snapshots` ghosted poses.
  py::array_t<std::uint8_t> render(const std::optional<Motors>& m, const py::object& step,
                                   std::optional<int> snapshots, int width, int height,
                                   const std::optional<std::vector<double>>& view, bool caption,
                                   const std::optional<std::string>& style) {
    check_size(width, height);
    const int steps = env_.profile().environment.dmp.steps;
    render::PictureSpec spec;
    spec.caption = caption;
    spec.state = state_index(step, steps);
    if (snapshots) {
      if (!step.is_none()) throw core::InputError("choose one of step and snapshots");
      render::check_snapshots(*snapshots, steps, "snapshots=" + std::to_string(*snapshots));
      spec.snapshots = *snapshots;
    }
    const std::optional<std::vector<double>> motor = motor_of(m);
    if (!motor && ((spec.state && *spec.state != 0) || spec.snapshots > 0)) {
      throw core::InputError(
          "no movement given: m is needed for a step or a snapshot (without it the picture is "
          "the scene at rest)");
    }
    const std::optional<render::ViewBox> box = view_box(view);
    py::array_t<std::uint8_t> pixels({height, width, 3});
    const std::span<std::uint8_t> out(pixels.mutable_data(),
                                      static_cast<std::size_t>(pixels.size()));
    const std::string path = style.value_or(render::default_style_path());
    paint(Movement{motor, std::nullopt}, std::vector<render::PictureSpec>{spec}, box, width,
          height, path,
          [&](const render::Image& image, std::size_t) { render::copy_rgb_top_down(image, out); });
    return pixels;
  }

  // Every step of a movement as frames: steps x H x W x 3 uint8.
  py::array_t<std::uint8_t> render_frames(const Motors& m, int width, int height,
                                          const std::optional<std::vector<double>>& view,
                                          bool caption, const std::optional<std::string>& style) {
    check_size(width, height);
    const int steps = env_.profile().environment.dmp.steps;
    const std::optional<std::vector<double>> motor = motor_of(m);
    const std::optional<render::ViewBox> box = view_box(view);
    std::vector<render::PictureSpec> specs(static_cast<std::size_t>(steps));
    for (int t = 0; t < steps; ++t) {
      specs[t].state = t + 1;
      specs[t].caption = caption;
    }
    py::array_t<std::uint8_t> pixels({steps, height, width, 3});
    std::uint8_t* base = pixels.mutable_data();
    const std::size_t frame = static_cast<std::size_t>(width) * height * 3;
    const std::string path = style.value_or(render::default_style_path());
    paint(Movement{motor, std::nullopt}, specs, box, width, height, path,
          [&](const render::Image& image, std::size_t k) {
            render::copy_rgb_top_down(image, std::span<std::uint8_t>(base + k * frame, frame));
          });
    return pixels;
  }

  void seed(std::uint64_t seed) {
    auto lock = lock_environment();
    env_.seed(seed);
  }

  // The stream's state as text ("" in a scene that draws nothing), and back.
  std::string random_state() {
    auto lock = lock_environment();
    return env_.random_state();
  }
  void set_random_state(const std::string& state) {
    auto lock = lock_environment();
    env_.set_random_state(state);
  }

  // (sensory, final, trajectory arrays) of one movement: execute(m) with
  // every step recorded.
  py::tuple trajectory(const Motors& m) {
    const std::optional<std::vector<double>> motor = motor_of(m);
    sim::Outcome o;
    {
      auto lock = lock_environment();
      std::optional<py::gil_scoped_release> release;
      if (env_.engine() == sim::EngineKind::box2d) release.emplace();
      o = env_.execute(*motor, /*record_states=*/true);
    }
    return outcome_tuple(o);
  }

  // The same for a command trajectory: `steps` rows of `dofs` commanded
  // positions (what the DMP gives a movement: commands(m)), not clipped.
  py::tuple command_trajectory(const Motors& c) {
    check_commands(c);
    const std::span<const double> rows(c.data(), static_cast<std::size_t>(c.size()));
    sim::Outcome o;
    {
      auto lock = lock_environment();
      std::optional<py::gil_scoped_release> release;
      if (env_.engine() == sim::EngineKind::box2d) release.emplace();
      o = env_.execute_flat_commands(rows, /*record_states=*/true);
    }
    return outcome_tuple(o);
  }

  // The DMP rollout of a motor vector: steps x dofs (clipped motor values
  // in, unclipped commands out), as execute() runs it.
  py::array_t<double> commands(const Motors& m) {
    const std::optional<std::vector<double>> motor = motor_of(m);
    std::vector<double> flat;
    dmp_.rollout_flat(*motor, flat);
    const int steps = env_.profile().environment.dmp.steps;
    py::array_t<double> out(
        {static_cast<py::ssize_t>(steps), static_cast<py::ssize_t>(env_.dofs())});
    std::memcpy(out.mutable_data(), flat.data(), flat.size() * sizeof(double));
    return out;
  }

  // (sensory, final, trajectory arrays of one step) of the scene at rest:
  // the classic rest state, or the scene's rest frame; no draw, no engine.
  py::tuple rest() const {
    const sim::Profile& profile = env_.profile();
    const int steps = profile.environment.dmp.steps;
    sim::Outcome o;
    if (profile.scene.classic) {
      // The classic rest state, with the classic kinematics (as a classic
      // engine's first recorded state).
      const sim::SceneState rest = sim::rest_state(profile.environment);
      o = sim::rest_outcome(profile.scene, sim::classic_frame(profile.environment, rest), steps);
      o.states = {rest};
    } else {
      o = sim::rest_outcome(profile.scene, sim::scene_rest_frame(profile.scene), steps);
    }
    py::array_t<double> sensory(static_cast<py::ssize_t>(o.sensory.size()));
    std::memcpy(sensory.mutable_data(), o.sensory.data(), o.sensory.size() * sizeof(double));
    py::array_t<double> final(static_cast<py::ssize_t>(o.final_columns.size()));
    std::memcpy(final.mutable_data(), o.final_columns.data(),
                o.final_columns.size() * sizeof(double));
    return py::make_tuple(std::move(sensory), std::move(final), trajectory_arrays(profile, o));
  }

  // A test goal set (assets/test-goals/<name>.toml or a path) resolved
  // against this scene's layout, as `tooluse evaluate` resolves it for a
  // run whose architecture declares no space of its own.
  py::dict test_goal_set(const std::string& name_or_path) const {
    const auto set = learning::load_test_goal_set(name_or_path);
    const learning::ModuleGraph no_declared_spaces;
    const learning::SpaceDef space =
        learning::resolve_goal_space(*set, no_declared_spaces, env_.layout(), env_.motor_dims());
    const auto n = static_cast<py::ssize_t>(set->points.size());
    const auto d = static_cast<py::ssize_t>(space.size);
    py::array_t<double> points({n, d});
    double* p = points.mutable_data();
    for (const std::vector<double>& point : set->points) {
      for (double v : point) *p++ = v;
    }
    py::list columns;
    for (int c : space.columns()) columns.append(c);
    py::dict out;
    out["name"] = set->name;
    out["file"] = set->file;
    out["description"] = set->description;
    out["space"] = set->space;
    out["columns"] = columns;
    out["points"] = points;
    return out;
  }

  // Pictures of a command trajectory (as render() draws a movement's).
  py::array_t<std::uint8_t> render_commands(const Motors& c, const py::object& step, int width,
                                            int height,
                                            const std::optional<std::vector<double>>& view,
                                            bool caption, const std::optional<std::string>& style) {
    check_size(width, height);
    check_commands(c);
    const int steps = env_.profile().environment.dmp.steps;
    render::PictureSpec spec;
    spec.caption = caption;
    spec.state = state_index(step, steps);
    const std::optional<render::ViewBox> box = view_box(view);
    py::array_t<std::uint8_t> pixels({height, width, 3});
    const std::span<std::uint8_t> out(pixels.mutable_data(),
                                      static_cast<std::size_t>(pixels.size()));
    const std::string path = style.value_or(render::default_style_path());
    const std::vector<double> rows(c.data(), c.data() + c.size());
    paint(Movement{std::nullopt, rows}, std::vector<render::PictureSpec>{spec}, box, width, height,
          path,
          [&](const render::Image& image, std::size_t) { render::copy_rgb_top_down(image, out); });
    return pixels;
  }

  py::list sensory_names() const {
    py::list names;
    for (const auto& n : env_.layout().column_names()) names.append(n);
    return names;
  }
  py::list final_names() const {
    py::list names;
    for (const std::string& n : env_.final_column_names()) names.append(n);
    return names;
  }
  py::dict spaces() const {
    py::dict d;
    for (const sim::Space& s : env_.layout().spaces())
      d[py::str(s.name)] = py::make_tuple(s.offset, s.size);
    return d;
  }
  py::array_t<double> sensory_bounds() const {
    const auto& bounds = env_.layout().bounds();
    py::array_t<double> b({static_cast<py::ssize_t>(bounds.size()), py::ssize_t{2}});
    double* p = b.mutable_data();
    for (const sim::Interval& i : bounds) {
      *p++ = i.min;
      *p++ = i.max;
    }
    return b;
  }
  const sim::Environment& environment() const { return env_; }

 private:
  // What paint() draws: a motor vector, a command trajectory or (neither)
  // the scene at rest.
  struct Movement {
    std::optional<std::vector<double>> motor;
    std::optional<std::vector<double>> commands;
  };

  py::tuple outcome_tuple(const sim::Outcome& o) const {
    py::array_t<double> sensory(env_.layout().dims());
    py::array_t<double> final(final_dims());
    copy_outcome(o, sensory.mutable_data(), final.mutable_data());
    return py::make_tuple(std::move(sensory), std::move(final),
                          trajectory_arrays(env_.profile(), o));
  }

  void check_commands(const Motors& c) const {
    const int steps = env_.profile().environment.dmp.steps;
    const int dofs = env_.dofs();
    if (c.ndim() != 2 || c.shape(0) != steps || c.shape(1) != dofs) {
      throw core::InputError("commands: expected a " + std::to_string(steps) + " x " +
                             std::to_string(dofs) +
                             " array (a row of commanded positions per step, one per DOF), got "
                             "shape " +
                             shape_text(c));
    }
    const double* p = c.data();
    for (py::ssize_t i = 0; i < c.size(); ++i) {
      if (!std::isfinite(p[i])) {
        throw core::InputError("commands[" + std::to_string(i / dofs) + ", " +
                               std::to_string(i % dofs) + "]: '" +
                               py::repr(py::float_(p[i])).cast<std::string>() +
                               "' is not finite");
      }
    }
  }

  py::ssize_t final_dims() const {
    return static_cast<py::ssize_t>(env_.final_column_names().size());
  }
  void copy_outcome(const sim::Outcome& o, double* sensory, double* final) const {
    std::memcpy(sensory, o.sensory.data(), o.sensory.size() * sizeof(double));
    if (!env_.profile().scene.classic) {
      std::memcpy(final, o.final_columns.data(), o.final_columns.size() * sizeof(double));
      return;
    }
    const auto columns = sim::final_state_columns(o.final);
    std::memcpy(final, columns.data(), columns.size() * sizeof(double));
  }

  // Locks this environment; a caller that must wait does so with the GIL
  // released, so the thread holding the lock can take the GIL back.
  std::unique_lock<std::mutex> lock_environment() {
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) {
      py::gil_scoped_release release;
      lock.lock();
    }
    return lock;
  }

  std::optional<std::vector<double>> motor_of(const std::optional<Motors>& m) const {
    if (!m) return std::nullopt;
    const int dims = env_.motor_dims();
    if (m->ndim() != 1) {
      throw core::InputError("m: expected a vector of " + std::to_string(dims) +
                             " motor values, got an array of shape " + shape_text(*m));
    }
    std::vector<double> motor(m->data(), m->data() + m->size());
    apps::check_motor_values(motor, "m", dims);
    return motor;
  }

  static void check_size(int width, int height) {
    if (width < render::kMinImageSide || width > render::kMaxImageSide ||
        height < render::kMinImageSide || height > render::kMaxImageSide) {
      throw core::InputError("size=(" + std::to_string(width) + ", " + std::to_string(height) +
                             "): expected (width, height), each in " +
                             std::to_string(render::kMinImageSide) + ".." +
                             std::to_string(render::kMaxImageSide));
    }
  }

  // The CLI's Environment, its messages in the parameters' words
  // ("use engine='box2d'").
  static sim::Environment make(std::string profile, std::string engine, std::string contact) {
    try {
      return apps::EnvironmentOptions{std::move(profile), std::move(engine), std::move(contact)}
          .make();
    } catch (const core::InputError& e) {
      throw core::InputError(in_python_terms(e.what(), environment_names()));
    }
  }

  // None: the last state; "rest": 0; an int T: T + 1.
  static std::optional<int> state_index(const py::object& step, int steps) {
    if (step.is_none()) return std::nullopt;
    if (py::isinstance<py::str>(step) && step.cast<std::string>() == "rest") return 0;
    const std::string what = "step=" + py::repr(step).cast<std::string>();
    if (py::isinstance<py::int_>(step) && !py::isinstance<py::bool_>(step)) {
      int overflow = 0;  // a step beyond long long is as out of range as 50
      const long long t = PyLong_AsLongLongAndOverflow(step.ptr(), &overflow);
      if (overflow != 0) return render::step_state_index(-1, steps, what);
      const int clamped = t < -1 || t > steps ? -1 : static_cast<int>(t);
      return render::step_state_index(clamped, steps, what);
    }
    return render::step_state_index(-1, steps, what);
  }

  static std::optional<render::ViewBox> view_box(const std::optional<std::vector<double>>& view) {
    if (!view) return std::nullopt;
    std::string what = "view=(";
    for (std::size_t i = 0; i < view->size(); ++i) {
      what += (i ? ", " : "") + py::repr(py::float_((*view)[i])).cast<std::string>();
    }
    what += view->size() == 1 ? ",)" : ")";
    if (view->size() != 4) {
      throw core::InputError(what + ": expected 4 numbers (xmin, xmax, ymin, ymax)");
    }
    const render::ViewBox box{(*view)[0], (*view)[1], (*view)[2], (*view)[3]};
    render::validate_view_box(box, what);
    return box;
  }

  // Executes the movement (if any) and paints each spec, handing every
  // image to `take` with its index; the GIL is released throughout.
  template <typename Take>
  void paint(const Movement& movement, const std::vector<render::PictureSpec>& specs,
             const std::optional<render::ViewBox>& box, int width, int height,
             const std::string& style_path, Take take) {
    auto lock = lock_environment();
    py::gil_scoped_release release;
    const sim::EnvironmentDef& def = env_.profile().environment;
    const sim::SceneDef& scene = env_.profile().scene;
    std::vector<sim::SceneState> states;
    std::vector<sim::SceneFrame> frames;  // a scene other than the classic one
    if (movement.motor || movement.commands) {
      sim::Outcome o = movement.motor
                           ? env_.execute(*movement.motor, /*record_states=*/true)
                           : env_.execute_flat_commands(*movement.commands, /*record_states=*/true);
      states = std::move(o.states);
      frames = std::move(o.frames);
    } else if (scene.classic) {
      states = {sim::rest_state(def)};
    } else {
      frames = {sim::scene_rest_frame(scene)};
    }
    Renderer& renderer = Renderer::get();
    std::lock_guard<std::mutex> drawing(renderer.mutex);
    const render::Style& style = renderer.style(style_path);
    const render::View v(box.value_or(style.default_view), width, height);
    const std::string head =
        render::caption_head(env_.profile().name, env_.engine(), env_.contact());
    render::Painter& painter = renderer.painter();
    if (!scene.classic) {
      const render::SceneDrawing drawing(scene, style);
      for (std::size_t k = 0; k < specs.size(); ++k) {
        take(painter.paint(render::scene_picture(drawing, frames, specs[k], v.box(), head), v), k);
      }
      return;
    }
    const render::SceneBuilder builder(def, style);
    for (std::size_t k = 0; k < specs.size(); ++k) {
      take(painter.paint(render::picture(builder, def, states, specs[k], v.box(), head), v), k);
    }
  }

  sim::Environment env_;
  sim::Dmp dmp_;          // the environment's own rollout, for commands()
  sim::Outcome outcome_;  // reused between executions, as the learning loop does
  std::mutex mutex_;
};

}  // namespace

void bind_environment(py::module_& m) {
  py::class_<PyEnvironment>(m, "Environment",
                            "The simulated scene with one engine (see tooluse.Environment).")
      .def(py::init<std::string, std::string, std::optional<std::string>>(), py::arg("profile"),
           py::arg("engine"), py::arg("contact"))
      .def("execute", &PyEnvironment::execute, py::arg("m"))
      .def("seed", &PyEnvironment::seed, py::arg("seed"))
      .def("random_state", &PyEnvironment::random_state)
      .def("set_random_state", &PyEnvironment::set_random_state, py::arg("state"))
      .def("trajectory", &PyEnvironment::trajectory, py::arg("m"))
      .def("command_trajectory", &PyEnvironment::command_trajectory, py::arg("commands"))
      .def("commands", &PyEnvironment::commands, py::arg("m"))
      .def("rest", &PyEnvironment::rest)
      .def("test_goal_set", &PyEnvironment::test_goal_set, py::arg("name_or_path"))
      .def("render_commands", &PyEnvironment::render_commands, py::arg("commands"),
           py::arg("step"), py::arg("width"), py::arg("height"), py::arg("view"),
           py::arg("caption"), py::arg("style"))
      .def("execute_batch", &PyEnvironment::execute_batch, py::arg("M"))
      .def("render", &PyEnvironment::render, py::arg("m"), py::arg("step"), py::arg("snapshots"),
           py::arg("width"), py::arg("height"), py::arg("view"), py::arg("caption"),
           py::arg("style"))
      .def("render_frames", &PyEnvironment::render_frames, py::arg("m"), py::arg("width"),
           py::arg("height"), py::arg("view"), py::arg("caption"), py::arg("style"))
      .def_property_readonly("motor_names",
                             [](const PyEnvironment& e) {
                               return sim::motor_column_names(e.environment().motor_dims());
                             })
      .def_property_readonly("sensory_names", &PyEnvironment::sensory_names)
      .def_property_readonly("final_names", &PyEnvironment::final_names)
      .def_property_readonly("spaces", &PyEnvironment::spaces)
      .def_property_readonly("sensory_bounds", &PyEnvironment::sensory_bounds)
      .def_property_readonly("motor_dims",
                             [](const PyEnvironment& e) { return e.environment().motor_dims(); })
      .def_property_readonly("dofs",
                             [](const PyEnvironment& e) { return e.environment().dofs(); })
      .def_property_readonly(
          "dt", [](const PyEnvironment& e) { return e.environment().profile().environment.dmp.dt; })
      .def_property_readonly(
          "steps",
          [](const PyEnvironment& e) { return e.environment().profile().environment.dmp.steps; })
      .def_property_readonly("profile",
                             [](const PyEnvironment& e) { return e.environment().profile().name; })
      .def_property_readonly(
          "profile_source", [](const PyEnvironment& e) { return e.environment().profile().source; })
      .def_property_readonly("engine",
                             [](const PyEnvironment& e) {
                               return std::string(sim::to_string(e.environment().engine()));
                             })
      .def_property_readonly("contact", [](const PyEnvironment& e) -> std::optional<std::string> {
        const auto c = e.environment().contact();
        if (!c) return std::nullopt;
        return std::string(sim::to_string(*c));
      });
}

}  // namespace tooluse::python
