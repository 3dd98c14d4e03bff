// output_folder_test.cpp: the lock, the staging and the commit of an output folder
// (app/output_folder.h).
#include "app/output_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>

#include "app/io.h"
#include "tests/test_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir() { return testing::fresh_dir() / "out"; }  // not made yet

// The visible files (not the suite's own dot files), relative.
std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel.rfind(".paa-", 0) == 0) continue;
    out.insert(rel + (e.is_directory() ? "/" : ""));
  }
  return out;
}

TEST(OutputFolder, NothingChangesBeforeTheCommitAndAnAbandonedRunLeavesNoTrace) {
  const fs::path dir = fresh_dir();
  {
    OutputFolder f(dir.string(), "test");
    f.write("old.csv", "old\n");
    f.commit();
  }
  {
    OutputFolder f(dir.string(), "test");
    f.write("old.csv", "new\n");
    f.write("sub/new.csv", "new\n");
    EXPECT_EQ(read_file((dir / "old.csv").string()), "old\n");
    EXPECT_EQ(listing(dir), std::set<std::string>{"old.csv"});
  }  // not committed: as if it never ran
  EXPECT_EQ(read_file((dir / "old.csv").string()), "old\n");
  EXPECT_EQ(listing(dir), std::set<std::string>{"old.csv"});
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().rfind(".paa-staging", 0), std::string::npos);
}

// A run that fails into a folder it created (with parents) leaves no folder and no lock file;
// a folder that existed, or one a file was put into meanwhile, stays.
TEST(OutputFolder, AnAbandonedRunRemovesTheFoldersItCreated) {
  const fs::path base = fresh_dir();
  const fs::path dir = base / "a" / "b";
  {
    OutputFolder f(dir.string(), "test");
    f.write("x.csv", "x\n");
    EXPECT_TRUE(fs::exists(dir / ".paa-lock"));
  }
  EXPECT_FALSE(fs::exists(base));
  fs::create_directories(base);
  {
    OutputFolder f(dir.string(), "test");
    std::ofstream(base / "someone_elses.txt") << "kept\n";
  }
  EXPECT_FALSE(fs::exists(base / "a"));
  EXPECT_TRUE(fs::exists(base / "someone_elses.txt"));
  {
    OutputFolder f(dir.string(), "test");
    f.write("x.csv", "x\n");
    f.commit();
  }
  EXPECT_TRUE(fs::exists(dir / "x.csv"));
}

TEST(OutputFolder, CommitRemovesOnlyThisCommandsStaleFiles) {
  const fs::path dir = fresh_dir();
  {
    OutputFolder f(dir.string(), "diagnose");
    f.write("report.md", "four\n");
    f.write("a.png", "a");
    f.write("traces/a_F.csv", "a");
    f.write("traces/b_F.csv", "b");
    f.commit();
  }
  {
    OutputFolder other(dir.string(), "simulate");
    other.write("summary.json", "{}\n");
    other.commit();
  }
  std::ofstream(dir / "notes.txt") << "the user's own file\n";
  {
    OutputFolder f(dir.string(), "diagnose");
    f.write("report.md", "one\n");
    f.write("traces/b_F.csv", "b2");
    f.commit();
    EXPECT_EQ(f.written(), (std::set<std::string>{"report.md", "traces/b_F.csv"}));
  }
  EXPECT_EQ(listing(dir), (std::set<std::string>{"notes.txt", "report.md", "summary.json",
                                                 "traces/", "traces/b_F.csv"}));
  EXPECT_EQ(read_file((dir / "report.md").string()), "one\n");
  {
    OutputFolder f(dir.string(), "diagnose");
    f.write("report.md", "none\n");
    f.commit();
  }
  EXPECT_FALSE(fs::exists(dir / "traces")) << "an emptied folder of the command goes too";
}

TEST(OutputFolder, ASecondRunIsRefusedNamingTheHolder) {
  const fs::path dir = fresh_dir();
  set_run_description("paa sweep first.toml --out x");
  auto first = std::make_unique<OutputFolder>(dir.string(), "sweep");
  std::string message;
  try {
    OutputFolder second(dir.string(), "sweep");
  } catch (const OutputFolderError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("in use by another run"), std::string::npos) << message;
  EXPECT_NE(message.find("pid " + std::to_string(::getpid())), std::string::npos) << message;
  EXPECT_NE(message.find("paa sweep first.toml --out x"), std::string::npos) << message;
  first.reset();  // released: the next run gets it
  EXPECT_NO_THROW(OutputFolder(dir.string(), "sweep"));
}

TEST(OutputFolder, FolderProblemsAreFoundBeforeAnyWork) {
  const fs::path dir = fresh_dir();
  fs::create_directories(dir);
  std::ofstream(dir / "file") << "x";
  std::string message;
  try {
    OutputFolder f((dir / "file").string(), "simulate");
  } catch (const OutputFolderError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("exists and is not a folder"), std::string::npos) << message;
  try {
    OutputFolder f((dir / "file" / "below").string(), "simulate");
    message.clear();
  } catch (const OutputFolderError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("cannot create the output folder"), std::string::npos) << message;
}

TEST(OutputFolder, ErrorsNameTheFinalFileNotTheStagedOne) {
  const fs::path dir = fresh_dir();
  OutputFolder f(dir.string(), "simulate");
  const std::string staged = f.path("summary.json");
  EXPECT_EQ(with_final_names(staged + ": cannot write: No space left on device"),
            (dir / "summary.json").string() + ": cannot write: No space left on device");
}

}  // namespace
}  // namespace paa
