// check.h: the always-on check of a programmer's error (the first of the suite's three kinds
// of error, README "Errors"). PAA_CHECK(condition, message) is on in every build type (NDEBUG
// does not remove it): a condition that fails throws paa::ProgrammerError naming the source
// file, the line, the condition and the message. It guards what the code itself must make
// true (an index in range, a table that covers every enum value, sizes that agree), never user
// input (that is an InputError, input_error.h) or a numerical outcome (a status).
#pragma once

#include <stdexcept>
#include <string>

namespace paa {

// A broken invariant of the code: a bug, not the user's input. Derives from
// std::invalid_argument (a std::logic_error) so that the callers that already treat a bad
// argument from code as a programmer's error keep doing so.
class ProgrammerError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

[[noreturn]] void fail_check(const char* file, int line, const char* condition,
                             const std::string& message);

}  // namespace paa

#define PAA_CHECK(condition, message)                                             \
  do {                                                                            \
    if (!(condition)) ::paa::fail_check(__FILE__, __LINE__, #condition, message); \
  } while (false)
