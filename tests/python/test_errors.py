"""Every class of bad input raises polyview.InputError with the CLI's line and the right place;
nothing exits or crashes the interpreter."""
import json

import pytest

import polyview
from conftest import cli_error_line, linear_scene, write_scene


def bad(change):
    scene = linear_scene()
    change(scene)
    return scene


# (name, the scene file's text or a change of the scene, the place the error names)
CASES = [
    ("unknown_key", bad(lambda s: s["camera"].update(fovy=30)), "/camera/fovy"),
    ("value_out_of_range", bad(lambda s: s["camera"].update(fov_y=200)), "/camera/fov_y"),
    ("wrong_type", bad(lambda s: s["output"].update(width="wide")), "/output/width"),
    ("no_meshes", bad(lambda s: s.update(meshes=[])), "/meshes"),
    ("missing_mesh_file", bad(lambda s: s["meshes"].append({"file": "/nonexistent/mesh.ply"})), "/meshes/2/file"),
    ("bad_procedural", bad(lambda s: s["meshes"].append({"procedural": "teapot"})), "/meshes/2/procedural"),
    ("bad_mesh_file", bad(lambda s: s["meshes"].append({"file": "mesh.ply"})), "header"),
    ("invalid_json", '{"output": {"width": 64,,}}', "line 1, column 25"),
]


@pytest.mark.parametrize("name,scene,place", CASES, ids=[c[0] for c in CASES])
def test_bad_scene_gives_the_cli_line(renderer, tmp_path, name, scene, place):
    path = str(tmp_path / f"{name}.json")
    (tmp_path / "mesh.ply").write_text("ply\nformat ascii 1.0\nelement vertex two\nend_header\n")
    with open(path, "w") as f:
        f.write(scene if isinstance(scene, str) else json.dumps(scene))
    with pytest.raises(polyview.InputError) as caught:
        renderer.render(path)
    e = caught.value
    assert str(e) == cli_error_line("render", path, "-o", str(tmp_path / "x_####.exr"))
    if name == "bad_mesh_file":  # the mesh file's own diagnostic, reached from /meshes/2
        assert e.file == str(tmp_path / "mesh.ply") and "/meshes/2" in e.message
    else:
        assert (e.file, e.place) == (path, place)
    assert str(e).startswith(e.file) and e.message in str(e)
    with pytest.raises(polyview.InputError) as again:  # the same from validate()
        polyview.validate(path)
    assert str(again.value) == str(e)


def test_missing_scene_file(renderer, tmp_path):
    path = str(tmp_path / "none.json")
    with pytest.raises(polyview.InputError) as caught:
        renderer.render(path)
    assert caught.value.file == path and str(caught.value) == cli_error_line("validate", path)


def test_bad_override_names_the_define(renderer, tmp_path):
    path = write_scene(str(tmp_path), linear_scene())
    with pytest.raises(polyview.InputError) as caught:
        renderer.render(path, overrides={"/camrea/fov_y": 30})
    e = caught.value
    assert e.place == "/camrea/fov_y" and "did you mean /camera/fov_y" in e.message
    assert str(e) == cli_error_line("validate", path, "-D", "/camrea/fov_y=30")
    with pytest.raises(polyview.InputError) as caught:
        renderer.render(path, overrides={"/camera/fov_y": 500})
    assert caught.value.place == "/camera/fov_y" and "set by -D /camera/fov_y=500" in caught.value.message


def test_bad_in_memory_scenes_are_named_so(renderer):
    with pytest.raises(polyview.InputError) as caught:
        renderer.render('{"output": [}')
    assert caught.value.file == "<string>" and caught.value.place.startswith("line 1, column")
    with pytest.raises(polyview.InputError) as caught:
        renderer.render(bad(lambda s: s["camera"].update(fovy=30)))
    assert (caught.value.file, caught.value.place) == ("<dict>", "/camera/fovy")


def test_bad_arguments(renderer):
    with pytest.raises(polyview.InputError) as caught:
        renderer.render(linear_scene(), aovs=["normals"])
    assert caught.value.place == "aovs"
    with pytest.raises(polyview.InputError) as caught:  # weights need Singh's cameras or widgets
        renderer.render(linear_scene(), aovs=["weights"])
    assert caught.value.place == "aovs"
    with pytest.raises(polyview.InputError) as caught:
        polyview.Renderer(backend="vulkan")
    assert caught.value.place == "backend"
    with pytest.raises(TypeError):
        renderer.render(42)
    with pytest.raises(polyview.InputError):
        polyview.read_image("/nonexistent/image.exr")
    assert isinstance(caught.value, ValueError)  # an InputError is a ValueError too


def test_a_closed_renderer_raises_runtime_failure():
    r = polyview.Renderer()
    r.close()
    with pytest.raises(polyview.RuntimeFailure):
        r.render(linear_scene())


def test_the_renderer_still_works_after_errors(renderer):
    with pytest.raises(polyview.InputError):
        renderer.render(bad(lambda s: s.update(meshes=[])))
    assert renderer.render(linear_scene())[..., 3].max() > 0.5
