// validate(scene): `polyview validate` as a function (batch/scene_check.h), its findings as a dict.
#include "batch/scene_check.h"
#include "bindings.h"
#include "scene/json_fields.h"
#include "scene_arg.h"

namespace py = pybind11;

namespace pv::python {
namespace {

py::dict findings(const SceneCheck& check) {
  const Scene& s = check.scene;
  py::dict d;
  d["mode"] = std::string(projection_mode_name(s.mode));
  d["width"] = s.output.width;
  d["height"] = s.output.height;
  d["scene_hash"] = s.hash;
  py::list meshes, srfs, placements;
  for (const MeshCheck& m : check.meshes)
    meshes.append(py::dict(py::arg("vertices") = m.vertices, py::arg("triangles") = m.triangles,
                           py::arg("lo") = py::make_tuple(m.lo.x, m.lo.y, m.lo.z),
                           py::arg("hi") = py::make_tuple(m.hi.x, m.hi.y, m.hi.z)));
  for (const SrfCheck& c : check.srfs)
    srfs.append(py::dict(py::arg("pointer") = c.pointer, py::arg("id") = c.id, py::arg("solutions") = c.solutions));
  for (const PlacementCheck& c : check.placements)
    placements.append(py::dict(py::arg("pointer") = c.pointer, py::arg("views") = c.views, py::arg("range") = c.range));
  d["meshes"] = meshes;
  d["srfs"] = srfs;
  d["placements"] = placements;
  return d;
}

py::dict validate(const py::handle& scene, const py::handle& overrides, bool load_meshes) {
  const SceneInput input = scene_argument(scene);
  JobOptions job;
  job.scene = input.file;
  job.overrides = override_arguments(overrides);
  SceneCheck check;
  {
    py::gil_scoped_release unlocked;
    if (input.in_memory) job.document = parse_json_text(input.text, input.file, "scene");
    check = check_scene(job, load_meshes);
  }
  return findings(check);
}

}  // namespace

void bind_validate(py::module_& m) {
  m.def("validate", &validate, R"(validate(scene, overrides=None, load_meshes=True)

Checks a scene as `polyview validate` does, without rendering: every frame of its animation, its
mesh files (unless load_meshes=False), or an augmented panorama's object movies and SRFs.
Returns what it found: mode, width, height, scene_hash, meshes (vertices, triangles, world
bounds lo/hi), srfs, placements. Raises InputError naming what is wrong.)",
        py::arg("scene"), py::arg("overrides") = py::none(), py::arg("load_meshes") = true);
}

}  // namespace pv::python
