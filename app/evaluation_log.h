// evaluation_log.h: the evaluation log of `paa optimize` (issue 12 item 6): every design
// evaluation of every optimisation run, appended and flushed as it goes, and the resume of an
// interrupted run from it.
//
// Contract:
// - While a run goes, the log is DIR/evaluations.partial.csv beside its key
//   DIR/evaluations.partial.key (studies/optimize.h optimize_log_key). They are the only files
//   of the output folder that change before its commit (app/output_folder.h: the folder's
//   lock guards them; a run that is killed or fails leaves them). finish(), after the commit,
//   renames the log to DIR/evaluations.csv and removes the key.
// - One CSV line per evaluation, in the order they were made (one optimisation run at a time):
//   run label, evaluation, stage, objective, violation, feasible, mean absorbed, the smallest
//   margin of each limit over the speeds, the six design variables, what simulating it counted
//   (simulations, switch-cap hits, failures), best (1: it became its run's or its start's
//   best) and `speeds`: per sampled speed (';' between speeds, ' ' between fields, '_' an
//   undefined figure) the fields of its SpeedEvaluation: every field for a best evaluation
//   (kSpeedFieldsFull), else those the driver's decisions read (kSpeedFieldsDecision:
//   optim/nlopt_driver.h EvaluationRecord::best). Numbers by format_number (the shortest text
//   that reads back to the same double: a replay is bit for bit). SI units; each numeric
//   column's unit in its header.
// - Resume: a log with this run's key is read whole first; the run takes its evaluations in
//   order (replay(): each must be the run's next by run label, number, stage and free design
//   variables bit for bit). The first that is not ends the replay with a note (the run
//   diverged from the log: the rest of the log is discarded, those evaluations are simulated
//   again); new evaluations are appended after the last one taken. A last line without its
//   newline (a kill in the middle of a write) or a line that does not read is ignored with a
//   note, with every line after it. A log with another key (or without a key) is refused with
//   an InputError naming the file and the rule, unless `restart`: the log is then started
//   afresh.
// - Output errors throw std::runtime_error naming the file.
#pragma once

#include <fstream>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "optim/evaluation_text.h"
#include "studies/job_context.h"

namespace paa {

constexpr const char* kEvaluationLogName = "evaluations.partial.csv";
constexpr const char* kEvaluationKeyName = "evaluations.partial.key";
constexpr const char* kEvaluationLogFinalName = "evaluations.csv";
// Fields of a speed in the `speeds` column: kSpeedFieldsFull, kSpeedFieldsDecision
// (optim/evaluation_text.h, the one text of a SpeedEvaluation).

std::string evaluation_log_header();  // with its newline
std::string evaluation_log_line(const std::string& run, const EvaluationRecord& record);
// One line (without its newline) back; false with `why` for a line that does not read. A
// decision-only speed's figures the log does not hold are NaN (never shown: such a record is
// never a result, optim/nlopt_driver.h).
bool read_evaluation_log_line(std::string_view line, std::string* run, EvaluationRecord* record,
                              std::string* why);

// What a resumed run took from the log.
struct ResumeSummary {
  bool resumed = false;        // a log of this key was found and read
  std::string log;             // its path
  long logged = 0;             // evaluations it held (lines that read)
  long replayed = 0;           // of those, taken by the run
  long simulations_saved = 0;  // their simulations (not run again)
  bool diverged = false;       // the run left the log before its end
  std::vector<std::string> notes;
};

class EvaluationJournal : public EvaluationSink {
 public:
  // Opens (or, resuming, reads) the log of folder `dir`. Throws InputError for a log of
  // another key unless `restart`.
  EvaluationJournal(const std::string& dir, const std::string& key, bool restart);
  EvaluationJournal(const EvaluationJournal&) = delete;
  EvaluationJournal& operator=(const EvaluationJournal&) = delete;

  void append(const std::string& run, const EvaluationRecord& record) override;
  bool replay(const std::string& run, const EvaluationRecord& request,
              const std::vector<int>& free_variables, EvaluationRecord* out) override;
  void rejected(const std::string& run, const EvaluationRecord& request,
                const std::string& why) override;

  // Notes from now on go here (before: in summary().notes only).
  void set_note(std::function<void(const std::string&)> note) { note_ = std::move(note); }
  // After the output folder's commit: DIR/evaluations.csv is the log, the key is removed.
  void finish();
  const ResumeSummary& summary() const { return summary_; }

 private:
  struct Logged {
    std::string run;
    EvaluationRecord record;
    long line = 0;      // 1-based line of the file
    uintmax_t end = 0;  // byte offset after its newline
  };
  void say(const std::string& text);
  void start_appending();  // the file cut after the last evaluation taken, opened to append

  std::string dir_, path_, key_path_;
  std::vector<Logged> logged_;
  size_t next_ = 0;           // the next logged evaluation to take
  uintmax_t header_end_ = 0;  // byte offset after the header
  bool replaying_ = false;    // logged evaluations may still be taken
  bool appending_ = false;
  std::ofstream out_;
  ResumeSummary summary_;
  std::function<void(const std::string&)> note_;
};

// The log on MPI (core/distributed.h, more than one rank): rank 0 holds the journal (null on the
// other ranks, which write nothing); every rank asks replay() for the same evaluations in the same
// order (every rank runs the same job), and rank 0's answer goes to every rank (the record as
// the log writes it, read back bit for bit), so that every rank takes the same evaluations from
// the log and simulates the same others. Once rank 0 answers no, the journal takes no more
// (evaluation_log.h: the first evaluation not taken ends the replay), so no rank asks again (a
// fresh run: one question). append() and rejected() act on rank 0 only.
class RankJournal : public EvaluationSink {
 public:
  explicit RankJournal(EvaluationJournal* journal) : journal_(journal) {}
  void append(const std::string& run, const EvaluationRecord& record) override;
  bool replay(const std::string& run, const EvaluationRecord& request,
              const std::vector<int>& free_variables, EvaluationRecord* out) override;
  void rejected(const std::string& run, const EvaluationRecord& request,
                const std::string& why) override;

 private:
  EvaluationJournal* journal_;
  bool replaying_ = true;  // rank 0 has not yet answered no
};

}  // namespace paa
