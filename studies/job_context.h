// job_context.h: what a job sees of whoever runs it (issue 10: a job is read_x -> XSpec,
// run_x(const XSpec&, const JobContext&) -> XResult, write_x(XResult, dir) / to_json).
//
// Contract: a run_x writes no file and nothing to stderr. It takes its worker threads from
// `threads`, reports progress and log lines through the two callbacks and stops at its next
// stage once `cancel` is set (its result then says so). Persistence during a run (the
// optimisation's evaluation log) goes through `evaluation_sink`, an interface the front-end
// implements (the command line: evaluations.csv, app/optimize_report_robust.h
// EvaluationLog). Every member may be left empty: a context by default runs silently on every
// core. Lifetimes: `cancel` and `evaluation_sink` are borrowed and must outlive the run; the
// callbacks are called on the calling thread of run_x (assumption of every job today: their
// progress points are outside parallel sections), must not throw (they run inside NLopt).
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <thread>

#include "optim/design_problem.h"

namespace paa {

// Receives every design evaluation of every optimisation run as it is made (run label,
// evaluation number, NLopt stage, the design and its evaluation).
class EvaluationSink {
 public:
  virtual ~EvaluationSink() = default;
  virtual void append(const std::string& run, long evaluation, const std::string& stage,
                      const DesignPoint& x, const DesignEvaluation& e) = 0;
};

struct JobContext {
  unsigned threads = 0;                       // worker threads; 0: every core
  const std::atomic<bool>* cancel = nullptr;  // set by another thread: stop at the next stage
  // progress(stage, done, total): `done` of `total` steps of a named stage (total 0: unknown).
  std::function<void(const std::string& stage, long done, long total)> progress;
  std::function<void(const std::string& line)> log;  // one line of the job's log, no newline
  EvaluationSink* evaluation_sink = nullptr;

  bool cancelled() const { return cancel != nullptr && cancel->load(); }
  void report(const std::string& stage, long done, long total) const {
    if (progress) progress(stage, done, total);
  }
  void say(const std::string& line) const {
    if (log) log(line);
  }
  // The threads a job uses (0 resolved to the machine's cores, at least 1).
  unsigned resolved_threads() const {
    return threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  }
};

}  // namespace paa
