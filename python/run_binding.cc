// tooluse.run's C++ half: `tooluse run` without the command line. The
// options fill the same learning::RunOptions the CLI fills, and
// learning::run_experiment runs with the GIL released, so the folder, its
// bytes and the error messages are the CLI's, but for the names of the
// options they mention, which become the parameters' (python_terms.h). Ctrl-C (or an exception in
// the progress callback) stops the run as a kill would: the folder keeps
// its last snapshot and `resume=True` continues it.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "learning/experiment/experiment.h"
#include "python/bindings.h"
#include "python/python_plugins.h"
#include "python/python_terms.h"

namespace tooluse::python {

namespace py = pybind11;

namespace {

py::dict run(std::string condition, std::int64_t iterations, std::uint64_t seed, std::string out,
             std::string profile, std::string engine, std::optional<std::string> contact,
             std::optional<std::string> interest, std::optional<std::string> learning_rule,
             std::optional<std::string> neighbour_ties, std::optional<std::string> choice_ties,
             std::optional<std::string> motor_clip, std::optional<double> competence_floor,
             std::int64_t measure_every, std::int64_t checkpoint_every, bool resume,
             bool log_samples, std::optional<std::string> evaluate_at,
             std::optional<std::string> goals, std::optional<std::string> answer,
             py::object progress, py::object models, py::object interests) {
  learning::RunOptions o;
  learning::TrialConfig& t = o.trial;
  t.condition = std::move(condition);
  t.iterations = iterations;
  t.seed = seed;
  t.profile = std::move(profile);
  t.engine = std::move(engine);
  t.contact = contact.value_or("");
  t.rules.interest = interest.value_or("");
  t.rules.learning_rule = learning_rule.value_or("");
  t.rules.neighbour_ties = neighbour_ties.value_or("");
  t.rules.choice_ties = choice_ties.value_or("");
  t.rules.motor_clip = motor_clip.value_or("");
  t.rules.competence_floor = competence_floor;
  t.measure_every = measure_every;
  t.plugins = plugins_of(models, interests);
  o.out = out;
  o.checkpoint_every = checkpoint_every;
  o.resume = resume;
  o.log_samples = log_samples;
  // The words of the evaluation's messages, in its parameters' names.
  const std::vector<PythonName> evaluation_names = {{"--evaluate-at", "evaluate_at"},
                                                     {"--goals", "goals"},
                                                     {"--answer dataset", "answer=['dataset']"},
                                                     {"--answer", "answer"}};
  try {
    if (evaluate_at) {
      learning::EvaluationPlan plan;
      plan.at = learning::parse_checkpoints(*evaluate_at, "--evaluate-at");
      if (goals) plan.sets = learning::load_goal_sets(*goals);
      if (answer) plan.rules = learning::parse_answer_rules(*answer);
      o.evaluation = plan;
    } else if (goals || answer) {
      throw core::InputError(std::string(goals ? "--goals" : "--answer") + " needs --evaluate-at");
    }
  } catch (const core::InputError& e) {
    throw core::InputError(in_python_terms(e.what(), evaluation_names));
  }
  // Called about every 0.2 s from the runner's thread, without the GIL.
  o.progress = [&progress](std::int64_t done, std::int64_t total, double seconds) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!progress.is_none()) progress(done, total, seconds);
  };
  // The library's messages name the CLI's options; these are the
  // parameters they are said of here (python/python_terms.h).
  std::vector<PythonName> names = environment_names();
  names.insert(names.end(),
               {{"--iterations", "iterations=" + std::to_string(iterations)},
                {"--measure-every", "measure_every=" + std::to_string(measure_every)},
                {"--checkpoint-every", "checkpoint_every=" + std::to_string(checkpoint_every)},
                {"--competence-floor",
                 competence_floor ? "competence_floor=" +
                                        py::repr(py::float_(*competence_floor)).cast<std::string>()
                                  : "competence_floor"},
                {"--out", "out=" + py::repr(py::str(out)).cast<std::string>()},
                {"--resume", "resume=True"}});
  names.insert(names.end(), evaluation_names.begin(), evaluation_names.end());
  learning::RunResult r;
  try {
    py::gil_scoped_release release;
    r = learning::run_experiment(o);
  } catch (const core::InputError& e) {
    throw core::InputError(in_python_terms(e.what(), names));
  }
  py::dict d;
  d["already_complete"] = r.already_complete;
  d["resumed_from"] = r.resumed_from;
  d["seconds"] = r.seconds;
  d["iterations_per_second"] = r.iterations_per_second;
  return d;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("condition"), py::arg("iterations"), py::arg("seed"), py::arg("out"),
        py::arg("profile"), py::arg("engine"), py::arg("contact"), py::arg("interest"),
        py::arg("learning_rule"), py::arg("neighbour_ties"), py::arg("choice_ties"),
        py::arg("motor_clip"), py::arg("competence_floor"), py::arg("measure_every"),
        py::arg("checkpoint_every"), py::arg("resume"), py::arg("log_samples"), py::arg("evaluate_at"),
        py::arg("goals"), py::arg("answer"), py::arg("progress"), py::arg("models"),
        py::arg("interests"),
        "One trial into a run folder (see tooluse.run).");
}

}  // namespace tooluse::python
