#include "studies/study_file.h"

#include <fmt/format.h>

#include "core/input_file.h"
#include "core/text.h"
#include "core/toml_reader.h"

namespace paa {

StudyFile parse_study(const std::string& text, const std::string& source,
                      const std::vector<std::string>& study_tables, const Overrides& overrides) {
  StudyFile f;
  f.path = source;
  f.text = text;
  f.study = parse_toml(text, source, TomlSyntax::kArrays);
  apply_overrides(f.study, overrides, source);
  const toml::table& root = f.study;
  for (auto&& [key, node] : root) {
    const std::string k(key.str());
    bool is_study = false;
    for (const auto& t : study_tables) is_study = is_study || k == t;
    if (is_study && !node.is_table()) {
      throw InputError(
          fmt::format("{}: {}: must be a table, got {}", source, k, toml_type_name(node)));
    }
  }
  const std::string dir = [&] {
    const auto slash = source.find_last_of('/');
    return slash == std::string::npos ? std::string(".") : source.substr(0, slash);
  }();
  ConfigTableOptions options;
  options.other_tables = study_tables;
  f.config = parse_config_table(root, source, dir, options);
  f.config.source_hash = text_hash(text);
  for (const Override& o : overrides) f.config.overrides.push_back(o.text);
  return f;
}

StudyFile read_study(const std::string& path, const std::vector<std::string>& study_tables,
                     const Overrides& overrides) {
  return parse_study(read_input_file(path, kStudyFile), path, study_tables, overrides);
}

TomlTable study_table(const StudyFile& file, const std::string& name) {
  return TomlTable(file.path, name, file.study[name].as_table());
}

}  // namespace paa
