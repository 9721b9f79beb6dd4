// polyview Python module: frames as numpy arrays, handed over without a copy: the array owns the
// C++ vector it views (a capsule frees it with the array).
#pragma once

#include <vector>

#include <pybind11/numpy.h>

#include "image/image.h"

namespace pv::python {

// `values` (moved) as a C-contiguous float32 array of `shape`.
pybind11::array_t<float> take_array(std::vector<float>&& values, std::vector<pybind11::ssize_t> shape);

// The RGBA of `image` (moved out) as (height, width, 4).
pybind11::array_t<float> rgba_array(Image& image);

// The frame and its AOVs by name: "rgba" (h, w, 4), "Z" (h, w) when the image has depth,
// "weights" (h, w, n) from singh.w0..w{n-1}, "dominant" (h, w) from singh.dominant; other
// channels under their own names (h, w). Moves the image's data out.
pybind11::dict image_arrays(Image& image);

// A (h, w, 4) or (h, w, 3) array (any real dtype, converted to float32; 3 channels get alpha 1)
// as an Image; ValueError for another shape.
Image image_from_array(const pybind11::handle& array);

}  // namespace pv::python
