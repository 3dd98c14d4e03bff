// terminal_context.h: the command line's side of a job's JobContext (studies/job_context.h):
// progress as one terminal progress line per stage (app/io.h Progress) and log lines on
// stderr.
//
// Contract: a stage's line starts at its first report and ends (Progress::finish) when another
// stage reports, a log line is printed, or finish() is called (the destructor calls it). The
// TerminalContext must outlive every run given its context() (the callbacks refer to it).
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include "app/io.h"
#include "studies/job_context.h"

namespace paa {

class TerminalContext {
 public:
  explicit TerminalContext(unsigned threads, const std::atomic<bool>* cancel = nullptr);
  ~TerminalContext();
  TerminalContext(const TerminalContext&) = delete;
  TerminalContext& operator=(const TerminalContext&) = delete;

  // The context of a run (threads, cancel as given; progress and log lines here).
  const JobContext& context() const { return context_; }
  JobContext& context() { return context_; }
  void finish();

 private:
  void report(const std::string& stage, long done, long total);
  void say(const std::string& line);

  JobContext context_;
  std::mutex mutex_;
  std::string stage_;
  long done_ = 0;
  std::unique_ptr<Progress> bar_;
};

}  // namespace paa
