#pragma once
// The pieces of the `_tooluse` extension, each bound by its own file; the
// module (module.cc) calls them in order. Everything here is a thin layer
// over the libraries the CLI calls, so values and error messages are the
// CLI's (docs/python.md).
#include <pybind11/pybind11.h>

namespace tooluse::python {

// tooluse.InputError: what the CLI prints after "tooluse: error: ".
void bind_errors(pybind11::module_& m);
// Environment: execute, execute_batch, render and the layout's names.
void bind_environment(pybind11::module_& m);
// run(): one trial into a run folder, as `tooluse run`.
void bind_run(pybind11::module_& m);
// Agent: a trial driven from outside, produce() / perceive(), its state as bytes.
void bind_agent(pybind11::module_& m);
// The learners' parts alone: sensorimotor and interest models.
void bind_learners(pybind11::module_& m);
// Where the profiles and the style are found (sim::assets_dir).
void bind_assets(pybind11::module_& m);

}  // namespace tooluse::python
