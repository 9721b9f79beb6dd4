// polyview fuzzing: the entry points of the libFuzzer harnesses, one per reader (fuzz_*.cpp), and
// the temporary file they write the input to where the reader takes a path.
// Each returns normally for any input: a pv::InputError (bad input, diagnosed) is caught, anything
// else (another exception, a crash, a sanitizer report) escapes and is a bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/resource_limits.h"

namespace pv::fuzz {

// Writes the bytes to NAME in this process's own temporary folder (created once, removed at
// exit) and returns its path; the same name is reused from input to input.
std::filesystem::path write_input_file(const std::string& name, const std::uint8_t* data, std::size_t size);

// This process's temporary folder (base_dir of scenes, folder of manifests).
const std::filesystem::path& input_dir();

void feed_scene(const std::uint8_t* data, std::size_t size);         // fuzz_scene.cpp
void feed_scene_source(const std::uint8_t* data, std::size_t size);  // fuzz_scene_source.cpp
void feed_mesh(const std::uint8_t* data, std::size_t size);          // fuzz_mesh.cpp
void feed_object_movie(const std::uint8_t* data, std::size_t size);  // fuzz_object_movie.cpp
void feed_image(const std::uint8_t* data, std::size_t size);         // fuzz_image.cpp
void feed_frame_list(const std::uint8_t* data, std::size_t size);    // fuzz_frame_list.cpp
void feed_override(const std::uint8_t* data, std::size_t size);      // fuzz_override.cpp

}  // namespace pv::fuzz

// libFuzzer's entry, defined by each harness unless PV_FUZZ_NO_MAIN (the regression test links
// every harness and calls the feed_* functions itself). The resource limits come from
// POLYVIEW_LIMITS, as in polyview: scripts/fuzz.sh lowers them so that whatever they allow fits
// the 2 GiB RSS limit (the default image_pixels allows 4 GiB of float RGBA, so an image claiming
// 12000 x 12000 would be a libFuzzer out-of-memory report, not a bug).
#ifdef PV_FUZZ_NO_MAIN
#define PV_FUZZ_TARGET(feed)
#else
#define PV_FUZZ_TARGET(feed)                                                         \
  extern "C" int LLVMFuzzerInitialize(int*, char***) {                               \
    pv::set_resource_limits_from_environment();                                      \
    return 0;                                                                        \
  }                                                                                  \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    feed(data, size);                                                                \
    return 0;                                                                        \
  }
#endif
