// polyview camera: the three kinds of widget of the widgets paper, one enum for the scene, the
// layout and the renderer, with its names (core/enum_names.h).
#pragma once

namespace pv {

enum class WidgetKind { Unwrap, Clip, Fisheye };
inline constexpr const char* kWidgetKindNames[] = {"unwrap", "clip", "fisheye"};
constexpr const auto& enum_names(WidgetKind) { return kWidgetKindNames; }

}  // namespace pv
