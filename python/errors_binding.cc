// core::InputError becomes tooluse.InputError, a ValueError: bad input from
// the caller, with the message the CLI prints after "tooluse: error: ".
// Other C++ exceptions keep pybind11's mapping (std::runtime_error ->
// RuntimeError: a GL failure, not the caller's fault).
#include <pybind11/pybind11.h>

#include "core/error.h"
#include "python/bindings.h"

namespace tooluse::python {

void bind_errors(pybind11::module_& m) {
  pybind11::register_exception<core::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("InputError").attr("__doc__") =
      "Bad input (a profile, an engine name, a motor vector, an option): the message is the one "
      "the tooluse command prints after 'tooluse: error: '.";
}

}  // namespace tooluse::python
