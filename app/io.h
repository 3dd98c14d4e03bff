// io.h: the files every command writes, written the same way everywhere, and its progress line.
//
// Contract: outputs are whole or absent. write_file_atomic() writes to a temporary file in
// the target's folder, flushes it and renames it over the target, so a reader (or a crash)
// never sees half a file. Numbers go out in the C locale with enough digits to round-trip.
// The tables: core/tables.h; the plots: app/plots.h (run_gnuplot).
#pragma once

#include <condition_variable>
#include <cstdio>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "core/text.h"

namespace paa {

// Creates the folder (and its parents). Throws std::runtime_error naming it on failure.
void make_directories(const std::string& dir);

// Writes `content` to `path` atomically (a temporary file in the same folder, then rename).
// Throws std::runtime_error naming the path and the system's reason on failure (e.g. "x.csv:
// cannot write: No space left on device"); the temporary file is removed then.
void write_file_atomic(const std::string& path, const std::string& content);

// Reads a whole file; throws std::runtime_error naming it when it cannot be read.
std::string read_file(const std::string& path);

// A progress line on the terminal (stderr), rewritten in place when stderr is a terminal and
// printed every 10 % otherwise: done/total, percent, elapsed time and, once 1 % or 2 s of the
// work is done, an estimate of the time left (elapsed / done * remaining: assumes the remaining
// items cost what the done ones did on average). Thread-safe.
class Progress {
 public:
  // `start`: the time the work began (now_seconds(); negative: now), for a bar made only once
  // the work has run a while; such a late bar prints its first advance at once.
  Progress(std::string label, long total, double start = -1.0);
  void advance(long count = 1);
  void finish();

 private:
  std::string label_;
  long total_;
  long done_ = 0;
  int last_percent_ = -1;
  bool tty_;
  double start_;
  bool print_first_ = false;  // a late bar (a start given): its first advance is printed
};

// Calls `beat` every `interval` seconds on a thread of its own while it lives: the progress of
// a long stage that has no count of its own (a diagnosis's fit on a long recording), so that a
// run never goes silent for longer than the interval. The destructor stops it at once (it does
// not wait out an interval) and joins; `beat` must be thread-safe against the owner's output.
class Heartbeat {
 public:
  Heartbeat(double interval, std::function<void()> beat);
  ~Heartbeat();
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace paa
