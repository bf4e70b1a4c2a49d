#pragma once
// A researcher's Python objects as plug-in models and interests
// (learning/agents/plugins.h) in a trial the C++ loop runs. Each call takes
// the GIL (the loop runs without it), hands NumPy copies of the values and
// checks what comes back, so that a wrong answer is an InputError naming
// the module and the method, not a crash or a silent cast. An exception the
// object raises goes up through the loop unchanged: the run stops as a kill
// would stop it (resumable).
#include <pybind11/pybind11.h>

#include <string>

#include "learning/agents/plugins.h"

namespace tooluse::python {

// {"mod2": obj, ...} of `models=` and `interests=` (None: none). A model
// needs callable `infer(goal) -> x` and `update(x, y)`; an interest
// `interest() -> float >= 0` and `update(goal, reached)`: an object without
// them is refused here, naming the key.
learning::Plugins plugins_of(const pybind11::object& models, const pybind11::object& interests);

// While muted, plug-ins ignore update() (an agent restored from bytes
// replays its log into models that were restored as they were).
void set_plugins_muted(const learning::Plugins& plugins, bool muted);

}  // namespace tooluse::python
