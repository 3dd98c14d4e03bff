// output_folder.cpp: lock, staging and commit of a run's output folder (output_folder.h).
#include "app/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <utility>
#include <vector>

#include "app/io.h"

namespace paa {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLockFile = ".paa-lock";
constexpr const char* kStagingPrefix = ".paa-staging-";
constexpr const char* kManifestPrefix = ".paa-outputs-";

std::string& description() {
  static std::string text = "paa";
  return text;
}

// A path relative to the output folder that stays inside it.
bool inside(const std::string& relative) {
  if (relative.empty() || relative.front() == '/') return false;
  for (char c : relative)
    if (static_cast<unsigned char>(c) < 0x20) return false;
  for (const fs::path& part : fs::path(relative)) {
    if (part == ".." || part == ".") return false;
  }
  return relative.rfind(".paa-", 0) != 0;
}

std::string read_small(int fd) {
  std::string text;
  char buf[512];
  ssize_t n = 0;
  off_t at = 0;
  while ((n = ::pread(fd, buf, sizeof buf, at)) > 0 && text.size() < 4096) {
    text.append(buf, static_cast<size_t>(n));
    at += n;
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

// Staging folders of this process and their output folders (kept after the OutputFolder is
// gone: main() prints its error after the unwinding).
std::mutex names_mutex;
std::vector<std::pair<std::string, std::string>>& staging_names() {
  static std::vector<std::pair<std::string, std::string>> names;
  return names;
}

}  // namespace

std::string with_final_names(const std::string& message) {
  std::lock_guard<std::mutex> lock(names_mutex);
  std::string out = message;
  for (const auto& [staging, dir] : staging_names()) {
    for (size_t at = out.find(staging); at != std::string::npos; at = out.find(staging, at)) {
      out.replace(at, staging.size(), dir);
      at += dir.size();
    }
  }
  return out;
}

void set_run_description(const std::string& command_line) {
  std::string clean;
  for (char c : command_line) clean += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
  description() = clean;
}

const std::string& run_description() { return description(); }

OutputFolder::OutputFolder(const std::string& dir, const std::string& command)
    : dir_(dir.empty() ? "." : dir), command_(command) {
  for (char c : command_) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
      throw std::logic_error("OutputFolder: command name must be a plain word");
  }
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec)) {
    throw OutputFolderError(dir_ + ": the output folder exists and is not a folder");
  }
  for (fs::path p = fs::absolute(dir_, ec); !ec && !p.empty() && !fs::exists(p, ec);
       p = p.parent_path()) {
    created_.push_back(p.string());
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir_, ec);
  if (ec) throw OutputFolderError(dir_ + ": cannot create the output folder: " + ec.message());
  const std::string lock_path = (fs::path(dir_) / kLockFile).string();
  lock_fd_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) {
    throw OutputFolderError(dir_ + ": cannot write in the output folder (" + lock_path +
                            "): " + std::strerror(errno));
  }
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    std::string holder = e == EWOULDBLOCK ? read_small(lock_fd_) : std::string();
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (e != EWOULDBLOCK) {
      throw OutputFolderError(dir_ + ": cannot lock the output folder (" + lock_path +
                              "): " + std::strerror(e));
    }
    if (holder.empty()) holder = "a run that is starting";
    throw OutputFolderError(dir_ + ": the output folder is in use by another run (" + holder +
                            "); wait for it to end or choose another output folder");
  }
  const std::string who = "pid " + std::to_string(::getpid()) + ": " + run_description() + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 ||
      ::pwrite(lock_fd_, who.data(), who.size(), 0) != static_cast<ssize_t>(who.size())) {
    const int e = errno;
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw OutputFolderError(lock_path + ": cannot write: " + std::strerror(e));
  }
  // Staging folders of runs that were killed: nobody else can hold the lock now.
  for (const fs::directory_entry& entry : fs::directory_iterator(dir_, ec)) {
    if (entry.path().filename().string().rfind(kStagingPrefix, 0) == 0) {
      fs::remove_all(entry.path(), ec);
    }
  }
  staging_ = (fs::path(dir_) / (kStagingPrefix + std::to_string(::getpid()))).string();
  {
    std::lock_guard<std::mutex> lock(names_mutex);
    staging_names().emplace_back(staging_, dir_);
  }
  fs::create_directories(staging_, ec);
  if (ec) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw OutputFolderError(staging_ + ": cannot create the staging folder: " + ec.message());
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
  if (!committed_ && !created_.empty() && lock_fd_ >= 0) {
    // A folder this run created and filled with nothing but its lock: removed, lock first while
    // it is still held. Assumption: a second run that opened the lock file in between finds the
    // folder gone when it stages, and fails naming it (nothing of either run is lost).
    fs::remove(fs::path(dir_) / kLockFile, ec);
    for (const std::string& d : created_) {
      if (!fs::remove(d, ec)) break;  // not empty (or not removable): kept, with its parents
    }
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock
}

std::string OutputFolder::path(const std::string& relative) const {
  if (!inside(relative)) {
    throw std::logic_error("OutputFolder::path: not a plain relative name inside the folder");
  }
  const fs::path p = fs::path(staging_) / relative;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  if (ec) throw std::runtime_error(p.parent_path().string() + ": cannot create: " + ec.message());
  return p.string();
}

std::string OutputFolder::final_path(const std::string& relative) const {
  return (fs::path(dir_) / relative).string();
}

void OutputFolder::write(const std::string& relative, const std::string& content) const {
  write_file_atomic(path(relative), content);
}

void OutputFolder::commit() {
  if (committed_) throw std::logic_error("OutputFolder::commit: committed twice");
  std::error_code ec;
  std::vector<std::string> staged;
  for (auto it = fs::recursive_directory_iterator(staging_, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_regular_file(ec)) {
      const std::string relative = fs::relative(it->path(), staging_, ec).string();
      // Temporary files of writers that failed half-way are not outputs.
      if (fs::path(relative).filename().string().rfind(".paa-", 0) == 0) continue;
      if (relative.find(".tmp") != std::string::npos &&
          fs::path(relative).filename().string().front() == '.')
        continue;
      staged.push_back(relative);
    }
  }
  if (ec) throw std::runtime_error(staging_ + ": cannot list the staged files: " + ec.message());
  for (const std::string& relative : staged) {
    const fs::path target = fs::path(dir_) / relative;
    fs::create_directories(target.parent_path(), ec);
    if (ec) {
      throw std::runtime_error(target.parent_path().string() + ": cannot create: " + ec.message());
    }
    if (fs::is_directory(target, ec)) {
      throw std::runtime_error(target.string() + ": cannot write: a folder is in the way");
    }
    if (::rename((fs::path(staging_) / relative).c_str(), target.c_str()) != 0) {
      throw std::runtime_error(target.string() +
                               ": cannot rename into place: " + std::strerror(errno));
    }
    written_.insert(relative);
  }
  // This command's stale files: listed by its last commit, not written now.
  const fs::path manifest = fs::path(dir_) / (kManifestPrefix + command_);
  if (fs::exists(manifest, ec)) {
    std::istringstream old(read_file(manifest.string()));
    for (std::string line; std::getline(old, line);) {
      if (!inside(line) || written_.count(line)) continue;
      const fs::path stale = fs::path(dir_) / line;
      if (!fs::is_regular_file(stale, ec)) continue;
      fs::remove(stale, ec);
      // Folders this command made that are now empty (traces/ of a smaller set).
      for (fs::path parent = stale.parent_path();
           parent != fs::path(dir_) && fs::path(line).has_parent_path() &&
           fs::is_empty(parent, ec) && !ec;
           parent = parent.parent_path()) {
        fs::remove(parent, ec);
      }
    }
  }
  std::string list;
  for (const std::string& w : written_) list += w + "\n";
  write_file_atomic(manifest.string(), list);
  fs::remove_all(staging_, ec);
  staging_.clear();
  committed_ = true;
}

}  // namespace paa
