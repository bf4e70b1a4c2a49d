#pragma once
// The libraries' messages in the Python API's words. The checks the bindings
// reach are the CLI's (learning::validate, run_experiment, sim::Environment),
// and their messages name its options: "--iterations must be positive (got
// 0)", "pass --resume", "use --engine box2d". Raised from Python, they name
// the parameters instead: "iterations=0: must be positive", "pass
// resume=True", "use engine='box2d'". Translated here, at the binding
// boundary, so that the CLI keeps its words and every binding the same rule.
#include <string>
#include <vector>

namespace tooluse::python {

struct PythonName {
  std::string option;    // as the message names it: "--iterations", "--engine box2d"
  std::string argument;  // as Python writes it: "iterations=0", "engine='box2d'"
};

// A message that begins with an option ("--iterations must be positive (got
// 0)", "--out 'x' exists and is not a folder") begins with its argument
// instead, the value it states dropped ("iterations=0: must be positive",
// "out='x': exists and is not a folder"); an option elsewhere in the
// message is replaced by its argument ("pass resume=True to continue").
// Options not in `names` are left as they are.
std::string in_python_terms(const std::string& message, const std::vector<PythonName>& names);

// The names every binding shares: `use --engine box2d`.
const std::vector<PythonName>& environment_names();

}  // namespace tooluse::python
