#include "arrays.h"

#include <algorithm>
#include <string>

namespace py = pybind11;

namespace pv::python {

py::array_t<float> take_array(std::vector<float>&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<float>(std::move(values));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<float>*>(p); });
  return py::array_t<float>(shape, owned->data(), free_when_done);
}

py::array_t<float> rgba_array(Image& image) {
  return take_array(std::move(image.rgba), {image.height, image.width, 4});
}

py::dict image_arrays(Image& image) {
  py::dict out;
  const py::ssize_t h = image.height, w = image.width;
  out["rgba"] = rgba_array(image);
  if (!image.depth.empty()) out["Z"] = take_array(std::move(image.depth), {h, w});
  std::vector<std::vector<float>*> weights;
  for (ImageChannel& c : image.channels) {
    if (c.name.rfind("singh.w", 0) == 0)
      weights.push_back(&c.values);
    else
      out[py::str(c.name == "singh.dominant" ? "dominant" : c.name)] = take_array(std::move(c.values), {h, w});
  }
  if (!weights.empty()) {  // one (h, w, n) array: interleaved, the layout numpy code expects
    const size_t n = weights.size(), pixels = static_cast<size_t>(h * w);
    std::vector<float> all(pixels * n);
    for (size_t i = 0; i < n; ++i)
      for (size_t p = 0; p < pixels; ++p) all[p * n + i] = (*weights[i])[p];
    out["weights"] = take_array(std::move(all), {h, w, static_cast<py::ssize_t>(n)});
  }
  return out;
}

Image image_from_array(const py::handle& array) {
  const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!a || a.ndim() != 3 || (a.shape(2) != 4 && a.shape(2) != 3) || a.shape(0) < 1 || a.shape(1) < 1)
    throw py::value_error("array: expected a (height, width, 4) or (height, width, 3) array of numbers");
  Image image;
  image.height = static_cast<int>(a.shape(0));
  image.width = static_cast<int>(a.shape(1));
  const size_t channels = static_cast<size_t>(a.shape(2)), pixels = static_cast<size_t>(image.width) * image.height;
  image.rgba.resize(pixels * 4);
  const float* in = a.data();
  if (channels == 4) {
    std::copy(in, in + pixels * 4, image.rgba.begin());
    return image;
  }
  for (size_t p = 0; p < pixels; ++p) {  // RGB: opaque
    std::copy(in + p * 3, in + p * 3 + 3, image.rgba.begin() + p * 4);
    image.rgba[p * 4 + 3] = 1.0f;
  }
  return image;
}

}  // namespace pv::python
