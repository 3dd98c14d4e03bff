// robustness_report: runs the whole bad-input catalogue (tests/robustness/catalogue.h) on a
// built `paa` and writes the table of what each class got: results/robustness.md.
//
//   ./build/robustness_report --paa ./build/paa --write results/robustness.md
//
// The table is computed by running the cases (the same ones the bad-input suite asserts), not
// held: classes, inputs per class, how many were refused by name, warned, ran with a status,
// ran, hung or crashed, and every case that did not get what the catalogue says.
#include <fmt/format.h>

#include <cstdio>
#include <map>
#include <string>

#include "app/io.h"
#include "tests/robustness/catalogue.h"

using namespace paa::robustness;

int main(int argc, char** argv) {
  std::string paa = paa_binary(), out;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--paa")
      paa = argv[i + 1];
    else if (flag == "--write")
      out = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: robustness_report [--paa PATH] [--write FILE]\n");
      return 1;
    }
  }
  const fs::path work =
      fs::temp_directory_path() / ("paa_robustness_report_" + std::to_string(::getpid()));
  fs::create_directories(work);
  struct Row {
    int inputs = 0, passed = 0;
    std::map<Outcome, int> outcomes;
    double seconds = 0;
    std::string example;
    std::vector<std::string> failures;
  };
  std::map<std::string, Row> rows;
  const std::vector<std::string> classes = case_classes();
  int total = 0, passed = 0;
  for (const Case& c : catalogue()) {
    const CaseResult r = run_case(c, paa, work);
    Row& row = rows[c.cls];
    ++row.inputs;
    ++total;
    row.passed += r.passed;
    passed += r.passed;
    ++row.outcomes[r.outcome];
    row.seconds += r.seconds;
    if (row.example.empty() && r.outcome == Outcome::kRefused && !r.message.empty())
      row.example = r.message;
    if (!r.passed) row.failures.push_back(c.name + ": " + r.failure);
    std::fprintf(stderr, "%s %s / %s (%s)\n", r.passed ? "ok  " : "FAIL", c.cls.c_str(),
                 c.name.c_str(), outcome_name(r.outcome));
  }
  fs::remove_all(work);

  std::string md = "# Robustness: bad input, odd names, killed and concurrent runs, full disk\n\n";
  md += fmt::format(
      "Regenerate: `./build/robustness_report --paa ./build/paa --write results/robustness.md` "
      "(the catalogue of tests/robustness/catalogue.cpp, which the bad-input suite "
      "`robustness_tests` also asserts). Each input runs the built `paa` in a fresh sandbox "
      "folder; it passes when it gets the exit code, the message (file, key, line, rule) and "
      "the effect on the files the catalogue says: a refusal writes nothing at all, a run "
      "changes only its output folder, an older good result survives a failed or killed run "
      "byte for byte.\n\n**{} inputs in {} classes, {} got what the catalogue says.**\n\n",
      total, classes.size(), passed);
  md +=
      "| class | inputs | refused by name | warned | status (exit 2 or 3) | ran | hang | crash | "
      "as expected | time [s] |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& cls : classes) {
    Row& r = rows[cls];
    auto n = [&](Outcome o) { return r.outcomes.count(o) ? r.outcomes[o] : 0; };
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.1f} |\n", cls, r.inputs,
                      n(Outcome::kRefused), n(Outcome::kWarned), n(Outcome::kStatus),
                      n(Outcome::kOk), n(Outcome::kHang), n(Outcome::kCrash), r.passed, r.seconds);
  }
  md +=
      "\n\"ran\" includes the runs a case kills on purpose (killed runs) and the runs of the "
      "odd-name, CRLF/BOM and extreme-value classes that are physical and must simply work. "
      "Time: wall time of the class on this machine (2 cores shared).\n\n## A message of each "
      "class\n\n";
  for (const std::string& cls : classes) {
    if (!rows[cls].example.empty()) md += "- " + cls + ": `" + rows[cls].example + "`\n";
  }
  md += "\n## Cases that did not get what the catalogue says\n\n";
  bool any = false;
  for (const std::string& cls : classes) {
    for (const std::string& f : rows[cls].failures) {
      md += "- " + cls + " / " + f + "\n";
      any = true;
    }
  }
  if (!any) md += "None.\n";
  if (out.empty()) {
    std::fputs(md.c_str(), stdout);
  } else {
    paa::write_file_atomic(out, md);
    std::fprintf(stderr, "wrote %s: %d of %d as expected\n", out.c_str(), passed, total);
  }
  return passed == total ? 0 : 2;
}
