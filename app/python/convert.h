// convert.h: the suite's results as Python objects: JSON as dicts, lists, floats, ints, str,
// bool and None; a CSV table as a dict of columns, numpy arrays where the column is numeric.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/python/jobs.h"

namespace paa::python {

pybind11::object to_python(const nlohmann::json& value);

// Column name -> values, in the table's column order. A column whose every cell is an integer
// becomes an int64 numpy array; one whose every cell is a number or empty a float64 array
// (an empty cell, an undefined figure, is nan); any other column a list of str.
pybind11::dict table_columns(const Table& table);

pybind11::list string_list(const std::vector<std::string>& values);

}  // namespace paa::python
