// toml_support.h: what every TOML reader of the project shares (config, study and problem
// files): the name of a node's type for error messages ("must be a number, got a string"), and
// the config reader on an already parsed file.
#pragma once

#include <toml++/toml.h>

#include <string>

#include "core/config.h"

namespace paa {

// The config tables of a parsed file (a study or problem file, checked by check_toml_text and
// parsed by toml++ as a whole): the same rules and messages as parse_config, with the lines and
// columns of the file itself. Tables in options.other_tables are left to the caller; any other
// unknown table is an error that lists every table the file may hold. Throws ConfigError.
Config parse_config_table(const toml::table& root, const std::string& source,
                          const std::string& base_dir, const ConfigTableOptions& options);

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
