// catalogue.h: the bad inputs the suite is tried with, by class, each with what it must get.
//
// One catalogue, two drivers: the bad-input suite (robustness_test.cpp, one test per class, in
// the default ctest run) and the report (robustness_report.cpp, `results/robustness.md`), so
// the table in results/ is what the tests assert, computed by running the cases.
//
// A case prepares files in a fresh sandbox folder, runs the built `paa` in it and judges the run
// (runner.h): the exit code, the words its message must hold (the file, the key, the line, the
// rule), and what it may change: nothing at all for a refusal (every check happens before any
// work or write), only its output folder otherwise, and files a case marks as "kept" (an older
// good result) must survive byte for byte. Cases with their own protocol (kill -9, two runs at
// once) run a custom function.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tests/robustness/runner.h"

namespace paa::robustness {

// What a case got, as the report counts it.
enum class Outcome {
  kRefused,  // exit 1 with a message naming file, key or flag
  kWarned,   // exit 0 with a warning naming the value
  kStatus,   // exit 2, 3 or 4: a failed run as a status (simulation failed, infeasible)
  kOk,       // exit 0, nothing to say
  kHang,     // killed after the timeout
  kCrash,    // ended by a signal it did not catch
};
const char* outcome_name(Outcome outcome);

struct Sandbox {
  fs::path root;     // the run's working folder
  fs::path capture;  // stdout/stderr files, outside root
  std::string paa;   // the binary
  void write(const std::string& relative, const std::string& text) const;
  // Runs paa in root (the standard run; custom cases may run several).
  RunResult run(const std::vector<std::string>& args, const RunOptions& options = {}) const;
};

struct Case {
  std::string cls;   // class, e.g. "unit mistakes"
  std::string name;  // the input, e.g. "[initial] pressure = 5 (bar meant)"
  std::function<void(const Sandbox&)> setup;  // files before the run (and older good results)
  std::vector<std::string> args;              // after `paa`
  RunOptions options;
  std::vector<int> exit_codes = {1};  // accepted exit codes
  std::vector<std::string> words;     // each must be in the message (stderr + stdout)
  bool nothing_written = true;        // the sandbox must be exactly as before
  std::string out_dir;                // else: only this folder may change
  std::vector<std::string> kept;      // files that must survive byte for byte
  // Extra check after the run: "" when fine, else what is wrong.
  std::function<std::string(const Sandbox&, const RunResult&)> check;
  // A case with its own protocol replaces the standard run: returns the last run and fills
  // `failure` when something is wrong.
  std::function<RunResult(const Sandbox&, std::string* failure)> custom;
};

struct CaseResult {
  Outcome outcome = Outcome::kOk;
  bool passed = false;
  std::string failure;  // what was wrong (empty when passed)
  std::string message;  // the first line of the run's stderr
  double seconds = 0.0;
};

// Every case, in class order.
const std::vector<Case>& catalogue();
// The classes, in order.
std::vector<std::string> case_classes();

// Runs one case in a fresh sandbox under `work` and judges it.
CaseResult run_case(const Case& c, const std::string& paa, const fs::path& work);

}  // namespace paa::robustness
