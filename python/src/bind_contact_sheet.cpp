// contact_sheet(frames, labels): `polyview contact`'s sheet (report/contact_sheet.h) of arrays.
#include "arrays.h"
#include "bindings.h"
#include "core/error.h"
#include "report/contact_sheet.h"

namespace py = pybind11;

namespace pv::python {
namespace {

py::array_t<float> contact_sheet(const py::sequence& frames, const py::handle& labels, int columns, int thumb_width) {
  std::vector<Image> images;
  for (const py::handle& f : frames) images.push_back(image_from_array(f));
  if (images.empty()) throw py::value_error("frames: expected at least one (height, width, 4) array");
  std::vector<std::string> names;
  if (!labels.is_none())
    for (const py::handle& l : labels) names.push_back(py::str(l).cast<std::string>());
  if (!names.empty() && names.size() != images.size())
    throw py::value_error("labels: expected one per frame (" + std::to_string(images.size()) + ")");
  if (thumb_width < 16 || thumb_width > 4096)
    throw InputError("", "thumb_width", "is " + std::to_string(thumb_width) + "; expected 16 to 4096 pixels");
  if (columns < 0 || columns > 1000)
    throw InputError("", "columns", "is " + std::to_string(columns) + "; expected 0 (about square) to 1000");
  Image sheet;
  {
    py::gil_scoped_release unlocked;
    const int width = thumb_width > 0 ? thumb_width : images[0].width;
    const ContactSheetLayout layout =
        contact_sheet_layout(static_cast<int>(images.size()), columns, width, images[0].width, images[0].height);
    sheet = blank_contact_sheet(layout);
    for (size_t i = 0; i < images.size(); ++i)
      place_contact_thumbnail(sheet, layout, static_cast<int>(i), images[i], names.empty() ? "" : names[i]);
  }
  return rgba_array(sheet);
}

}  // namespace

void bind_contact_sheet(py::module_& m) {
  m.def("contact_sheet", &contact_sheet, R"(contact_sheet(frames, labels=None, columns=0, thumb_width=240)

The frames (linear premultiplied (h, w, 4) arrays) as `polyview contact` lays them out: a grid
(columns 0: about square) of thumbnails thumb_width wide (16 to 4096), each labelled below, on an opaque dark grey sheet. Returns the sheet as an (H, W, 4) array.)",
        py::arg("frames"), py::arg("labels") = py::none(), py::arg("columns") = 0, py::arg("thumb_width") = 240);
}

}  // namespace pv::python
