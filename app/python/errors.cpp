#include "app/python/errors.h"

#include "app/python/runner.h"
#include "core/input_error.h"

namespace paa::python {

namespace py = pybind11;

void register_errors(py::module_& module) {
  py::register_exception<paa::InputError>(module, "InputError", PyExc_ValueError);
  module.attr("InputError").attr("__doc__") =
      "Bad input (a config, study, problem or recording, or an argument): the message names "
      "the file (or <string>, <dict>), the line and column or the [table] key, and the rule "
      "it breaks. Raised before any work.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Cancelled& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
}

}  // namespace paa::python
