"""project() against `polyview project`'s CSV; read_image/write_image through the image layer;
compare() against `polyview compare --json`; validate() against `polyview validate`."""
import json

import numpy as np
import pytest

import polyview
from conftest import animated_scene, cli, linear_scene, singh_scene, write_scene


def cli_csv(tmp_path, scene_path, frame=0):
    out = tmp_path / f"cli_{frame}.csv"
    cli("project", scene_path, "-o", str(out), "--frame", str(frame))
    with open(out) as f:
        header = f.readline().strip().split(",")
    return header, np.loadtxt(out, delimiter=",", skiprows=1, ndmin=2)


@pytest.mark.parametrize("make", [linear_scene, singh_scene], ids=["linear", "singh"])
def test_project_equals_the_csv(renderer, tmp_path, make):
    path = write_scene(str(tmp_path), make())
    table = renderer.project(path)
    header, csv = cli_csv(tmp_path, path)
    assert table.shape == csv.shape and table.shape[1] == len(header)
    assert header[:5] == ["mesh", "vertex", "x", "y", "z"]
    # The CSV's %.9g round-trips each float: equal as float32, bit for bit.
    assert np.array_equal(table.astype(np.float32), csv.astype(np.float32))


def test_project_follows_the_frame(renderer, tmp_path):
    path = write_scene(str(tmp_path), animated_scene())
    frame3 = renderer.project(path, frame=3)
    assert np.array_equal(frame3.astype(np.float32), cli_csv(tmp_path, path, frame=3)[1].astype(np.float32))
    assert not np.array_equal(frame3, renderer.project(path, frame=0))  # the camera orbits


def test_write_then_read_round_trips(tmp_path):
    rng = np.random.default_rng(7)
    rgba = rng.random((12, 20, 4), dtype=np.float32)
    rgba[..., :3] *= rgba[..., 3:]  # premultiplied
    polyview.write_image(tmp_path / "a.exr", rgba, metadata={"study": "round trip"})
    assert np.array_equal(polyview.read_image(tmp_path / "a.exr"), rgba)
    polyview.write_image(str(tmp_path / "a.png"), rgba, bit_depth=16)
    png = polyview.read_image(tmp_path / "a.png")
    assert png.shape == rgba.shape and np.abs(png - rgba).max() < 2e-3  # 16-bit sRGB, straight alpha
    rgb = polyview.read_image(tmp_path / "a.exr")[..., :3]
    polyview.write_image(tmp_path / "rgb.exr", rgb)  # three channels: opaque
    assert np.all(polyview.read_image(tmp_path / "rgb.exr")[..., 3] == 1)
    with pytest.raises(ValueError):
        polyview.write_image(tmp_path / "bad.exr", np.zeros((4, 4)))
    with pytest.raises(polyview.InputError):
        polyview.write_image(tmp_path / "bad.tif", rgba)
    assert not (tmp_path / "bad.exr").exists() and not (tmp_path / "bad.tif").exists()


def test_compare_equals_the_cli_json(renderer, tmp_path):
    path = write_scene(str(tmp_path), linear_scene())
    a = renderer.render(path)
    b = a.copy()
    b[10:20, 10:20, 0] += 0.05
    polyview.write_image(tmp_path / "a.exr", a)
    polyview.write_image(tmp_path / "b.exr", b)
    same = polyview.compare(tmp_path / "a.exr", tmp_path / "a.exr")
    assert same["verdict"] == "pass" and same["max_error"] == 0
    options = {"fail": 0.01, "failpercent": 1, "warn": 0.001}
    result = polyview.compare(tmp_path / "b.exr", tmp_path / "a.exr", diff=str(tmp_path / "diff.png"), scale=8,
                              **options)
    run = cli("compare", str(tmp_path / "b.exr"), str(tmp_path / "a.exr"), "--json", "--fail", "0.01",
              "--failpercent", "1", "--warn", "0.001", check=False)
    expected = json.loads(run.stdout)
    assert run.returncode == 2 and result["verdict"] == "fail"
    assert {k: (list(v) if isinstance(v, tuple) else v) for k, v in result.items()} == expected
    assert (tmp_path / "diff.png").exists()
    missing = polyview.compare(tmp_path / "none.exr", tmp_path / "a.exr")
    assert missing["verdict"] == "file-error" and "none.exr" in missing["message"]
    with pytest.raises(TypeError):
        polyview.compare(tmp_path / "a.exr", tmp_path / "a.exr", failpercentage=1)


def test_validate_reports_what_the_cli_prints(tmp_path):
    path = write_scene(str(tmp_path), singh_scene())
    found = polyview.validate(path)
    printed = cli("validate", path).stdout.splitlines()
    assert printed[0].endswith(f"ok (2 meshes, 80x48, scene hash {found['scene_hash']})")
    assert found["mode"] == "singh" and len(found["meshes"]) == 2
    m = found["meshes"][0]
    assert printed[1].startswith(f"  /meshes/0: {m['vertices']} vertices, {m['triangles']} triangles")
    assert polyview.validate(singh_scene())["scene_hash"] == found["scene_hash"]  # a dict: the same scene
    assert polyview.validate(path, load_meshes=False)["meshes"] == []
    with pytest.raises(polyview.InputError) as caught:
        polyview.validate(path, overrides={"/cameras/0/fov_y": 0})
    assert caught.value.place == "/cameras/0/fov_y"


def test_contact_sheet_equals_the_cli_sheet(renderer, tmp_path):
    paths = []
    for i, fov in enumerate((30, 40, 50)):
        paths.append(str(tmp_path / f"fov_{fov}.png"))
        polyview.write_image(paths[-1], renderer.render(linear_scene(), overrides={"/camera/fov_y": fov}))
    cli("contact", *paths, "-o", str(tmp_path / "cli_sheet.png"), "--columns", "2", "--width", "100")
    frames = [polyview.read_image(p) for p in paths]
    sheet = polyview.contact_sheet(frames, labels=[p.rsplit("/", 1)[1] for p in paths], columns=2, thumb_width=100)
    polyview.write_image(tmp_path / "py_sheet.png", sheet)
    assert np.array_equal(polyview.read_image(tmp_path / "py_sheet.png"), polyview.read_image(tmp_path / "cli_sheet.png"))
    with pytest.raises(polyview.InputError) as caught:
        polyview.contact_sheet(frames, thumb_width=8)
    assert caught.value.place == "thumb_width"
