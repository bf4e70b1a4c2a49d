// tooluse.Agent's C++ half: a trial whose commands are executed by the
// caller (Explauto's produce() / perceive()). Without a folder it is the
// learner alone, its state to bytes and back; with one (`out`), it is
// `tooluse run` driven from outside: learning::RunSession writes the same
// files, byte for byte, when the caller executes what produce() asked in
// the trial's own environment.
//
// The state as bytes: the trial's arguments (JSON), the dataset log's
// records and the snapshot Trial::save_state() writes: what a run folder's
// checkpoint holds, so restoring replays the records (rebuilding every
// model and store) and loads the derived state, as a resume does.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/motor_csv.h"
#include "core/error.h"
#include "core/fingerprint.h"
#include "core/number_text.h"
#include "learning/experiment/checkpoint.h"
#include "learning/experiment/run_session.h"
#include "python/bindings.h"
#include "python/python_plugins.h"
#include "python/python_terms.h"

namespace tooluse::python {

namespace py = pybind11;

namespace {

using Values = py::array_t<double, py::array::c_style | py::array::forcecast>;
constexpr const char* kMagic = "tooluse-agent-1\n";

std::optional<std::string> optional_text(const py::dict& d, const char* key) {
  if (!d.contains(key) || d[key].is_none()) return std::nullopt;
  return d[key].cast<std::string>();
}

learning::TrialConfig trial_config(const py::dict& a) {
  learning::TrialConfig t;
  t.condition = a["condition"].cast<std::string>();
  t.iterations = a["iterations"].cast<std::int64_t>();
  t.seed = a["seed"].cast<std::uint64_t>();
  t.profile = a["profile"].cast<std::string>();
  t.engine = a["engine"].cast<std::string>();
  t.contact = optional_text(a, "contact").value_or("");
  t.rules.interest = optional_text(a, "interest").value_or("");
  t.rules.learning_rule = optional_text(a, "learning_rule").value_or("");
  t.rules.neighbour_ties = optional_text(a, "neighbour_ties").value_or("");
  t.rules.choice_ties = optional_text(a, "choice_ties").value_or("");
  t.rules.motor_clip = optional_text(a, "motor_clip").value_or("");
  if (!a["competence_floor"].is_none()) t.rules.competence_floor = a["competence_floor"].cast<double>();
  t.measure_every = a["measure_every"].cast<std::int64_t>();
  return t;
}

// The names the library's messages give the arguments, in Python's words.
std::vector<PythonName> names_of(const py::dict& a) {
  std::vector<PythonName> names = environment_names();
  auto arg = [&](const char* option, const char* key) {
    names.push_back({option, std::string(key) + "=" + py::repr(a[key]).cast<std::string>()});
  };
  arg("--iterations", "iterations");
  arg("--measure-every", "measure_every");
  if (a.contains("checkpoint_every")) arg("--checkpoint-every", "checkpoint_every");
  if (!a["competence_floor"].is_none()) arg("--competence-floor", "competence_floor");
  if (a.contains("out") && !a["out"].is_none()) arg("--out", "out");
  names.push_back({"--resume", "resume=True"});
  names.push_back({"--answer", "answer"});
  return names;
}

// A path stays a path wherever the state is restored: made absolute (a
// name is left as it is).
std::string portable(const std::string& name_or_path) {
  const bool path = name_or_path.find('/') != std::string::npos ||
                    (name_or_path.size() > 5 &&
                     name_or_path.compare(name_or_path.size() - 5, 5, ".toml") == 0);
  return path ? std::filesystem::absolute(name_or_path).lexically_normal().string()
              : name_or_path;
}

sim::FinalState final_state_of(std::span<const double> c) {
  sim::FinalState f;
  f.hand = {c[0], c[1]};
  f.stick_ends[0] = {c[2], c[3]};
  f.stick_ends[1] = {c[4], c[5]};
  f.sphere = {c[6], c[7]};
  f.held = static_cast<int>(c[8]);
  f.box = static_cast<int>(c[9]);
  return f;
}

// The classic scene's ten final-state columns, checked: finite, `held` in
// 0..3 and `box` a box's id or 0 (the measures index by them).
sim::FinalState checked_final_state(std::span<const double> c) {
  for (std::size_t j = 0; j < c.size(); ++j) {
    if (!std::isfinite(c[j])) {
      throw core::InputError("final: value " + std::to_string(j + 1) + " '" +
                             core::format_number(c[j]) + "' is not finite");
    }
  }
  if (c[8] != std::floor(c[8]) || c[8] < 0 || c[8] > 3) {
    throw core::InputError("final: held is " + core::format_number(c[8]) +
                           ", not 0 (none), 1, 2 (a stick) or 3 (both)");
  }
  if (c[9] != std::floor(c[9]) || c[9] < 0 || c[9] > 1e6) {
    throw core::InputError("final: box is " + core::format_number(c[9]) +
                           ", not a box's id (or 0: none)");
  }
  return final_state_of(c);
}

std::string describe_plugins(const nlohmann::json& p) {
  return p.is_object() && !p.empty() ? p.dump() : "none";
}

py::array_t<double> array_of(std::span<const double> v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

std::span<const double> vector_of(const Values& v, const char* what, std::size_t n) {
  if (v.ndim() != 1 || static_cast<std::size_t>(v.size()) != n) {
    py::ssize_t got = v.ndim() == 1 ? v.size() : -1;
    throw core::InputError(std::string(what) + ": expected a vector of " + std::to_string(n) +
                           " values, got " +
                           (got >= 0 ? std::to_string(got) + " values"
                                     : "an array of " + std::to_string(v.ndim()) + " dimensions"));
  }
  return {v.data(), n};
}

class PyAgent {
 public:
  // `arguments`: the trial's (Agent's keywords); `out` None: no folder.
  PyAgent(const py::dict& arguments, const py::object& models, const py::object& interests)
      : arguments_(arguments) {
    const std::vector<PythonName> names = names_of(arguments);
    try {
      learning::TrialConfig t = trial_config(arguments);
      t.plugins = plugins_of(models, interests);
      plugins_ = t.plugins;
      if (!arguments["out"].is_none()) {
        learning::RunOptions o;
        o.trial = t;
        o.out = arguments["out"].cast<std::string>();
        o.checkpoint_every = arguments["checkpoint_every"].cast<std::int64_t>();
        o.resume = arguments["resume"].cast<bool>();
        o.log_samples = arguments["log_samples"].cast<bool>();
        session_ = std::make_unique<learning::RunSession>(o);
      } else {
        learning::validate(t);
        trial_ = std::make_unique<learning::Trial>(t);
      }
    } catch (const core::InputError& e) {
      throw core::InputError(in_python_terms(e.what(), names));
    }
  }

  // A folder-less agent from to_bytes()' state. `plugins_restored`: the
  // plug-ins were pickled with their state (no replay into them).
  static std::unique_ptr<PyAgent> from_state(const py::bytes& state, const py::object& models,
                                             const py::object& interests, bool plugins_restored) {
    const std::string s = state;
    const std::size_t magic = std::strlen(kMagic);
    if (s.compare(0, magic, kMagic) != 0) {
      throw core::InputError("state: not an Agent's state (to_bytes() makes one)");
    }
    // The checksum last, over everything before it: a damaged state is
    // refused before any of it is read.
    std::uint64_t sum = 0;
    if (s.size() < magic + sizeof sum) throw core::InputError("state: truncated");
    std::memcpy(&sum, s.data() + s.size() - sizeof sum, sizeof sum);
    const std::size_t body = s.size() - sizeof sum;
    if (core::fnv1a(s.data(), body) != sum) {
      throw core::InputError("state: damaged or truncated (its checksum does not match)");
    }
    std::size_t at = magic;
    auto read_size = [&](const char* what) {
      std::uint64_t n = 0;
      if (at + sizeof n > body) throw core::InputError(std::string("state: truncated ") + what);
      std::memcpy(&n, s.data() + at, sizeof n);
      at += sizeof n;
      if (n > body - at) throw core::InputError(std::string("state: truncated ") + what);
      return static_cast<std::size_t>(n);
    };
    const std::size_t config_bytes = read_size("arguments");
    const nlohmann::json j = nlohmann::json::parse(s.substr(at, config_bytes), nullptr, false);
    at += config_bytes;
    if (j.is_discarded() || !j.is_object()) throw core::InputError("state: damaged arguments");
    const nlohmann::json saved_plugins = j.value("plugins", nlohmann::json());
    nlohmann::json args = j;
    args.erase("plugins");
    std::unique_ptr<PyAgent> agent;
    py::dict arguments;
    try {
      arguments = py::module_::import("json").attr("loads")(args.dump());
      arguments["out"] = py::none();
      agent = std::make_unique<PyAgent>(arguments, models, interests);
    } catch (const py::cast_error&) {
      throw core::InputError("state: damaged arguments");
    } catch (const py::error_already_set& e) {
      if (!e.matches(PyExc_KeyError) && !e.matches(PyExc_TypeError)) throw;
      throw core::InputError("state: damaged arguments");
    }
    // The plug-ins stand for parts of the learner: the same modules must
    // have them, of the same classes.
    const nlohmann::json given = agent->plugins_json();
    if (given != saved_plugins) {
      throw core::InputError("state: the agent was saved with the plug-ins " +
                             describe_plugins(saved_plugins) + ", not " +
                             describe_plugins(given) + ": give from_bytes() the same");
    }
    const std::size_t log_bytes = read_size("log");
    const char* p = s.data() + at;
    const char* end = p + log_bytes;
    at += log_bytes;
    learning::Trial& t = *agent->trial_;
    set_plugins_muted(agent->plugins_, plugins_restored);
    learning::IterationRecord r;
    try {
      while (p < end && learning::decode_record(p, end, r)) {
        if (t.finished()) throw core::InputError("state: more records than the trial's iterations");
        t.replay(r);
      }
      std::istringstream in(s.substr(at, body - at));
      t.load_state(in);
    } catch (...) {
      set_plugins_muted(agent->plugins_, false);
      throw;
    }
    set_plugins_muted(agent->plugins_, false);
    agent->log_.assign(s.data() + magic + sizeof(std::uint64_t) + config_bytes +
                           sizeof(std::uint64_t),
                       log_bytes);
    return agent;
  }

  py::bytes to_bytes() const {
    const learning::Trial& t = trial();
    if (session_) {
      throw core::InputError("to_bytes(): this agent records into '" +
                             session_->options().out.string() +
                             "', which holds its state: Agent(..., out=the folder, resume=True) "
                             "continues it");
    }
    if (t.produced()) {
      throw core::InputError("to_bytes(): produce() was called and perceive() has not followed: "
                             "the state is that of whole iterations");
    }
    nlohmann::json j = nlohmann::json::parse(
        py::module_::import("json").attr("dumps")(arguments_).cast<std::string>());
    j["condition"] = portable(j["condition"].get<std::string>());
    j["profile"] = portable(j["profile"].get<std::string>());
    j.erase("out");
    j["plugins"] = plugins_json();
    const std::string config = j.dump();
    std::ostringstream state;
    t.save_state(state);
    std::string s = kMagic;
    auto put_size = [&](std::uint64_t n) { s.append(reinterpret_cast<const char*>(&n), sizeof n); };
    put_size(config.size());
    s += config;
    put_size(log_.size());
    s += log_;
    s += state.str();
    const std::uint64_t sum = core::fnv1a(s.data(), s.size());
    s.append(reinterpret_cast<const char*>(&sum), sizeof sum);
    return py::bytes(s);
  }

  // (motor, babbling, goal, choice, choice_point, bootstrap, iteration)
  py::tuple produce() {
    learning::Trial& t = trial();
    if (t.produced()) {
      throw core::InputError("produce(): the last command produced was not perceived yet: "
                             "call perceive(m, s) first");
    }
    if (t.finished()) {
      throw core::InputError("produce(): the trial's " + std::to_string(t.total()) +
                             " iterations are done");
    }
    const learning::Production& p = guarded([&]() -> const learning::Production& {
      return session_ ? session_->produce() : t.produce();
    });
    const learning::IterationRecord& r = t.last();
    return py::make_tuple(array_of(p.motor), p.babbling,
                          p.goal.empty() ? py::object(py::none()) : py::object(array_of(p.goal)),
                          p.choice, p.choice_point.empty() ? py::object(py::none())
                                                           : py::object(array_of(p.choice_point)),
                          r.bootstrap, r.iteration);
  }

  // `scene_state`: the random stream of the environment that executed m
  // (agent.environment()'s), in a scene that draws, when the iteration ends
  // with a snapshot (snapshot_next()): what the snapshot holds.
  void perceive(const Values& m, const Values& sensory, const std::optional<Values>& final,
                const std::optional<std::string>& scene_state) {
    learning::Trial& t = trial();
    if (!t.produced()) {
      throw core::InputError("perceive(): no command was produced: call produce() first");
    }
    const sim::Environment& env = t.environment();
    const std::span<const double> motor = vector_of(m, "m", env.motor_dims());
    apps::check_motor_values(motor, "m", env.motor_dims());
    const std::span<const double> s =
        vector_of(sensory, "s", static_cast<std::size_t>(env.layout().dims()));
    for (std::size_t j = 0; j < s.size(); ++j) {
      if (!std::isfinite(s[j])) {
        throw core::InputError("s: value " + std::to_string(j + 1) + " '" +
                               core::format_number(s[j]) + "' is not finite");
      }
    }
    const bool classic = env.profile().scene.classic;
    sim::FinalState f;
    if (final) {
      const std::span<const double> c =
          vector_of(*final, "final", static_cast<std::size_t>(env.final_column_names().size()));
      if (classic) f = checked_final_state(c);
    } else if (classic && !session_) {
      // Without a folder nothing reads the final-state measures: a final
      // state that moved nothing keeps them empty.
      f.sphere = env.profile().environment.sphere.rest;
    } else if (classic) {
      // The run's measures read the final state, which the sensory vector
      // does not hold: the movement again in an environment like the
      // trial's (the classic scene draws nothing), if it gives this very
      // sensory vector; otherwise the caller's environment is another.
      if (!shadow_) {
        shadow_ = std::make_unique<sim::Environment>(env.shared_profile(), env.engine(),
                                                     env.contact());
      }
      shadow_->execute(motor, false, shadow_outcome_);
      const std::vector<double>& mine = shadow_outcome_.sensory;
      for (std::size_t j = 0; j < s.size(); ++j) {
        if (mine[j] != s[j]) {
          throw core::InputError(
              "perceive(): s is not what this agent's environment (profile '" +
              env.profile().name + "', " + std::string(sim::to_string(env.engine())) +
              ") gives for m (value " + std::to_string(j + 1) + ": " +
              core::format_number(s[j]) + ", not " + core::format_number(mine[j]) +
              "), and a run folder's measures need the final state: pass the Execution that "
              "Environment.execute(m) returned (or final=its .final)");
        }
      }
      f = shadow_outcome_.final;
    }
    // Copies: the records keep what was executed, and Python may reuse its arrays.
    motor_.assign(motor.begin(), motor.end());
    guarded([&] {
      if (scene_state && !scene_state->empty()) t.set_scene_random_state(*scene_state);
      if (session_) {
        session_->perceive(motor_, s, f);
      } else {
        t.perceive(motor_, s, f);
        learning::encode_record(t.last(), record_);
        log_ += record_;
      }
    });
  }

  // Runs a step of the trial; an error from within it (a plug-in's, a
  // disk's) leaves the iteration half done, so the agent refuses to go on:
  // a folder resumes from its last snapshot, as after a kill.
  template <typename F>
  auto guarded(F f) -> decltype(f()) {
    try {
      return f();
    } catch (...) {
      const learning::Trial& t = session_ ? session_->trial() : *trial_;
      broken_ = "the agent stopped at an error in its iteration " +
                std::to_string(t.completed() + 1) + " and cannot go on" +
                (session_ ? ": close() it; Agent(..., out='" + session_->options().out.string() +
                                "', resume=True) continues from the folder's last snapshot"
                          : std::string(": restore an earlier to_bytes() state"));
      throw;
    }
  }

  // Whether the next perceive() ends with a snapshot of a folder (or its
  // last iteration): the caller then passes its scene's stream.
  bool snapshot_next() const {
    if (!session_ || closed_) return false;
    const learning::Trial& t = session_->trial();
    const std::int64_t done = t.completed() + 1;
    const std::int64_t main_done = done - t.bootstrap();
    const std::int64_t every = session_->options().checkpoint_every;
    return done >= t.total() || (every > 0 && main_done > 0 && main_done % every == 0);
  }
  void set_scene_random_state(const std::string& state) {
    if (!state.empty()) trial().set_scene_random_state(state);
  }

  // config.json's contents for a folder, else the trial's resolved configuration.
  std::string config_json() const {
    const learning::Trial& t = trial();
    return (session_ ? learning::run_config_json(t, session_->options()) : t.resolved_json())
        .dump();
  }

  nlohmann::json plugins_json() const {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [name, m] : plugins_.models) j["models"][name] = m->description();
    for (const auto& [name, i] : plugins_.interests) j["interests"][name] = i->description();
    return j;
  }

  learning::Trial& trial() {
    if (closed_) throw core::InputError("the agent was closed");
    if (!broken_.empty()) throw core::InputError(broken_);
    return session_ ? session_->trial() : *trial_;
  }
  const learning::Trial& trial() const {
    if (closed_) throw core::InputError("the agent was closed");
    return session_ ? session_->trial() : *trial_;
  }
  bool complete() const { return session_ ? session_->complete() : trial().finished(); }
  py::object out() const {
    if (!session_) return py::none();
    return py::str(session_->options().out.string());
  }
  // Leaves the folder as it is (resumable if unfinished) and frees it.
  void close() {
    session_.reset();
    trial_.reset();
    closed_ = true;
  }
  bool closed() const { return closed_; }
  const py::dict& arguments() const { return arguments_; }

 private:
  py::dict arguments_;
  learning::Plugins plugins_;
  std::unique_ptr<learning::RunSession> session_;
  std::unique_ptr<learning::Trial> trial_;
  std::vector<double> motor_;
  std::string log_, record_;
  bool closed_ = false;
  std::string broken_;  // why the agent refuses to go on (an error midway through a call)
  // perceive() of a bare sensory vector into a folder: the final state by
  // executing the movement again here.
  std::unique_ptr<sim::Environment> shadow_;
  sim::Outcome shadow_outcome_;
};

}  // namespace

void bind_agent(py::module_& m) {
  py::class_<PyAgent>(m, "Agent", "A trial driven from outside (see tooluse.Agent).")
      .def(py::init<const py::dict&, const py::object&, const py::object&>(), py::arg("arguments"),
           py::arg("models"), py::arg("interests"))
      .def_static("from_state", &PyAgent::from_state, py::arg("state"), py::arg("models"),
                  py::arg("interests"), py::arg("plugins_restored"))
      .def("produce", &PyAgent::produce)
      .def("perceive", &PyAgent::perceive, py::arg("m"), py::arg("s"), py::arg("final"),
           py::arg("scene_state"))
      .def("to_bytes", &PyAgent::to_bytes)
      .def_property_readonly("snapshot_next", &PyAgent::snapshot_next)
      .def("set_scene_random_state", &PyAgent::set_scene_random_state, py::arg("state"))
      .def("close", &PyAgent::close)
      .def_property_readonly("closed", &PyAgent::closed)
      .def_property_readonly("out", &PyAgent::out)
      .def_property_readonly("complete", &PyAgent::complete)
      .def_property_readonly("arguments", &PyAgent::arguments)
      // A folder found finished is not replayed: its iterations are all done.
      .def_property_readonly("completed",
                             [](const PyAgent& a) {
                               return a.complete() ? a.trial().total() : a.trial().completed();
                             })
      .def_property_readonly("total", [](const PyAgent& a) { return a.trial().total(); })
      .def_property_readonly("bootstrap", [](const PyAgent& a) { return a.trial().bootstrap(); })
      .def_property_readonly("module_names", [](const PyAgent& a) { return a.trial().module_names(); })
      .def_property_readonly("interests",
                             [](const PyAgent& a) {
                               std::vector<double> v;
                               a.trial().agent().interests(v);
                               return v;
                             })
      .def_property_readonly(
          "scene_random_state",
          [](const PyAgent& a) { return a.trial().environment().random_state(); })
      .def_property_readonly("config_json", &PyAgent::config_json);
}

}  // namespace tooluse::python
