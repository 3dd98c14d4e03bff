#include "app/python/toml_text.h"

#include <pybind11/numpy.h>

#include <cstdint>
#include <vector>

#include "app/python/jobs.h"
#include "core/input_error.h"

namespace paa::python {

namespace py = pybind11;

namespace {

// A bare key, or a quoted one when it has other characters (TOML 1.0 bare keys).
std::string key_text(const std::string& key) {
  bool bare = !key.empty();
  for (char c : key) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    bare = bare && ok;
  }
  return bare ? key : toml_string_text(key);
}

struct Writer {
  std::string source;
  std::string out;

  // "[device] bore" / "bore" for messages.
  static std::string where(const std::vector<std::string>& path, const std::string& key) {
    std::string table;
    for (const std::string& p : path) table += (table.empty() ? "" : ".") + p;
    return table.empty() ? key : "[" + table + "] " + key;
  }
  [[noreturn]] void fail(const std::vector<std::string>& path, const std::string& key,
                         const std::string& rule) const {
    throw InputError(source + ": " + where(path, key), rule);
  }

  static bool is_table(const py::handle& v) { return py::isinstance<py::dict>(v); }
  static bool is_array_of_tables(const py::handle& v) {
    if (!py::isinstance<py::list>(v) && !py::isinstance<py::tuple>(v)) return false;
    const py::sequence s = py::reinterpret_borrow<py::sequence>(v);
    if (s.size() == 0) return false;
    for (const py::handle item : s) {
      if (!is_table(item)) return false;
    }
    return true;
  }

  std::string scalar(const py::handle& v, const std::vector<std::string>& path,
                     const std::string& key) const {
    if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
    if (py::isinstance<py::str>(v)) return toml_string_text(v.cast<std::string>());
    if (py::isinstance<py::array>(v)) return value(v.attr("tolist")(), path, key);  // numpy
    if (py::isinstance<py::int_>(v) || py::hasattr(v, "__index__")) {
      // numpy integers have __index__; an int beyond 64 bits has no TOML form.
      PyObject* index = PyNumber_Index(v.ptr());
      if (index != nullptr) {
        const py::int_ i = py::reinterpret_steal<py::int_>(index);
        int overflow = 0;
        const long long number = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
        if (overflow != 0) fail(path, key, "an integer beyond 64 bits has no TOML form");
        return std::to_string(number);
      }
      PyErr_Clear();
    }
    if (py::isinstance<py::float_>(v) || py::hasattr(v, "__float__"))
      return toml_float_text(v.cast<double>());
    const std::string type = py::str(py::type::handle_of(v).attr("__name__"));
    fail(path, key,
         "a value of type " + type +
             " has no TOML form (a table is a dict; a value is a bool, int, float, str or a "
             "list of them; leave an absent key out)");
  }

  std::string value(const py::handle& v, const std::vector<std::string>& path,
                    const std::string& key) const {
    if (is_table(v)) {  // an inline table inside an array
      std::string s = "{ ";
      bool first = true;
      for (const auto& [k, item] : py::reinterpret_borrow<py::dict>(v)) {
        const std::string name = key_of(k, path);
        s += (first ? "" : ", ") + key_text(name) + " = " + value(item, path, name);
        first = false;
      }
      return s + (first ? "}" : " }");
    }
    if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
      std::string s = "[";
      bool first = true;
      for (const py::handle item : py::reinterpret_borrow<py::sequence>(v)) {
        s += (first ? "" : ", ") + value(item, path, key);
        first = false;
      }
      return s + "]";
    }
    return scalar(v, path, key);
  }

  std::string key_of(const py::handle& k, const std::vector<std::string>& path) const {
    if (!py::isinstance<py::str>(k)) {
      fail(path, py::str(py::repr(k)).cast<std::string>(),
           "a key must be a str, got " +
               py::str(py::type::handle_of(k).attr("__name__")).cast<std::string>());
    }
    return k.cast<std::string>();
  }

  static std::string header(const std::vector<std::string>& path) {
    std::string s;
    for (const std::string& p : path) s += (s.empty() ? "" : ".") + key_text(p);
    return s;
  }

  // The keys of `table` at `path`: its scalars, then its tables and arrays of tables.
  void table(const py::dict& table, const std::vector<std::string>& path) {
    for (const auto& [k, v] : table) {
      const std::string key = key_of(k, path);
      if (is_table(v) || is_array_of_tables(v)) continue;
      out += key_text(key) + " = " + value(v, path, key) + "\n";
    }
    for (const auto& [k, v] : table) {
      const std::string key = key_of(k, path);
      std::vector<std::string> sub = path;
      sub.push_back(key);
      if (is_table(v)) {
        out += "\n[" + header(sub) + "]\n";
        this->table(py::reinterpret_borrow<py::dict>(v), sub);
      } else if (is_array_of_tables(v)) {
        for (const py::handle item : py::reinterpret_borrow<py::sequence>(v)) {
          out += "\n[[" + header(sub) + "]]\n";
          this->table(py::reinterpret_borrow<py::dict>(item), sub);
        }
      }
    }
  }
};

}  // namespace

std::string to_toml_text(const py::dict& document, const std::string& source) {
  Writer w{source, ""};
  w.table(document, {});
  return w.out;
}

}  // namespace paa::python
