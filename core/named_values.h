#pragma once
// Enumerations spelled by name in profiles and on the command line: one
// table of (name, value) per enumeration, read both ways. An unknown name is
// an InputError that lists the known ones (docs/architecture.md §2: models by name).
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "core/error.h"

namespace tooluse::core {

template <class E>
using NamedValue = std::pair<std::string_view, E>;

// `what` names the kind of value in the message ("learning rule").
template <class E>
E parse_named(std::span<const NamedValue<E>> table, std::string_view name, std::string_view what) {
  std::string known;
  for (const auto& [n, v] : table) {
    if (n == name) return v;
    known += (known.empty() ? "" : ", ") + std::string(n);
  }
  throw InputError("unknown " + std::string(what) + " '" + std::string(name) +
                   "' (known: " + known + ")");
}

template <class E>
std::string_view name_of(std::span<const NamedValue<E>> table, E value) {
  for (const auto& [n, v] : table) {
    if (v == value) return n;
  }
  return "?";
}

}  // namespace tooluse::core
