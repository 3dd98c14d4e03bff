// `paa diagnose RECORDINGS_DIR [--out DIR]`: where and why recordings and the baseline model
// differ (optim/diagnosis.h for the method, RECORDINGS.md for the formats). Writes
// report.json ("paa-diagnosis/1"), report.md (verdict first) and one plot per recording.
#include <cstdio>
#include <memory>
#include <sstream>

#include "core/recording.h"
#include "studies/commands.h"
#include "studies/diagnosis_proof.h"
#include "studies/io.h"

namespace paa {

void register_diagnose(CLI::App& app) {
  struct Args {
    std::string dir, out = "diagnosis";
    int threads = 2;
    double significance = 10.0;
    std::string candidates;
    bool no_validation = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "diagnose", "Locate and name the physics a recording set shows and the baseline leaves out");
  cmd->add_option("recordings", args->dir, "folder of NAME.csv + NAME.toml pairs (RECORDINGS.md)")
      ->required();
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_option("--threads", args->threads, "parallel simulations")->capture_default_str();
  cmd->add_option("--significance", args->significance,
                  "BIC (and held-out chi^2) decrease needed to name an effect")
      ->capture_default_str();
  cmd->add_option("--candidates", args->candidates,
                  "comma-separated effect ids to try (default: all of RECORDINGS.md)");
  cmd->add_flag("--no-validation", args->no_validation, "skip the leave-one-out validation");
  cmd->callback([args]() {
    const std::vector<Recording> set = load_recording_set(args->dir);
    for (const Recording& r : set)
      for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    DiagnosisOptions opt;
    opt.threads = args->threads;
    opt.significance = args->significance;
    opt.validate = !args->no_validation;
    std::stringstream ss(args->candidates);
    for (std::string id; std::getline(ss, id, ',');)
      if (!id.empty()) opt.candidates.push_back(id);
    const DiagnosisReport rep =
        diagnose(set, opt, [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); });
    make_directories(args->out);
    const std::string plot_errors = write_diagnosis(rep, args->out);
    if (!plot_errors.empty()) std::fprintf(stderr, "plots: %s\n", plot_errors.c_str());
    std::printf("%s\nreport: %s/report.md (%.1f s, %ld simulations)\n", rep.verdict.c_str(),
                args->out.c_str(), rep.seconds, rep.simulations);
  });
}

}  // namespace paa
