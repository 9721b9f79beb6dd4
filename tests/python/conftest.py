"""Shared fixtures of the Python module's tests: the CLI to compare with, small procedural scenes
(no test data needed), and a Renderer per test module."""
import json
import os
import subprocess

import numpy as np
import pytest

import polyview

POLYVIEW = os.environ.get("POLYVIEW_BINARY", "polyview")


def linear_scene(width=64, height=48):
    return {
        "output": {"width": width, "height": height, "samples": 4, "path": "out/linear_####.exr", "bit_depth": 32,
                   "background": [0.1, 0.2, 0.3, 0.5]},
        "camera": {"eye": [0.4, 0.3, 3.0], "center": [0, 0, 0], "fov_y": 40, "near": 0.1, "far": 20},
        "meshes": [{"procedural": "knotted_mug", "color": [0.8, 0.5, 0.2]},
                   {"procedural": "box", "transform": {"translate": [0.9, -0.4, -0.5], "scale": 0.3}}],
        "lights": [{"direction": [0.5, 1, 0.8]}, {"type": "headlight", "intensity": 0.4}],
    }


def singh_scene(width=80, height=48):
    camera = {"eye": [0, 0, 0], "fov_y": 40, "near": 0.1, "far": 30,
              "directional": {"intensity": 1, "radius": 1.5, "decay": 2}}
    return {
        "output": {"width": width, "height": height, "samples": 2, "path": "out/singh_####.exr", "bit_depth": 32},
        "cameras": [dict(camera, center=[-1.5, 0, -2.6], viewport={"sx": 0.6, "sy": 0.6, "tx": -0.4}),
                    dict(camera, center=[1.5, 0, -2.6], viewport={"sx": 0.6, "sy": 0.6, "tx": 0.4})],
        "meshes": [{"procedural": "sphere", "transform": {"translate": [-1.5, 0, -2.6], "scale": 0.4}},
                   {"procedural": "helix", "transform": {"translate": [1.5, 0, -2.6], "scale": 0.45}}],
    }


def animated_scene():
    scene = linear_scene()
    scene["animation"] = {"start": 0, "end": 7, "orbits": [{"camera": "/camera", "center": [0, 0, 0], "degrees": 90}]}
    return scene


def write_scene(folder, scene, name="scene.json"):
    path = os.path.join(folder, name)
    with open(path, "w") as f:
        json.dump(scene, f)
    return path


def cli(*args, check=True):
    """Runs the CLI; returns the completed process (stdout, stderr as text)."""
    result = subprocess.run([POLYVIEW, *args], capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError(f"polyview {' '.join(args)}: exit {result.returncode}: {result.stderr}")
    return result


def cli_exr(tmp_path, scene_path, frame=0, defines=()):
    """The CLI's float EXR of a frame, read back through the image layer (all channels)."""
    out = str(tmp_path / "cli_####.exr")
    args = ["render", scene_path, "--frame", str(frame), "-o", out, "--log", "quiet"]
    for pointer, value in defines:
        args += ["-D", f"{pointer}={value}"]
    cli(*args)
    return polyview.read_image(out.replace("####", f"{frame:04d}"), aovs=True)


def cli_error_line(*args):
    """The one line the CLI prints for bad input (exit 2)."""
    result = cli(*args, check=False)
    assert result.returncode == 2, (result.returncode, result.stderr)
    return result.stderr.strip().splitlines()[-1]


@pytest.fixture(scope="module")
def renderer():
    with polyview.Renderer() as r:
        yield r


def max_difference(a, b):
    assert a.shape == b.shape, (a.shape, b.shape)
    return float(np.max(np.abs(a.astype(np.float64) - b.astype(np.float64))))
