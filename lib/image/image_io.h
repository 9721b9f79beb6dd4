// polyview image: writing frames with OpenImageIO (PNG 8/16-bit sRGB, EXR half/float linear with
// R G B A Z) atomically: a temporary file in the same folder, renamed when complete; and reading
// any image OpenImageIO knows back into the in-memory frame (for reports and contact sheets).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "image/image.h"

namespace pv {

struct ImageMetadata {
  std::string scene_hash;
  glm::mat4 world_to_camera{1.0f};  // OpenEXR worldToCamera (camera looks down -z)
  glm::mat4 world_to_ndc{1.0f};     // OpenEXR worldToNDC: world -> canonical screen after the divide
  std::vector<std::pair<std::string, std::string>> extra;  // more "polyview:key" = value strings
};

// Writes `image` to `path`. PNG: un-premultiplied, sRGB-encoded, 8 or 16 bits. EXR: linear
// premultiplied RGBA (+ Z when the image has depth), 16 = half, 32 = float. Creates the folder.
// Throws RuntimeFailure (naming the file and OIIO's reason) and leaves no file behind on failure.
// OpenImageIO lives in a module loaded on first use (image/oiio_module.h).
void write_image(const Image& image, const std::filesystem::path& path, ImageFormat format, int bit_depth,
                 const ImageMetadata& metadata);

// Reads `path` into linear, premultiplied RGBA (+ depth from a Z channel): 8/16-bit files are
// taken as sRGB-encoded with straight alpha (as polyview writes PNG), float files (EXR) as linear
// premultiplied. Grey is spread to RGB; no alpha channel means opaque. Other named channels are kept in `channels`.
// Throws InputError naming the file when it is missing or not a readable image.
Image read_image(const std::filesystem::path& path);

}  // namespace pv
