// The `_tooluse` extension: the C++ half of the `tooluse` Python package
// (python/tooluse/ holds the Python half: type hints, docstrings, pandas).
#include <pybind11/pybind11.h>

#include "python/bindings.h"

PYBIND11_MODULE(_tooluse, m) {
  m.doc() =
      "C++ core of the tooluse package: the simulator, the renderer and the trial runner of the "
      "`tooluse` command. Use it through `import tooluse`.";
  m.attr("__version__") = TOOLUSE_VERSION;
  tooluse::python::bind_errors(m);
  tooluse::python::bind_assets(m);
  tooluse::python::bind_environment(m);
  tooluse::python::bind_run(m);
  tooluse::python::bind_agent(m);
  tooluse::python::bind_learners(m);
}
