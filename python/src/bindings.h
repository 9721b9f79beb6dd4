// polyview Python module: the parts of polyview._polyview, each added by its own file.
#pragma once

#include <pybind11/pybind11.h>

namespace pv::python {

void bind_errors(pybind11::module_& m);         // errors.cpp: the library's errors as polyview.errors' classes
void bind_renderer(pybind11::module_& m);       // bind_renderer.cpp: Renderer
void bind_images(pybind11::module_& m);         // bind_images.cpp: read_image, write_image, compare
void bind_validate(pybind11::module_& m);       // bind_validate.cpp: validate
void bind_contact_sheet(pybind11::module_& m);  // bind_contact_sheet.cpp: contact_sheet

}  // namespace pv::python
