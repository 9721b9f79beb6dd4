// polyview._polyview: the CPython extension behind `import polyview` (python/polyview/__init__.py).
#include "bindings.h"
#include "core/version.h"

PYBIND11_MODULE(_polyview, m) {
  m.doc() = "polyview's library for Python: renders, projections, comparisons and image files (docs/PYTHON.md)";
  m.attr("__version__") = pv::kPolyviewVersion;
  pv::python::bind_errors(m);
  pv::python::bind_renderer(m);
  pv::python::bind_images(m);
  pv::python::bind_validate(m);
  pv::python::bind_contact_sheet(m);
}
