// layering_test.cpp: the jobs (studies/) compute; what writes files, draws plots, starts
// processes or owns an output folder is the front-end's (app/). Checked on the sources: no file
// of studies/ includes a header of app/ (io.h, plots.h, output_folder.h, process.h,
// cli_checks.h, sweep_parts.h, ...), nor the system headers a writer or a process starter needs,
// nor a JSON library (the writers build the JSON).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// The #include lines of a source file.
std::vector<std::string> includes_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("#include", 0) == 0) out.push_back(line);
  }
  return out;
}

TEST(Layering, NoJobIncludesAWriterAProcessStarterOrJson) {
  const fs::path studies = fs::path(PAA_SOURCE_DIR) / "studies";
  ASSERT_TRUE(fs::is_directory(studies)) << studies;
  // <unistd.h> (write, fork, exec), <spawn.h>, <sys/wait.h>: a process or a raw write;
  // <fstream>: a file written (the study files are read through core/ readers); <nlohmann/...>:
  // JSON, which the writers build from a job's structured result (app/report_json.h, to_json).
  const std::vector<std::string> forbidden = {"\"app/",       "<unistd.h>", "<spawn.h>",
                                              "<sys/wait.h>", "<fstream>",  "<nlohmann/"};
  int files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(studies)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".h" && ext != ".cpp") continue;
    ++files;
    for (const std::string& line : includes_of(e.path())) {
      for (const std::string& f : forbidden) {
        EXPECT_EQ(line.find(f), std::string::npos) << e.path().filename() << ": " << line;
      }
    }
  }
  EXPECT_GT(files, 10);  // the folder was read
}

}  // namespace
