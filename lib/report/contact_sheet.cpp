#include "report/contact_sheet.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace pv {
namespace {

constexpr float kBackground[3] = {0.015f, 0.015f, 0.018f};  // linear: sRGB ~0.12 grey
constexpr float kLabelColor = 0.75f;                        // linear: sRGB ~0.88
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.4;

// The label, shortened from the front ("...0042.png") until it fits `width` pixels.
std::string fitted_label(const std::string& label, int width) {
  std::string text = label;
  int baseline = 0;
  while (text.size() > 4 && cv::getTextSize(text, kFont, kFontScale, 1, &baseline).width > width)
    text = "..." + text.substr(4);
  return text;
}

// sheet = over + (1 - alpha) * sheet, premultiplied RGBA, at (x0, y0).
void composite(Image& sheet, const cv::Mat& over, int x0, int y0) {
  for (int y = 0; y < over.rows; ++y) {
    const cv::Vec4f* row = over.ptr<cv::Vec4f>(y);
    for (int x = 0; x < over.cols; ++x) {
      float* dst = &sheet.rgba[(static_cast<size_t>(y0 + y) * sheet.width + x0 + x) * 4];
      const float keep = 1.0f - std::clamp(row[x][3], 0.0f, 1.0f);
      for (int c = 0; c < 4; ++c) dst[c] = row[x][c] + keep * dst[c];
    }
  }
}

}  // namespace

ContactSheetLayout contact_sheet_layout(int frames, int columns, int thumb_width, int frame_width, int frame_height) {
  ContactSheetLayout l;
  l.frames = frames;
  l.columns = columns > 0 ? columns : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(frames))));
  l.columns = std::clamp(l.columns, 1, std::max(frames, 1));
  l.rows = (frames + l.columns - 1) / l.columns;
  l.thumb_width = thumb_width;
  l.thumb_height = std::max(
      1, static_cast<int>(std::lround(static_cast<double>(thumb_width) * frame_height / std::max(frame_width, 1))));
  l.width = l.columns * (l.thumb_width + l.gap) + l.gap;
  l.height = l.rows * (l.thumb_height + l.label_height + l.gap) + l.gap;
  return l;
}

Image blank_contact_sheet(const ContactSheetLayout& layout) {
  Image sheet;
  sheet.width = layout.width;
  sheet.height = layout.height;
  sheet.rgba.resize(static_cast<size_t>(layout.width) * layout.height * 4);
  for (size_t i = 0; i < sheet.rgba.size(); i += 4) {
    std::copy_n(kBackground, 3, &sheet.rgba[i]);
    sheet.rgba[i + 3] = 1.0f;
  }
  return sheet;
}

void place_contact_thumbnail(Image& sheet, const ContactSheetLayout& layout, int index, const Image& frame,
                             const std::string& label) {
  const int cell_x = layout.gap + (index % layout.columns) * (layout.thumb_width + layout.gap);
  const int cell_y = layout.gap + (index / layout.columns) * (layout.thumb_height + layout.label_height + layout.gap);
  if (frame.width > 0 && frame.height > 0) {
    // Scale to fit the box (aspect kept); INTER_AREA averages premultiplied colour, as it should.
    const double s = std::min(static_cast<double>(layout.thumb_width) / frame.width,
                              static_cast<double>(layout.thumb_height) / frame.height);
    const int w = std::clamp(static_cast<int>(std::lround(frame.width * s)), 1, layout.thumb_width);
    const int h = std::clamp(static_cast<int>(std::lround(frame.height * s)), 1, layout.thumb_height);
    const cv::Mat source(frame.height, frame.width, CV_32FC4, const_cast<float*>(frame.rgba.data()));
    cv::Mat thumb;
    cv::resize(source, thumb, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    composite(sheet, thumb, cell_x + (layout.thumb_width - w) / 2, cell_y + (layout.thumb_height - h) / 2);
  }
  // The label as an anti-aliased coverage mask, blended in the label colour.
  const std::string text = fitted_label(label, layout.thumb_width - 4);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, kFontScale, 1, &baseline);
  cv::Mat mask(layout.label_height, layout.thumb_width, CV_8UC1, cv::Scalar(0));
  const cv::Point origin((layout.thumb_width - size.width) / 2, (layout.label_height + size.height) / 2);
  cv::putText(mask, text, origin, kFont, kFontScale, cv::Scalar(255), 1, cv::LINE_AA);
  const int label_y = cell_y + layout.thumb_height;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      const float coverage = mask.at<uint8_t>(y, x) / 255.0f;
      float* dst = &sheet.rgba[(static_cast<size_t>(label_y + y) * sheet.width + cell_x + x) * 4];
      for (int c = 0; c < 3; ++c) dst[c] += coverage * (kLabelColor - dst[c]);
    }
}

}  // namespace pv
