// io_test.cpp: app/io.h write_file_atomic's error messages (issue 8 section 6: "cannot rename
// into place: Success", the rename's error code overwritten by the cleanup).
#include "app/io.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

namespace paa {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("paa_io_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A rename that fails (the target is a non-empty folder) names the file and the system's
// reason, not "Success", and leaves no temporary file behind.
TEST(WriteFileAtomic, AFailedRenameNamesTheFileAndItsReasonAndLeavesNoTemporary) {
  const fs::path d = fresh_dir("rename");
  fs::create_directories(d / "out.csv" / "inside");
  std::string message;
  try {
    write_file_atomic((d / "out.csv").string(), "a,b\n");
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find((d / "out.csv").string() + ": cannot rename into place: "),
            std::string::npos)
      << message;
  EXPECT_EQ(message.find("Success"), std::string::npos) << message;
  const std::string reason = message.substr(message.rfind(": ") + 2);
  EXPECT_FALSE(reason.empty()) << message;
  int files = 0;
  for (const auto& e : fs::directory_iterator(d)) files += e.is_regular_file();
  EXPECT_EQ(files, 0) << "a temporary file was left";
  fs::remove_all(d);
}

// A file that cannot be created (its folder is missing) names the file and the reason.
TEST(WriteFileAtomic, AnUncreatableFileIsNamedWithItsReason) {
  const fs::path d = fresh_dir("create");
  const std::string path = (d / "missing" / "x.csv").string();
  try {
    write_file_atomic(path, "x");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot write: No such file or directory");
  }
  fs::remove_all(d);
}

// A heartbeat beats while it lives, and not after: the destructor stops it without waiting
// out an interval (a 10 s interval ends at once here).
TEST(Heartbeat, BeatsWhileItLivesAndStopsAtOnce) {
  std::atomic<int> beats{0};
  {
    const Heartbeat h(0.01, [&] { ++beats; });
    for (int i = 0; i < 500 && beats < 3; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const int at_end = beats;
  EXPECT_GE(at_end, 3);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(beats, at_end);
  const auto t0 = std::chrono::steady_clock::now();
  {
    const Heartbeat slow(10.0, [&] { ++beats; });
  }
  EXPECT_EQ(beats, at_end);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

}  // namespace
}  // namespace paa
