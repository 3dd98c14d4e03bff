#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>

namespace paa {

namespace {

// The shared part of both: indices handed out from `next`, the first exception kept.
struct Batch {
  const std::function<void(long)>* body = nullptr;
  long n = 0;
  std::atomic<long> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;

  void work() {
    for (long i = next.fetch_add(1); i < n; i = next.fetch_add(1)) {
      try {
        (*body)(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;  // hand out nothing more
      }
    }
  }
  void rethrow() {
    if (error) std::rethrow_exception(error);
  }
};

}  // namespace

int default_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

int thread_count(int threads) { return threads > 0 ? threads : default_threads(); }

void parallel_for(long n, int threads, const std::function<void(long)>& body) {
  const int workers = static_cast<int>(std::min<long>(thread_count(threads), std::max<long>(n, 1)));
  Batch batch;
  batch.body = &body;
  batch.n = n;
  if (workers == 1) {
    batch.work();
  } else {
    std::vector<std::thread> pool;
    for (int t = 1; t < workers; ++t) pool.emplace_back([&batch] { batch.work(); });
    batch.work();
    for (std::thread& t : pool) t.join();
  }
  batch.rethrow();
}

struct WorkerPool::State {
  std::mutex mutex;
  std::condition_variable start, done;
  Batch* batch = nullptr;
  int running = 0;      // workers still in the current batch
  long generation = 0;  // batch counter
  bool stop = false;
};

WorkerPool::WorkerPool(int threads) : state_(std::make_unique<State>()) {
  for (int k = 1; k < thread_count(threads); ++k) {
    workers_.emplace_back([s = state_.get()] {
      long seen = 0;
      for (;;) {
        std::unique_lock<std::mutex> lock(s->mutex);
        s->start.wait(lock, [&] { return s->stop || s->generation != seen; });
        if (s->stop) return;
        seen = s->generation;
        Batch* batch = s->batch;
        lock.unlock();
        batch->work();
        lock.lock();
        if (--s->running == 0) s->done.notify_all();
      }
    });
  }
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    state_->stop = true;
  }
  state_->start.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::parallel_for(long n, const std::function<void(long)>& body) {
  Batch batch;
  batch.body = &body;
  batch.n = n;
  if (workers_.empty() || n <= 1) {
    batch.work();
    batch.rethrow();
    return;
  }
  State* s = state_.get();
  {
    std::lock_guard<std::mutex> lock(s->mutex);
    s->batch = &batch;
    s->running = static_cast<int>(workers_.size());
    ++s->generation;
  }
  s->start.notify_all();
  batch.work();
  {
    std::unique_lock<std::mutex> lock(s->mutex);
    s->done.wait(lock, [&] { return s->running == 0; });
  }
  batch.rethrow();
}

}  // namespace paa
