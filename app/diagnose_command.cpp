// `paa diagnose RECORDINGS_DIR [--out DIR]`: where and why recordings and the baseline model
// differ (studies/diagnosis.h for the method, RECORDINGS.md for the formats). Writes
// report.json ("paa-diagnosis/1"), report.md (verdict first) and one plot per recording.
// The flags and the candidate ids are checked before the recordings are read; the recordings
// (core/recording.h: strict reading and the toml-against-csv consistency checks) before any fit;
// a diagnosis estimated above 30 min needs --force (work_estimate.h); the output folder is
// locked before the work and written all at once at the end (app/output_folder.h), so a
// smaller set diagnosed into the folder of a larger one leaves no plots of the old recordings.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/diagnosis_report.h"
#include "app/io.h"
#include "app/output_folder.h"
#include "core/recording.h"
#include "core/timer.h"
#include "studies/work_estimate.h"

namespace paa {

namespace {

// Assumed from the proof (results/diagnosis/proof.csv: 1300 to 6000 simulations of a
// four-recording set): each recording is simulated about this many times by a diagnosis.
constexpr double kRunsPerRecording = 1500.0;
// [s] the longest a diagnosis goes without a line on the terminal.
constexpr double kHeartbeat = 15.0;

}  // namespace

void register_diagnose(CLI::App& app) {
  struct Args {
    std::string dir, out = "out/diagnose";
    int threads = 2;
    double significance = 10.0;
    std::string candidates;
    bool no_validation = false;
    bool force = false;
    long max_steps = 0;
    std::vector<std::string> sets;  // --set table.key=value on every toml (core/overrides.h)
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "diagnose", "Locate and name the physics a recording set shows and the baseline leaves out");
  add_set_option(cmd, &args->sets, "recordings' tomls (the nominal device)");
  cmd->add_option("recordings", args->dir, "folder of NAME.csv + NAME.toml pairs (RECORDINGS.md)")
      ->required();
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_option("--threads", args->threads, "parallel simulations")
      ->check(threads_check())
      ->capture_default_str();
  cmd->add_option("--significance", args->significance,
                  "BIC (and held-out chi^2) decrease needed to name an effect")
      ->check(non_negative_check())
      ->capture_default_str();
  cmd->add_option("--candidates", args->candidates,
                  "comma-separated effect ids to try (default: all of RECORDINGS.md)");
  cmd->add_flag("--no-validation", args->no_validation, "skip the leave-one-out validation");
  cmd->add_flag("--force", args->force, "start a diagnosis estimated to run longer than 30 min");
  cmd->add_option("--max-steps", args->max_steps,
                  "work budget of every simulation: steps allowed, rejected ones included "
                  "(default: the kernel's)")
      ->check(count_check(1, 1000000000));
  cmd->callback([args]() {
    DiagnosisOptions opt;
    opt.threads = args->threads;
    opt.significance = args->significance;
    opt.max_steps = args->max_steps;
    opt.validate = !args->no_validation;
    std::stringstream ss(args->candidates);
    for (std::string id; std::getline(ss, id, ',');) {
      if (id.empty()) continue;
      if (std::find(all_effect_ids().begin(), all_effect_ids().end(), id) ==
          all_effect_ids().end()) {
        std::string known;
        for (const std::string& e : all_effect_ids()) known += (known.empty() ? "" : ", ") + e;
        throw std::invalid_argument("--candidates: unknown effect id '" + id +
                                    "' (one of: " + known + ")");
      }
      opt.candidates.push_back(id);
    }
    const std::vector<Recording> set = load_recording_set(args->dir, parse_overrides(args->sets));
    for (const Recording& r : set) {
      for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
      for (const std::string& w : r.config.warnings)
        std::fprintf(stderr, "warning: %s\n", w.c_str());
    }
    // Size before work: one baseline run of each recording, times the runs a diagnosis makes.
    double per_pass = 0.0;
    long rows = 0;
    SimulationOptions probe;
    probe.settings.rtol = opt.rtol;
    for (const Recording& r : set) {
      per_pass += time_one_simulation(r.config, probe);
      rows += static_cast<long>(r.t.size());
    }
    const double estimate = kRunsPerRecording * per_pass / opt.threads;
    std::fprintf(stderr,
                 "paa diagnose: %zu recordings, %ld rows; estimated about %s (one pass over the "
                 "set took %.3g s)\n",
                 set.size(), rows, human_duration(estimate).c_str(), per_pass);
    check_work("paa diagnose", kRunsPerRecording * static_cast<double>(set.size()),
               per_pass / static_cast<double>(set.size()), opt.threads, args->force);
    OutputFolder folder(args->out, "diagnose");
    const Stopwatch clock;
    std::mutex out_mutex;
    std::string stage = "baseline";  // the last stage logged, for the heartbeat
    const auto print = [&](const std::string& s) {
      const double elapsed = clock.seconds();
      std::fprintf(stderr, "[%s of about %s] %s\n", human_duration(elapsed).c_str(),
                   human_duration(std::max(estimate, elapsed)).c_str(), s.c_str());
    };
    DiagnosisReport rep;
    {
      // A stage on a long recording can take minutes without a log line: every kHeartbeat s the
      // run says that it works, the time left by the estimate above, and where it is.
      const Heartbeat heartbeat(kHeartbeat, [&] {
        std::lock_guard<std::mutex> lock(out_mutex);
        const double left = estimate - clock.seconds();
        print(fmt::format(
            "working ({}) after: {}",
            left > 0.0 ? "about " + human_duration(left) + " left" : "longer than estimated",
            stage));
      });
      rep = diagnose(set, opt, [&](const std::string& s) {
        std::lock_guard<std::mutex> lock(out_mutex);
        stage = s;
        print(s);
      });
    }
    const std::string plot_errors = write_diagnosis(rep, folder.staging());
    folder.commit();
    if (!plot_errors.empty()) std::fprintf(stderr, "plots: %s\n", plot_errors.c_str());
    std::printf("%s\nreport: %s/report.md (%.1f s, %ld simulations)\n", rep.verdict.c_str(),
                args->out.c_str(), rep.seconds, rep.simulations);
  });
}

}  // namespace paa
