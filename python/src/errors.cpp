// The library's errors as Python exceptions: pv::InputError -> polyview.InputError (file, place,
// message; str() is the CLI's line), every other C++ failure -> polyview.RuntimeFailure. Python's
// own exceptions and MemoryError pass through; nothing reaches the interpreter as a crash.
#include <new>

#include "bindings.h"
#include "core/error.h"
#include "text.h"

namespace py = pybind11;

namespace pv::python {
namespace {

void raise(const char* name, py::tuple args) {
  const py::object type = py::module_::import("polyview.errors").attr(name);
  const py::object error = type(*args);
  PyErr_SetObject(type.ptr(), error.ptr());
}

}  // namespace

void bind_errors(py::module_& /*m*/) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::error_already_set&) {
      throw;  // a Python exception: pybind11 restores it
    } catch (const py::builtin_exception&) {
      throw;  // TypeError, ValueError ... raised on purpose
    } catch (const std::bad_alloc&) {
      throw;  // MemoryError
    } catch (const InputError& e) {
      raise("InputError", py::make_tuple(text(e.what()), text(e.file()), text(e.where()), text(e.message())));
    } catch (const std::exception& e) {
      raise("RuntimeFailure", py::make_tuple(text(e.what())));
    }
  });
}

}  // namespace pv::python
