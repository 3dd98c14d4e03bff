// overrides.h: `--set table.key=value` (issue 13 section 3): what-if runs without editing
// files. An override replaces (or adds) one value of a TOML document after the guarded parse
// and before the strict reader sees it, so the value meets exactly the rules and messages of
// the same value written in the file. The reader names an overridden value by its origin:
//   "cfg.toml (--set device.friction=-1): [device] friction = -1: must be >= 0"
// (the value node keeps the source region of its own parse, named "--set KEY=VALUE";
// core/toml_reader.cpp's positions print that name instead of a line of the file).
//
// Syntax of one override: `KEY=VALUE`. KEY is a dotted key of bare-key parts
// ([A-Za-z0-9_-]+), the last one the key, the ones before it the table
// ("device.friction", "problem.deceleration_limit", "effects.viscous_friction.damping").
// VALUE is a TOML value ("20", "1.5e-6", "[1, 2, 3]", "\"impact\"", "true"); a VALUE that is
// not a TOML value but a bare word ([A-Za-z0-9_.+-]+, e.g. `objective=max_speed`) is taken
// as a string, as a shell user would type it (assumption: no key of the suite takes a date).
// Bad syntax is an InputError naming the override and the rule.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

namespace paa {

struct Override {
  std::string text;               // as given: "device.friction=20" (for messages, reports)
  std::vector<std::string> path;  // {"device", "friction"}
  std::string value_text;         // "20"
};

using Overrides = std::vector<Override>;

// One `KEY=VALUE`; throws InputError ("--set KEY=VALUE: <rule>").
Override parse_override(const std::string& text);
Overrides parse_overrides(const std::vector<std::string>& texts);

// Sets every override's value in `root` (tables on the path created as needed; a path through
// a value that is not a table is an InputError naming the override and `source`). Later
// overrides of the same key win, as a shell user expects.
void apply_overrides(toml::table& root, const Overrides& overrides, const std::string& source);

// True for a node an override set (its source region is named "--set ...").
bool is_override_node(const toml::node& node);

}  // namespace paa
