// polyview camera: the relations between widgets (parent, chain), checked once for the scene
// loader and the layout: links name another widget, a chain is a list within one parent, no cycles.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "camera/widget_layout.h"

namespace pv {

// Whom a widget follows, by index into its list; -1 = none.
struct WidgetLinks {
  int parent = -1;  // its local camera is this widget's default camera
  int chain = -1;   // the widget it is laid out after
};

// The rules of the widgets paper's section 10 on `links`: each link names another widget of the
// list, a chain stays within one parent, at most one widget is chained after each, and neither
// parents nor chains form a cycle. Throws InputError("", "/widgets/K/parent|chain", message) at
// the first widget K that breaks one; messages name widget k as `name(k)` (an id, or "widget 3").
void check_widget_links(const std::vector<WidgetLinks>& links, const std::function<std::string(int)>& name);

// check_widget_links on the layout's widgets (named by index), and each fixed scale > 0.
void check_widget_relations(const std::vector<LayoutWidget>& widgets);

// Throws InputError for layout options out of range (margin, zoom_step, max_steps, clip_max_width,
// shell_cover_max, shell_moved).
void check_layout_options(const LayoutOptions& options);

}  // namespace pv
