// recording.h: test-stand recordings, RECORDINGS.md format v1 (NAME.csv + NAME.toml).
//
// Read strictly: a malformed file throws InputError naming the file, the line (and column)
// and the rule, e.g. "a.csv:17: column 't': time must be strictly increasing (0.31 <= 0.31)".
// Missing samples (empty cells) are simply absent from a channel; unknown columns are kept out
// and reported in `warnings`.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/config.h"

namespace paa {

// One measured signal: the samples that are present, at their times.
struct Channel {
  std::vector<double> t;      // [s] strictly increasing
  std::vector<double> value;  // SI unit of the channel
};

struct Recording {
  std::string name;  // the stem, e.g. "tri_300N"
  std::string csv_path;
  std::string toml_path;
  // FNV-1a hashes (core/text.h text_hash) of the csv's and the toml's text as read (provenance);
  // empty for a recording made in memory (synthesize_recording) and not read from files.
  std::string csv_hash, toml_hash;
  std::vector<double> t;  // [s] every row's time
  std::vector<double> z;  // [m] displacement, one per row (z is required in every row)
  // Optional channels by RECORDINGS.md name: "F", "p_C", "p_D", "T_C", "T_D", "valve".
  std::map<std::string, Channel> channels;
  Config config;  // device, initial state, controller, drive = table of (t, z)
  bool has_initial_temperature = false;  // [initial] temperature keys were given
  std::vector<std::string> warnings;     // e.g. ignored columns

  bool has(const std::string& channel) const { return channels.count(channel) != 0; }
};

// The known optional columns, in RECORDINGS.md order.
const std::vector<std::string>& recording_channel_names();

// Parses the csv text (`source` names it in messages) into t, z and channels.
void parse_recording_csv(std::string_view csv_text, const std::string& source, Recording* out);

// Reads NAME.csv and NAME.toml (path may name either, or the stem), then checks that they agree
// (check_recording_consistency). `overrides` (--set table.key=value) apply to the toml as to a
// config file (parse_config_strict). Throws InputError.
Recording load_recording(const std::string& path, const Overrides& overrides = {});

// Tolerances of the consistency checks (assumed: far above a stand's noise, far below the
// mistakes they catch).
constexpr double kSlowestRowStep = 0.5;             // [s] a median row step at or above: ms?
constexpr double kDisplacementMargin = 1e-3;        // [m] z may leave [0, stroke] by this (or 2 %)
constexpr double kPressureTolerance = 10e3;         // [Pa] first samples against the toml ...
constexpr double kPressureRelativeTolerance = 0.1;  // ... or 10 % of the stated pressure
constexpr double kTemperatureTolerance = 5.0;       // [K]

// Before any fit: the csv against its own toml and against physics. Throws InputError
// naming the file, the column and the probable cause when
// - the median time step is kSlowestRowStep or more (t in ms?);
// - z leaves [0, stroke] by more than the margin (z in mm? a wrong stroke?);
// - a pressure or temperature column is outside the registry's physical range
//   (core/parameters.h: bar, MPa or degrees Celsius named when they fit);
// - the toml's initial pressures (temperatures) differ from the median of the first 5 samples
//   (at most 5 within 5 ms of the first) of p_C, p_D (T_C, T_D) by more than 10 kPa or 10 % (5 K);
// - there is a valve column while [device] valve_area = 0.
// Unknown columns are warnings of the csv reader (Recording::warnings); `warnings` receives
// any further warning.
void check_recording_consistency(const Recording& recording, std::vector<std::string>* warnings);

// Every NAME.csv/NAME.toml pair of a folder, sorted by name. A csv without its toml (or the
// reverse) is an error. Throws if the folder holds no recording. `overrides` apply to every
// recording's toml (load_recording).
std::vector<Recording> load_recording_set(const std::string& dir, const Overrides& overrides = {});

// Writes a recording pair atomically (write to temporary files, then rename). Channels are
// written at the rows of `t` where they have a sample; absent samples are empty cells.
void write_recording(const Recording& recording, const std::string& dir);

}  // namespace paa
