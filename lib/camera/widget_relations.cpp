// The relations between layout widgets (see widget_relations.h).
#include "camera/widget_relations.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace pv {
namespace {

std::string widget_pointer(int k, const char* key) { return "/widgets/" + std::to_string(k) + "/" + key; }

void check_index(const std::vector<LayoutWidget>& widgets, int k, int index, const char* key) {
  const int n = static_cast<int>(widgets.size());
  if (index < -1 || index >= n)
    throw InputError("", widget_pointer(k, key),
                     "is " + std::to_string(index) + "; expected a widget's index (0.." + std::to_string(n - 1) +
                         ", or -1 for none)");
  if (index == k) throw InputError("", widget_pointer(k, key), "refers to the widget itself; expected another widget");
}

void check_no_cycle(const std::vector<LayoutWidget>& widgets, int k, bool parent) {
  int at = k;
  for (size_t hops = 0; hops <= widgets.size(); ++hops) {
    at = parent ? widgets[at].parent : widgets[at].chain;
    if (at < 0) return;
  }
  throw InputError("", widget_pointer(k, parent ? "parent" : "chain"),
                   std::string("is part of a cycle of ") + (parent ? "parents" : "chains") + "; expected none");
}

}  // namespace

void check_widget_relations(const std::vector<LayoutWidget>& widgets) {
  std::vector<int> followers(widgets.size(), 0);
  for (int k = 0; k < static_cast<int>(widgets.size()); ++k) {
    const LayoutWidget& w = widgets[k];
    if (!(w.fixed_scale > 0.0f) || !std::isfinite(w.fixed_scale))
      throw InputError("", widget_pointer(k, "fixed_scale"), "is not a finite number > 0; expected one");
    check_index(widgets, k, w.parent, "parent");
    check_index(widgets, k, w.chain, "chain");
    if (w.chain < 0) continue;
    if (widgets[w.chain].parent != w.parent)
      throw InputError("", widget_pointer(k, "chain"),
                       "widget " + std::to_string(w.chain) + " has another parent; expected a chain within one parent");
    if (++followers[w.chain] > 1)
      throw InputError(
          "", widget_pointer(k, "chain"),
          "widget " + std::to_string(w.chain) + " already has a widget chained after it; expected one after each");
  }
  for (int k = 0; k < static_cast<int>(widgets.size()); ++k) {
    check_no_cycle(widgets, k, true);
    check_no_cycle(widgets, k, false);
  }
}

}  // namespace pv
