// force_ref_scan_test.cpp: studies/force_ref_scan.h on a small problem (two speeds, coarse
// scans): every run opens the valve exactly where the located peak crosses the threshold, on
// both paths; the only step of the window is at F*; the paths agree elsewhere; the step at F*
// shrinks with the hysteresis. (The files: tests/app/force_ref_scan_report_test.cpp.)
#include "studies/force_ref_scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/text.h"
#include "tests/test_support.h"

namespace paa {
namespace {

ForceRefScan small_scan() {
  DesignProblem p = ideal_relay_design_problem();  // the relay's threshold: the ideal relay
  p.speeds = {2.0, 4.5};
  ForceRefScanSettings s;
  s.full_points = 30;
  s.window_points = 20;
  s.margins_per_decade = 1;
  s.hysteresis_check = {1.0, 10.0};
  return run_force_ref_scan(p, s);
}

TEST(ForceRefScan, TheValveOpensExactlyWhereThePeakCrossesTheThreshold) {
  const ForceRefScan scan = small_scan();
  ASSERT_EQ(scan.boundaries.size(), 2u);
  for (const ForceRefBoundary& b : scan.boundaries) {
    long runs = 0, window_fast = 0;
    double smallest_margin = 1e300;  // [N]
    for (const ForceRefScanRun& r : scan.runs) {
      if (r.speed != b.speed) continue;
      if (r.series == 2) smallest_margin = std::min(smallest_margin, std::abs(r.offset));
      if (r.series != 2) ++runs;
      // Margins reach 1e-6 of the peak; decided to the integration error, far below that.
      if (std::abs(r.offset) > 1e-6 * b.peak_gas_force)
        EXPECT_TRUE(r.consistent())
            << b.speed << " m/s, " << integrator_name(r.path) << ", offset " << r.offset << " N";
      if (r.series == 1 && r.path == IntegratorKind::kFast) ++window_fast;
    }
    EXPECT_EQ(runs, 2 * (30 + 20));
    EXPECT_LT(smallest_margin, 1e-5 * b.peak_gas_force);  // down to 1e-6 .. 1e-5 of the peak
    EXPECT_EQ(window_fast, 20);
    ASSERT_TRUE(b.open_limit && b.closed_absorbed);
    EXPECT_GT(*b.open_limit, *b.closed_absorbed);  // the valve's work at the boundary
  }
}

// In the window (+-2 N around F*) the figure changes by far the most across F*, and the two
// paths agree on every run away from F* (1e-4 of the peak): no false step anywhere.
TEST(ForceRefScan, TheOnlyStepIsAtTheBoundaryAndThePathsAgree) {
  const ForceRefScan scan = small_scan();
  for (const ForceRefBoundary& b : scan.boundaries) {
    std::vector<const ForceRefScanRun*> fast, cvode;
    for (const ForceRefScanRun& r : scan.runs) {
      if (r.speed != b.speed || r.series != 1) continue;
      (r.path == IntegratorKind::kFast ? fast : cvode).push_back(&r);
    }
    ASSERT_EQ(fast.size(), cvode.size());
    double across = 0.0, elsewhere = 0.0;
    for (size_t i = 0; i + 1 < fast.size(); ++i) {
      const double d =
          std::abs(fast[i + 1]->absorbed_fraction.value() - fast[i]->absorbed_fraction.value());
      if (fast[i]->offset < 0.0 && fast[i + 1]->offset > 0.0)
        across = d;
      else
        elsewhere = std::max(elsewhere, d);
    }
    EXPECT_GT(across, 100.0 * elsewhere) << b.speed << " m/s";
    for (size_t i = 0; i < fast.size(); ++i) {
      // The paths agree to 1e-5 on the absorbed fraction (measured 6e-6 at rtol 1e-7 / 1e-9).
      EXPECT_NEAR(fast[i]->absorbed_fraction.value(), cvode[i]->absorbed_fraction.value(), 1e-5)
          << b.speed << " m/s, offset " << fast[i]->offset;
    }
  }
}

// The step at F* is the relay's hysteresis: it shrinks with dF (about in proportion).
TEST(ForceRefScan, TheStepShrinksWithTheHysteresis) {
  const ForceRefScan scan = small_scan();
  ASSERT_EQ(scan.hysteresis.size(), 3u);  // 1, 10 N and the design's own dF
  const HysteresisStep &small = scan.hysteresis[0], &large = scan.hysteresis[1];
  EXPECT_GT(small.step_fast.value(), 0.0);
  EXPECT_LT(small.step_fast.value(), 0.2 * large.step_fast.value());
  EXPECT_NEAR(small.step_fast.value(), small.step_cvode.value(), 1e-5);
}

// The committed results/kernel/force_ref_scan.csv (`paa force-ref-scan --out results/kernel`):
// its boundaries recomputed, the closed-valve peak |F_gas| of the optimiser's own evaluation at
// the problem's initial point per speed (what run_force_ref_scan starts from). Each "full" row
// holds force_ref and its offset from the opening threshold F* = peak - dF, so
// peak = force_ref - offset + dF; the CSV's numbers round-trip (format_number), so the only
// difference is that subtraction's rounding (1e-9 N).
TEST(ForceRefScan, CommittedBoundariesAreReproduced) {
  const DesignProblem p = ideal_relay_design_problem();
  const DesignEvaluator fast(p, 1, IntegratorKind::kFast);
  DesignPoint closed = initial_point(p);
  closed[kVarForceRef] = 1e12;  // [N] the relay never opens
  const std::vector<std::string> lines =
      text_lines(testing::read_text(testing::source_path("results/kernel/force_ref_scan.csv")));
  ASSERT_FALSE(lines.empty());
  std::vector<std::string> header;
  ASSERT_TRUE(split_csv_line(lines[0], &header));
  auto column = [&header](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<size_t>(it - header.begin());
  };
  const size_t series = column("series"), speed_col = column("speed [m/s]"),
               force_ref = column("force_ref [N]"), offset = column("offset [N]");
  std::set<double> checked;
  for (size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> cells;
    ASSERT_TRUE(split_csv_line(lines[i], &cells)) << lines[i];
    if (cells[series] != "full") continue;
    const double speed = std::stod(cells[speed_col]);
    if (checked.count(speed) > 0) continue;
    if (std::find(p.speeds.begin(), p.speeds.end(), speed) == p.speeds.end()) continue;
    const SpeedEvaluation e = fast.evaluate_speed(closed, speed);
    ASSERT_TRUE(e.figures.peak_gas_force.has_value()) << lines[i];
    const double peak =
        std::stod(cells[force_ref]) - std::stod(cells[offset]) + closed[kVarHysteresis];
    EXPECT_NEAR(*e.figures.peak_gas_force, peak, 1e-9) << lines[i];
    checked.insert(speed);
  }
  EXPECT_EQ(checked.size(), p.speeds.size());
}

}  // namespace
}  // namespace paa
