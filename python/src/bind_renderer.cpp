// polyview.Renderer: one warm GL context for its life; render() and project() with the GIL
// released while the library works.
#include <memory>
#include <optional>
#include <string>

#include "arrays.h"
#include "bindings.h"
#include "core/enum_names.h"
#include "core/error.h"
#include "renderer_core.h"
#include "scene_arg.h"

namespace py = pybind11;

namespace pv::python {
namespace {

// The Python object: close() (or leaving a `with` block) gives the GL context back early; a
// render still running in another thread keeps its own reference until it is done.
struct PyRenderer {
  std::shared_ptr<RendererCore> core;
  std::shared_ptr<RendererCore> get() const {
    if (!core) throw RuntimeFailure("the Renderer is closed; expected a Renderer that is open");
    return core;
  }
};

Backend backend_argument(const std::string& name) {
  if (const std::optional<Backend> backend = enum_from_name<Backend>(name)) return *backend;
  throw InputError("", "backend", "\"" + name + "\" is not a backend; expected \"auto\", \"egl\" or \"osmesa\"");
}

// The AOV names asked for: "Z", "weights", "dominant".
void read_aovs(const py::handle& aovs, RenderRequest& request) {
  for (const py::handle& a : aovs) {
    const std::string name = py::str(a).cast<std::string>();
    if (name == "weights")
      request.weights = true;
    else if (name == "dominant")
      request.dominant = true;
    else if (name != "Z")
      throw InputError("", "aovs", "\"" + name + "\" is not an AOV; expected \"Z\", \"weights\" or \"dominant\"");
  }
}

py::object render(PyRenderer& self, const py::handle& scene, int frame, const py::handle& overrides,
                  const py::handle& aovs) {
  RenderRequest request{scene_argument(scene), frame, override_arguments(overrides)};
  if (!aovs.is_none()) read_aovs(aovs, request);
  const std::shared_ptr<RendererCore> core = self.get();
  Image image;
  {
    py::gil_scoped_release unlocked;
    image = core->render(request);
  }
  if (aovs.is_none()) return rgba_array(image);
  return image_arrays(image);
}

py::array_t<double> project(PyRenderer& self, const py::handle& scene, int frame, const py::handle& overrides) {
  const SceneInput input = scene_argument(scene);
  const std::vector<std::string> texts = override_arguments(overrides);
  const std::shared_ptr<RendererCore> core = self.get();
  VertexTable table;
  {
    py::gil_scoped_release unlocked;
    table = core->project(input, frame, texts);
  }
  const auto columns = static_cast<py::ssize_t>(table.columns.size());
  auto* owned = new std::vector<double>(std::move(table.values));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>({static_cast<py::ssize_t>(owned->size()) / columns, columns}, owned->data(),
                             free_when_done);
}

py::dict info(PyRenderer& self) {
  const std::shared_ptr<RendererCore> core = self.get();
  const ContextInfo& c = core->context_info();
  const RendererStats s = core->stats();
  py::dict d;
  d["backend"] = c.backend;
  d["device"] = c.device;
  d["gl_renderer"] = c.renderer;
  d["gl_version"] = c.version;
  d["renderers_made"] = s.renderers_made;
  d["meshes_loaded"] = s.meshes_loaded;
  d["setup_s"] = s.setup_s;
  d["load_s"] = s.load_s;
  return d;
}

constexpr const char* kRenderDoc = R"(render(scene, frame=0, overrides=None, aovs=None)

Renders one frame of `scene` as `polyview render` writes it to a float EXR: a float32 numpy array
(height, width, 4), linear RGB premultiplied by alpha (coverage), top row first.

scene: a scene file path, JSON text, or a dict (relative paths in text or a dict resolve in the
    working directory).
frame: the animation frame.
overrides: {JSON pointer: value}, applied as -D /pointer=value is (named so in errors).
aovs: a list of "Z", "weights", "dominant": returns a dict of arrays instead: "rgba" (h, w, 4),
    "Z" (h, w), "weights" (h, w, n cameras), "dominant" (h, w).

The scene's meshes stay loaded and uploaded while later scenes share its structure and its files
are unchanged (path, size, modification time). The GIL is released while it renders.
Raises InputError for bad input, RuntimeFailure for the rest.)";

}  // namespace

void bind_renderer(py::module_& m) {
  // close(): the reference dropped without the GIL, as the last one runs GL teardown.
  const auto close = [](PyRenderer& self) {
    std::shared_ptr<RendererCore> core = std::move(self.core);
    py::gil_scoped_release unlocked;
    core.reset();
  };
  py::class_<PyRenderer>(m, "Renderer", R"(Renderer(backend="auto")

One offscreen OpenGL 4.5 context (EGL, else OSMesa) kept for the Renderer's life, with the shaders
and meshes of the last scene structure it drew. Usable from any thread (calls are serialised on
the context's own thread); close() or a `with` block gives the context back early.)")
      .def(py::init([](const std::string& backend) {
             const Backend b = backend_argument(backend);
             py::gil_scoped_release unlocked;
             return PyRenderer{std::make_shared<RendererCore>(b)};
           }),
           py::arg("backend") = "auto")
      .def("render", &render, kRenderDoc, py::arg("scene"), py::arg("frame") = 0, py::arg("overrides") = py::none(),
           py::arg("aovs") = py::none())
      .def("project", &project, R"(project(scene, frame=0, overrides=None)

The frame's projected vertices as `polyview project -o FILE.csv` writes them: a float64 array,
one row per vertex of every mesh in scene order, columns mesh, vertex, x, y, z (canonical screen
space) and, for Singh's cameras or widgets, the weights w0..w{n-1}. The GIL is released.)",
           py::arg("scene"), py::arg("frame") = 0, py::arg("overrides") = py::none())
      .def_property_readonly("info", &info, "The GL context (backend, device, gl_renderer, gl_version) and counters")
      .def("close", close, "Gives the GL context back (once no render is running); later calls raise RuntimeFailure")
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__", [close](PyRenderer& self, py::args) { close(self); });
}

}  // namespace pv::python
