// sweep_parts.h: a sweep's output folder, the command line's store of the sweep job
// (studies/sweep.h SweepChunkStore): its part files (DIR/parts/chunk_NNNNNN.csv, the resume
// state), each read back with check_part() (studies/sweep_part.h), and the command line's sweep
// that writes sweep.csv and its reports beside them.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "app/output_folder.h"
#include "studies/sweep.h"
#include "studies/sweep_part.h"

namespace paa {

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
