// The layout's report as JSON text (see widget_layout.h).
#include <cmath>
#include <cstdio>
#include <string>

#include "camera/widget_layout.h"
#include "core/enum_names.h"

namespace pv {

namespace {

std::string json_number(float v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  return buf;
}
std::string json_vec2(glm::vec2 v) {
  std::string out = "[";
  out += json_number(v.x);
  out += ", ";
  out += json_number(v.y);
  return out + "]";
}
std::string json_box(const ScreenBox& b) {
  return "{\"min\": " + json_vec2(b.min) + ", \"max\": " + json_vec2(b.max) + "}";
}
std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20)
      out += ' ';
    else
      out += c;
  }
  return out + "\"";
}

}  // namespace

std::string layout_report(const LayoutResult& r) {
  const PvCamera& D = r.default_camera;
  std::string out = "{\"default_camera\": {\"cop\": " + json_vec2({D.cop.x, D.cop.y}) +
                    ", \"zoom\": " + json_number(D.lens.x) + "}, \"steps\": " + std::to_string(r.steps) +
                    ", \"model_box\": " + json_box(r.model_box) + ", \"widgets\": [";
  for (size_t k = 0; k < r.widgets.size(); ++k) {
    const WidgetDestination& w = r.widgets[k];
    out += std::string(k ? ", " : "") + "{\"kind\": \"" + enum_name(w.kind) + "\", \"placement\": \"" +
           enum_name(w.placement) + "\", \"box\": " + json_box(w.box) +
           ", \"cop\": " + json_vec2({w.local.cop.x, w.local.cop.y}) + ", \"zoom\": " + json_number(w.local.lens.x) +
           ", \"fits\": " + (w.fits ? "true" : "false") + ", \"shell_cover\": " + json_number(w.shell_cover) + "}";
  }
  out += "], \"warnings\": [";
  for (size_t i = 0; i < r.warnings.size(); ++i) out += (i ? ", " : "") + json_string(r.warnings[i]);
  return out + "]}";
}

}  // namespace pv
