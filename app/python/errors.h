// errors.h: the module's exceptions. paa.InputError (a ValueError) carries paa::InputError's
// message unchanged (file, line and column or [table] key, the rule). paa::python::Cancelled,
// which never reaches Python in normal use (runner.h raises the Python exception that caused
// it), becomes KeyboardInterrupt. Every other std::exception keeps pybind11's translation
// (std::invalid_argument: ValueError, std::runtime_error: RuntimeError, ...).
#pragma once

#include <pybind11/pybind11.h>

namespace paa::python {

void register_errors(pybind11::module_& module);

}  // namespace paa::python
