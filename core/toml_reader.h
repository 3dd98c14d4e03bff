// toml_reader.h: the one strict TOML reader of the suite (config, recording toml, study and
// problem files), over one guarded parse.
//
// parse_toml() guards toml++ 3.3.0 first (toml_reader.cpp: a scan that refuses what crashes
// it: a table header that does not start with a key, a non-ASCII character outside strings
// and comments, brackets that do not match) and turns every syntax error into an InputError
// "<file>:<line>:<column>: TOML syntax error: <what>". TomlTable then reads one table strictly:
// every key it does not allow, every wrong type, every missing required key and every value
// outside its rule is an InputError naming "<file>:<line>:<column>: [table] key" (the value's
// position where the key is in the file; "<file>: [table] key" for a missing key) and the rule:
//   "a.toml:3:9: [sweep] chunk_size = 0: must be an integer in [1, 1000000]".
// Reference lifetime: a TomlTable points into the parsed toml::table it was made from, which
// must outlive it.
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace paa {

enum class TomlSyntax {
  kScalars,  // no arrays or inline tables (config files and recordings: no key takes one)
  kArrays,   // arrays and inline tables allowed (study and problem files)
};

// The guarded parse. Throws InputError.
toml::table parse_toml(std::string_view text, const std::string& source, TomlSyntax syntax);

// The guard alone (for callers that parse a document themselves).
void check_toml_text(std::string_view text, const std::string& source, TomlSyntax syntax);

// "a string", "an integer", ... for messages ("must be a number, got a string").
const char* toml_type_name(const toml::node& node);

// A node's number (integer or float) that must be finite; `where` names it in the message.
double toml_number(const toml::node& node, const std::string& where);

// Where a dotted key ("device.bore") is in the file: "file:line:column: [device] bore", or
// "file: [device] bore" when the key is not in the file.
std::string toml_position(const toml::table& root, const std::string& source,
                          std::string_view dotted_key);

// "[device] bore" for "device.bore", "[effects.seal_leakage] leak_area" for
// "effects.seal_leakage.leak_area" (a key without a dot is returned as it is).
std::string key_where(std::string_view dotted_key);

class TomlTable {
 public:
  // `name` is the table's dotted path for messages ("sweep.parameter #2"); a null table is an
  // absent one (present() is false; every required key of it is missing).
  TomlTable(std::string source, std::string name, const toml::table* table);

  bool present() const { return table_ != nullptr; }
  const toml::table* table() const { return table_; }
  const std::string& source() const { return source_; }
  const std::string& name() const { return name_; }

  std::string where(std::string_view key) const;  // "file: [table] key"
  std::string at(std::string_view key) const;     // "file:line:column: [table] key"
  [[noreturn]] void fail(std::string_view key, std::string_view rule) const;
  // "<at(key)> = <value>: <rule>".
  [[noreturn]] void fail_value(std::string_view key, std::string_view value,
                               std::string_view rule) const;

  // Every key of the table must be one of `allowed` ("unknown key<context> (allowed: ...)").
  void allow(std::initializer_list<std::string_view> allowed, std::string_view context = "") const;
  void allow(const std::vector<std::string>& allowed, std::string_view context = "") const;

  bool has(std::string_view key) const;
  const toml::node* node(std::string_view key) const;

  std::optional<double> optional_number(std::string_view key) const;
  double number(std::string_view key) const;  // required
  double number_or(std::string_view key, double fallback) const;
  std::int64_t integer(std::string_view key) const;  // required
  // In [min, max] ("= v: must be an integer in [min, max]"); `fallback` when absent.
  std::int64_t integer_or(std::string_view key, std::int64_t fallback, std::int64_t min,
                          std::int64_t max) const;
  std::optional<std::string> optional_string(std::string_view key) const;
  std::string string(std::string_view key) const;  // required
  std::string string_or(std::string_view key, const std::string& fallback) const;
  std::vector<double> numbers(std::string_view key) const;  // required, non-empty, finite
  // The sub-table `key` (absent: a TomlTable that is not present); not a table: an error.
  TomlTable subtable(std::string_view key) const;
  const toml::array* array_of_tables(std::string_view key) const;  // null when absent

 private:
  std::string source_, name_;
  const toml::table* table_;
};

// TOML text of a value, read back exactly by parse_toml: a float in shortest round-trip form
// (always with a '.' or an exponent), and a basic string with the escapes the spec requires.
std::string toml_float(double value);
std::string toml_string(std::string_view text);

}  // namespace paa
