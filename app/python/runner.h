// runner.h: how the module runs a job: on a worker thread, without the GIL, with progress
// relayed to a Python callback on the calling thread and Ctrl-C (KeyboardInterrupt) honoured.
//
// Contract of run_job(callback, threads, work):
// - work(context) runs on a new thread; the calling thread releases the GIL and waits, so other
//   Python threads run meanwhile. work must not touch Python objects.
// - Every kPollSeconds, and as soon as the job reports progress or ends, the calling thread
//   takes the GIL back, calls callback(stage, done, total) for the progress reported since
//   (consecutive reports of one stage are merged into the latest, so a fast job costs Python
//   little; the last report of a stage is always delivered), and checks for signals
//   (PyErr_CheckSignals: Ctrl-C raises KeyboardInterrupt there).
// - A Python exception there (KeyboardInterrupt, or one the callback raised) sets the job's
//   cancel flag; the job stops at its next progress point (throwing Cancelled), and that
//   Python exception is raised once the worker has ended. No callback is called after it.
// - Otherwise the work's exception (paa::InputError ...) is rethrown on the calling thread
//   (errors.h translates it) or its result returned.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace paa::python {

constexpr double kPollSeconds = 0.02;  // [s] how often the waiting thread looks at Python

// A job stopped because its caller asked (KeyboardInterrupt, an exception of the callback).
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("paa: cancelled") {}
};

struct ProgressEvent {
  std::string stage;
  long done = 0;
  long total = 0;  // 0: unknown
};

// What a job sees of its caller. progress() and cancelled() may be called from any thread.
class JobContext {
 public:
  explicit JobContext(int threads) : threads_(threads) {}
  int threads() const { return threads_; }  // 0: every core
  void progress(const std::string& stage, long done, long total);
  bool cancelled() const { return cancel_.load(); }
  const std::atomic<bool>* cancel_flag() const { return &cancel_; }
  void check_cancel() const {
    if (cancelled()) throw Cancelled();
  }

  // The runner's side.
  void cancel() { cancel_.store(true); }
  void finish();
  // Waits up to `seconds` for progress or the end; moves the queued events into `events`;
  // true when the job has ended.
  bool wait(double seconds, std::vector<ProgressEvent>* events);

 private:
  int threads_;
  std::atomic<bool> cancel_{false};
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<ProgressEvent> queue_;
  bool done_ = false;
};

// Runs `work` as described above; `callback` is None or a callable (stage, done, total).
void run_job_void(const pybind11::object& callback, JobContext& context,
                  const std::function<void()>& work);

template <class Result, class Work>
Result run_job(const pybind11::object& callback, int threads, Work&& work) {
  JobContext context(threads);
  std::optional<Result> result;
  run_job_void(callback, context, [&] { result.emplace(work(context)); });
  return std::move(*result);
}

}  // namespace paa::python
