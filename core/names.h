// names.h: one name table per enum, used both ways (NLopt's nlopt_algorithm_to_string and
// nlopt_algorithm_from_string loop over one table; so do we).
//
//   constexpr NameTable<Objective, 3> kObjectiveNames{{{
//       {Objective::kMinAbsorbed, "min_absorbed"}, ...}}};
//   kObjectiveNames.name(Objective::kMinAbsorbed)        -> "min_absorbed"
//   kObjectiveNames.find("max_speed")                     -> Objective::kMaxSpeed
//   kObjectiveNames.parse(text, "a.toml: [problem] objective")  -> the value, or an InputError
//     "a.toml: [problem] objective = "x": must be one of "min_absorbed", ..."
//   kObjectiveNames.list()                                 -> "min_absorbed, mean_absorbed, ..."
// A value missing from its table is a programmer's error (PAA_CHECK), and so is a table that
// names one value twice (tests/{core,optim,studies}/names_test.cpp check every table of the
// suite both ways).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/check.h"
#include "core/input_error.h"

namespace paa {

template <class E>
struct NameEntry {
  E value;
  const char* name;
};

template <class E, size_t N>
class NameTable {
 public:
  constexpr explicit NameTable(std::array<NameEntry<E>, N> entries) : entries_(entries) {}

  const char* name(E value) const {
    for (const NameEntry<E>& e : entries_)
      if (e.value == value) return e.name;
    PAA_CHECK(false, "a value without a name in its table");
  }
  std::optional<E> find(std::string_view text) const {
    for (const NameEntry<E>& e : entries_)
      if (text == e.name) return e.value;
    return std::nullopt;
  }
  // The value named `text`; an InputError "<where> = "text": must be one of ..." otherwise.
  E parse(std::string_view text, std::string_view where) const {
    if (std::optional<E> v = find(text)) return *v;
    throw InputError(std::string(where) + " = \"" + std::string(text) + "\": must be one of " +
                     list(true));
  }
  // The names in table order, "a, b, c" (quoted: "\"a\", \"b\", \"c\"").
  std::string list(bool quoted = false) const {
    std::string out;
    for (const NameEntry<E>& e : entries_) {
      if (!out.empty()) out += ", ";
      out += quoted ? "\"" + std::string(e.name) + "\"" : std::string(e.name);
    }
    return out;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const NameEntry<E>& e : entries_) out.emplace_back(e.name);
    return out;
  }
  const std::array<NameEntry<E>, N>& entries() const { return entries_; }

 private:
  std::array<NameEntry<E>, N> entries_;
};

}  // namespace paa
