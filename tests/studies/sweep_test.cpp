// paa sweep: a point equals a direct simulate(), a resumed sweep equals an uninterrupted one
// byte for byte, the Latin hypercube is seeded and stratified, bad study keys are refused.
#include "studies/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>

#include "core/input_error.h"
#include "core/scenario.h"
#include "core/simulate.h"
#include "core/text.h"
#include "studies/display_units.h"
#include "studies/study_file.h"
#include "studies/summary.h"
#include "studies/sweep_part.h"
#include "tests/sweep_test_study.h"
#include "tests/test_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

const char* kStudy = testing::kSweepStudy;

// A value of a parameter's list outside its physical range is named with its line and column
// (the element's own, not the list's).
TEST(SweepStudy, AValueOutsideItsRangeIsNamedWhereItStands) {
  std::string text = testing::kSweepStudy;
  text.replace(text.find("values = [3.0, 5.0]"), 19, "values = [3.0, 1e300]");
  try {
    read_sweep_study(parse_study(text, "bad.toml", {"sweep"}));
    FAIL() << "a speed of 1e300 m/s was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.toml:16:16: [sweep.parameter #1] values[1] = 1e+300"), std::string::npos)
        << m;
    EXPECT_NE(m.find("must be <= 500 m/s"), std::string::npos) << m;
  }
}

TEST(Sweep, PointEqualsDirectSimulation) {
  const SweepStudy s = read_sweep_study(parse_study(kStudy, "test.toml", {"sweep"}));
  const auto points = sweep_points(s);
  ASSERT_EQ(points.size(), 18u);
  // Point 13 = speed 5 (second block of 9), pressure index 1, valve area index 1.
  EXPECT_EQ(points[13], (std::vector<double>{5.0, 4e5, 3e-6}));
  const std::vector<std::string> row = sweep_row(s, 13, points[13]);
  // The same inputs set by hand on the default config.
  Config c = default_config();
  c.controller.force_ref = 400;
  c.controller.hysteresis = 10;
  c.drive.impact.mass = 3;
  c.drive.impact.speed = 5;
  c.initial.pressure_C = c.initial.pressure_D = 4e5;
  c.device.valve_area = 3e-6;
  const SimulationResult r = simulate(make_scenario(c));
  ASSERT_TRUE(r.ok());
  const auto figures = figure_columns(r);
  const std::vector<std::string> header = sweep_header(s);
  ASSERT_EQ(row.size(), header.size());
  ASSERT_EQ(header.size(), 1 + 3 + 1 + figures.size());
  for (size_t i = 0; i < figures.size(); ++i) {
    EXPECT_EQ(header[5 + i], with_unit(figures[i].first, figure_si_unit(figures[i].first)));
    EXPECT_EQ(row[5 + i], figure_cell(figures[i].second)) << figures[i].first;
  }
  const bool over = r.impact_figures.stroke_used.value() > 0.06;
  EXPECT_EQ(row[4], r.impact_figures.bottomed_out ? "bottomed_out"
                    : over                        ? "limit_broken: stroke_used > 0.06"
                                                  : "ok");
}

// A chunk store in memory: what it holds is taken in and not computed again.
class MemoryStore : public SweepChunkStore {
 public:
  void open(const std::string& key) override { key_ = key; }
  std::optional<std::string> load(long c, const ExpectedPart& expected) override {
    const auto it = chunks_.find(c);
    if (it == chunks_.end() || !check_part(it->second, expected).empty()) return std::nullopt;
    return it->second;
  }
  void save(long c, const std::string& text) override {
    std::lock_guard<std::mutex> lock(mutex_);
    chunks_[c] = text;
  }
  std::map<long, std::string> chunks_;
  std::string key_;

 private:
  std::mutex mutex_;
};

// The job computes apart from its files: without a store (the Python module) and with a store
// in memory it gives the same CSV; a store's chunks are reused, a chunk it lost is computed
// again, and the result is the same. (The same CSV as the parts folder's sweep.csv:
// tests/app/sweep_parts_test.cpp.)
TEST(Sweep, TheJobWithoutFilesReusesAStoresChunks) {
  const SweepStudy s = read_sweep_study(parse_study(kStudy, "test.toml", {"sweep"}));
  SweepRunOptions o;
  o.threads = 2;
  SweepNoStore none;
  const SweepResult job = run_sweep(s, o, none);
  EXPECT_EQ(job.report.computed, 18);
  EXPECT_EQ(std::count(job.csv.begin(), job.csv.end(), '\n'), 19);  // header + 18 rows

  MemoryStore memory;
  EXPECT_EQ(run_sweep(s, o, memory).csv, job.csv);
  EXPECT_EQ(memory.key_, sweep_resume_key(s));
  ASSERT_EQ(memory.chunks_.size(), 5u);
  memory.chunks_.erase(2);
  const SweepResult again = run_sweep(s, o, memory);
  EXPECT_EQ(again.report.computed, 4);
  EXPECT_EQ(again.report.chunks_skipped, 4);
  EXPECT_EQ(again.csv, job.csv);
}

TEST(Sweep, ProgressHookCountsPointsAndItsExceptionStopsTheSweep) {
  const SweepStudy s = read_sweep_study(parse_study(kStudy, "test.toml", {"sweep"}));
  SweepRunOptions o;
  o.threads = 1;
  std::vector<std::pair<long, long>> reports;
  o.on_progress = [&](long done, long total) { reports.emplace_back(done, total); };
  SweepNoStore none;
  run_sweep(s, o, none);
  // One report per chunk of 4 (the last of 2), counting points: 4, 8, 12, 16, 18 of 18.
  const std::vector<std::pair<long, long>> expected = {
      {4, 18}, {8, 18}, {12, 18}, {16, 18}, {18, 18}};
  EXPECT_EQ(reports, expected);

  // A hook that throws at the second chunk: no further chunk starts (one thread), run_sweep
  // rethrows, and the store keeps the two finished chunks (each given to it before its report).
  SweepRunOptions stop = o;
  long calls = 0;
  stop.on_progress = [&](long, long) {
    if (++calls == 2) throw std::runtime_error("stop");
  };
  MemoryStore memory;
  EXPECT_THROW(run_sweep(s, stop, memory), std::runtime_error);
  EXPECT_EQ(calls, 2);
  ASSERT_EQ(memory.chunks_.size(), 2u);
  EXPECT_EQ(memory.chunks_.count(0), 1u);
  EXPECT_EQ(memory.chunks_.count(1), 1u);
}

TEST(Sweep, LatinHypercubeSeededAndStratified) {
  std::string text = kStudy;
  const std::string lhs = R"(
[sweep]
design = "lhs"
samples = 10
seed = 42
[[sweep.parameter]]
name = "test.speed"
values = [3.0, 5.0]
[[sweep.parameter]]
name = "initial.pressure"
min = 2e5
max = 6e5
[[sweep.parameter]]
name = "device.valve_area"
min = 1e-6
max = 5e-6
)";
  text = text.substr(0, text.find("[sweep]")) + lhs;
  const SweepStudy s = read_sweep_study(parse_study(text, "lhs.toml", {"sweep"}));
  const auto p = sweep_points(s);
  ASSERT_EQ(p.size(), 20u);
  EXPECT_EQ(p, sweep_points(s));
  for (int speed = 0; speed < 2; ++speed) {
    std::vector<int> count_p(10, 0), count_a(10, 0);
    for (int i = 0; i < 10; ++i) {
      const auto& x = p[speed * 10 + i];
      EXPECT_EQ(x[0], speed ? 5.0 : 3.0);
      ++count_p[static_cast<int>((x[1] - 2e5) / 4e5 * 10)];
      ++count_a[static_cast<int>((x[2] - 1e-6) / 4e-6 * 10)];
    }
    for (int k = 0; k < 10; ++k) EXPECT_EQ(count_p[k], 1) << k;
    for (int k = 0; k < 10; ++k) EXPECT_EQ(count_a[k], 1) << k;
  }
  std::string other = text;
  other.replace(other.find("seed = 42"), 9, "seed = 43");
  EXPECT_NE(sweep_points(read_sweep_study(parse_study(other, "lhs.toml", {"sweep"}))), p);
}

TEST(Sweep, StudyErrorsNameFileTableAndKey) {
  auto message = [](const std::string& text) {
    try {
      read_sweep_study(parse_study(text, "bad.toml", {"sweep"}));
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string base = kStudy;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_NE(
      message(with("chunk_size = 4", "chunk_sise = 4")).find("[sweep] chunk_sise: unknown key"),
      std::string::npos);
  EXPECT_NE(message(with("chunk_size = 4", "chunk_size = \"4\""))
                .find("[sweep] chunk_size: must be an integer"),
            std::string::npos);
  EXPECT_NE(message(with("points = 3\n\n[[sweep.parameter]]\nname = \"device.valve_area\"",
                         "points = 1\n\n[[sweep.parameter]]\nname = \"device.valve_area\""))
                .find("points = 1: must be an integer in [2, 100000]"),
            std::string::npos);
  EXPECT_NE(
      message(with("name = \"test.speed\"", "name = \"device.colour\"")).find("unknown parameter"),
      std::string::npos);
  // A range end no absorber has: the registry's rule (core/parameters.h), named at the key.
  EXPECT_NE(message(with("min = 2e5", "min = -2e5"))
                .find("[sweep.parameter #2] min = -200000: must be >= 1000 Pa"),
            std::string::npos);
  EXPECT_NE(message(with("min = 2e5", "min = 2")).find("was it given in bar (2 bar = 200000 Pa)"),
            std::string::npos);
  EXPECT_NE(message(with("[sweep.limits]", "[sweep.limit]")).find("[sweep] limit: unknown key"),
            std::string::npos);
  EXPECT_NE(
      message(with("[controller]", "[controler]")).find("bad.toml: [controler]: unknown table"),
      std::string::npos);
  // A config rule is still the config reader's, with its message.
  EXPECT_NE(message(with("mass = 3.0", "mass = -3.0")).find("[test] mass"), std::string::npos);
}

// The committed results/studies/sweep/sweep.csv (`paa sweep studies/sweep_default.toml`):
// every 50th point recomputed by sweep_row gives its row: the same status and every figure
// within kSameRunTolerance.
TEST(Sweep, CommittedSweepRowsAreReproduced) {
  const SweepStudy s = read_sweep_study(
      read_study(testing::source_path("studies/sweep_default.toml").string(), {"sweep"}));
  const auto points = sweep_points(s);
  const std::vector<std::string> lines =
      text_lines(testing::read_text(testing::source_path("results/studies/sweep/sweep.csv")));
  ASSERT_EQ(lines.size(), points.size() + 1);
  // [-] relative: the same simulation at the same rtol; only the summation order of a figure
  // may differ between builds (1e-12 relative), far inside this.
  constexpr double kSameRunTolerance = 1e-9;
  const size_t status = 1 + s.parameters.size();
  int checked = 0;
  for (size_t i = 0; i < points.size(); i += 50, ++checked) {
    std::vector<std::string> committed;
    ASSERT_TRUE(split_csv_line(lines[i + 1], &committed));
    const std::vector<std::string> ours = sweep_row(s, static_cast<long>(i), points[i]);
    ASSERT_EQ(ours.size(), committed.size());
    EXPECT_EQ(ours[status], committed[status]) << lines[i + 1];
    for (size_t c = status + 1; c < ours.size(); ++c) {
      if (committed[c].empty()) {
        EXPECT_TRUE(ours[c].empty()) << lines[i + 1];
        continue;
      }
      const double v = std::stod(committed[c]);
      EXPECT_NEAR(std::stod(ours[c]), v, kSameRunTolerance * std::abs(v) + 1e-300)
          << "column " << c << ": " << lines[i + 1];
    }
  }
  EXPECT_GE(checked, 30);
}

}  // namespace
}  // namespace paa
