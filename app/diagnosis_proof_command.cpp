// diagnosis_proof_command.cpp: `paa diagnosis-proof [--out DIR] [--seed N] [--effects LIST]
// [--threads N]` (studies/diagnosis_proof.h): the set names checked, the output folder locked
// before any work, the recordings handed over through the set folders (written and read back
// by core/recording.h), the proof run with progress on the terminal, its files
// (app/diagnosis_proof_report.h) staged and moved in together (app/output_folder.h): a
// proof that fails half-way leaves the old one whole.
#include <cstdio>
#include <memory>
#include <string>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/diagnosis_proof_report.h"
#include "app/output_folder.h"
#include "app/terminal_context.h"
#include "core/recording.h"

namespace paa {
namespace {

struct ProofArgs {
  std::string out = "out/diagnosis-proof";
  ProofSpec spec;
  int threads = 2;
};

// The command line's store: DIR/sets/SET/recordings, read back by the strict reader; a report
// names the files relative to its set's folder (recordings/NAME.csv), where it lies beside them
// once the staging folder is committed.
class SetFolderStore : public ProofRecordingStore {
 public:
  explicit SetFolderStore(std::string dir) : dir_(std::move(dir)) {}
  std::vector<Recording> hand_over(const std::string& set,
                                   const std::vector<Recording>& made) override {
    const std::string rec_dir = set_dir(set) + "/recordings";
    for (const Recording& r : made) write_recording(r, rec_dir);
    return load_recording_set(rec_dir);
  }
  std::string report_path(const std::string& set, const std::string& path) const override {
    const std::string prefix = set_dir(set) + "/";
    return path.rfind(prefix, 0) == 0 ? path.substr(prefix.size()) : path;
  }

 private:
  std::string set_dir(const std::string& set) const { return dir_ + "/sets/" + set; }
  std::string dir_;
};

void proof_command(const ProofArgs& a) {
  check_proof_spec(a.spec);
  OutputFolder folder(a.out, "diagnosis-proof");
  SetFolderStore store(folder.staging());
  TerminalContext terminal(static_cast<unsigned>(a.threads));
  const ProofResult r = run_proof(a.spec, store, terminal.context());
  terminal.finish();
  const std::string plot_errors = write_proof(r, folder.staging(), a.out);
  if (!plot_errors.empty()) std::fprintf(stderr, "plots: %s\n", plot_errors.c_str());
  folder.commit();
  std::printf("%d of %zu sets correct; slowest %.1f s; %s/proof.md\n", r.correct, r.sets.size(),
              r.worst_seconds, a.out.c_str());
}

}  // namespace

void register_diagnosis_proof(CLI::App& app) {
  auto args = std::make_shared<ProofArgs>();
  CLI::App* cmd = app.add_subcommand(
      "diagnosis-proof", "Prove `paa diagnose` on recording sets with concealed effects");
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_option("--seed", args->spec.seed, "seed of the first set (set k uses seed + k)")
      ->check(seed_check())
      ->capture_default_str();
  cmd->add_option("--effects", args->spec.effects,
                  "comma-separated set names (effect ids, none, none_friction, "
                  "seal_leakage+valve_delay); default all");
  cmd->add_option("--threads", args->threads, "parallel simulations")
      ->check(threads_check())
      ->capture_default_str();
  cmd->callback([args]() { proof_command(*args); });
}

}  // namespace paa
