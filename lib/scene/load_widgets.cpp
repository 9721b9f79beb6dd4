// Scene loading, the widgets section: each widget's volume, camera parameters, destination and
// relations, and the rules between widgets (unique ids, existing targets, children inside their
// parents; the links themselves: camera/widget_relations.h).
#include <cmath>
#include <string>

#include "camera/widget_relations.h"
#include "core/error.h"
#include "scene/scene_readers.h"

namespace pv {
namespace {

// The most widgets: the Singh block's 16 cameras hold the default camera and one per widget.
constexpr size_t kMaxWidgets = 15;

WidgetVolume read_volume(JsonFields& f, WidgetKind type) {
  WidgetVolume v;
  const bool has_sphere = f.has("sphere"), has_box = f.has("box");
  if (has_sphere == has_box)
    f.fail(has_box ? "sphere" : "box", "expected exactly one of \"sphere\" or \"box\" (the source volume)");
  if (type == WidgetKind::Clip && has_sphere)
    f.fail("sphere", "is not a clipping widget's volume; expected a \"box\" (a section of the model)");
  v.box = has_box;
  JsonFields vf(*f.get(has_box ? "box" : "sphere"), f.pointer(has_box ? "box" : "sphere"), f.file());
  v.center = vf.vec3("center", v.center);
  if (!v.box) {
    v.r_in = static_cast<float>(vf.number("r_in", v.r_in));
    v.r_out = static_cast<float>(vf.number("r_out", v.r_out));
    if (v.r_in < 0.0f) vf.fail("r_in", "is negative; expected a radius >= 0");
    if (!(v.r_out > v.r_in))
      vf.fail("r_out", "is " + std::to_string(v.r_out) + "; expected more than r_in (" + std::to_string(v.r_in) + ")");
  } else {
    v.half_size = 0.5f * vf.vec3("size", 2.0f * v.half_size);
    if (!(v.half_size.x > 0.0f && v.half_size.y > 0.0f && v.half_size.z > 0.0f))
      vf.fail("size", "expected three sizes > 0");
    v.axes = read_rotation(vf, "rotate");
    if (type != WidgetKind::Clip) {
      v.falloff = static_cast<float>(vf.number("falloff", 0.1));
      if (!(v.falloff > 0.0f)) vf.fail("falloff", "is not positive; expected a width > 0 (world units)");
    }
  }
  vf.finish();
  return v;
}

void read_destination(JsonFields& f, Widget& w) {
  const Json* d = f.get("destination");
  if (!d || (d->is_string() && *d == "auto")) return;
  if (!d->is_object()) f.fail("destination", "expected \"auto\" or {\"center\": [x, y], \"scale\": s}");
  JsonFields df(*d, f.pointer("destination"), f.file());
  w.auto_destination = false;
  w.destination_center = df.vec2("center", w.destination_center);
  w.destination_scale = static_cast<float>(df.number("scale", w.destination_scale));
  if (!(w.destination_scale > 0.0f)) df.fail("scale", "is not positive; expected a zoom factor > 0");
  df.finish();
}

Widget read_widget(JsonFields& f, std::vector<std::string>& parent_ids, std::vector<std::string>& chain_ids) {
  Widget w;
  w.type = f.choice<WidgetKind>("type");
  w.id = f.string("id", "");
  if (w.id.empty()) f.fail("id", "is missing or empty; expected a name other widgets can refer to");
  w.volume = read_volume(f, w.type);
  if (f.has("normal")) {
    if (w.type != WidgetKind::Unwrap)
      f.fail("normal", "is only for unwrap widgets; expected it on an unwrap widget only");
    w.has_normal = true;
    w.normal = f.vec3("normal", w.normal);
    if (glm::length(w.normal) < 1e-12f)
      f.fail("normal", "is the zero vector; expected the surface normal at the center");
    w.normal = glm::normalize(w.normal);
  }
  if (f.has("magnification") && w.type != WidgetKind::Fisheye)
    f.fail("magnification", "is only for fisheye widgets; expected it on a fisheye widget only");
  w.magnification = static_cast<float>(f.number("magnification", w.magnification));
  if (!(w.magnification > 0.0f)) f.fail("magnification", "is not positive; expected m > 0");
  read_destination(f, w);
  parent_ids.push_back(f.string("parent", ""));
  chain_ids.push_back(f.string("chain", ""));
  f.finish();
  return w;
}

// The index of the widget named `id`, or a located error.
int widget_index(const std::vector<Widget>& widgets, const std::string& id, JsonFields& root, const std::string& at) {
  for (size_t i = 0; i < widgets.size(); ++i)
    if (widgets[i].id == id) return static_cast<int>(i);
  throw InputError(root.file(), at,
                   "names widget \"" + id + "\", which does not exist; expected the id of another widget");
}

// The paper's rule for parent-child widgets (section 10.2): the child's region of influence lies
// inside the parent's inner region (r_in; a box parent: the box).
void check_child_inside(const Widget& child, const Widget& parent, JsonFields& root, size_t index) {
  const WidgetVolume& c = child.volume;
  const WidgetVolume& p = parent.volume;
  const float reach = c.box ? glm::length(c.half_size) + c.falloff : c.r_out;
  bool inside = true;
  if (!p.box) {
    inside = glm::length(c.center - p.center) + reach <= p.r_in;
  } else {
    const glm::vec3 local = glm::transpose(p.axes) * (c.center - p.center);
    for (int k = 0; k < 3; ++k) inside = inside && std::abs(local[k]) + reach <= p.half_size[k];
  }
  if (!inside)
    throw InputError(root.file(), "/widgets/" + std::to_string(index) + "/parent",
                     "widget \"" + child.id + "\" reaches " + std::to_string(reach) +
                         " from its center, outside the inner region of its parent \"" + parent.id + "\" (" +
                         (p.box ? "its box" : "r_in " + std::to_string(p.r_in)) + "); expected a child inside it");
}

DestinationFrames read_destination_frames(JsonFields& root) {
  DestinationFrames d;
  const Json* v = root.get("destination_frames");
  if (!v) return d;
  if (!root.has("widgets")) root.fail("destination_frames", "needs \"widgets\"; expected it only with them");
  if (!v->is_object()) root.fail("destination_frames", "expected an object {\"color\": [r, g, b], \"width\": pixels}");
  JsonFields f(*v, root.pointer("destination_frames"), root.file());
  d.enabled = true;
  d.color = f.vec3("color", d.color);
  if (!(d.color.r >= 0.0f && d.color.g >= 0.0f && d.color.b >= 0.0f))
    f.fail("color", "has a negative component; expected linear RGB >= 0");
  d.width = static_cast<float>(f.number("width", d.width));
  if (!(d.width > 0.0f && d.width <= 64.0f))
    f.fail("width", "is " + std::to_string(d.width) + "; expected a line width in pixels in (0, 64]");
  f.finish();
  return d;
}

}  // namespace

void read_widgets(JsonFields& root, Scene& scene) {
  scene.destination_frames = read_destination_frames(root);
  if (!root.has("widgets")) return;
  if (!scene.cameras.empty())
    root.fail("widgets",
              "cannot be combined with \"cameras\"; expected \"camera\": widgets blend with the default camera");
  scene.mode = ProjectionMode::Widgets;
  std::vector<std::string> ids, parent_ids, chain_ids;
  scene.widgets = root.list<Widget>(
      "widgets",
      [&](JsonFields& f) {
        Widget w = read_widget(f, parent_ids, chain_ids);
        for (size_t j = 0; j < ids.size(); ++j)
          if (ids[j] == w.id)
            f.fail("id", "\"" + w.id + "\" is already the id of /widgets/" + std::to_string(j) +
                             "; expected ids that differ");
        ids.push_back(w.id);
        return w;
      },
      {.min = 1, .max = kMaxWidgets, .what = "widgets"});
  std::vector<WidgetLinks> links(scene.widgets.size());
  for (size_t i = 0; i < scene.widgets.size(); ++i) {
    const std::string at = "/widgets/" + std::to_string(i);
    if (!parent_ids[i].empty()) links[i].parent = widget_index(scene.widgets, parent_ids[i], root, at + "/parent");
    if (!chain_ids[i].empty()) links[i].chain = widget_index(scene.widgets, chain_ids[i], root, at + "/chain");
    scene.widgets[i].parent = links[i].parent;
    scene.widgets[i].chain = links[i].chain;
  }
  try {
    check_widget_links(links, [&](int k) { return "\"" + scene.widgets[static_cast<size_t>(k)].id + "\""; });
  } catch (const InputError& e) {
    throw with_context(e, root.file(), "");
  }
  for (size_t i = 0; i < scene.widgets.size(); ++i)
    if (scene.widgets[i].parent >= 0)
      check_child_inside(scene.widgets[i], scene.widgets[static_cast<size_t>(scene.widgets[i].parent)], root, i);
}

}  // namespace pv
