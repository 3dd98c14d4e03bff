// toml_support.h: what every TOML reader of the project shares (config, study and problem
// files): the name of a node's type for error messages ("must be a number, got a string").
#pragma once

#include <toml++/toml.h>

namespace paa {

inline const char* toml_type_name(const toml::node& node) {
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

}  // namespace paa
