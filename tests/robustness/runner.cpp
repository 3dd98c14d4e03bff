// runner.cpp: the sandboxed runs of the bad-input suite (runner.h).
#include "tests/robustness/runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace paa::robustness {

namespace {

std::atomic<unsigned long> capture_counter{0};

std::string fnv(const std::string& text) {
  unsigned long long h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return std::to_string(h);
}

}  // namespace

std::string paa_binary() {
  if (const char* dir = std::getenv("PAA_BINARY_DIR")) return std::string(dir) + "/paa";
#ifdef PAA_BINARY_DIR
  return std::string(PAA_BINARY_DIR) + "/paa";
#else
  return "paa";
#endif
}

void write_text(const fs::path& path, const std::string& text) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Child spawn_paa(const std::string& paa, const std::vector<std::string>& args, const fs::path& cwd,
                const fs::path& capture_dir, const RunOptions& options) {
  fs::create_directories(capture_dir);
  Child c;
  const std::string stem = (capture_dir / ("run-" + std::to_string(::getpid()) + "-" +
                                           std::to_string(capture_counter.fetch_add(1))))
                               .string();
  c.out_file = stem + ".out";
  c.err_file = stem + ".err";
  // Absolute: the child changes its folder before exec.
  const std::string program = paa.find('/') == std::string::npos ? paa : fs::absolute(paa).string();
  std::vector<std::string> argv = {program};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargs;
  for (std::string& a : argv) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  c.start = now_seconds();
  c.pid = ::fork();
  if (c.pid < 0) throw std::runtime_error("fork failed");
  if (c.pid == 0) {
    // The child: its folder, its capture files, the file-size limit (a full disk), then paa.
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int out = ::open(c.out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(c.err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_RDONLY);
    if (out < 0 || err < 0 || null < 0) ::_exit(126);
    ::dup2(null, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    if (options.file_size_limit > 0) {
      ::signal(SIGXFSZ, SIG_IGN);  // kept across exec: writes fail with EFBIG instead
      struct rlimit limit;
      limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(options.file_size_limit);
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ::execv(program.c_str(), cargs.data());
    ::_exit(127);
  }
  return c;
}

namespace {

RunResult collect(Child& c, int status) {
  RunResult r;
  r.seconds = now_seconds() - c.start;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = read_text(c.out_file);
  r.err = read_text(c.err_file);
  std::error_code ec;
  fs::remove(c.out_file, ec);
  fs::remove(c.err_file, ec);
  c.pid = -1;
  return r;
}

}  // namespace

RunResult finish(Child& c, double timeout) {
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(c.pid, &status, WNOHANG);
    if (done == c.pid) return collect(c, status);
    if (now_seconds() - c.start > timeout) {
      ::kill(c.pid, SIGKILL);
      ::waitpid(c.pid, &status, 0);
      RunResult r = collect(c, status);
      r.timed_out = true;
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

RunResult kill9(Child& c) {
  int status = 0;
  ::kill(c.pid, SIGKILL);
  ::waitpid(c.pid, &status, 0);
  return collect(c, status);
}

RunResult run_paa(const std::string& paa, const std::vector<std::string>& args, const fs::path& cwd,
                  const fs::path& capture_dir, const RunOptions& options) {
  Child c = spawn_paa(paa, args, cwd, capture_dir, options);
  return finish(c, options.timeout);
}

Snapshot snapshot(const fs::path& root) {
  Snapshot s;
  std::error_code ec;
  if (!fs::exists(root, ec)) return s;
  for (auto it = fs::recursive_directory_iterator(root, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string rel = fs::relative(it->path(), root, ec).string();
    if (it->is_directory(ec)) {
      s[rel + "/"] = "";
      continue;
    }
    const auto size = it->is_regular_file(ec) ? it->file_size(ec) : 0;
    const auto time = fs::last_write_time(it->path(), ec).time_since_epoch().count();
    std::string print = std::to_string(size) + "@" + std::to_string(time);
    if (size < (1u << 20)) print += "#" + fnv(read_text(it->path()));
    s[rel] = print;
  }
  return s;
}

std::vector<std::string> changed(const Snapshot& before, const Snapshot& after) {
  std::vector<std::string> out;
  for (const auto& [path, print] : before) {
    auto it = after.find(path);
    if (it == after.end() || it->second != print) out.push_back(path);
  }
  for (const auto& [path, print] : after)
    if (!before.count(path)) out.push_back(path);
  return out;
}

}  // namespace paa::robustness
