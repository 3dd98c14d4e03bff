// recording.cpp: RECORDINGS.md format v1, read strictly and written atomically.
#include "core/recording.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <system_error>

#include "core/input_file.h"
#include "core/parameters.h"
#include "core/text.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& message) { throw InputError(message); }

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> cells;
  size_t start = 0;
  while (true) {
    const size_t end = line.find(sep, start);
    if (end == std::string_view::npos) {
      cells.push_back(line.substr(start));
      return cells;
    }
    cells.push_back(line.substr(start, end - start));
    start = end + 1;
  }
}

void write_atomically(const fs::path& path, const std::string& text) {
  fs::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail(fmt::format("{}: cannot create", tmp.string()));
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) fail(fmt::format("{}: write failed", tmp.string()));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    fail(fmt::format("{}: cannot rename the temporary file into place", path.string()));
  }
}

bool must_be_positive(const std::string& name) {
  return name == "p_C" || name == "p_D" || name == "T_C" || name == "T_D";
}

}  // namespace

const std::vector<std::string>& recording_channel_names() {
  static const std::vector<std::string> names = {"F", "p_C", "p_D", "T_C", "T_D", "valve"};
  return names;
}

namespace {

// The file's lines without '\r', a UTF-8 byte-order mark and the blank lines at its end; the
// empty file and another dialect (semicolons, tabs) refused.
std::vector<std::string_view> csv_lines(std::string_view csv_text, const std::string& source) {
  std::vector<std::string_view> lines = split(csv_text, '\n');
  for (std::string_view& l : lines) {
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
  }
  if (!lines.empty() && lines[0].substr(0, 3) == "\xEF\xBB\xBF") lines[0].remove_prefix(3);
  // Blank lines are allowed only at the very end.
  size_t n_lines = lines.size();
  while (n_lines > 0 && trim(lines[n_lines - 1]).empty()) --n_lines;
  if (n_lines == 0)
    fail(fmt::format("{}:1: empty file: expected a header with columns t and z", source));
  lines.resize(n_lines);

  // A file of another dialect is named as such (rather than "required column 't' missing").
  if (lines[0].find(',') == std::string_view::npos) {
    for (const auto& [sep, what] :
         {std::pair<char, const char*>{';', "semicolons"}, {'\t', "tabs"}}) {
      if (lines[0].find(sep) != std::string_view::npos) {
        fail(fmt::format(
            "{}:1: the columns are separated by {} (a spreadsheet export?): RECORDINGS.md wants "
            "commas between columns and a '.' decimal point",
            source, what));
      }
    }
  }
  return lines;
}

// The header: each column's name and role (-1 ignored, 0 t, 1 z, 2 + k channel k of
// recording_channel_names()).
struct CsvHeader {
  std::vector<std::string> names;
  std::vector<int> role;
};

CsvHeader parse_header(std::string_view line, const std::string& source,
                       std::vector<std::string>* warnings) {
  const std::vector<std::string>& known = recording_channel_names();
  CsvHeader h;
  int t_col = -1, z_col = -1;
  for (std::string_view raw : split(line, ',')) {
    const std::string name(trim(raw));
    const int col = static_cast<int>(h.names.size());
    if (name.empty()) fail(fmt::format("{}:1: column {}: empty column name", source, col + 1));
    for (int j = 0; j < col; ++j) {
      if (h.names[j] == name) {
        fail(fmt::format("{}:1: column '{}' appears twice (columns {} and {})", source, name, j + 1,
                         col + 1));
      }
    }
    int r = -1;
    if (name == "t") {
      r = 0;
      t_col = col;
    } else if (name == "z") {
      r = 1;
      z_col = col;
    } else {
      for (size_t k = 0; k < known.size(); ++k) {
        if (known[k] == name) r = 2 + static_cast<int>(k);
      }
      if (r < 0) {
        warnings->push_back(fmt::format(
            "{}: column '{}' is not a RECORDINGS.md channel (t z F p_C p_D T_C T_D valve): ignored",
            source, name));
      }
    }
    h.names.push_back(name);
    h.role.push_back(r);
  }
  if (t_col < 0) fail(fmt::format("{}:1: required column 't' missing", source));
  if (z_col < 0) fail(fmt::format("{}:1: required column 'z' missing", source));
  return h;
}

// Where a cell is, for a message ("FILE:LINE"); formatted only when a rule fails.
struct CellPlace {
  const std::string& source;
  size_t line;
};
std::string place_text(const CellPlace& p) { return fmt::format("{}:{}", p.source, p.line); }

// A non-empty cell's value.
double cell_value(std::string_view cell, const CellPlace& at, const std::string& name) {
  const auto where = [&] { return fmt::format("{}: column '{}'", place_text(at), name); };
  double v = 0.0;
  switch (parse_decimal(cell, &v)) {
    case DecimalStatus::kOk:
      break;
    case DecimalStatus::kNotFinite:
      fail(fmt::format("{}: '{}' is not a finite number (nan and inf are errors)", where(), cell));
    case DecimalStatus::kOutOfRange:
      fail(fmt::format("{}: '{}' is out of the range of a double", where(), cell));
    case DecimalStatus::kNotANumber:
      fail(fmt::format("{}: '{}' is not a number (C locale decimal expected)", where(), cell));
  }
  return v;
}

// A channel sample's physical rules (valve 0 or 1, absolute pressures and temperatures > 0).
void check_channel_value(const std::string& channel, double v, std::string_view cell,
                         const CellPlace& at) {
  if (channel == "valve" && v != 0.0 && v != 1.0) {
    fail(fmt::format("{}: column 'valve': {}: must be 0 or 1", place_text(at), cell));
  }
  if (must_be_positive(channel) && !(v > 0)) {
    fail(fmt::format("{}: column '{}': {}: must be > 0 ({})", place_text(at), channel, cell,
                     channel[0] == 'p'
                         ? "an absolute pressure in Pa: was a gauge pressure recorded?"
                         : "an absolute temperature in K: was it recorded in degrees "
                           "Celsius?"));
  }
}

}  // namespace

void parse_recording_csv(std::string_view csv_text, const std::string& source, Recording* out) {
  const std::vector<std::string_view> lines = csv_lines(csv_text, source);
  std::vector<std::string> warnings;
  const CsvHeader header = parse_header(lines[0], source, &warnings);
  const std::vector<std::string>& names = header.names;
  const std::vector<int>& role = header.role;
  const std::vector<std::string>& known = recording_channel_names();

  std::vector<double> t, z;
  std::vector<Channel> channels(known.size());
  std::vector<bool> channel_column(known.size(), false);
  for (int r : role) {
    if (r >= 2) channel_column[r - 2] = true;
  }
  for (size_t i = 1; i < lines.size(); ++i) {
    const size_t line_no = i + 1;
    if (trim(lines[i]).empty()) {
      fail(fmt::format("{}:{}: empty line inside the data (only allowed at the end)", source,
                       line_no));
    }
    const std::vector<std::string_view> cells = split(lines[i], ',');
    if (cells.size() != names.size()) {
      fail(fmt::format("{}:{}: {} cells, the header has {} columns", source, line_no, cells.size(),
                       names.size()));
    }
    const CellPlace at{source, line_no};
    double row_t = 0.0;
    for (size_t col = 0; col < cells.size(); ++col) {
      const int r = role[col];
      if (r < 0) continue;
      const std::string& name = names[col];
      const std::string_view cell = trim(cells[col]);
      if (cell.empty()) {
        if (r <= 1) {
          fail(fmt::format("{}: column '{}': empty cell: t and z are required in every row",
                           place_text(at), name));
        }
        continue;  // a missing sample
      }
      const double v = cell_value(cell, at, name);
      if (r == 0) {
        if (!t.empty() && !(v > t.back())) {
          fail(fmt::format("{}: column 't': time must be strictly increasing ({} <= {})",
                           place_text(at), v, t.back()));
        }
        row_t = v;
      } else if (r == 1) {
        z.push_back(v);
      } else {
        check_channel_value(known[r - 2], v, cell, at);
        channels[r - 2].value.push_back(v);
      }
    }
    // Channel times are filled once the row's t is known (t may come after them in the row).
    t.push_back(row_t);
    for (size_t col = 0; col < cells.size(); ++col) {
      const int r = role[col];
      if (r >= 2 && channels[r - 2].value.size() > channels[r - 2].t.size()) {
        channels[r - 2].t.push_back(row_t);
      }
    }
  }
  if (t.size() < 2) {
    fail(fmt::format("{}: {} data row(s): at least 2 are needed", source, t.size()));
  }

  Recording& rec = *out;
  rec.t = std::move(t);
  rec.z = std::move(z);
  rec.channels.clear();
  for (size_t k = 0; k < known.size(); ++k) {
    if (!channel_column[k]) continue;
    if (channels[k].t.empty()) {
      warnings.push_back(
          fmt::format("{}: column '{}' has no sample: channel ignored", source, known[k]));
      continue;
    }
    rec.channels[known[k]] = std::move(channels[k]);
  }
  rec.warnings.insert(rec.warnings.end(), warnings.begin(), warnings.end());
}

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(mid), v.end());
  return v[mid];
}

// The median of a channel's first samples: at most kFirstSamples within kFirstWindow of its
// first one (the noise averages out, the motion that follows does not enter).
constexpr size_t kFirstSamples = 5;
constexpr double kFirstWindow = 5e-3;  // [s]
double first_value(const Channel& ch, size_t* used) {
  std::vector<double> v;
  for (size_t i = 0; i < ch.value.size() && v.size() < kFirstSamples; ++i) {
    if (ch.t[i] > ch.t[0] + kFirstWindow) break;
    v.push_back(ch.value[i]);
  }
  *used = v.size();
  return median(v);
}

}  // namespace

void check_recording_consistency(const Recording& rec, std::vector<std::string>* warnings) {
  const std::string& csv = rec.csv_path;
  const std::string& toml = rec.toml_path;
  const Config& c = rec.config;
  // The time column: a stand records at tens of Hz or faster; rows a second or more apart are
  // almost surely milliseconds written as seconds.
  {
    std::vector<double> dt;
    for (size_t i = 1; i < rec.t.size(); ++i) dt.push_back(rec.t[i] - rec.t[i - 1]);
    const double step = median(dt);
    if (step >= kSlowestRowStep) {
      fail(fmt::format(
          "{}: column 't': the median time step is {:g} s ({} rows over {:g} s): was t given in "
          "ms ({:g} ms = {:g} s)? RECORDINGS.md wants seconds, and the diagnosis needs rows {:g} s "
          "apart or closer",
          csv, step, rec.t.size(), rec.t.back() - rec.t.front(), step, step, 1e-3 * step,
          kSlowestRowStep));
    }
  }
  // z within [0, stroke], with a margin for offsets and noise.
  {
    const double stroke = c.device.geometry.stroke;
    const double margin = std::max(kDisplacementMargin, 0.02 * stroke);
    const auto [lo, hi] = std::minmax_element(rec.z.begin(), rec.z.end());
    if (*hi > stroke + margin || *lo < -margin) {
      const bool mm = *hi * 1e-3 <= stroke + margin && *lo * 1e-3 >= -margin;
      fail(fmt::format(
          "{}: column 'z': values from {:g} to {:g} m leave the stroke [0, {:g}] m of {} [device] "
          "stroke (margin {:g} m){}",
          csv, *lo, *hi, stroke, toml, margin,
          mm ? ": was z given in mm?" : ": a wrong stroke in the toml, or z in another unit?"));
    }
  }
  // Pressures and temperatures in absolute SI units, against the registry's physical ranges.
  const ParameterSpec* pressure = find_parameter("initial.pressure");
  const ParameterSpec* temperature = find_parameter("initial.temperature");
  for (const auto& [name, ch] : rec.channels) {
    const ParameterSpec* spec = name[0] == 'p' ? pressure : name[0] == 'T' ? temperature : nullptr;
    if (spec == nullptr) continue;
    const double typical = median(ch.value);
    if (std::string rule = physical_rule(*spec, typical); !rule.empty()) {
      fail(fmt::format("{}: column '{}': its median {:g} {} {}", csv, name, typical, spec->unit,
                       rule));
    }
    const auto [lo, hi] = std::minmax_element(ch.value.begin(), ch.value.end());
    for (double v : {*lo, *hi}) {
      if (std::string rule = physical_rule(*spec, v); !rule.empty()) {
        const size_t at = static_cast<size_t>((v == *lo ? lo : hi) - ch.value.begin());
        fail(fmt::format("{}: column '{}': {:g} {} at t = {:g} s {}", csv, name, v, spec->unit,
                         ch.t[at], rule));
      }
    }
  }
  // The toml's initial state against the first samples (the state at the first row).
  auto compare = [&](const char* channel, double stated, const char* key, double tolerance,
                     const char* unit, const ParameterSpec* spec) {
    auto it = rec.channels.find(channel);
    if (it == rec.channels.end()) return;
    size_t used = 0;
    const double measured = first_value(it->second, &used);
    if (std::abs(measured - stated) <= tolerance) return;
    std::string cause = "the toml does not describe this csv's first row";
    const std::string hint = probable_unit(*spec, stated);
    if (!hint.empty()) cause = "the toml's value looks like another unit" + hint;
    fail(fmt::format(
        "{}: [initial] {} = {:g} {}, but column '{}' of {} starts at {:g} {} (median of its first "
        "{} sample(s), within {:g} s of the first; allowed difference {:g} {}): {}",
        toml, key, stated, unit, channel, csv, measured, unit, used, kFirstWindow, tolerance, unit,
        cause));
  };
  const InitialState& init = c.initial;
  compare("p_C", init.pressure_C, "pressure (chamber C)",
          std::max(kPressureTolerance, kPressureRelativeTolerance * init.pressure_C), "Pa",
          pressure);
  compare("p_D", init.pressure_D, "pressure (chamber D)",
          std::max(kPressureTolerance, kPressureRelativeTolerance * init.pressure_D), "Pa",
          pressure);
  compare("T_C", init.temperature_C, "temperature (chamber C)", kTemperatureTolerance, "K",
          temperature);
  compare("T_D", init.temperature_D, "temperature (chamber D)", kTemperatureTolerance, "K",
          temperature);
  // A valve command without a valve.
  if (rec.has("valve") && c.device.valve_area == 0.0) {
    fail(fmt::format(
        "{}: column 'valve': the recording has a valve command, but {} [device] valve_area = 0 "
        "(a sealed device without a valve): set the valve's area or remove the column",
        csv, toml));
  }
  (void)warnings;  // the reader's own warnings (ignored columns) are already in rec.warnings
}

Recording load_recording(const std::string& path, const Overrides& overrides) {
  fs::path stem(path);
  if (stem.extension() == ".csv" || stem.extension() == ".toml") stem.replace_extension();
  fs::path csv = stem, toml = stem;
  csv += ".csv";
  toml += ".toml";
  std::error_code ec;
  for (const fs::path& p : {csv, toml}) {
    if (!fs::exists(p, ec)) {
      fail(fmt::format("{}: missing (a recording is NAME.csv + NAME.toml side by side)",
                       p.string()));
    }
  }
  Recording rec;
  rec.name = stem.filename().string();
  rec.csv_path = csv.string();
  rec.toml_path = toml.string();
  const std::string csv_text = read_input_file(csv.string(), kRecordingFile);
  const std::string toml_text = read_input_file(toml.string(), kRecordingFile);
  rec.csv_hash = text_hash(csv_text);
  rec.toml_hash = text_hash(toml_text);
  parse_recording_csv(csv_text, rec.csv_path, &rec);
  const fs::path dir = stem.parent_path();
  rec.config =
      parse_config_strict(toml_text, rec.toml_path, dir.empty() ? "." : dir.string(), overrides);
  rec.config.drive.kind = DriveKind::kTable;
  rec.config.drive.table.t = rec.t;
  rec.config.drive.table.z = rec.z;
  rec.config.drive.table.source = rec.csv_path;
  rec.has_initial_temperature = true;  // [initial] temperature is required in a recording
  check_recording_consistency(rec, &rec.warnings);
  return rec;
}

std::vector<Recording> load_recording_set(const std::string& dir, const Overrides& overrides) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) fail(fmt::format("{}: not a folder", dir));
  std::map<std::string, std::pair<bool, bool>> stems;  // name -> (csv, toml)
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    const fs::path& p = entry.path();
    if (p.extension() == ".csv") stems[p.stem().string()].first = true;
    if (p.extension() == ".toml") stems[p.stem().string()].second = true;
  }
  if (ec) fail(fmt::format("{}: cannot list the folder: {}", dir, ec.message()));
  for (const auto& [name, has] : stems) {
    if (!has.first || !has.second) {
      const fs::path present = fs::path(dir) / (name + (has.first ? ".csv" : ".toml"));
      fail(fmt::format("{}: orphan: {} is missing (a recording is NAME.csv + NAME.toml)",
                       present.string(), name + (has.first ? ".toml" : ".csv")));
    }
  }
  if (stems.empty()) {
    fail(fmt::format("{}: no recording in the folder (expected NAME.csv + NAME.toml pairs)", dir));
  }
  std::vector<Recording> set;
  for (const auto& [name, has] : stems)
    set.push_back(load_recording((fs::path(dir) / name).string(), overrides));
  return set;
}

void write_recording(const Recording& rec, const std::string& dir) {
  if (rec.name.empty()) fail("write_recording: the recording has no name");
  if (rec.z.size() != rec.t.size()) {
    fail(fmt::format("{}: write_recording: {} times but {} displacements", rec.name, rec.t.size(),
                     rec.z.size()));
  }
  std::vector<const Channel*> columns;
  std::vector<std::string> header = {"t", "z"};
  for (const std::string& name : recording_channel_names()) {
    auto it = rec.channels.find(name);
    if (it == rec.channels.end()) continue;
    if (it->second.t.size() != it->second.value.size()) {
      fail(fmt::format("{}: write_recording: channel '{}' has {} times but {} values", rec.name,
                       name, it->second.t.size(), it->second.value.size()));
    }
    columns.push_back(&it->second);
    header.push_back(name);
  }
  std::string csv = fmt::format("{}\n", fmt::join(header, ","));
  std::vector<size_t> next(columns.size(), 0);
  for (size_t i = 0; i < rec.t.size(); ++i) {
    // t in shortest round-trip form (exact, so it stays strictly increasing); values "{:.10g}".
    csv += fmt::format("{},{:.10g}", rec.t[i], rec.z[i]);
    for (size_t c = 0; c < columns.size(); ++c) {
      const Channel& ch = *columns[c];
      csv += ',';
      if (next[c] < ch.t.size() && ch.t[next[c]] == rec.t[i]) {
        csv += fmt::format("{:.10g}", ch.value[next[c]]);
        ++next[c];
      }
    }
    csv += '\n';
  }
  for (size_t c = 0; c < columns.size(); ++c) {
    if (next[c] != columns[c]->t.size()) {
      fail(
          fmt::format("{}: write_recording: channel '{}' has a sample at t = {} that is not a "
                      "row time",
                      rec.name, header[2 + c], columns[c]->t[next[c]]));
    }
  }
  Config config = rec.config;
  config.drive.kind = DriveKind::kTable;  // z(t) is the csv beside the toml
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) fail(fmt::format("{}: cannot create the folder: {}", dir, ec.message()));
  write_atomically(fs::path(dir) / (rec.name + ".csv"), csv);
  write_atomically(fs::path(dir) / (rec.name + ".toml"), to_toml(config));
}

}  // namespace paa
