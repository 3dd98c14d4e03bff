// output_folder.h: one run's output folder, locked and written all at once.
//
// Contract:
// - Lock: the constructor creates DIR (and its parents) and takes an exclusive flock on
//   DIR/.paa-lock, in which it writes who holds it (pid and command line). A second run on the
//   same folder is refused at once with OutputFolderError naming the holder ("... is in use by
//   another run: pid 4242: paa sweep a.toml --out x"). The kernel drops the lock when the holder
//   ends in any way (kill -9 included), so a lock is never stale.
// - Staging: every new file of the run is written under DIR/.paa-staging-PID/ (path() and
//   write()); nothing in DIR itself changes until commit(). A run that throws, or is killed,
//   leaves the folder's previous contents exactly as they were (the next run that takes the
//   lock removes the staging folders left by killed runs).
// - Commit: moves every staged file into place (one rename each: each file whole, a reader sees
//   the old or the new file), then removes the files the previous run of the same command
//   wrote that this run did not (they are listed in DIR/.paa-outputs-COMMAND, rewritten by each
//   commit), e.g. the plots of recordings that are not in this diagnosis. Files of other
//   commands and files the suite did not write are never touched.
// - Problems with the folder (not creatable, not writable, a file in the way) are found by the
//   constructor, before any work.
// Assumed: DIR and its staging folder are on one file system (the staging folder is inside
// DIR), so a commit is renames only; a crash in the middle of a commit (a few renames) can leave
// some files new and some old, each of them whole.
#pragma once

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace paa {

class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A message with every staging folder of this process replaced by its output folder, so that a
// write error names the file the user will look for ("out/summary.json", not
// "out/.paa-staging-4242/summary.json"). main() passes every error through it.
std::string with_final_names(const std::string& message);

// The command line of this process, as the lock file names it (set once by main()).
void set_run_description(const std::string& command_line);
const std::string& run_description();

class OutputFolder {
 public:
  // `command` names the outputs (e.g. "simulate"); `dir` the folder (created when absent).
  // Throws OutputFolderError naming the folder and the reason, or the run that holds it.
  OutputFolder(const std::string& dir, const std::string& command);
  // Not committed: the staging folder is removed, DIR is as it was (a DIR this run created is
  // removed again, with the parents it created, when nothing else was put into them).
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& dir() const { return dir_; }
  // The staging folder: write every new file of the run under it (plots included).
  const std::string& staging() const { return staging_; }
  // The staged path of a file named relative to DIR ("traces/a_F.csv"); creates its folder.
  std::string path(const std::string& relative) const;
  // The final path of a file named relative to DIR (for messages and links).
  std::string final_path(const std::string& relative) const;
  // write_file_atomic into the staging folder.
  void write(const std::string& relative, const std::string& content) const;
  // Moves the staged files into DIR and removes this command's stale files (see above).
  // Throws std::runtime_error naming the file that could not be moved.
  void commit();
  bool committed() const { return committed_; }
  // The files the last commit moved in, relative to DIR.
  const std::set<std::string>& written() const { return written_; }

 private:
  std::string dir_, command_, staging_;
  int lock_fd_ = -1;
  bool committed_ = false;
  std::vector<std::string> created_;  // the folders the constructor created, DIR first
  std::set<std::string> written_;
};

}  // namespace paa
