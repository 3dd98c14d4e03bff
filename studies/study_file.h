// study_file.h: a study TOML file = the device tables of a config (core/config.h: [device],
// [gas], [ambient], [initial], [controller], [test]) plus the study's own tables ([sweep],
// [thresholds], [sensitivity] and their sub-tables).
//
// Contract: read_study() splits the file. The config tables are read by parse_config_table
// from the parsed file itself (every rule of config.h applies, with this file's lines and
// columns); the study tables are returned as a toml::table for the study to read with
// TomlTable (core/toml_reader.h), which checks every key strictly. A study table other than
// the ones a command accepts is an error of that command. Throws InputError.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "core/config.h"

namespace paa {

struct StudyFile {
  std::string path;   // as given
  std::string text;   // the whole file
  Config config;      // the device tables, through parse_config_table
  toml::table study;  // the whole parsed file (the study reads its own tables from it)
};

// Reads PATH (core/input_file.h: at most 16 MiB); `study_tables` are the top-level tables the
// command accepts besides the config tables.
// `overrides` (core/overrides.h: --set table.key=value) replace values of the file before it
// is read, under the same rules.
StudyFile read_study(const std::string& path, const std::vector<std::string>& study_tables,
                     const Overrides& overrides = {});

// As read_study on text; `source` names it in messages.
StudyFile parse_study(const std::string& text, const std::string& source,
                      const std::vector<std::string>& study_tables,
                      const Overrides& overrides = {});

// The study's table `name` (a TomlTable that is not present when the file has none).
TomlTable study_table(const StudyFile& file, const std::string& name);

}  // namespace paa
