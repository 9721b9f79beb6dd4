// polyview image: comparing two images with OpenImageIO idiff's thresholds and verdicts (pass,
// warn, fail), its metrics (max, mean, RMSE, PSNR, failing pixels) and an optional diff image.
#pragma once

#include <limits>
#include <string>
#include <string_view>

namespace pv {

struct CompareThresholds {
  double fail = 1e-6;         // a pixel fails when any channel differs by more than this
  double fail_percent = 0.0;  // ... and the comparison fails when more than this % of pixels fail
  double warn = 1e-6;
  double warn_percent = 0.0;
  double hard_fail = std::numeric_limits<double>::infinity();  // any one pixel above this fails
};

enum class CompareVerdict { Pass = 0, Warn = 1, Fail = 2 };

struct CompareResult {
  CompareVerdict verdict = CompareVerdict::Pass;
  std::string message;  // why it failed when the images could not be compared (size, file)
  int width = 0, height = 0, channels = 0;
  double max_error = 0.0, mean_error = 0.0, rms_error = 0.0, psnr = 0.0;
  int max_x = 0, max_y = 0, max_channel = 0;
  long long warn_pixels = 0, fail_pixels = 0, pixels = 0;
  double warn_percent = 0.0, fail_percent = 0.0;
};

inline std::string_view verdict_name(CompareVerdict verdict) {
  switch (verdict) {
    case CompareVerdict::Pass:
      return "pass";
    case CompareVerdict::Warn:
      return "warn";
    case CompareVerdict::Fail:
      return "fail";
  }
  return "fail";
}

// Compares the files; a size or channel-count mismatch or an unreadable file is a Fail with a
// message. When `diff_path` is given, writes |A - B| * diff_scale (alpha set to 1) there.
CompareResult compare_images(const std::string& a, const std::string& b, const CompareThresholds& t,
                             const std::string& diff_path = "", float diff_scale = 1.0f);

}  // namespace pv
