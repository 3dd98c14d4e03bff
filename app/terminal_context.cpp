// terminal_context.cpp: progress lines and log lines of a job on stderr
// (app/terminal_context.h).
#include "app/terminal_context.h"

#include <algorithm>
#include <cstdio>

namespace paa {

TerminalContext::TerminalContext(unsigned threads, const std::atomic<bool>* cancel) {
  context_.threads = threads;
  context_.cancel = cancel;
  context_.progress = [this](const std::string& stage, long done, long total) {
    report(stage, done, total);
  };
  context_.log = [this](const std::string& line) { say(line); };
}

TerminalContext::~TerminalContext() { finish(); }

void TerminalContext::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (bar_) bar_->finish();
  bar_.reset();
  stage_.clear();
}

void TerminalContext::report(const std::string& stage, long done, long total) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!bar_ || stage != stage_) {
    if (bar_) bar_->finish();
    bar_ = std::make_unique<Progress>(stage, total);
    stage_ = stage;
    done_ = 0;
  }
  if (done > done_) bar_->advance(done - done_);
  done_ = std::max(done_, done);
}

void TerminalContext::say(const std::string& line) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (bar_) bar_->finish();
    bar_.reset();
    stage_.clear();
  }
  std::fprintf(stderr, "%s\n", line.c_str());
}

}  // namespace paa
