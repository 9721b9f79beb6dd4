"""Renderer.render against the CLI's float EXR of the same scene, and the ways to give a scene."""
import json

import numpy as np
import pytest

import polyview
from conftest import animated_scene, cli_exr, linear_scene, max_difference, singh_scene, write_scene

TOLERANCE = 1e-6  # the bound; the same library on the same GL gives the same floats


@pytest.mark.parametrize("make", [linear_scene, singh_scene], ids=["linear", "singh"])
def test_render_equals_the_cli_float_exr(renderer, tmp_path, make):
    path = write_scene(str(tmp_path), make())
    rgba = renderer.render(path)
    assert rgba.dtype == np.float32 and rgba.shape == (48, make()["output"]["width"], 4)
    assert rgba.flags.c_contiguous and not rgba.flags.owndata  # the renderer's buffer, not a copy
    assert rgba[..., 3].max() > 0.5, "nothing was drawn"
    assert max_difference(rgba, cli_exr(tmp_path, path)["rgba"]) <= TOLERANCE


def test_animated_frame_equals_the_cli_frame(renderer, tmp_path):
    path = write_scene(str(tmp_path), animated_scene())
    frame3 = renderer.render(path, frame=3)
    assert max_difference(frame3, cli_exr(tmp_path, path, frame=3)["rgba"]) <= TOLERANCE
    assert max_difference(frame3, renderer.render(path, frame=0)) > 0.01  # the orbit moved


def test_aovs_equal_the_cli_channels(renderer, tmp_path):
    scene = singh_scene()
    scene["output"]["aovs"] = ["weights", "dominant"]
    path = write_scene(str(tmp_path), scene)
    frame = renderer.render(path, aovs=["Z", "weights", "dominant"])
    cli = cli_exr(tmp_path, path)
    assert set(frame) == {"rgba", "Z", "weights", "dominant"}
    assert frame["weights"].shape == (48, 80, 2)
    assert max_difference(frame["rgba"], cli["rgba"]) <= TOLERANCE
    assert max_difference(frame["Z"], cli["Z"]) <= TOLERANCE
    # read_image names the file's singh.w0, singh.w1 and singh.dominant channels so too.
    assert max_difference(frame["weights"], cli["weights"]) <= TOLERANCE
    assert max_difference(frame["dominant"], cli["dominant"]) <= TOLERANCE
    assert set(np.unique(frame["dominant"])) == {-1.0, 0.0, 1.0}


def test_dict_json_text_and_path_scenes_agree(renderer, tmp_path):
    scene = linear_scene()
    from_path = renderer.render(write_scene(str(tmp_path), scene))
    assert np.array_equal(renderer.render(scene), from_path)
    assert np.array_equal(renderer.render(json.dumps(scene)), from_path)
    assert np.array_equal(renderer.render(tmp_path / "scene.json"), from_path)  # os.PathLike


def test_overrides_behave_as_defines(renderer, tmp_path):
    path = write_scene(str(tmp_path), linear_scene())
    defines = {"/camera/fov_y": 25, "/meshes/0/color": [0.2, 0.3, 0.9], "/output/background": [1, 1, 1, 1]}
    rendered = renderer.render(path, overrides=defines)
    cli = cli_exr(tmp_path, path, defines=[(k, json.dumps(v)) for k, v in defines.items()])
    assert max_difference(rendered, cli["rgba"]) <= TOLERANCE
    assert max_difference(rendered, renderer.render(path)) > 0.1  # they changed the frame
    # An override changes the size: a new render target, same answer as the CLI.
    wide = renderer.render(path, overrides={"/output/width": 96})
    assert wide.shape == (48, 96, 4)
    assert max_difference(wide, cli_exr(tmp_path, path, defines=[("/output/width", "96")])["rgba"]) <= TOLERANCE


def test_a_rewritten_mesh_file_is_read_again(renderer, tmp_path):
    import os
    import shutil
    import subprocess
    from conftest import POLYVIEW
    # Two different PLY meshes written by `polyview project` under one name, in turn.
    scene = linear_scene()
    first = write_scene(str(tmp_path), scene, "mug.json")
    subprocess.run([POLYVIEW, "project", first, "-o", str(tmp_path / "mug.ply")], check=True, capture_output=True)
    scene["meshes"] = [{"procedural": "sphere"}]
    second = write_scene(str(tmp_path), scene, "sphere.json")
    subprocess.run([POLYVIEW, "project", second, "-o", str(tmp_path / "sphere.ply")], check=True, capture_output=True)
    mesh = tmp_path / "mesh.ply"
    shutil.copy(tmp_path / "mug.ply", mesh)
    scene["meshes"] = [{"file": str(mesh)}]
    before = renderer.render(scene)
    shutil.copy(tmp_path / "sphere.ply", mesh)
    os.utime(mesh, ns=(os.stat(mesh).st_mtime_ns + 10**9,) * 2)  # a later modification time, surely
    after = renderer.render(scene)
    assert max_difference(before, after) > 0.1


def test_meshes_are_loaded_once_across_structures(tmp_path):
    import shutil
    from conftest import POLYVIEW
    import subprocess
    # A mesh file (the mug, written by `polyview project`) rendered at two sizes: two renderers,
    # one load; the same frames as fresh Renderers give.
    path = write_scene(str(tmp_path), linear_scene(), "mug.json")
    subprocess.run([POLYVIEW, "project", path, "-o", str(tmp_path / "mug.ply")], check=True, capture_output=True)
    scene = linear_scene()
    scene["meshes"] = [{"file": str(tmp_path / "mug.ply"), "color": [0.8, 0.5, 0.2]}]
    with polyview.Renderer() as r:
        small = r.render(scene)
        large = r.render(scene, overrides={"/output/width": 96})
        r.project(scene)
        assert (r.info["renderers_made"], r.info["meshes_loaded"]) == (2, 1)
    with polyview.Renderer() as fresh:
        assert np.array_equal(fresh.render(scene, overrides={"/output/width": 96}), large)
    assert small.shape == (48, 64, 4) and large.shape == (48, 96, 4)
