#include "core/text.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/check.h"
#include "core/input_error.h"

namespace paa {

std::string format_number(double value) {
  // Inputs are range-checked (core/parameters.h) and undefined figures are left out by the
  // writers, so a non-finite value here is a programmer's error that names itself.
  PAA_CHECK(std::isfinite(value), std::string("format_number: non-finite value (") +
                                      (std::isnan(value) ? "nan"
                                       : value > 0       ? "inf"
                                                         : "-inf") +
                                      "): a writer did not check a figure before formatting it");
  char buf[64];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

namespace {

// `value` printed with a "%.*f" or "%.*e" format of `digits` digits, whatever its length.
std::string printf_number(const char* format, int digits, double value) {
  const int n = std::snprintf(nullptr, 0, format, digits, value);
  std::string out(static_cast<size_t>(std::max(n, 0)) + 1, '\0');
  std::snprintf(out.data(), out.size(), format, digits, value);
  out.pop_back();
  return out;
}

}  // namespace

std::string fixed_decimals(double value, int digits) {
  return printf_number("%.*f", digits, value);
}

std::string scientific_number(double value, int digits) {
  return printf_number("%.*e", digits, value);
}

std::string table_number(double value, int significant) {
  PAA_CHECK(std::isfinite(value),
            "table_number: non-finite value: a writer did not check a figure "
            "before formatting it");
  PAA_CHECK(significant >= 1 && significant <= 17, "table_number: significant figures in 1..17");
  if (value == 0.0) return "0";
  // Rounded to `significant` figures first, so that 999.96 becomes 1000 and its exponent is the
  // rounded value's.
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", significant - 1, value);
  const double rounded = std::strtod(buf, nullptr);
  const int exponent = static_cast<int>(std::floor(std::log10(std::fabs(rounded))));
  std::string text;
  if (exponent >= -3 && exponent < 6) {
    text = fmt::format("{:.{}f}", rounded, std::max(0, significant - 1 - exponent));
    if (text.find('.') != std::string::npos) {
      while (text.back() == '0') text.pop_back();
      if (text.back() == '.') text.pop_back();
    }
  } else {
    // d.ddde+XX with the mantissa's trailing zeros dropped.
    const std::string_view sci(buf);
    const size_t e = sci.find('e');
    std::string_view mantissa = sci.substr(0, e);
    if (mantissa.find('.') != std::string_view::npos) {
      while (mantissa.back() == '0') mantissa.remove_suffix(1);
      if (mantissa.back() == '.') mantissa.remove_suffix(1);
    }
    text = fmt::format("{}{}", mantissa, sci.substr(e));
  }
  return text == "-0" ? "0" : text;
}

DecimalStatus parse_decimal(std::string_view s, double* value) {
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '-' || s.front() == '+')) return DecimalStatus::kNotANumber;
  }
  if (s.empty()) return DecimalStatus::kNotANumber;
  const char* last = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), last, *value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) return DecimalStatus::kOutOfRange;
  if (ec != std::errc() || ptr != last) return DecimalStatus::kNotANumber;
  if (!std::isfinite(*value)) return DecimalStatus::kNotFinite;
  return DecimalStatus::kOk;
}

std::optional<double> parse_finite_number(std::string_view text) {
  double value = 0.0;
  if (parse_decimal(text, &value) != DecimalStatus::kOk) return std::nullopt;
  return value;
}

namespace {
std::string csv_cell(const std::string& cell) {
  if (cell.find_first_of(",\"\n\r") == std::string::npos) return cell;
  std::string out = "\"";
  for (char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}
}  // namespace

std::string csv_line(const std::vector<std::string>& cells) {
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ',';
    line += csv_cell(cells[i]);
  }
  return line + "\n";
}

bool split_csv_line(std::string_view line, std::vector<std::string>* cells) {
  cells->clear();
  std::string cell;
  bool quoted = false, closed = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
        closed = true;
      } else {
        cell += c;
      }
    } else if (c == ',') {
      cells->push_back(cell);
      cell.clear();
      closed = false;
    } else if (closed) {
      return false;  // text after a closing quote
    } else if (c == '"' && cell.empty()) {
      quoted = true;
    } else {
      cell += c;
    }
  }
  if (quoted) return false;
  cells->push_back(cell);
  return true;
}

std::vector<std::string> text_lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string l = text.substr(start, end - start);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
    start = end + 1;
  }
  return lines;
}

void Fnv64::add(const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ull;
}

std::string Fnv64::hex() const { return fmt::format("{:016x}", h_); }

std::string text_hash(std::string_view text) {
  Fnv64 f;
  f.add(text);
  return f.hex();
}

std::vector<double> parse_start_stop_count(const std::string& text, const std::string& flag) {
  const std::string where = flag + " " + text;
  const size_t a = text.find(':');
  const size_t b = a == std::string::npos ? a : text.find(':', a + 1);
  if (a == std::string::npos || b == std::string::npos ||
      text.find(':', b + 1) != std::string::npos)
    throw InputError(where, "must be START:STOP:COUNT (e.g. 1:5:9)");
  const std::string_view s(text);
  auto number = [&](std::string_view part) {
    const std::optional<double> v = parse_finite_number(part);
    if (!v) {
      throw InputError(where,
                       fmt::format("'{}' is not a number (START:STOP:COUNT, e.g. 1:5:9)", part));
    }
    return *v;
  };
  const double lo = number(s.substr(0, a));
  const double hi = number(s.substr(a + 1, b - a - 1));
  const double n = number(s.substr(b + 1));
  if (!(n >= 1 && n <= 10000 && n == std::floor(n)))
    throw InputError(where, "COUNT must be an integer in [1, 10000]");
  if (hi < lo) throw InputError(where, "STOP must be >= START");
  if (n == 1 && hi != lo) throw InputError(where, "COUNT 1 needs START = STOP");
  if (n > 1 && hi == lo) throw InputError(where, "START = STOP needs COUNT 1");
  std::vector<double> values;
  const long count = static_cast<long>(n);
  for (long i = 0; i < count; ++i)
    values.push_back(count == 1 ? lo : lo + (hi - lo) * static_cast<double>(i) / (count - 1));
  return values;
}

std::string safe_file_stem(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool keep =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '-';
    out += keep ? c : '_';
  }
  if (out.empty() || out[0] == '.' || out[0] == '-') out.insert(out.begin(), '_');
  return out;
}

std::string one_line(std::string_view name) {
  std::string out;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\x{:02x}", u);
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace paa
