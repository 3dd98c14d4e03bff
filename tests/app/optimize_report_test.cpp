// optimize_report_test.cpp: the committed results of `paa optimize --out results/optimize`
// hold together: the written designs (design.toml, design_adaptive.toml) re-simulated at the
// top speed give the figures report.json states for the relay as built on them (the Ipopt
// bound's rows, the centre case on the fast path at the problem's rtol). A rerun of the whole
// optimisation is minutes of CPU; this is the key figure of its committed report, recomputed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/io.h"
#include "core/config.h"
#include "core/scenario.h"
#include "core/simulate.h"
#include "tests/test_support.h"

namespace paa {
namespace {

// [-] relative: the same fast path at the same rtol; the designs are written with the
// shortest round-trip numbers (core/text.h), so only the summation order of the figures may
// differ between builds (1e-12 relative), far inside this.
constexpr double kSameRunTolerance = 1e-9;

TEST(OptimizeReport, CommittedDesignsReproduceTheReportedRelayFigures) {
  const nlohmann::json report = nlohmann::json::parse(
      read_file(testing::source_path("results/optimize/report.json").string()));
  SimulationOptions options;
  options.settings.rtol = report["problem"]["rtol"].get<double>();
  int checked = 0;
  for (const auto& [file, hardware] :
       {std::pair{"design.toml", "fixed design"}, {"design_adaptive.toml", "adaptive design"}}) {
    const auto path = testing::source_path(std::string("results/optimize/") + file);
    const Config config = load_config(path.string());
    const SimulationResult r = simulate(make_scenario(config), options);
    ASSERT_TRUE(r.ok()) << file << ": " << r.message;
    for (const auto& row : report["ipopt_bound"]) {
      if (row["hardware"] != hardware) continue;
      const double decel = row["relay_peak_deceleration"].get<double>();
      const double stroke = row["relay_stroke_used"].get<double>();
      EXPECT_NEAR(*r.impact_figures.peak_deceleration, decel, kSameRunTolerance * decel) << file;
      EXPECT_NEAR(*r.impact_figures.stroke_used, stroke, kSameRunTolerance * stroke) << file;
      EXPECT_LE(*r.impact_figures.stroke_used, report["problem"]["stroke_limit"].get<double>());
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2);
}

}  // namespace
}  // namespace paa
