// evaluation_log_test.cpp: the resume of `paa optimize` from its evaluation log (issue 12
// item 6, app/evaluation_log.h). A small robust problem run whole; the same run killed after k
// evaluations (the log then holds exactly k lines, as after kill -9: the job's cancel flag set
// by a sink that stops logging) with a torn last line appended, and rerun: the same report.json
// (timings aside), design files and evaluation log bit for bit, the k evaluations taken from the
// log. A log whose design was changed diverges there and the rest is simulated (same result);
// a log of another problem is refused naming the file and the rule.
#include "app/evaluation_log.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/io.h"
#include "app/optimize_command.h"
#include "app/output_folder.h"
#include "core/input_error.h"
#include "core/text.h"
#include "optim/design_problem.h"
#include "studies/optimize.h"
#include "tests/test_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

// A small robust problem (2 to 4 kg and the device's tolerances, two speeds) with every stage
// that optimises: robust rounds, the global-stage comparison, the ideal relay.
OptimizeArgs small_args(const fs::path& dir, const std::string& out) {
  const std::string problem = (dir / "problem.toml").string();
  if (!fs::exists(problem)) {
    DesignProblem p = default_design_problem();
    p.speeds = {1.5, 3.0};
    write_file_atomic(problem, design_problem_toml(p));
  }
  OptimizeArgs a;
  a.problem_path = problem;
  a.out_dir = (dir / out).string();
  a.evaluations = 60;
  a.adaptive_evaluations = 6;
  a.bound = false;
  a.plots = false;
  a.samples = 8;
  a.threads = 2;
  return a;
}

// Forwards the first `k` evaluations to the log, then stops the run as a kill would: nothing
// more is logged and the job's cancel flag is set.
class KilledAfter : public EvaluationSink {
 public:
  KilledAfter(EvaluationSink* log, long k, std::atomic<bool>* cancel)
      : log_(log), k_(k), cancel_(cancel) {}
  void append(const std::string& run, const EvaluationRecord& r) override {
    if (n_++ < k_) {
      log_->append(run, r);
    } else {
      cancel_->store(true);
    }
  }

 private:
  EvaluationSink* log_;
  long k_, n_ = 0;
  std::atomic<bool>* cancel_;
};

// The run of `a` killed after k evaluations: its folder holds the log of those k.
void run_killed_after(const OptimizeArgs& a, long k) {
  const OptimizeSpec spec = optimize_spec(a);
  OutputFolder folder(a.out_dir, "optimize");  // never committed: the kill
  EvaluationJournal log(a.out_dir, optimize_log_key(spec), false);
  std::atomic<bool> cancel{false};
  KilledAfter sink(&log, k, &cancel);
  JobContext context;
  context.threads = a.threads;
  context.cancel = &cancel;
  context.evaluation_sink = &sink;
  const OptimizeResult r = run_optimize(spec, context);
  ASSERT_EQ(r.status, OptimizeStatus::kCancelled);
}

// report.json without what may differ between two runs of the same problem: the wall times
// and the mean time per simulation, and the resume's own record.
nlohmann::json without_timings(nlohmann::json j) {
  if (j.is_object()) {
    for (const char* k : {"wall_time", "mean_fast_simulation_time", "resume"}) j.erase(k);
    for (auto& [key, value] : j.items()) value = without_timings(value);
  } else if (j.is_array()) {
    for (auto& v : j) v = without_timings(v);
  }
  return j;
}

std::vector<std::string> log_lines(const fs::path& file) {
  return text_lines(read_file(file.string()));
}

long simulations_of(const std::vector<std::string>& lines, long k) {
  long sum = 0;
  for (long i = 1; i <= k; ++i) {
    std::string run, why;
    EvaluationRecord r;
    EXPECT_TRUE(read_evaluation_log_line(lines[i], &run, &r, &why)) << why;
    sum += r.simulations;
  }
  return sum;
}

TEST(OptimizeResume, KilledAndRerunGivesTheWholeRunsResultBitForBit) {
  const fs::path dir = testing::fresh_dir("resume");
  const OptimizeArgs whole = small_args(dir, "whole");
  ASSERT_EQ(optimize_command(whole), 0);
  const fs::path w = whole.out_dir;
  EXPECT_FALSE(fs::exists(w / kEvaluationLogName));  // the log became evaluations.csv
  EXPECT_FALSE(fs::exists(w / kEvaluationKeyName));
  const std::vector<std::string> lines = log_lines(w / "evaluations.csv");
  const long n = static_cast<long>(lines.size()) - 1;
  ASSERT_GT(n, 100);
  const nlohmann::json wr = nlohmann::json::parse(read_file((w / "report.json").string()));
  EXPECT_TRUE(wr["resume"].is_null());

  // Killed after k evaluations (in the robust rounds), a torn line after them, rerun.
  const long k = n / 2;
  const OptimizeArgs again = small_args(dir, "resumed");
  run_killed_after(again, k);
  const fs::path r = again.out_dir;
  ASSERT_EQ(static_cast<long>(log_lines(r / kEvaluationLogName).size()), k + 1);
  {
    std::ofstream torn(r / kEvaluationLogName, std::ios::app);
    torn << lines[k + 1].substr(0, lines[k + 1].size() / 2);  // no newline: cut by the kill
  }
  ::testing::internal::CaptureStderr();
  const int code = optimize_command(again);
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(code, 0) << err;
  EXPECT_NE(err.find("the last line is cut"), std::string::npos) << err;
  const nlohmann::json rr = nlohmann::json::parse(read_file((r / "report.json").string()));
  EXPECT_EQ(without_timings(rr), without_timings(wr));
  for (const char* f : {"design.toml", "design_adaptive.toml", "speeds.csv", "history_fixed.csv",
                        "history_adaptive.csv", "evaluations.csv"}) {
    EXPECT_EQ(read_file((r / f).string()), read_file((w / f).string())) << f;
  }
  const nlohmann::json& resume = rr["resume"];
  ASSERT_TRUE(resume.is_object());
  EXPECT_EQ(resume["logged"], k);
  EXPECT_EQ(resume["replayed"], k);
  EXPECT_EQ(resume["simulations_saved"], simulations_of(lines, k));
  EXPECT_GT(resume["simulations_saved"].get<long>(), 0);
  EXPECT_FALSE(resume["diverged"].get<bool>());
  EXPECT_NE(read_file((r / "report.md").string()).find("Resumed from the evaluation log"),
            std::string::npos);
}

TEST(OptimizeResume, ALogThatDivergesIsLeftThereAndTheRestSimulated) {
  const fs::path dir = testing::fresh_dir("resume_diverged");
  OptimizeArgs whole = small_args(dir, "whole");
  whole.compare_global = false;  // the runs after the divergence are not what is tested here
  whole.ideal = false;
  const long k = 40, j = 25;  // killed after k; the design of evaluation j changed in the log
  run_killed_after(whole, k);
  const fs::path log = fs::path(whole.out_dir) / kEvaluationLogName;
  std::vector<std::string> lines = log_lines(log);
  ASSERT_EQ(static_cast<long>(lines.size()), k + 1);
  std::string run, why;
  EvaluationRecord changed;
  ASSERT_TRUE(read_evaluation_log_line(lines[j], &run, &changed, &why)) << why;
  changed.point[kVarForceRef] = std::nextafter(changed.point[kVarForceRef], 1e9);  // one ulp
  lines[j] = evaluation_log_line(run, changed);
  lines[j].pop_back();  // text_lines' lines have no newline
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  write_file_atomic(log.string(), text);
  ::testing::internal::CaptureStderr();
  const int code = optimize_command(whole);
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(code, 0) << err;
  EXPECT_NE(err.find("line " + std::to_string(j + 1) + ": the log's next evaluation"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("the run diverged from the log"), std::string::npos) << err;
  const nlohmann::json rr =
      nlohmann::json::parse(read_file((fs::path(whole.out_dir) / "report.json").string()));
  EXPECT_EQ(rr["resume"]["replayed"], j - 1);
  EXPECT_TRUE(rr["resume"]["diverged"].get<bool>());
  // The log holds the run as simulated: evaluation j's true design again.
  const std::vector<std::string> final_lines =
      log_lines(fs::path(whole.out_dir) / "evaluations.csv");
  ASSERT_GT(final_lines.size(), lines.size());
  EvaluationRecord redone;
  ASSERT_TRUE(read_evaluation_log_line(final_lines[j], &run, &redone, &why)) << why;
  EXPECT_NE(redone.point[kVarForceRef], changed.point[kVarForceRef]);
  for (long i = 1; i < j; ++i) EXPECT_EQ(final_lines[i], lines[i]) << i;
}

TEST(OptimizeResume, ALogOfAnotherProblemIsRefusedNamingTheFileAndTheRule) {
  const fs::path dir = testing::fresh_dir("resume_foreign");
  OptimizeArgs other = small_args(dir, "out");
  other.seed = 2;
  run_killed_after(other, 5);
  OptimizeArgs a = small_args(dir, "out");  // seed 1: another key
  try {
    optimize_command(a);
    FAIL() << "a log of another problem was taken";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find((fs::path(a.out_dir) / kEvaluationLogName).string()), std::string::npos) << m;
    EXPECT_NE(m.find("another problem"), std::string::npos) << m;
    EXPECT_NE(m.find("--restart"), std::string::npos) << m;
  }
  // --restart discards it: a fresh log (its header only).
  const OptimizeSpec spec = optimize_spec(a);
  {
    EvaluationJournal fresh(a.out_dir, optimize_log_key(spec), true);
    EXPECT_FALSE(fresh.summary().resumed);
  }
  EXPECT_EQ(read_file((fs::path(a.out_dir) / kEvaluationLogName).string()),
            evaluation_log_header());
  EXPECT_EQ(read_file((fs::path(a.out_dir) / kEvaluationKeyName).string()),
            optimize_log_key(spec) + "\n");
}

TEST(OptimizeResume, ALogLineReadsBackBitForBit) {
  DesignProblem p = default_design_problem();
  p.speeds = {1.5, 3.0};
  const DesignEvaluator ev(p, 1);
  EvaluationRecord r;
  r.number = 7;
  r.stage = "local";
  r.point = initial_point(p);
  r.point[kVarHysteresis] = 0.1 + 0.2;  // not a short decimal
  r.evaluation = ev.evaluate_fixed(r.point);
  r.simulations = 12;
  r.best = true;
  const std::string line = evaluation_log_line("robust round 1, fixed threshold", r);
  std::string run, why;
  EvaluationRecord back;
  ASSERT_TRUE(read_evaluation_log_line(std::string_view(line).substr(0, line.size() - 1), &run,
                                       &back, &why))
      << why;
  EXPECT_EQ(run, "robust round 1, fixed threshold");
  EXPECT_EQ(evaluation_log_line(run, back), line);  // every field, bit for bit
  EXPECT_EQ(back.point[kVarHysteresis], 0.1 + 0.2);
  ASSERT_EQ(back.evaluation.speeds.size(), 2u);
  EXPECT_EQ(back.evaluation.speeds[1].figures.peak_force,
            r.evaluation.speeds[1].figures.peak_force);
  // Not a best: the decision fields only; violation() and the margins are the same.
  r.best = false;
  const std::string partial = evaluation_log_line("x", r);
  EXPECT_LT(partial.size(), line.size());
  ASSERT_TRUE(read_evaluation_log_line(std::string_view(partial).substr(0, partial.size() - 1),
                                       &run, &back, &why))
      << why;
  for (size_t i = 0; i < 2; ++i) {
    const SpeedEvaluation &a = r.evaluation.speeds[i], &b = back.evaluation.speeds[i];
    EXPECT_EQ(b.violation(), a.violation());
    EXPECT_EQ(b.margin_stroke, a.margin_stroke);
    EXPECT_EQ(b.margin_switches, a.margin_switches);
  }
  EXPECT_FALSE(read_evaluation_log_line("a,b,c", &run, &back, &why));
  EXPECT_NE(why.find("cells"), std::string::npos);
}

}  // namespace
}  // namespace paa
