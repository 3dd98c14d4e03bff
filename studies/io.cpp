#include "studies/io.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace paa {

namespace fs = std::filesystem;

void make_directories(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create folder: " + ec.message());
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const fs::path target(path);
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path tmp =
      parent / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write (" + tmp.string() + ")");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(path + ": write failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot rename into place: " + ec.message());
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string format_number(double value) {
  if (!std::isfinite(value)) throw std::logic_error("format_number: non-finite value");
  char buf[64];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

namespace {
std::string csv_cell(const std::string& cell) {
  if (cell.find_first_of(",\"\n\r") == std::string::npos) return cell;
  std::string out = "\"";
  for (char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}
std::string csv_line(const std::vector<std::string>& cells) {
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ',';
    line += csv_cell(cells[i]);
  }
  return line + "\n";
}
}  // namespace

void CsvTable::add_row(std::vector<std::string> cells) {
  if (cells.size() != header_.size())
    throw std::logic_error("CsvTable: row has " + std::to_string(cells.size()) + " cells, header " +
                           std::to_string(header_.size()));
  rows_.push_back(std::move(cells));
}

std::string CsvTable::str() const {
  std::string out = csv_line(header_);
  for (const auto& r : rows_) out += csv_line(r);
  return out;
}

void MarkdownTable::add_row(std::vector<std::string> cells) {
  if (cells.size() != header_.size()) throw std::logic_error("MarkdownTable: wrong row width");
  rows_.push_back(std::move(cells));
}

std::string MarkdownTable::str() const {
  std::string out = "|";
  for (const auto& h : header_) out += " " + h + " |";
  out += "\n|";
  for (size_t i = 0; i < header_.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& r : rows_) {
    out += "|";
    for (const auto& c : r) out += " " + c + " |";
    out += "\n";
  }
  return out;
}

bool run_gnuplot(const std::string& dir, const std::string& name, const std::string& script,
                 std::string* error) {
  const std::string script_path = (fs::path(dir) / (name + ".gp")).string();
  write_file_atomic(script_path, script);
  const std::string cmd = "cd '" + dir + "' && gnuplot '" + name + ".gp' 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) {
    if (error) *error = "cannot start gnuplot";
    return false;
  }
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  const int rc = ::pclose(pipe);
  if (rc != 0) {
    if (error) *error = "gnuplot failed on " + script_path + ": " + output;
    return false;
  }
  return true;
}

namespace {
std::mutex progress_mutex;
double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

Progress::Progress(std::string label, long total)
    : label_(std::move(label)), total_(total), tty_(::isatty(2)), start_(now_seconds()) {}

void Progress::advance(long count) {
  std::lock_guard<std::mutex> lock(progress_mutex);
  done_ += count;
  const int percent = total_ > 0 ? static_cast<int>(100 * done_ / total_) : 100;
  const int step = tty_ ? 1 : 10;
  if (percent / step == last_percent_ / step && done_ != total_) return;
  last_percent_ = percent;
  const double elapsed = now_seconds() - start_;
  std::fprintf(stderr, "%s%s: %ld/%ld (%d%%) %.1f s%s", tty_ ? "\r" : "", label_.c_str(), done_,
               total_, percent, elapsed, tty_ ? "" : "\n");
  std::fflush(stderr);
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(progress_mutex);
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace paa
