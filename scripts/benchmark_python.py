#!/usr/bin/env python3
"""The timings of scripts/benchmark-python.sh (read its header).
Usage: benchmark_python.py POLYVIEW OUT RENDERS DRAGON_FRAMES DRAGON_MESH WIDTH HEIGHT"""
import json
import math
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import polyview


def bunny_scene(i, n):
    a = 2 * math.pi * i / n  # 20 eyes on a circle around the bunny, a little above it
    eye = [-0.017 + 0.25 * math.sin(a), 0.16, -0.0015 + 0.25 * math.cos(a)]
    return {
        "output": {"width": 320, "height": 240, "samples": 4, "path": f"bunny_{i:02d}.exr", "bit_depth": 32},
        "camera": {"eye": eye, "center": [-0.017, 0.11, -0.0015], "fov_y": 40, "near": 0.01, "far": 10},
        "meshes": [{"file": "${POLYVIEW_DATA}/bunny.ply", "color": [0.75, 0.62, 0.5]}],
        "lights": [{"direction": [0.5, 1, 0.8]}, {"type": "headlight", "intensity": 0.4}],
    }


def bunny(polyview_binary, out, n):
    scenes = []
    for i in range(n):
        path = os.path.join(out, f"bunny_{i:02d}.json")
        with open(path, "w") as f:
            json.dump(bunny_scene(i, n), f)
        scenes.append(path)
    print(f"== {n} renders of the bunny, 320x240, samples 4, {n} camera eyes, each written as a float EXR")
    start = time.perf_counter()
    for i, path in enumerate(scenes):
        subprocess.run([polyview_binary, "render", path, "-o", os.path.join(out, f"cli_{i:02d}.exr"), "--log", "quiet"],
                       check=True, stdout=subprocess.DEVNULL)
    cli = time.perf_counter() - start
    print(f"CLI, one process per scene: {cli:.2f} s ({cli / n * 1000:.0f} ms a frame)")
    start = time.perf_counter()
    with polyview.Renderer() as r:
        for i, path in enumerate(scenes):
            polyview.write_image(os.path.join(out, f"py_{i:02d}.exr"), r.render(path))
        made = r.info["renderers_made"]
    py = time.perf_counter() - start
    print(f"Python, one Renderer: {py:.2f} s ({py / n * 1000:.0f} ms a frame; meshes loaded {made} time(s))")
    print(f"Python / CLI wall time: {py / cli:.2f}x")
    for i in range(n):
        a = polyview.read_image(os.path.join(out, f"cli_{i:02d}.exr"))
        b = polyview.read_image(os.path.join(out, f"py_{i:02d}.exr"))
        if not np.array_equal(a, b):
            sys.exit(f"frame {i} differs between the CLI and the Renderer")
    print(f"(all {n} frames equal between the two)")


def python_orbit(path, frames, out):
    """The orbit through one Renderer, each frame written as EXR half on a writer thread while the
    next one renders (the GIL is released in both), as the CLI's writer thread does."""
    os.makedirs(out, exist_ok=True)
    with polyview.Renderer() as r, ThreadPoolExecutor(max_workers=1) as writer:
        written = [writer.submit(polyview.write_image, os.path.join(out, f"f_{f:04d}.exr"), r.render(path, frame=f),
                                 None, 16) for f in range(frames)]
        for w in written:
            w.result()


def dragon(polyview_binary, out, frames, mesh, width, height, runs):
    scene = {
        "output": {"width": width, "height": height, "samples": 1, "path": "seq/f_####.exr", "bit_depth": 16},
        "camera": {"eye": [0, 0.15, 0.32], "center": [0, 0.12, 0], "fov_y": 40, "near": 0.01, "far": 10},
        "meshes": [{"file": "${POLYVIEW_DATA}/dragon/" + mesh, "color": [0.28, 0.42, 0.22], "back_faces": "cull"}],
        "lights": [{"direction": [0.5, 1, 0.8]}, {"type": "headlight", "intensity": 0.4}],
        "animation": {"start": 0, "end": frames - 1,
                      "orbits": [{"camera": "/camera", "center": [0, 0.12, 0], "degrees": 360}]},
    }
    path = os.path.join(out, "orbit.json")
    with open(path, "w") as f:
        json.dump(scene, f)
    print(f"== {frames}-frame orbit of the dragon ({mesh}), {width}x{height}, samples 1, EXR half, {runs} runs of "
          "each, interleaved; wall time of the whole run (set-up, mesh load and writes included)")
    cli, py = [], []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run([polyview_binary, "render", path, "-o", os.path.join(out, "seq", "f_####.exr"), "--log", "quiet"],
                       check=True, stdout=subprocess.DEVNULL)
        cli.append(time.perf_counter() - start)
        start = time.perf_counter()
        python_orbit(path, frames, os.path.join(out, "py"))
        py.append(time.perf_counter() - start)
    print("CLI, one process, in-process sequence: " + ", ".join(f"{t:.2f} s" for t in cli) +
          f" (best {frames / min(cli):.2f} frames/s)")
    print("Python, one Renderer, writes on a writer thread: " + ", ".join(f"{t:.2f} s" for t in py) +
          f" (best {frames / min(py):.2f} frames/s)")
    print(f"Python / CLI wall time, best runs: {min(py) / min(cli):.2f}x")


def main():
    polyview_binary, out, renders, dragon_frames, mesh, width, height = sys.argv[1:8]
    bunny(polyview_binary, out, int(renders))
    runs = 1 if os.environ.get("POLYVIEW_BENCH_QUICK") else 2
    dragon(polyview_binary, out, int(dragon_frames), mesh, int(width), int(height), runs)


if __name__ == "__main__":
    main()
