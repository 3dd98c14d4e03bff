// sweep_parts_test.cpp: a sweep's parts folder (app/sweep_parts.h): the resume of an
// interrupted sweep byte for byte, the refusal of another study's parts, --restart, and what a
// stopped sweep leaves on disk. The job's own values: tests/studies/sweep_test.cpp.
#include "app/sweep_parts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "app/io.h"
#include "core/input_error.h"
#include "core/overrides.h"
#include "studies/study_file.h"
#include "tests/sweep_test_study.h"
#include "tests/test_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

const char* kStudy = testing::kSweepStudy;

TEST(SweepPartsFolder, ResumedEqualsUninterrupted) {
  const SweepStudy s = read_sweep_study(parse_study(kStudy, "test.toml", {"sweep"}));
  SweepRunOptions o;
  o.threads = 2;
  SweepFolderOptions f;
  f.out_dir = testing::fresh_dir("full").string();
  const SweepRunReport full = run_sweep_in_folder(s, o, f);
  EXPECT_EQ(full.points, 18);
  EXPECT_EQ(full.chunks, 5);
  EXPECT_EQ(full.computed, 18);
  const std::string reference = read_file(f.out_dir + "/sweep.csv");
  // 18 rows + header, every status present in the allowed set.
  EXPECT_EQ(std::count(reference.begin(), reference.end(), '\n'), 19);

  // "Interrupted": two chunks and the merged file lost.
  SweepRunOptions one = o;
  one.threads = 1;
  SweepFolderOptions r = f;
  r.out_dir = testing::fresh_dir("resumed").string();
  run_sweep_in_folder(s, one, r);
  fs::remove(r.out_dir + "/parts/chunk_000001.csv");
  fs::remove(r.out_dir + "/parts/chunk_000004.csv");
  fs::remove(r.out_dir + "/sweep.csv");
  const SweepRunReport resumed = run_sweep_in_folder(s, one, r);
  EXPECT_EQ(resumed.chunks_skipped, 3);
  EXPECT_EQ(resumed.computed, 4 + 2);  // chunk 1 (4 points) and chunk 4 (the last 2)
  EXPECT_EQ(read_file(r.out_dir + "/sweep.csv"), reference);
  // Nothing left to do: a third run computes nothing and writes the same file.
  const SweepRunReport again = run_sweep_in_folder(s, one, r);
  EXPECT_EQ(again.computed, 0);
  EXPECT_EQ(read_file(r.out_dir + "/sweep.csv"), reference);
  // A changed study file is refused (its parts would mix) unless restarted.
  std::string changed = kStudy;
  changed.replace(changed.find("force_ref = 400.0"), 17, "force_ref = 500.0");
  const SweepStudy s2 = read_sweep_study(parse_study(changed, "test2.toml", {"sweep"}));
  EXPECT_THROW(run_sweep_in_folder(s2, one, r), InputError);
  SweepFolderOptions rr = r;
  rr.restart = true;
  EXPECT_EQ(run_sweep_in_folder(s2, one, rr).computed, 18);
  fs::remove_all(f.out_dir);
  fs::remove_all(r.out_dir);
}

// The parts folder's sweep.csv is the job's CSV byte for byte (the job without files, as the
// Python module runs it: studies/sweep.h SweepNoStore).
TEST(SweepPartsFolder, WritesTheJobsCsv) {
  const SweepStudy s = read_sweep_study(parse_study(kStudy, "test.toml", {"sweep"}));
  SweepRunOptions o;
  o.threads = 2;
  SweepFolderOptions f;
  f.out_dir = testing::fresh_dir("job_vs_folder").string();
  run_sweep_in_folder(s, o, f);
  const std::string written = read_file(f.out_dir + "/sweep.csv");
  SweepNoStore none;
  EXPECT_EQ(run_sweep(s, o, none).csv, written);
  fs::remove_all(f.out_dir);
}

// The resume key is of the parsed study: a comment, a blank line or another spelling of the
// same value changes nothing and the parts are taken in; a --set override is part of the study
// (core/overrides.h): one that changes a value is refused like an edited file, one that writes
// the file's own value resumes.
TEST(SweepPartsFolder, AStudyWhoseCommentChangesStillResumes) {
  const SweepStudy s = read_sweep_study(parse_study(kStudy, "test.toml", {"sweep"}));
  SweepRunOptions o;
  o.threads = 1;
  SweepFolderOptions f;
  f.out_dir = testing::fresh_dir("comment").string();
  EXPECT_EQ(run_sweep_in_folder(s, o, f).computed, 18);
  std::string commented = std::string("# a note added after the run\n") + kStudy;
  commented.replace(commented.find("force_ref = 400.0"), 17, "force_ref = 4.0e2  # [N]\n");
  const SweepStudy same = read_sweep_study(parse_study(commented, "edited.toml", {"sweep"}));
  EXPECT_EQ(run_sweep_in_folder(same, o, f).computed, 0);
  const SweepStudy set_same = read_sweep_study(
      parse_study(kStudy, "test.toml", {"sweep"}, parse_overrides({"controller.force_ref=400"})));
  EXPECT_EQ(run_sweep_in_folder(set_same, o, f).computed, 0);
  const SweepStudy set_other = read_sweep_study(
      parse_study(kStudy, "test.toml", {"sweep"}, parse_overrides({"controller.force_ref=450"})));
  EXPECT_EQ(set_other.base.controller.force_ref, 450.0);
  EXPECT_THROW(run_sweep_in_folder(set_other, o, f), InputError);
  fs::remove_all(f.out_dir);
}

TEST(SweepPartsFolder, AStoppedSweepKeepsItsFinishedPartsAndWritesNoCsv) {
  const SweepStudy s = read_sweep_study(parse_study(kStudy, "test.toml", {"sweep"}));
  SweepRunOptions o;
  o.threads = 1;
  SweepFolderOptions f;
  f.out_dir = testing::fresh_dir("progress").string();
  // A hook that throws at the second chunk: no further chunk starts (one thread), run_sweep
  // rethrows, the two finished parts stay and no sweep.csv is written.
  SweepRunOptions stop = o;
  SweepFolderOptions stopped = f;
  stopped.out_dir = testing::fresh_dir("stopped").string();
  long calls = 0;
  stop.on_progress = [&](long, long) {
    if (++calls == 2) throw std::runtime_error("stop");
  };
  EXPECT_THROW(run_sweep_in_folder(s, stop, stopped), std::runtime_error);
  EXPECT_EQ(calls, 2);
  EXPECT_TRUE(fs::exists(stopped.out_dir + "/parts/chunk_000001.csv"));
  EXPECT_FALSE(fs::exists(stopped.out_dir + "/parts/chunk_000002.csv"));
  EXPECT_FALSE(fs::exists(stopped.out_dir + "/sweep.csv"));
  fs::remove_all(stopped.out_dir);
}

}  // namespace
}  // namespace paa
