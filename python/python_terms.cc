#include "python/python_terms.h"

#include <cctype>

namespace tooluse::python {

namespace {

// Whether `option` occurs in `text` at `at` as a whole word (not the head
// of a longer option: "--seed" in "--seed-base").
bool whole_word_at(const std::string& text, std::size_t at, const std::string& option) {
  const std::size_t end = at + option.size();
  const bool starts = at == 0 || std::isalnum(static_cast<unsigned char>(text[at - 1])) == 0;
  const bool ends =
      end == text.size() || (std::isalnum(static_cast<unsigned char>(text[end])) == 0 &&
                             text[end] != '-' && text[end] != '_');
  return starts && ends;
}

}  // namespace

std::string in_python_terms(const std::string& message, const std::vector<PythonName>& names) {
  for (const PythonName& n : names) {
    if (message.rfind(n.option + " ", 0) != 0) continue;
    std::string rest = message.substr(n.option.size() + 1);
    if (!rest.empty() && rest[0] == '\'') {
      // The option's value, quoted: the argument shows it.
      const std::size_t close = rest.find("' ", 1);
      if (close != std::string::npos) rest = rest.substr(close + 2);
    } else if (const std::size_t got = rest.rfind(" (got ");
               got != std::string::npos && rest.back() == ')') {
      rest = rest.substr(0, got);
    }
    return in_python_terms(n.argument + ": " + rest, names);
  }
  std::string text = message;
  for (const PythonName& n : names) {
    for (std::size_t at = text.find(n.option); at != std::string::npos;
         at = text.find(n.option, at)) {
      if (whole_word_at(text, at, n.option)) {
        text.replace(at, n.option.size(), n.argument);
        at += n.argument.size();
      } else {
        at += n.option.size();
      }
    }
  }
  return text;
}

const std::vector<PythonName>& environment_names() {
  static const std::vector<PythonName> names = {{"--engine box2d", "engine='box2d'"}};
  return names;
}

}  // namespace tooluse::python
