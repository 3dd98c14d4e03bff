#include "app/python/runner.h"

#include <chrono>
#include <exception>
#include <thread>

namespace paa::python {

namespace py = pybind11;

void JobContext::progress(const std::string& stage, long done, long total) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Merged with the report before it when it is of the same stage (see runner.h).
    if (!queue_.empty() && queue_.back().stage == stage) {
      queue_.back().done = done;
      queue_.back().total = total;
    } else {
      queue_.push_back({stage, done, total});
    }
  }
  changed_.notify_all();
}

void JobContext::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  changed_.notify_all();
}

bool JobContext::wait(double seconds, std::vector<ProgressEvent>* events) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, std::chrono::duration<double>(seconds),
                    [this] { return done_ || !queue_.empty(); });
  events->swap(queue_);
  queue_.clear();
  return done_;
}

void run_job_void(const py::object& callback, JobContext& context,
                  const std::function<void()>& work) {
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
    context.finish();
  });
  std::optional<py::error_already_set> python_error;
  try {
    std::vector<ProgressEvent> events;
    for (bool done = false; !done;) {
      {
        py::gil_scoped_release release;
        done = context.wait(kPollSeconds, &events);
      }
      if (python_error) continue;  // cancelled: wait for the job to stop, call nothing
      try {
        for (const ProgressEvent& e : events) {
          if (!callback.is_none()) callback(e.stage, e.done, e.total);
        }
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      } catch (py::error_already_set& e) {
        python_error.emplace(std::move(e));
        context.cancel();
      }
    }
  } catch (...) {
    // Anything else on this side (out of memory building an argument): stop the job first.
    context.cancel();
    py::gil_scoped_release release;
    worker.join();
    throw;
  }
  {
    py::gil_scoped_release release;
    worker.join();
  }
  if (python_error) throw std::move(*python_error);
  if (failure) std::rethrow_exception(failure);
}

}  // namespace paa::python
