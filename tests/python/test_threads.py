"""Renderers in threads: two in one process, and a render that lets other Python threads run."""
import threading
import time

import numpy as np

import polyview
from conftest import linear_scene, singh_scene


def test_two_renderers_in_one_process():
    a, b = polyview.Renderer(), polyview.Renderer()
    first_a, first_b = a.render(linear_scene()), b.render(singh_scene())
    assert np.array_equal(a.render(singh_scene()), b.render(singh_scene()))
    assert np.array_equal(b.render(linear_scene()), first_a)
    a.close()  # b's context is its own: it renders on
    assert np.array_equal(b.render(singh_scene()), first_b)
    b.close()


def test_renderers_in_parallel_threads_agree():
    results = {}

    def work(name):
        with polyview.Renderer() as r:
            results[name] = [r.render(linear_scene(), overrides={"/camera/fov_y": 30 + i}) for i in range(3)]

    threads = [threading.Thread(target=work, args=(n,)) for n in ("a", "b")]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(x, y) for x, y in zip(results["a"], results["b"]))


def test_a_render_in_a_thread_lets_python_run(renderer):
    big = linear_scene(1024, 768)
    big["output"]["samples"] = 8
    big["meshes"][0]["subdivide"] = 2
    renderer.render(big)  # the renderer is made for this scene: the timed call only draws
    start = time.perf_counter()
    renderer.render(big)
    alone = time.perf_counter() - start
    done = threading.Event()
    thread = threading.Thread(target=lambda: (renderer.render(big), done.set()))
    ticks = []
    thread.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    thread.join()
    gaps = np.diff(ticks) if len(ticks) > 1 else np.array([alone])
    # With the GIL held the main thread would stop for the whole render; released, it keeps ticking.
    assert alone > 0.05, f"the render took {alone:.3f} s: too short to tell"
    assert len(ticks) >= 10 and gaps.max() < alone / 2, (len(ticks), gaps.max(), alone)


def test_one_renderer_from_several_threads(renderer):
    expected = renderer.render(singh_scene())
    results = []
    threads = [threading.Thread(target=lambda: results.append(renderer.render(singh_scene()))) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 4 and all(np.array_equal(r, expected) for r in results)
