// toml_text.h: a Python dict as TOML text, so that a dict config goes through the same strict
// reader as a file and gets the same messages (README "Python").
//
// Contract: the dict's keys are the top-level tables and keys of the document. A dict value is
// a table ([a.b]; an inline table of a file, heatmap = { ... }, is the same table), a list of
// dicts an array of tables ([[sweep.parameter]]), a list of scalars an array; bool, int, float
// (and numpy scalars and 1-D arrays) and str are the scalars. Within a table the scalar keys come
// first, then the sub-tables, each group in the dict's order. Anything else (None, a set, an
// object) and a key that is not a str is an InputError naming "<source>: [table] key" and the
// rule. The reader then checks every table, key and value as it does for a file; its messages
// give the line and column of the generated text (to_toml_text(d) shows it) besides the
// [table] key.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace paa::python {

std::string to_toml_text(const pybind11::dict& document, const std::string& source);

}  // namespace paa::python
