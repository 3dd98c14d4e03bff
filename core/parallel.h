// parallel.h: the one way the suite runs work on several threads.
//
// Contract: parallel_for(n, threads, body) runs body(i) for every i in [0, n), each index once,
// on up to `threads` threads (0 = every core: default_threads()), the calling thread included,
// and returns when all are done. Indices are handed out in increasing order to whichever thread
// is free, so a body must write only its own slot: results are then the same whatever the
// thread count. The first exception a body throws stops the handing out of further indices and
// is rethrown to the caller once every thread has finished its current index (later exceptions
// are dropped). WorkerPool keeps its threads between calls (the design evaluator runs a few
// simulations thousands of times) with the same rule. Neither is reentrant: a body must not
// call parallel_for on the same pool.
#pragma once

#include <functional>
#include <memory>
#include <thread>
#include <vector>

namespace paa {

// std::thread::hardware_concurrency(), at least 1.
int default_threads();

// `threads` itself, or every core for 0 (and at least 1).
int thread_count(int threads);

void parallel_for(long n, int threads, const std::function<void(long)>& body);

// A fixed set of threads for repeated parallel_for calls.
class WorkerPool {
 public:
  explicit WorkerPool(int threads);  // 0: every core
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  void parallel_for(long n, const std::function<void(long)>& body);
  int size() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  struct State;
  std::unique_ptr<State> state_;
  std::vector<std::thread> workers_;
};

}  // namespace paa
