// The relations between widgets (see widget_relations.h).
#include "camera/widget_relations.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace pv {
namespace {

std::string widget_pointer(int k, const char* key) { return "/widgets/" + std::to_string(k) + "/" + key; }

int link_of(const WidgetLinks& l, bool parent) { return parent ? l.parent : l.chain; }

void check_link(const std::vector<WidgetLinks>& links, int k, bool parent) {
  const int n = static_cast<int>(links.size()), index = link_of(links[k], parent);
  const char* key = parent ? "parent" : "chain";
  if (index < -1 || index >= n)
    throw InputError("", widget_pointer(k, key),
                     "is " + std::to_string(index) + "; expected a widget's index (0.." + std::to_string(n - 1) +
                         ", or -1 for none)");
  if (index == k) throw InputError("", widget_pointer(k, key), "refers to the widget itself; expected another widget");
}

// Follows the links from k; a walk longer than the list is a cycle.
void check_no_cycle(const std::vector<WidgetLinks>& links, int k, bool parent,
                    const std::function<std::string(int)>& name) {
  int at = k;
  for (size_t hops = 0; hops <= links.size(); ++hops) {
    at = link_of(links[static_cast<size_t>(at)], parent);
    if (at < 0) return;
  }
  throw InputError("", widget_pointer(k, parent ? "parent" : "chain"),
                   "makes a cycle of " + std::string(parent ? "parents" : "chains") + " (" + name(k) +
                       " leads back to itself); expected a tree of parents and chains");
}

}  // namespace

void check_widget_links(const std::vector<WidgetLinks>& links, const std::function<std::string(int)>& name) {
  const int n = static_cast<int>(links.size());
  for (int k = 0; k < n; ++k) {
    check_link(links, k, true);
    check_link(links, k, false);
  }
  std::vector<int> followers(links.size(), 0);
  for (int k = 0; k < n; ++k) {
    const int previous = links[k].chain;
    if (previous < 0) continue;
    if (links[previous].parent != links[k].parent)
      throw InputError("", widget_pointer(k, "chain"),
                       name(previous) + " has another parent; expected a chain within one parent");
    if (++followers[previous] > 1)
      throw InputError("", widget_pointer(k, "chain"),
                       name(previous) +
                           " already has a widget chained after it; expected one widget after each (a chain is a sequence)");
  }
  for (int k = 0; k < n; ++k) {
    check_no_cycle(links, k, true, name);
    check_no_cycle(links, k, false, name);
  }
}

void check_widget_relations(const std::vector<LayoutWidget>& widgets) {
  std::vector<WidgetLinks> links;
  for (size_t k = 0; k < widgets.size(); ++k) {
    if (!(widgets[k].fixed_scale > 0.0f) || !std::isfinite(widgets[k].fixed_scale))
      throw InputError("", widget_pointer(static_cast<int>(k), "fixed_scale"),
                       "is not a finite number > 0; expected one");
    links.push_back({.parent = widgets[k].parent, .chain = widgets[k].chain});
  }
  check_widget_links(links, [](int k) { return "widget " + std::to_string(k); });
}

void check_layout_options(const LayoutOptions& o) {
  if (!(o.margin >= 0.0f && o.margin < 0.5f))
    throw InputError("", "layout options/margin", "is outside [0, 0.5); expected canonical units in it");
  if (!(o.zoom_step > 0.0f && o.zoom_step < 1.0f))
    throw InputError("", "layout options/zoom_step", "is outside (0, 1); expected a factor in it");
  if (o.max_steps < 0) throw InputError("", "layout options/max_steps", "is negative; expected >= 0");
  if (!(o.clip_max_width > 0.0f))
    throw InputError("", "layout options/clip_max_width", "is not positive; expected > 0");
  if (!(o.shell_cover_max >= 0.0f && o.shell_cover_max <= 1.0f))
    throw InputError("", "layout options/shell_cover_max", "is outside [0, 1]; expected a share in it");
  if (!(o.shell_moved >= 0.0f))
    throw InputError("", "layout options/shell_moved", "is negative; expected canonical units >= 0");
}

}  // namespace pv
