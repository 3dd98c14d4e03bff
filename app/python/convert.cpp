#include "app/python/convert.h"

#include <pybind11/numpy.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

namespace paa::python {

namespace py = pybind11;

py::object to_python(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(value.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const nlohmann::json& item : value) list.append(to_python(item));
      return std::move(list);
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : value.items()) dict[py::str(key)] = to_python(item);
      return std::move(dict);
    }
    default:  // binary and discarded values: the suite writes neither
      throw std::logic_error("paa: a JSON value of an unexpected type");
  }
}

namespace {

bool parse_integer(const std::string& cell, std::int64_t* value) {
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, *value);
  return ec == std::errc() && ptr == end && !cell.empty();
}

bool parse_double(const std::string& cell, double* value) {
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, *value);
  return ec == std::errc() && ptr == end && !cell.empty();
}

}  // namespace

py::dict table_columns(const Table& table) {
  py::dict columns;
  const size_t n = table.rows.size();
  for (size_t c = 0; c < table.header.size(); ++c) {
    auto cell = [&](size_t row) -> const std::string& {
      static const std::string empty;
      return c < table.rows[row].size() ? table.rows[row][c] : empty;
    };
    bool integers = n > 0, numbers = true;
    for (size_t row = 0; row < n && numbers; ++row) {
      std::int64_t i = 0;
      double d = 0.0;
      if (!parse_integer(cell(row), &i)) integers = false;
      if (!cell(row).empty() && !parse_double(cell(row), &d)) numbers = false;
    }
    py::object column;
    if (integers) {
      py::array_t<std::int64_t> a(static_cast<py::ssize_t>(n));
      auto v = a.mutable_unchecked<1>();
      for (size_t row = 0; row < n; ++row) parse_integer(cell(row), &v(row));
      column = std::move(a);
    } else if (numbers) {
      py::array_t<double> a(static_cast<py::ssize_t>(n));
      auto v = a.mutable_unchecked<1>();
      for (size_t row = 0; row < n; ++row) {
        v(row) = std::numeric_limits<double>::quiet_NaN();
        parse_double(cell(row), &v(row));
      }
      column = std::move(a);
    } else {
      py::list list;
      for (size_t row = 0; row < n; ++row) list.append(py::str(cell(row)));
      column = std::move(list);
    }
    columns[py::str(table.header[c])] = column;
  }
  return columns;
}

py::list string_list(const std::vector<std::string>& values) {
  py::list list;
  for (const std::string& v : values) list.append(py::str(v));
  return list;
}

}  // namespace paa::python
