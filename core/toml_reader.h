#pragma once
// A validating view of one TOML table. Every read names the key; every
// error names the file, the line and the dotted key ("file:12: dmp.tau: ...").
// finish() rejects the keys nobody read, so a typo is an error, not a default.
#include <toml++/toml.h>

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.h"

namespace tooluse::core {

class TableReader {
 public:
  // `file` is for messages; `prefix` is the dotted path of `table` ("" at the root).
  TableReader(const toml::table& table, std::string file, std::string prefix);

  // Parses `path` (throws InputError with file:line on a syntax error) and
  // returns the document; the reader of its root refers into it.
  static std::shared_ptr<const toml::table> parse_file(const std::string& path);
  // The same for text already read; `file` names it in messages.
  static std::shared_ptr<const toml::table> parse_text(std::string_view text,
                                                       const std::string& file);

  bool has(std::string_view key) const;
  // Required values. Integers are accepted where a float is asked.
  double number(std::string_view key);
  std::int64_t integer(std::string_view key);
  bool boolean(std::string_view key);
  std::string string(std::string_view key);
  // An array of numbers; `count` = 0 accepts any non-empty length.
  std::vector<double> numbers(std::string_view key, std::size_t count = 0);
  std::vector<std::int64_t> integers(std::string_view key, std::size_t count = 0);
  // A string, or an array of strings (`allow_empty`: [] too).
  std::vector<std::string> strings(std::string_view key, bool allow_empty = false);
  // An array of arrays of `width` numbers each ([[x, y], ...]).
  std::vector<std::vector<double>> number_rows(std::string_view key, std::size_t width);
  TableReader table(std::string_view key);
  std::vector<TableReader> tables(std::string_view key);  // array of tables

  // A string naming a value, turned into it by `parse`, whose InputError
  // (an unknown name, listing the known ones) is put at the key: a wrong
  // type is the reader's own message, said once.
  template <class Parse>
  auto named(std::string_view key, Parse parse) {
    const std::string value = string(key);
    try {
      return parse(value);
    } catch (const InputError& e) {
      fail(key, e.what());
    }
  }

  // Constrained reads (the constraint is part of the message).
  double positive(std::string_view key);      // > 0
  double non_negative(std::string_view key);  // >= 0
  std::int64_t integer_in(std::string_view key, std::int64_t lo, std::int64_t hi);

  // Throws InputError("file:line: prefix.key: message"); the line is the key's
  // if it exists, else the table's.
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  // Rejects every key of the table that was not read (the first in file
  // order), suggesting the nearest key that was read or asked for.
  void finish() const;
  // Rejects, before anything is read, a key that is none of `known`, with
  // the nearest suggested: where a table's checks would otherwise speak of
  // a key it lacks first ("give one of a and b") when one is only misspelt.
  void expect_keys(std::initializer_list<std::string_view> known) const;
  // The line of `key` if it exists, else the table's (for later messages).
  int line(std::string_view key) const { return line_of(key); }

  const std::string& file() const { return file_; }
  const std::string& prefix() const { return prefix_; }
  const toml::table& raw() const { return *table_; }

 private:
  const toml::node& require(std::string_view key);
  std::string dotted(std::string_view key) const;
  int line_of(std::string_view key) const;

  const toml::table* table_;
  std::string file_;
  std::string prefix_;
  // The first key (in file order) not among `known`, or "" and 0.
  std::pair<std::string, int> first_unknown(const std::vector<std::string>& known) const;
  [[noreturn]] void fail_unknown(const std::string& key, int line,
                                 const std::vector<std::string>& known) const;

  std::vector<std::string> read_;
  mutable std::vector<std::string> asked_;  // has(): keys looked for, for suggestions
};

}  // namespace tooluse::core
