// toml_reader.cpp: the guarded parse and the strict table reader (toml_reader.h).
#include "core/toml_reader.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "core/input_error.h"
#include "core/overrides.h"

namespace paa {

namespace {

bool is_bare_key_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

// Guards against three toml++ 3.3.0 bugs that fuzzing found (libtomlplusplus-dev 3.3.0):
// - a table header whose key starts with a character that cannot start a key ("[[[a]]]", "[[=",
//   "[\x7f") trips an assertion (aborts where assertions are on; fixed upstream by
//   marzer/tomlplusplus PR #301; the release library reports a parse error);
// - a non-ASCII character where the parser tests for whitespace (right after a bare key or a
//   value, or after a backslash in a multi-line basic string, including the first character
//   after a line-ending backslash) reaches TOML_UNREACHABLE in is_non_ascii_horizontal_whitespace:
//   undefined behaviour.
// - an array whose closing bracket is wrong ("a = [}") trips an assertion in parse_value.
// This scan follows strings and comments as TOML 1.0 does and reports those cases as syntax
// errors before toml++ sees the text. Non-ASCII text is still fine in strings and comments.
// Valid TOML refused: arrays and inline tables (no key of this format takes one), and a
// line-ending backslash followed by a non-ASCII character; each message says so.
void prescan_toml(std::string_view s, const std::string& source, bool allow_arrays) {
  const size_t n = s.size();
  // A UTF-8 byte order mark (Windows editors write one) starts the file: skipped, as toml++ does.
  size_t i = s.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0, line = 1, line_start = i;
  bool statement_start = true;  // at the start of a line outside any value
  std::string brackets;         // open arrays and inline tables (allow_arrays only)
  bool in_header = false;
  bool in_value = false;  // after the '=' of a key-value line
  char prev = '\n';       // the last character outside strings, comments and blanks
  auto error = [&](size_t at, std::string_view what) {
    throw InputError(
        fmt::format("{}:{}:{}: TOML syntax error: {}", source, line, at - line_start + 1, what));
  };
  auto newline = [&](size_t at) {
    ++line;
    line_start = at + 1;
  };
  auto skip_string = [&] {
    const char q = s[i];
    const bool multi = i + 2 < n && s[i + 1] == q && s[i + 2] == q;
    i += multi ? 3 : 1;
    while (i < n) {
      const char c = s[i];
      if (c == '\\' && q == '"') {
        if (!multi) {
          i += 2;
          continue;
        }
        size_t j = i + 1;
        if (j < n && static_cast<unsigned char>(s[j]) >= 0x80) {
          error(j, "invalid escape sequence in a string");
        }
        if (j < n && (s[j] == ' ' || s[j] == '\t' || s[j] == '\r' || s[j] == '\n')) {
          // A line-ending backslash: toml++ skips the whitespace that follows.
          while (j < n && (s[j] == ' ' || s[j] == '\t' || s[j] == '\r' || s[j] == '\n')) {
            if (s[j] == '\n') newline(j);
            ++j;
          }
          if (j < n && static_cast<unsigned char>(s[j]) >= 0x80) {
            error(j,
                  "a non-ASCII character right after a line-ending backslash is not supported "
                  "(toml++ 3.3 bug): put it on the backslash's line or escape it");
          }
          i = j;
          continue;
        }
        i += 2;
      } else if (c == q && (!multi || (i + 2 < n && s[i + 1] == q && s[i + 2] == q))) {
        i += multi ? 3 : 1;
        for (int extra = 0; multi && extra < 2 && i < n && s[i] == q; ++extra) ++i;
        return;
      } else if (c == '\n') {
        if (!multi) return;  // unterminated: toml++ reports it
        newline(i);
        ++i;
      } else {
        ++i;
      }
    }
  };
  while (i < n) {
    const char c = s[i];
    if (c == '\n') {
      newline(i);
      ++i;
      in_header = false;
      in_value = false;
      statement_start = true;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
      continue;
    }
    if (c == '#') {
      while (i < n && s[i] != '\n') ++i;
      continue;
    }
    if (static_cast<unsigned char>(c) >= 0x80) {
      error(i, "non-ASCII character outside a string or comment");
    }
    if (statement_start && c == '[') {
      size_t j = i + 1;
      while (j < n && (s[j] == ' ' || s[j] == '\t')) ++j;
      if (j == i + 1 && j < n && s[j] == '[') {
        ++j;
        while (j < n && (s[j] == ' ' || s[j] == '\t')) ++j;
      }
      if (j < n && !(is_bare_key_char(s[j]) || s[j] == '"' || s[j] == '\'' || s[j] == ']')) {
        error(j, "a table header must start with a key");
      }
      statement_start = false;
      in_header = true;
      prev = '[';
      i = j;
      continue;
    }
    // A quote opens a string only where a key or a value starts; elsewhere (e.g. "60e'x") it
    // is part of a malformed token that toml++ reads on, character by character.
    const bool token_start =
        statement_start || prev == '=' || (!in_value && (prev == '.' || prev == '[')) ||
        (allow_arrays && in_value && (prev == '[' || prev == ',' || prev == '{'));
    statement_start = false;
    if ((c == '"' || c == '\'') && token_start) {
      skip_string();
      prev = '"';
      continue;
    }
    prev = c;
    if (c == '=' && !in_header) in_value = true;
    if (!in_header && (c == '[' || c == '{')) {
      // toml++ 3.3.0 asserts on malformed ones ("[}"): where arrays are allowed, every
      // bracket must close with its own kind.
      if (!allow_arrays) error(i, "an array or inline table: no key of this format takes one");
      brackets.push_back(c);
    } else if (!in_header && allow_arrays && (c == ']' || c == '}')) {
      if (brackets.empty() || brackets.back() != (c == ']' ? '[' : '{'))
        error(i, "a bracket that closes nothing, or the wrong kind of bracket");
      brackets.pop_back();
    }
    ++i;
  }
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

void check_toml_text(std::string_view text, const std::string& source, TomlSyntax syntax) {
  prescan_toml(text, source, syntax == TomlSyntax::kArrays);
}

toml::table parse_toml(std::string_view text, const std::string& source, TomlSyntax syntax) {
  check_toml_text(text, source, syntax);
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", source, e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
}

const char* toml_type_name(const toml::node& node) {
  switch (node.type()) {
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
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "no value";
  }
}

double toml_number(const toml::node& node, const std::string& where) {
  double value = 0.0;
  if (auto i = node.as_integer()) {
    value = static_cast<double>(i->get());
  } else if (auto f = node.as_floating_point()) {
    value = f->get();
  } else {
    throw InputError(where, fmt::format("must be a number, got {}", toml_type_name(node)));
  }
  if (!std::isfinite(value)) throw InputError(fmt::format("{} = {}: must be finite", where, value));
  return value;
}

std::string key_where(std::string_view key) {
  const size_t dot = key.rfind('.');
  if (dot == std::string_view::npos) return std::string(key);
  return fmt::format("[{}] {}", key.substr(0, dot), key.substr(dot + 1));
}

std::string toml_position(const toml::table& root, const std::string& source,
                          std::string_view dotted_key) {
  const toml::node* node = root.at_path(dotted_key).node();
  if (node != nullptr && is_override_node(*node))
    return fmt::format("{} ({}): {}", source, *node->source().path, key_where(dotted_key));
  if (node == nullptr || !node->source().begin)
    return fmt::format("{}: {}", source, key_where(dotted_key));
  return fmt::format("{}:{}:{}: {}", source, node->source().begin.line, node->source().begin.column,
                     key_where(dotted_key));
}

TomlTable::TomlTable(std::string source, std::string name, const toml::table* table)
    : source_(std::move(source)), name_(std::move(name)), table_(table) {}

std::string TomlTable::where(std::string_view key) const {
  return fmt::format("{}: [{}] {}", source_, name_, key);
}

std::string TomlTable::at(std::string_view key) const {
  const toml::node* n = node(key);
  if (n == nullptr && !key.empty() && key.back() == ']') {
    // "values[1]": the element of an array key, where it stands in the file.
    const size_t open = key.rfind('[');
    const toml::node* whole = open == std::string_view::npos ? nullptr : node(key.substr(0, open));
    const toml::array* array = whole ? whole->as_array() : nullptr;
    if (array != nullptr) {
      const std::string_view digits = key.substr(open + 1, key.size() - open - 2);
      size_t index = 0;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (ec == std::errc() && end == digits.data() + digits.size() && index < array->size())
        n = array->get(index);
    }
  }
  if (n != nullptr && is_override_node(*n))
    return fmt::format("{} ({}): [{}] {}", source_, *n->source().path, name_, key);
  if (n == nullptr || !n->source().begin) return where(key);
  return fmt::format("{}:{}:{}: [{}] {}", source_, n->source().begin.line, n->source().begin.column,
                     name_, key);
}

void TomlTable::fail(std::string_view key, std::string_view rule) const {
  throw InputError(at(key), rule);
}

void TomlTable::fail_value(std::string_view key, std::string_view value,
                           std::string_view rule) const {
  throw InputError(fmt::format("{} = {}", at(key), value), rule);
}

void TomlTable::allow(std::initializer_list<std::string_view> allowed,
                      std::string_view context) const {
  allow(std::vector<std::string>(allowed.begin(), allowed.end()), context);
}

void TomlTable::allow(const std::vector<std::string>& allowed, std::string_view context) const {
  if (!table_) return;
  for (auto&& [key, node] : *table_) {
    bool known = false;
    for (const std::string& a : allowed) known = known || key.str() == a;
    if (!known) fail(key.str(), fmt::format("unknown key{} (allowed: {})", context, join(allowed)));
  }
}

bool TomlTable::has(std::string_view key) const { return node(key) != nullptr; }

const toml::node* TomlTable::node(std::string_view key) const {
  return table_ ? table_->get(key) : nullptr;
}

std::optional<double> TomlTable::optional_number(std::string_view key) const {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  return toml_number(*n, at(key));
}

double TomlTable::number(std::string_view key) const {
  std::optional<double> v = optional_number(key);
  if (!v) throw InputError(where(key), "missing (required key)");
  return *v;
}

double TomlTable::number_or(std::string_view key, double fallback) const {
  return optional_number(key).value_or(fallback);
}

std::int64_t TomlTable::integer(std::string_view key) const {
  const toml::node* n = node(key);
  if (n == nullptr) throw InputError(where(key), "missing (required key)");
  auto i = n->as_integer();
  if (!i) fail(key, fmt::format("must be an integer, got {}", toml_type_name(*n)));
  return i->get();
}

std::int64_t TomlTable::integer_or(std::string_view key, std::int64_t fallback, std::int64_t min,
                                   std::int64_t max) const {
  if (!has(key)) return fallback;
  const std::int64_t v = integer(key);
  if (v < min || v > max) {
    fail_value(key, std::to_string(v), fmt::format("must be an integer in [{}, {}]", min, max));
  }
  return v;
}

std::optional<std::string> TomlTable::optional_string(std::string_view key) const {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  auto s = n->as_string();
  if (!s) fail(key, fmt::format("must be a string, got {}", toml_type_name(*n)));
  return s->get();
}

std::string TomlTable::string(std::string_view key) const {
  std::optional<std::string> s = optional_string(key);
  if (!s) throw InputError(where(key), "missing (required key)");
  return *s;
}

std::string TomlTable::string_or(std::string_view key, const std::string& fallback) const {
  return optional_string(key).value_or(fallback);
}

std::vector<double> TomlTable::numbers(std::string_view key) const {
  const toml::node* n = node(key);
  if (n == nullptr) throw InputError(where(key), "missing (required key)");
  auto a = n->as_array();
  if (!a) fail(key, fmt::format("must be an array of numbers, got {}", toml_type_name(*n)));
  std::vector<double> v;
  for (size_t i = 0; i < a->size(); ++i) {
    v.push_back(toml_number(*a->get(i), fmt::format("{}[{}]", at(key), i)));
  }
  if (v.empty()) fail(key, "must not be empty");
  return v;
}

TomlTable TomlTable::subtable(std::string_view key) const {
  const toml::node* n = node(key);
  if (n == nullptr) return TomlTable(source_, fmt::format("{}.{}", name_, key), nullptr);
  auto t = n->as_table();
  if (!t) fail(key, fmt::format("must be a table, got {}", toml_type_name(*n)));
  return TomlTable(source_, fmt::format("{}.{}", name_, key), t);
}

const toml::array* TomlTable::array_of_tables(std::string_view key) const {
  const toml::node* n = node(key);
  if (n == nullptr) return nullptr;
  auto a = n->as_array();
  if (!a || !a->is_array_of_tables()) fail(key, "must be an array of tables ([[...]])");
  return a;
}

std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"') {
      out += "\\\"";
    } else if (ch == '\\') {
      out += "\\\\";
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\u{:04X}", u);
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string toml_float(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{}", x);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

}  // namespace paa
