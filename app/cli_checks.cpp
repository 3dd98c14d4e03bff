// cli_checks.cpp: the shared flag rules (cli_checks.h).
#include "app/cli_checks.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/text.h"

namespace paa {

namespace {

bool parse_integer(const std::string& text, long long* value) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, *value);
  return ec == std::errc() && ptr == last && !text.empty();
}

}  // namespace

CLI::Validator rtol_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::optional<double> v = parse_finite_number(text);
        if (!v || !(*v >= 1e-14 && *v <= 1e-2)) {
          return text + ": must be a finite number in [1e-14, 1e-2] (a relative tolerance)";
        }
        return "";
      },
      "in [1e-14, 1e-2]");
}

CLI::Validator threads_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        long long n = 0;
        if (!parse_integer(text, &n) || n < 1 || n > 1024) {
          return text + ": must be an integer in [1, 1024] (leave the flag out for every core)";
        }
        return "";
      },
      "in [1, 1024]");
}

CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || text[0] == '-' || text[0] == '+' || ec != std::errc() ||
            ptr != text.data() + text.size()) {
          return text + ": must be an integer in [0, 18446744073709551615] without a sign";
        }
        return "";
      },
      "unsigned integer");
}

CLI::Validator count_check(long long min, long long max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        long long n = 0;
        if (!parse_integer(text, &n) || n < min || n > max) {
          return text + ": must be an integer in [" + std::to_string(min) + ", " +
                 std::to_string(max) + "]";
        }
        return "";
      },
      "in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
}

CLI::Validator non_negative_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::optional<double> v = parse_finite_number(text);
        if (!v || !(*v >= 0)) return text + ": must be a finite number >= 0";
        return "";
      },
      ">= 0");
}

int& command_exit_code() {
  static int code = 0;
  return code;
}

void add_set_option(CLI::App* command, std::vector<std::string>* sets, const std::string& what) {
  command
      ->add_option("--set", *sets,
                   "table.key=value: replaces (or adds) one value of the " + what +
                       " before it is read, under the same rules (repeatable; e.g. --set "
                       "device.friction=20); recorded in the report's provenance")
      ->expected(1)  // one value per --set, so a positional argument after it stays one
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

}  // namespace paa
