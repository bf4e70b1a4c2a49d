#pragma once
// Errors at the project's boundaries (files, command lines, motor vectors).
// One typed error: what is wrong and where (file:line, the value). `main`
// prints what() and exits non-zero; nothing catches it to carry on.
#include <stdexcept>
#include <string>

namespace tooluse::core {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tooluse::core
