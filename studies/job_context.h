// job_context.h: what a job sees of whoever runs it (issue 10: a job is read_x -> XSpec,
// run_x(const XSpec&, const JobContext&) -> XResult, write_x(XResult, dir) / to_json).
//
// Contract: a run_x writes no file and nothing to stderr. It takes its worker threads from
// `threads`, reports progress and log lines through the two callbacks and stops at its next
// stage once `cancel` is set (its result then says so). Persistence during a run (the
// optimisation's evaluation log) goes through `evaluation_sink`, an interface the front-end
// implements (the command line: evaluations.partial.csv, then evaluations.csv, and the resume
// from it: app/evaluation_log.h EvaluationJournal). Every member may be left empty: a context by
// default runs silently on every core. Lifetimes: `cancel` and `evaluation_sink` are borrowed and
// must outlive the run; the callbacks are called on the calling thread of run_x (assumption of
// every job today: their progress points are outside parallel sections), must not throw (they run
// inside NLopt).
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "optim/nlopt_driver.h"

namespace paa {

// Receives every design evaluation of every optimisation run as it is made (run label and the
// record: number, NLopt stage, design, evaluation, what simulating it counted) and, to resume
// an interrupted run (issue 12 item 6), may answer an evaluation from its log instead
// (optim/nlopt_driver.h OptimizerSettings::replay: the record of that run's next evaluation
// when it has that number, stage and free design variables; false: simulate it, and the sink
// then takes the new evaluations). `rejected`: the driver refused the record replay() gave
// (the run diverged from the log: the sink discards the rest of its log).
class EvaluationSink {
 public:
  virtual ~EvaluationSink() = default;
  virtual void append(const std::string& run, const EvaluationRecord& record) = 0;
  virtual bool replay(const std::string& /*run*/, const EvaluationRecord& /*request*/,
                      const std::vector<int>& /*free_variables*/, EvaluationRecord* /*out*/) {
    return false;
  }
  virtual void rejected(const std::string& /*run*/, const EvaluationRecord& /*request*/,
                        const std::string& /*why*/) {}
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
