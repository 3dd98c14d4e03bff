// sweep_parts.h: a sweep's output folder: its part files (DIR/parts/chunk_NNNNNN.csv, the
// resume state) as the job's chunk store, read back as strictly as user input (they are the
// suite's own files, but a crash, a full disk, an editor or another program may have left them
// short, cut, or with rows of some other study), and the command line's sweep that writes
// sweep.csv and its reports beside them.
//
// Contract: check_part() accepts a part only when it is exactly what this sweep would have
// written for that chunk: the header line of the study; one row per point of the chunk, in
// order, each with as many cells as the header; the point number and every parameter cell
// equal to the chunk's own points (format_number text); a status of the known forms ("ok",
// "bottomed_out", "limit_broken: ...", "failure: ...", "invalid: ...", or any other single
// word followed by ": " and a reason); every figure cell empty or a finite C-locale number;
// the file ending with a newline. Anything else is reported as "line N: <what>" and the chunk
// is computed again; nothing of a rejected part is used.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/text.h"
#include "studies/output_folder.h"
#include "studies/sweep.h"

namespace paa {

// What one chunk's part must hold.
struct ExpectedPart {
  std::string header_line;                       // the CSV header, without the newline
  long first_point = 0;                          // index of the chunk's first point
  std::vector<std::vector<std::string>> inputs;  // per row: the parameter cells (format_number)
};

// "" when `text` is a valid part for `expected` (its rows, split, in `rows` when given), else
// what is wrong, e.g. "line 5: 12 cells, the header has 17".
std::string check_part(std::string_view text, const ExpectedPart& expected,
                       std::vector<std::vector<std::string>>* rows = nullptr);

// The parts folder DIR/parts as a sweep's chunk store. open() locks DIR (OutputFolder, held
// until commit or destruction) and makes DIR/parts hold the parts of the study's resume key:
// kept when its study.hash is that key; otherwise refused (InputError naming the folder, both
// keys and --restart) or, with `restart`, replaced whole by a fresh folder (built beside, then
// swapped in by two renames: a restart that fails half-way leaves either the old parts with their
// own key or the fresh folder, never a mix). load() checks a part with check_part() and warns on
// stderr of an invalid one; save() writes a part atomically.
class SweepPartsFolder : public SweepChunkStore {
 public:
  // `source` names the study in a refusal.
  SweepPartsFolder(std::string out_dir, bool restart, std::string source);
  void open(const std::string& resume_key) override;
  std::optional<std::string> load(long c, const ExpectedPart& expected) override;
  void save(long c, const std::string& text) override;
  long rejected() const override { return rejected_; }
  // The locked output folder (after open()).
  OutputFolder& folder() { return *folder_; }

 private:
  std::string out_dir_, source_;
  bool restart_;
  std::unique_ptr<OutputFolder> folder_;
  long rejected_ = 0;
};

struct SweepFolderOptions {
  std::string out_dir = "out/sweep";
  bool restart = false;  // discard the parts of another study
  // The reports beside sweep.csv (summary.md and heat maps: app/sweep_report.h
  // write_sweep_reports), called on rank 0 with the staging folder, the merged CSV and the run's
  // report before the folder is committed; empty: none.
  std::function<void(const std::string& dir, const std::string& merged,
                     const SweepRunReport& report)>
      write_reports;
};

// The command line's sweep: run_sweep with DIR's parts as its store, then (rank 0) sweep.csv and
// the reports staged and moved in together.
SweepRunReport run_sweep_in_folder(const SweepStudy& study, const SweepRunOptions& options,
                                   const SweepFolderOptions& folder);

}  // namespace paa
