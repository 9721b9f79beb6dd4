// Finds and opens libpolyview_oiio.so, and the library's public image functions, which forward
// to it. Search order: $POLYVIEW_OIIO_MODULE, beside the executable, <exe>/../lib/polyview/,
// beside the shared object that holds this code (the Python extension: python3 is the
// executable), then the build tree it was built in.
#include <dlfcn.h>
#include <unistd.h>

#include <future>
#include <mutex>
#include <vector>

#include "core/error.h"
#include "core/resource_limits.h"
#include "image/oiio_module.h"

namespace pv {
namespace {

constexpr const char* kModuleName = "libpolyview_oiio.so";

struct LoadedModule {
  const OiioModuleApi* api = nullptr;
  std::string error;  // every path tried and why it failed, when api is null
};

std::vector<std::string> candidate_paths() {
  std::vector<std::string> paths;
  if (const char* env = std::getenv("POLYVIEW_OIIO_MODULE")) paths.push_back(env);
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    paths.push_back((exe.parent_path() / kModuleName).string());
    paths.push_back((exe.parent_path() / ".." / "lib" / "polyview" / kModuleName).string());
  }
  Dl_info self{};
  if (dladdr(reinterpret_cast<void*>(&candidate_paths), &self) && self.dli_fname)
    paths.push_back((std::filesystem::path(self.dli_fname).parent_path() / kModuleName).string());
  paths.push_back(POLYVIEW_OIIO_MODULE_BUILD_PATH);
  return paths;
}

LoadedModule load_module() {
  LoadedModule result;
  for (const std::string& path : candidate_paths()) {
    if (!std::filesystem::exists(path)) {
      result.error += " [" + path + ": not found]";
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      result.error += " [" + path + ": " + dlerror() + "]";
      continue;
    }
    using Entry = const OiioModuleApi* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, "polyview_oiio_module_api"));
    const OiioModuleApi* api = entry ? entry() : nullptr;
    if (api && api->abi == kOiioModuleAbi) {
      result.api = api;
      return result;
    }
    result.error += " [" + path + ": not a polyview " + std::to_string(kOiioModuleAbi) + " image module]";
    dlclose(handle);
  }
  return result;
}

std::once_flag started;
std::shared_future<LoadedModule> loading;

}  // namespace

void preload_image_module() {
  std::call_once(started, [] { loading = std::async(std::launch::async, load_module).share(); });
}

const OiioModuleApi& image_module() {
  preload_image_module();
  const LoadedModule& module = loading.get();
  if (!module.api)
    throw RuntimeFailure(std::string("cannot load the image module ") + kModuleName + "; tried:" + module.error);
  return *module.api;
}

void write_image(const Image& image, const std::filesystem::path& path, ImageFormat format, int bit_depth,
                 const ImageMetadata& metadata) {
  image_module().write_image(image, path, format, bit_depth, metadata);
}

CompareResult compare_images(const std::string& a, const std::string& b, const CompareThresholds& t,
                             const std::string& diff_path, float diff_scale, DiffMap diff_map) {
  return image_module().compare_images(a, b, t, diff_path, diff_scale, diff_map, resource_limits().image_pixels);
}

ImageHeader read_image_header(const std::filesystem::path& path) {
  return image_module().read_image_header(path, resource_limits().image_pixels);
}

Image read_image(const std::filesystem::path& path) {
  return image_module().read_image(path, resource_limits().image_pixels);
}

Image read_image_fitted(const std::filesystem::path& path, int max_width, int max_height) {
  return image_module().read_image_fitted(path, resource_limits().image_pixels, max_width, max_height);
}

}  // namespace pv
