#include "app/io.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "core/check.h"
#include "core/text.h"
#include "core/timer.h"

namespace paa {

namespace fs = std::filesystem;

void make_directories(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create folder: " + ec.message());
}

namespace {
std::atomic<unsigned long> temporary_counter{0};

std::string system_reason(int error_number) { return std::strerror(error_number); }
}  // namespace

void write_file_atomic(const std::string& path, const std::string& content) {
  const fs::path target(path);
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path tmp =
      parent / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                std::to_string(temporary_counter.fetch_add(1)));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(path + ": cannot write: " + system_reason(errno));
  size_t done = 0;
  int write_error = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      write_error = n < 0 ? errno : EIO;
      break;
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0 && write_error == 0) write_error = errno;
  if (write_error != 0) {
    ::unlink(tmp.c_str());
    throw std::runtime_error(path + ": cannot write: " + system_reason(write_error));
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int rename_error = errno;  // kept before the cleanup can overwrite it
    ::unlink(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename into place: " + system_reason(rename_error));
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read: " + system_reason(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {
std::mutex progress_mutex;
std::string fmt_seconds(double value, const char* unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f %s", value < 10 ? 1 : 0, value, unit);
  return buf;
}
}  // namespace

Progress::Progress(std::string label, long total, double start)
    : label_(std::move(label)),
      total_(total),
      tty_(::isatty(2)),
      start_(start >= 0.0 ? start : now_seconds()),
      print_first_(start >= 0.0) {}

void Progress::advance(long count) {
  std::lock_guard<std::mutex> lock(progress_mutex);
  done_ += count;
  const int percent = total_ > 0 ? static_cast<int>(100 * done_ / total_) : 100;
  const int step = tty_ ? 1 : 10;
  const bool first = print_first_ && last_percent_ < 0;
  if (!first && percent / step == last_percent_ / step && done_ != total_) return;
  last_percent_ = percent;
  const double elapsed = now_seconds() - start_;
  std::string left;
  if (done_ < total_ && done_ > 0 && (elapsed >= 2.0 || 100 * done_ >= total_)) {
    const double remaining = elapsed / static_cast<double>(done_) * (total_ - done_);
    left = remaining < 120    ? fmt_seconds(remaining, "s")
           : remaining < 7200 ? fmt_seconds(remaining / 60, "min")
                              : fmt_seconds(remaining / 3600, "h");
    left = ", about " + left + " left";
  }
  std::fprintf(stderr, "%s%s: %ld/%ld (%d%%) %.1f s%s%s", tty_ ? "\r" : "", label_.c_str(), done_,
               total_, percent, elapsed, left.c_str(), tty_ ? "\033[K" : "\n");
  std::fflush(stderr);
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(progress_mutex);
  if (tty_) std::fprintf(stderr, "\n");
}

Heartbeat::Heartbeat(double interval, std::function<void()> beat) {
  PAA_CHECK(interval > 0.0 && beat, "Heartbeat: needs an interval > 0 and a beat");
  thread_ = std::thread([this, interval, beat = std::move(beat)] {
    const auto period = std::chrono::duration<double>(interval);
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, period, [this] { return stop_; })) {
      lock.unlock();
      beat();
      lock.lock();
    }
  });
}

Heartbeat::~Heartbeat() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

}  // namespace paa
