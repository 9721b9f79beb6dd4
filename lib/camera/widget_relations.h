// polyview camera: the relations between layout widgets (parent, chain) checked before they are
// laid out: indices in range, no cycles, a chain a list within one parent, positive fixed scales.
#pragma once

#include <vector>

#include "camera/widget_layout.h"

namespace pv {

// Throws InputError at "/widgets/K/<field>" for the first widget whose relations are broken.
void check_widget_relations(const std::vector<LayoutWidget>& widgets);

}  // namespace pv
