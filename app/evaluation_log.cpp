// evaluation_log.cpp: the evaluation log of `paa optimize` and its resume (evaluation_log.h).
#include "app/evaluation_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "app/io.h"
#include "core/check.h"
#include "core/distributed.h"
#include "core/input_error.h"
#include "core/text.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

constexpr int kNumCells = 11 + kNumDesignVariables + 5;

}  // namespace

std::string evaluation_log_header() {
  std::vector<std::string> h = {"run",
                                "evaluation [-]",
                                "stage",
                                "objective [-]",
                                "violation [-]",
                                "feasible [-]",
                                "mean_absorbed [-]",
                                "min_margin_stroke [-]",
                                "min_margin_deceleration [-]",
                                "min_margin_pressure [-]",
                                "min_margin_switches [-]"};
  for (int i = 0; i < kNumDesignVariables; ++i)
    h.push_back(std::string(design_variable_name(i)) + " [" + design_variable_unit(i) + "]");
  for (const char* c : {"simulations [-]", "too_many_switches [-]", "failures [-]", "best [-]"})
    h.push_back(c);
  h.push_back("speeds");
  return csv_line(h);
}

std::string evaluation_log_line(const std::string& run, const EvaluationRecord& r) {
  const DesignEvaluation& e = r.evaluation;
  std::array<double, 4> m = {1e300, 1e300, 1e300, 1e300};
  std::string speeds;
  for (const SpeedEvaluation& s : e.speeds) {
    m[0] = std::min(m[0], s.margin_stroke);
    m[1] = std::min(m[1], s.margin_deceleration);
    m[2] = std::min(m[2], s.margin_pressure);
    m[3] = std::min(m[3], s.margin_switches);
    speeds += (speeds.empty() ? "" : ";") + speed_evaluation_text(s, r.best);
  }
  std::vector<std::string> c = {run,
                                std::to_string(r.number),
                                r.stage,
                                format_number(e.objective),
                                format_number(e.violation),
                                e.feasible ? "1" : "0",
                                format_number(e.mean_absorbed)};
  for (double v : m) c.push_back(format_number(v));
  for (double v : r.point) c.push_back(format_number(v));
  c.push_back(std::to_string(r.simulations));
  c.push_back(std::to_string(r.too_many_switches));
  c.push_back(std::to_string(r.failures));
  c.push_back(r.best ? "1" : "0");
  c.push_back(speeds);
  return csv_line(c);
}

bool read_evaluation_log_line(std::string_view line, std::string* run, EvaluationRecord* r,
                              std::string* why) {
  std::vector<std::string> c;
  if (!split_csv_line(line, &c)) {
    *why = "not a CSV line";
    return false;
  }
  if (static_cast<int>(c.size()) != kNumCells) {
    *why = fmt::format("{} cells, the log's lines have {}", c.size(), kNumCells);
    return false;
  }
  *run = c[0];
  r->stage = c[2];
  DesignEvaluation& e = r->evaluation;
  bool ok = read_long_field(c[1], 1, std::numeric_limits<long>::max(), &r->number) &&
            read_double_field(c[3], &e.objective) && read_double_field(c[4], &e.violation) &&
            read_flag_field(c[5], &e.feasible) && read_double_field(c[6], &e.mean_absorbed);
  for (int i = 0; i < kNumDesignVariables && ok; ++i)
    ok = read_double_field(c[11 + i], &r->point[i]);
  const int k = 11 + kNumDesignVariables;
  ok = ok && read_long_field(c[k], 0, std::numeric_limits<long>::max(), &r->simulations) &&
       read_long_field(c[k + 1], 0, std::numeric_limits<long>::max(), &r->too_many_switches) &&
       read_long_field(c[k + 2], 0, std::numeric_limits<long>::max(), &r->failures) &&
       read_flag_field(c[k + 3], &r->best);
  if (!ok) {
    *why = "a cell that does not read";
    return false;
  }
  e.speeds.clear();
  if (!c[k + 4].empty()) {
    for (std::string_view s : split_fields(c[k + 4], ';')) {
      SpeedEvaluation se;
      if (!read_speed_evaluation(s, r->best, &se)) {
        *why = "a speed's fields that do not read";
        return false;
      }
      e.speeds.push_back(se);
    }
  }
  return true;
}

EvaluationJournal::EvaluationJournal(const std::string& dir, const std::string& key, bool restart)
    : dir_(dir),
      path_((fs::path(dir) / kEvaluationLogName).string()),
      key_path_((fs::path(dir) / kEvaluationKeyName).string()) {
  summary_.log = path_;
  std::error_code ec;
  const bool have_log = fs::exists(path_, ec);
  if (have_log && !restart) {
    const std::string held =
        fs::exists(key_path_, ec) ? read_file(key_path_) : std::string("(no key file)\n");
    if (held != key + "\n") {
      throw InputError(
          path_,
          fmt::format(
              "the log of an interrupted run of another problem (key {}, this run's {}): a run "
              "resumes only with the same problem file, --set options, stage options (--seed, "
              "--evaluations, --adaptive-evaluations, --global, --samples, --robust-rounds, "
              "--no-compare-global, --no-bound, --bound-intervals, --no-ideal) and program; rerun "
              "with --restart to discard it and start afresh",
              held.substr(0, held.find('\n')), key));
    }
    const std::string text = read_file(path_);
    const std::string header = evaluation_log_header();
    if (text.compare(0, header.size(), header) != 0) {
      throw InputError(path_,
                       "its header is not the evaluation log's (another format): rerun "
                       "with --restart to discard it and start afresh");
    }
    summary_.resumed = true;
    header_end_ = header.size();
    size_t at = header.size();
    long line_no = 1;
    while (at < text.size()) {
      ++line_no;
      const size_t nl = text.find('\n', at);
      if (nl == std::string::npos) {
        summary_.notes.push_back(fmt::format(
            "{} line {}: the last line is cut (no newline: the run was killed while writing "
            "it): ignored, that evaluation is simulated again",
            path_, line_no));
        break;
      }
      Logged l;
      std::string why;
      if (!read_evaluation_log_line(std::string_view(text).substr(at, nl - at), &l.run, &l.record,
                                    &why)) {
        summary_.notes.push_back(
            fmt::format("{} line {}: does not read ({}): ignored with the {} lines after it, those "
                        "evaluations are simulated again",
                        path_, line_no, why, std::count(text.begin() + nl, text.end(), '\n')));
        break;
      }
      l.line = line_no;
      l.end = nl + 1;
      logged_.push_back(std::move(l));
      at = nl + 1;
    }
    summary_.logged = static_cast<long>(logged_.size());
    replaying_ = !logged_.empty();
    summary_.notes.push_back(
        fmt::format("resuming from {}: {} evaluations logged", path_, summary_.logged));
    return;
  }
  // A fresh log: the key first (a log is never without its key), then the header.
  write_file_atomic(key_path_, key + "\n");
  out_.open(path_, std::ios::trunc);
  if (!out_) throw std::runtime_error(path_ + ": cannot be written");
  out_ << evaluation_log_header() << std::flush;
  if (!out_) throw std::runtime_error(path_ + ": write failed");
  appending_ = true;
}

void EvaluationJournal::say(const std::string& text) {
  summary_.notes.push_back(text);
  if (note_) note_(text);
}

void EvaluationJournal::start_appending() {
  if (appending_) return;
  if (replaying_) {
    replaying_ = false;
    if (next_ < logged_.size()) {
      summary_.diverged = true;
    }
  }
  const uintmax_t end = next_ == 0 ? header_end_ : logged_[next_ - 1].end;
  std::error_code ec;
  fs::resize_file(path_, end, ec);
  if (ec)
    throw std::runtime_error(path_ +
                             ": cannot be cut after the evaluations taken: " + ec.message());
  out_.open(path_, std::ios::app);
  if (!out_) throw std::runtime_error(path_ + ": cannot be written");
  appending_ = true;
}

bool EvaluationJournal::replay(const std::string& run, const EvaluationRecord& request,
                               const std::vector<int>& free, EvaluationRecord* out) {
  if (!replaying_) return false;
  if (next_ >= logged_.size()) {
    replaying_ = false;
    say(
        fmt::format("{}: all {} logged evaluations taken ({} simulations saved); simulating "
                    "from {} evaluation {}",
                    path_, summary_.replayed, summary_.simulations_saved, run, request.number));
    return false;
  }
  const Logged& l = logged_[next_];
  bool same = l.run == run && l.record.number == request.number && l.record.stage == request.stage;
  for (int i : free) {
    same = same &&
           std::bit_cast<uint64_t>(l.record.point[i]) == std::bit_cast<uint64_t>(request.point[i]);
  }
  if (!same) {
    replaying_ = false;
    summary_.diverged = true;
    say(fmt::format(
        "{} line {}: the log's next evaluation is \"{}\" {} ({}), the run's is \"{}\" "
        "{} ({}){}: the run diverged from the log; the {} logged evaluations from "
        "here are discarded and simulated again ({} taken, {} simulations saved)",
        path_, l.line, l.run, l.record.number, l.record.stage, run, request.number, request.stage,
        l.run == run && l.record.number == request.number ? " with another design" : "",
        logged_.size() - next_, summary_.replayed, summary_.simulations_saved));
    return false;
  }
  *out = l.record;
  ++next_;
  ++summary_.replayed;
  summary_.simulations_saved += l.record.simulations;
  return true;
}

void EvaluationJournal::rejected(const std::string& run, const EvaluationRecord& request,
                                 const std::string& why) {
  PAA_CHECK(next_ > 0, "rejected() follows a replay()");
  --next_;
  --summary_.replayed;
  summary_.simulations_saved -= logged_[next_].record.simulations;
  replaying_ = false;
  summary_.diverged = true;
  say(
      fmt::format("{} line {}: the optimiser refused the logged evaluation \"{}\" {} ({}): the "
                  "run diverged from the log; the rest of it is discarded and simulated again",
                  path_, logged_[next_].line, run, request.number, why));
}

void EvaluationJournal::append(const std::string& run, const EvaluationRecord& record) {
  start_appending();
  out_ << evaluation_log_line(run, record) << std::flush;
  if (!out_) throw std::runtime_error(path_ + ": write failed");
}

void EvaluationJournal::finish() {
  start_appending();
  out_.close();
  if (!out_) throw std::runtime_error(path_ + ": write failed");
  const std::string final_path = (fs::path(dir_) / kEvaluationLogFinalName).string();
  if (std::rename(path_.c_str(), final_path.c_str()) != 0) {
    throw std::runtime_error(path_ + ": cannot be renamed to " + final_path);
  }
  std::error_code ec;
  fs::remove(key_path_, ec);
}

void RankJournal::append(const std::string& run, const EvaluationRecord& record) {
  if (journal_) journal_->append(run, record);
}

bool RankJournal::replay(const std::string& run, const EvaluationRecord& request,
                         const std::vector<int>& free_variables, EvaluationRecord* out) {
  if (!replaying_) return false;
  // Rank 0's answer: "0" (simulate it) or "1" and the record's log line.
  std::string answer = "0";
  if (journal_ && journal_->replay(run, request, free_variables, out))
    answer = "1" + evaluation_log_line(run, *out);
  broadcast_text(&answer);
  if (answer[0] == '0') {
    replaying_ = false;
    return false;
  }
  if (journal_) return true;
  std::string logged_run, why;
  std::string_view line(answer);
  line.remove_prefix(1);
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  PAA_CHECK(read_evaluation_log_line(line, &logged_run, out, &why),
            "rank 0's replayed evaluation does not read: " + why);
  return true;
}

void RankJournal::rejected(const std::string& run, const EvaluationRecord& request,
                           const std::string& why) {
  if (journal_) journal_->rejected(run, request, why);
}

}  // namespace paa
