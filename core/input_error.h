// input_error.h: the one exception type of bad user input (the second of the suite's three kinds
// of error, README "Errors"). Every reader (config, recording, study, problem and sweep-part
// files, command-line values, a job's spec) throws an InputError whose message names where the
// input is (the file, and the line and column or the [table] key, or the flag) and the rule it
// breaks, e.g.
//   "a.toml:12:12: [initial] pressure = 5: must be >= 1000 Pa (...); was it given in bar?"
// It is thrown before any work or write (a job checks its whole spec first), so a caller that
// catches it knows that nothing happened. A numerical outcome is never an InputError: it is a
// status in the result (core/figures.h Status, the jobs' statuses).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace paa {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  // "<where>: <rule>", the form of every message.
  InputError(std::string_view where, std::string_view rule)
      : std::runtime_error(std::string(where) + ": " + std::string(rule)) {}
};

}  // namespace paa
