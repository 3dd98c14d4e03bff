#include "core/overrides.h"

#include <fmt/format.h>

#include "core/input_error.h"
#include "core/toml_reader.h"

namespace paa {
namespace {

constexpr std::string_view kOriginPrefix = "--set ";

bool bare_key(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

bool bare_word(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s) {
    const bool ok = bare_key(std::string_view(&c, 1)) || c == '.' || c == '+';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

Override parse_override(const std::string& text) {
  const std::string where = fmt::format("{}{}", kOriginPrefix, text);
  const size_t eq = text.find('=');
  if (eq == std::string::npos) {
    throw InputError(where, "expected KEY=VALUE (e.g. device.friction=20)");
  }
  Override o;
  o.text = text;
  o.value_text = text.substr(eq + 1);
  const std::string key = text.substr(0, eq);
  size_t start = 0;
  while (true) {
    const size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (!bare_key(part)) {
      throw InputError(where,
                       fmt::format("key '{}': every part of a dotted key must be a bare TOML key "
                                   "(letters, digits, '_' or '-'), as in device.friction",
                                   key));
    }
    o.path.push_back(part);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (o.path.size() < 2) {
    throw InputError(where, fmt::format("key '{}': must name a table and a key (table.key, e.g. "
                                        "device.{})",
                                        key, key));
  }
  if (o.value_text.empty()) throw InputError(where, "the value is empty");
  return o;
}

Overrides parse_overrides(const std::vector<std::string>& texts) {
  Overrides out;
  for (const std::string& t : texts) out.push_back(parse_override(t));
  return out;
}

bool is_override_node(const toml::node& node) {
  const auto& path = node.source().path;
  return path && path->starts_with(kOriginPrefix);
}

void apply_overrides(toml::table& root, const Overrides& overrides, const std::string& source) {
  for (const Override& o : overrides) {
    const std::string origin = fmt::format("{}{}", kOriginPrefix, o.text);
    // The value: a TOML value, else a bare word taken as a string. Parsed through the one
    // guarded parse (arrays and inline tables allowed: the file's reader decides whether its
    // key takes one).
    toml::table doc;
    try {
      doc = parse_toml("v = " + o.value_text, origin, TomlSyntax::kArrays);
    } catch (const InputError&) {
      if (!bare_word(o.value_text)) {
        throw InputError(origin, fmt::format("'{}' is neither a TOML value (20, 1.5e-6, [1, 2], "
                                             "\"text\", true) nor a bare word",
                                             o.value_text));
      }
      doc = parse_toml("v = " + toml_string(o.value_text), origin, TomlSyntax::kArrays);
    }
    toml::table* table = &root;
    for (size_t i = 0; i + 1 < o.path.size(); ++i) {
      toml::node* next = table->get(o.path[i]);
      if (next == nullptr) {
        next = table->insert(o.path[i], toml::table{}).first->second.as_table();
      }
      if (!next->is_table()) {
        throw InputError(origin,
                         fmt::format("{}: '{}' is a value, not a table", source,
                                     fmt::join(o.path.begin(), o.path.begin() + i + 1, ".")));
      }
      table = next->as_table();
    }
    // Moved with its source region (named `origin`), which is how the reader names it.
    doc.get("v")->visit([&](auto&& v) { table->insert_or_assign(o.path.back(), std::move(v)); });
  }
}

}  // namespace paa
