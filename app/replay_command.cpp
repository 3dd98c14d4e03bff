// replay_command.cpp: `paa replay MODEL.toml RECORDING [--out DIR] [--fit-acquisition]`
// (app/replay_report.h): the model and the recording read, the output folder locked, the
// replay (studies/diagnosis.h replay_recording), its files written all at once, the exit code
// (2 when the replay failed).
#include <cstdio>
#include <memory>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/diagnosis_plots.h"
#include "app/output_folder.h"
#include "app/replay_report.h"
#include "core/config.h"
#include "core/recording.h"
#include "core/text.h"

namespace paa {

void register_replay(CLI::App& app) {
  struct Args {
    std::string model, recording, out = "out/replay";
    std::vector<std::string> sets;  // --set table.key=value on the model (core/overrides.h)
    bool fit_acquisition = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Replay a recording on a model (e.g. calibrated.toml of paa diagnose): RMSE per "
      "channel, measured against simulated");
  add_set_option(cmd, &args->sets, "model file");
  cmd->add_option("model", args->model, "config file of the model (device tables, [effects.*])")
      ->required();
  cmd->add_option("recording", args->recording, "NAME.csv (or NAME.toml) of a recording")
      ->required();
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_flag("--fit-acquisition", args->fit_acquisition,
                "fit the recording's own measurement chain (channel delays, sensor lags) first: "
                "for a recording made with another logger or sensor than the model's");
  cmd->callback([args]() {
    const Config model = load_config(args->model, parse_overrides(args->sets));
    for (const std::string& w : model.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    const Recording rec = load_recording(args->recording);
    for (const std::string& w : rec.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    OutputFolder folder(args->out, "replay");
    const ReplayResult r = replay_recording(model, rec, DiagnosisOptions{}, args->fit_acquisition);
    const std::string plot_error = write_replay(r, args->model, folder.staging());
    folder.commit();
    if (!plot_error.empty()) std::fprintf(stderr, "plot: %s\n", plot_error.c_str());
    if (!r.ok) {
      std::fprintf(stderr, "paa replay: %s\n", r.failure.c_str());
      command_exit_code() = exit_code(ExitCode::kRunFailed);
      return;
    }
    for (const auto& [ch, v] : r.rmse)
      std::printf("%s RMSE %s %s\n", ch.c_str(),
                  table_number(v * channel_display_scale(ch)).c_str(), channel_display_unit(ch));
    std::printf("report: %s/replay.md\n", args->out.c_str());
  });
}

}  // namespace paa
