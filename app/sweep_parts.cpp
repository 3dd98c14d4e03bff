// sweep_parts.cpp: a sweep's parts folder (sweep_parts.h).
#include "app/sweep_parts.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "app/io.h"
#include "core/input_error.h"
#include "core/text.h"

namespace paa {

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
