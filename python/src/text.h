// polyview Python module: C++ text (UTF-8, or bytes of a path that is not) as a Python str that
// never fails to decode: a byte that is not UTF-8 shows as \xNN.
#pragma once

#include <string>

#include <pybind11/pybind11.h>

namespace pv::python {

inline pybind11::str text(const std::string& s) {
  PyObject* o = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "backslashreplace");
  if (!o) throw pybind11::error_already_set();
  return pybind11::reinterpret_steal<pybind11::str>(o);
}

}  // namespace pv::python
