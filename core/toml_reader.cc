#include "core/toml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/nearest_name.h"

namespace tooluse::core {

namespace {

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}

// Shortest text that reads back as v: what the user wrote, not 17 digits.
std::string show(double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

// A number node's value as a double. toml++'s value<double>() of an integer
// is empty when the integer has no exact double (beyond 2^53, such as
// -500000000000000062, found by the style_toml fuzz target): such an
// integer is rounded to the nearest double, as a float literal would be.
double as_double(const toml::node& n) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  return n.as_floating_point()->get();
}

}  // namespace

TableReader::TableReader(const toml::table& table, std::string file, std::string prefix)
    : table_(&table), file_(std::move(file)), prefix_(std::move(prefix)) {}

std::shared_ptr<const toml::table> TableReader::parse_file(const std::string& path) {
  try {
    return std::make_shared<const toml::table>(toml::parse_file(path));
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << path << ":" << e.source().begin.line << ": " << e.description();
    throw InputError(msg.str());
  }
}

std::shared_ptr<const toml::table> TableReader::parse_text(std::string_view text,
                                                           const std::string& file) {
  try {
    return std::make_shared<const toml::table>(toml::parse(text, file));
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << file << ":" << e.source().begin.line << ": " << e.description();
    throw InputError(msg.str());
  }
}

std::string TableReader::dotted(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

int TableReader::line_of(std::string_view key) const {
  if (const toml::node* n = table_->get(key)) {
    if (n->source().begin.line > 0) return static_cast<int>(n->source().begin.line);
  }
  return static_cast<int>(table_->source().begin.line);
}

void TableReader::fail(std::string_view key, const std::string& message) const {
  std::ostringstream msg;
  msg << file_ << ":" << line_of(key) << ": " << dotted(key) << ": " << message;
  throw InputError(msg.str());
}

bool TableReader::has(std::string_view key) const {
  if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.emplace_back(key);
  return table_->contains(key);
}

const toml::node& TableReader::require(std::string_view key) {
  const toml::node* n = table_->get(key);
  if (!n) {
    std::ostringstream msg;
    msg << file_ << ":" << line_of(key) << ": "
        << (prefix_.empty() ? std::string("top level") : "[" + prefix_ + "]") << ": missing key '"
        << key << "'";
    throw InputError(msg.str());
  }
  if (std::find(read_.begin(), read_.end(), key) == read_.end()) read_.emplace_back(key);
  return *n;
}

double TableReader::number(std::string_view key) {
  const toml::node& n = require(key);
  if (!n.is_number()) fail(key, "expected a number, found " + type_name(n));
  double v = as_double(n);
  if (!std::isfinite(v)) fail(key, "expected a finite number, got " + show(v));
  return v;
}

std::int64_t TableReader::integer(std::string_view key) {
  const toml::node& n = require(key);
  if (!n.is_integer()) fail(key, "expected an integer, found " + type_name(n));
  return n.value<std::int64_t>().value();
}

bool TableReader::boolean(std::string_view key) {
  const toml::node& n = require(key);
  if (!n.is_boolean()) fail(key, "expected true or false, found " + type_name(n));
  return n.value<bool>().value();
}

std::string TableReader::string(std::string_view key) {
  const toml::node& n = require(key);
  if (!n.is_string()) fail(key, "expected a string, found " + type_name(n));
  return n.value<std::string>().value();
}

std::vector<double> TableReader::numbers(std::string_view key, std::size_t count) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (!a) fail(key, "expected an array of numbers, found " + type_name(n));
  if (count != 0 && a->size() != count) {
    fail(key, "expected " + std::to_string(count) + " numbers, found " + std::to_string(a->size()));
  }
  if (a->empty()) fail(key, "expected a non-empty array");
  std::vector<double> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_number()) {
      fail(key, "element " + std::to_string(i) + " is " + type_name(e) + ", expected a number");
    }
    double v = as_double(e);
    if (!std::isfinite(v)) fail(key, "element " + std::to_string(i) + " is not finite");
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> TableReader::strings(std::string_view key, bool allow_empty) {
  const toml::node& n = require(key);
  if (n.is_string()) return {n.value<std::string>().value()};
  const toml::array* a = n.as_array();
  if (!a) fail(key, "expected a string or an array of strings, found " + type_name(n));
  if (a->empty() && !allow_empty) fail(key, "expected a non-empty array");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_string()) {
      fail(key, "element " + std::to_string(i) + " is " + type_name(e) + ", expected a string");
    }
    out.push_back(e.value<std::string>().value());
  }
  return out;
}

std::vector<std::int64_t> TableReader::integers(std::string_view key, std::size_t count) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (!a) fail(key, "expected an array of integers, found " + type_name(n));
  if (count != 0 && a->size() != count) {
    fail(key,
         "expected " + std::to_string(count) + " integers, found " + std::to_string(a->size()));
  }
  if (a->empty()) fail(key, "expected a non-empty array");
  std::vector<std::int64_t> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_integer()) {
      fail(key, "element " + std::to_string(i) + " is " + type_name(e) + ", expected an integer");
    }
    out.push_back(e.value<std::int64_t>().value());
  }
  return out;
}

std::vector<std::vector<double>> TableReader::number_rows(std::string_view key, std::size_t width) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (!a) fail(key, "expected an array of arrays, found " + type_name(n));
  if (a->empty()) fail(key, "expected a non-empty array");
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::array* r = a->get(i)->as_array();
    if (!r || r->size() != width) {
      fail(key, "element " + std::to_string(i) + " must be an array of " + std::to_string(width) +
                    " numbers");
    }
    std::vector<double> row;
    for (std::size_t j = 0; j < width; ++j) {
      const toml::node& e = *r->get(j);
      if (!e.is_number() || !std::isfinite(as_double(e))) {
        fail(key, "element " + std::to_string(i) + " must hold finite numbers only");
      }
      row.push_back(as_double(e));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

TableReader TableReader::table(std::string_view key) {
  const toml::node& n = require(key);
  const toml::table* t = n.as_table();
  if (!t) fail(key, "expected a table, found " + type_name(n));
  return TableReader(*t, file_, dotted(key));
}

std::vector<TableReader> TableReader::tables(std::string_view key) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (!a) fail(key, "expected an array of tables ([[" + dotted(key) + "]]), found " + type_name(n));
  std::vector<TableReader> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table* t = a->get(i)->as_table();
    if (!t) fail(key, "element " + std::to_string(i) + " is not a table");
    out.emplace_back(*t, file_, dotted(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

double TableReader::positive(std::string_view key) {
  double v = number(key);
  if (!(v > 0)) fail(key, "must be > 0, got " + show(v));
  return v;
}

double TableReader::non_negative(std::string_view key) {
  double v = number(key);
  if (!(v >= 0)) fail(key, "must be >= 0, got " + show(v));
  return v;
}

std::int64_t TableReader::integer_in(std::string_view key, std::int64_t lo, std::int64_t hi) {
  std::int64_t v = integer(key);
  if (v < lo || v > hi) {
    fail(key, "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                  std::to_string(v));
  }
  return v;
}

std::pair<std::string, int> TableReader::first_unknown(
    const std::vector<std::string>& known) const {
  int first_line = 0;
  std::string first_key;
  for (auto&& [k, v] : *table_) {  // the table itself is sorted by name
    std::string_view key = k.str();
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    int line = k.source().begin.line > 0 ? static_cast<int>(k.source().begin.line)
                                         : static_cast<int>(v.source().begin.line);
    if (first_key.empty() || line < first_line) {
      first_line = line;
      first_key = key;
    }
  }
  return {first_key, first_line};
}

void TableReader::fail_unknown(const std::string& key, int line,
                               const std::vector<std::string>& known) const {
  std::ostringstream msg;
  msg << file_ << ":" << line << ": " << dotted(key) << ": unknown key" << did_you_mean(key, known);
  throw InputError(msg.str());
}

void TableReader::finish() const {
  const auto [key, line] = first_unknown(read_);
  if (key.empty()) return;
  std::vector<std::string> known = read_;
  known.insert(known.end(), asked_.begin(), asked_.end());
  fail_unknown(key, line, known);
}

void TableReader::expect_keys(std::initializer_list<std::string_view> keys) const {
  const std::vector<std::string> known(keys.begin(), keys.end());
  const auto [key, line] = first_unknown(known);
  if (!key.empty()) fail_unknown(key, line, known);
}

}  // namespace tooluse::core
