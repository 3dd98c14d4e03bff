// sweep_parts.cpp: strict reading of a sweep's part files (sweep_parts.h).
#include "studies/sweep_parts.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/input_error.h"
#include "core/text.h"
#include "studies/io.h"

namespace paa {

namespace {

bool known_status(const std::string& s) {
  if (s == "ok" || s == "bottomed_out") return true;
  // "<word>: <reason>", the word made of lowercase letters and '_' (limit_broken, failure, ...).
  const size_t colon = s.find(": ");
  if (colon == std::string::npos || colon == 0 || colon + 2 >= s.size()) return false;
  for (size_t i = 0; i < colon; ++i) {
    const char c = s[i];
    if (!((c >= 'a' && c <= 'z') || c == '_')) return false;
  }
  return true;
}

}  // namespace

std::string check_part(std::string_view text, const ExpectedPart& expected,
                       std::vector<std::vector<std::string>>* rows) {
  if (text.empty()) return "line 1: empty file";
  if (text.back() != '\n') return "the last line has no newline (the file was cut short)";
  std::vector<std::string> header;
  if (!split_csv_line(expected.header_line, &header)) {
    throw std::logic_error("check_part: the expected header is not a CSV line");
  }
  const size_t n_inputs = expected.inputs.empty() ? 0 : expected.inputs.front().size();
  const size_t status_col = 1 + n_inputs;
  std::vector<std::vector<std::string>> parsed;
  size_t start = 0, line_no = 0;
  std::vector<std::string> cells;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 1) {
      if (line != expected.header_line) return "line 1: not the header of this sweep";
      continue;
    }
    const size_t row = line_no - 2;
    if (row >= expected.inputs.size()) {
      return fmt::format("line {}: more rows than the chunk's {} points", line_no,
                         expected.inputs.size());
    }
    if (!split_csv_line(line, &cells)) return fmt::format("line {}: a broken quoted cell", line_no);
    if (cells.size() != header.size()) {
      return fmt::format("line {}: {} cells, the header has {}", line_no, cells.size(),
                         header.size());
    }
    if (cells[0] != std::to_string(expected.first_point + static_cast<long>(row))) {
      return fmt::format("line {}: point '{}', expected {}", line_no, cells[0],
                         expected.first_point + static_cast<long>(row));
    }
    for (size_t k = 0; k < n_inputs; ++k) {
      if (cells[1 + k] != expected.inputs[row][k]) {
        return fmt::format("line {}: column '{}' = '{}', this sweep's point has {}", line_no,
                           header[1 + k], cells[1 + k], expected.inputs[row][k]);
      }
    }
    if (!known_status(cells[status_col])) {
      return fmt::format("line {}: status '{}' is not one this sweep writes", line_no,
                         cells[status_col]);
    }
    for (size_t k = status_col + 1; k < cells.size(); ++k) {
      if (!cells[k].empty() && !parse_finite_number(cells[k])) {
        return fmt::format("line {}: column '{}' = '{}' is not a finite number", line_no, header[k],
                           cells[k]);
      }
    }
    parsed.push_back(cells);
  }
  if (line_no < 1) return "line 1: empty file";
  if (parsed.size() != expected.inputs.size()) {
    return fmt::format("{} rows, the chunk has {} points (the file was cut short)", parsed.size(),
                       expected.inputs.size());
  }
  if (rows) *rows = std::move(parsed);
  return "";
}

namespace fs = std::filesystem;

namespace {

std::string chunk_path(const std::string& dir, long c) {
  return fmt::format("{}/parts/chunk_{:06d}.csv", dir, c);
}

}  // namespace

SweepPartsFolder::SweepPartsFolder(std::string out_dir, bool restart, std::string source)
    : out_dir_(std::move(out_dir)), source_(std::move(source)), restart_(restart) {}

void SweepPartsFolder::open(const std::string& key) {
  folder_ = std::make_unique<OutputFolder>(out_dir_, "sweep");
  const fs::path out(out_dir_);
  const fs::path parts = out / "parts";
  const fs::path key_file = parts / "study.hash";
  std::error_code ec;
  // Folders a killed restart left behind (nobody else holds the lock).
  for (const fs::directory_entry& e : fs::directory_iterator(out, ec)) {
    if (e.path().filename().string().rfind(".paa-parts-", 0) == 0) fs::remove_all(e.path(), ec);
  }
  if (fs::exists(parts, ec)) {
    std::string old;
    if (fs::is_regular_file(key_file, ec)) {
      const std::vector<std::string> lines = text_lines(read_file(key_file.string()));
      if (!lines.empty()) old = lines.front();
    }
    if (old == key) return;
    if (!restart_) {
      throw InputError(fmt::format(
          "{}: holds the parts of {} (resume key {}; {} has {}: the study, a file it names or "
          "the program differ); rerun with --restart to discard them, or choose another --out",
          parts.string(), old.empty() ? "an unknown sweep (no study.hash)" : "another sweep",
          old.empty() ? "none" : old, source_, key));
    }
  }
  const fs::path fresh = out / (".paa-parts-new-" + std::to_string(::getpid()));
  const fs::path retired = out / (".paa-parts-old-" + std::to_string(::getpid()));
  fs::create_directories(fresh, ec);
  if (ec) throw std::runtime_error(fresh.string() + ": cannot create: " + ec.message());
  write_file_atomic((fresh / "study.hash").string(), key + "\n");
  if (fs::exists(parts, ec)) {
    fs::rename(parts, retired, ec);
    if (ec) throw std::runtime_error(parts.string() + ": cannot move aside: " + ec.message());
  }
  fs::rename(fresh, parts, ec);
  if (ec) throw std::runtime_error(parts.string() + ": cannot move into place: " + ec.message());
  fs::remove_all(retired, ec);
}

std::optional<std::string> SweepPartsFolder::load(long c, const ExpectedPart& expected) {
  const std::string path = chunk_path(out_dir_, c);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  std::string text, why;
  try {
    text = read_file(path);
    why = check_part(text, expected);
  } catch (const std::runtime_error& e) {
    why = e.what();
  }
  if (why.empty()) return text;
  ++rejected_;
  std::fprintf(stderr, "paa sweep: warning: %s: %s: not used, computed again\n", path.c_str(),
               why.c_str());
  return std::nullopt;
}

void SweepPartsFolder::save(long c, const std::string& text) {
  write_file_atomic(chunk_path(out_dir_, c), text);
}

SweepRunReport run_sweep_in_folder(const SweepStudy& study, const SweepRunOptions& options,
                                   const SweepFolderOptions& f) {
  SweepPartsFolder store(f.out_dir, f.restart, study.source);
  const SweepResult result = run_sweep(study, options, store);
  if (!result.report.root) return result.report;
  store.folder().write("sweep.csv", result.csv);
  if (f.write_reports) f.write_reports(store.folder().staging(), result.csv, result.report);
  store.folder().commit();
  return result.report;
}

}  // namespace paa
