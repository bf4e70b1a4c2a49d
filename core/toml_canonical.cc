#include "core/toml_canonical.h"

#include <charconv>
#include <map>
#include <sstream>

namespace tooluse::core {

namespace {

void append_number(std::string& out, double v) {
  char buf[64];
  // Shortest text that reads back to the same double: exact, and "0.1" in a
  // message rather than "0.10000000000000001".
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_string(std::string& out, const std::string& s) {
  out += '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      static const char hex[] = "0123456789abcdef";
      out += "\\u00";
      out += hex[(c >> 4) & 0xf];
      out += hex[c & 0xf];
    } else {
      out += c;
    }
  }
  out += '"';
}

void append_value(std::string& out, const toml::node& n);

void append_inline_table(std::string& out, const toml::table& t) {
  out += '{';
  bool first = true;
  for (const auto& [key, value] : t) {  // toml::table iterates in key order
    if (!first) out += ", ";
    first = false;
    append_string(out, std::string(key.str()));
    out += " = ";
    append_value(out, value);
  }
  out += '}';
}

void append_value(std::string& out, const toml::node& n) {
  if (const auto* i = n.as_integer()) {
    // Profiles' integers are small; the float of the same value reads alike.
    append_number(out, static_cast<double>(i->get()));
  } else if (const auto* f = n.as_floating_point()) {
    append_number(out, f->get());
  } else if (const auto* b = n.as_boolean()) {
    out += b->get() ? "true" : "false";
  } else if (const auto* s = n.as_string()) {
    append_string(out, s->get());
  } else if (const auto* a = n.as_array()) {
    out += '[';
    for (std::size_t k = 0; k < a->size(); ++k) {
      if (k) out += ", ";
      append_value(out, *a->get(k));
    }
    out += ']';
  } else if (const auto* t = n.as_table()) {
    append_inline_table(out, *t);
  } else {
    // Dates and times: TOML's own spelling is canonical for them.
    std::ostringstream o;
    n.visit([&](const auto& v) { o << v; });
    out += o.str();
  }
}

void append_table(std::string& out, const toml::table& t, const std::string& prefix) {
  for (const auto& [key, value] : t) {
    const std::string path = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const auto* sub = value.as_table()) {
      append_table(out, *sub, path);
    } else if (const auto* a = value.as_array(); a && a->is_array_of_tables() && !a->empty()) {
      for (std::size_t k = 0; k < a->size(); ++k) {
        append_table(out, *a->get(k)->as_table(), path + "[" + std::to_string(k) + "]");
      }
    } else {
      out += path;
      out += " = ";
      append_value(out, value);
      out += '\n';
    }
  }
}

std::map<std::string, std::string> parse_lines(const std::string& text) {
  std::map<std::string, std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    lines.emplace(line.substr(0, eq), line.substr(eq + 3));
  }
  return lines;
}

nlohmann::json json_value(const toml::node& n) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = n.as_floating_point()) return f->get();
  if (const auto* b = n.as_boolean()) return b->get();
  if (const auto* s = n.as_string()) return s->get();
  if (const auto* a = n.as_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t k = 0; k < a->size(); ++k) out.push_back(json_value(*a->get(k)));
    return out;
  }
  if (const auto* t = n.as_table()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, value] : *t) out[std::string(key.str())] = json_value(value);
    return out;
  }
  std::ostringstream o;
  n.visit([&](const auto& v) { o << v; });
  return o.str();
}

}  // namespace

nlohmann::json canonical_json(const toml::table& document) { return json_value(document); }

std::string canonical_toml(const toml::table& document) {
  std::string out;
  append_table(out, document, "");
  return out;
}

std::vector<std::string> canonical_differences(const std::string& before,
                                               const std::string& after) {
  const auto a = parse_lines(before);
  const auto b = parse_lines(after);
  std::vector<std::string> out;
  auto i = a.begin();
  auto j = b.begin();
  while (i != a.end() || j != b.end()) {
    if (j == b.end() || (i != a.end() && i->first < j->first)) {
      out.push_back(i->first + ": removed (was " + i->second + ")");
      ++i;
    } else if (i == a.end() || j->first < i->first) {
      out.push_back(j->first + ": added (" + j->second + ")");
      ++j;
    } else {
      if (i->second != j->second) {
        out.push_back(i->first + ": was " + i->second + ", now " + j->second);
      }
      ++i;
      ++j;
    }
  }
  return out;
}

}  // namespace tooluse::core
