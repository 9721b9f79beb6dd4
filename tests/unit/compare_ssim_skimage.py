#!/usr/bin/env python3
"""polyview compare --ssim against scikit-image's structural_similarity (Wang et al. 2004 with the
paper's Gaussian window: sigma 1.5, K1 0.01, K2 0.03, population covariances, data range 1), on
the pairs of test_image_metrics.cpp and on random images, RGB and grey.
Usage: compare_ssim_skimage.py POLYVIEW. Exit 77 (skipped) without python3-skimage."""
import json
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
    from skimage.metrics import structural_similarity
except ImportError:
    # A failure under CI=true or POLYVIEW_REQUIRE_DATA=1 (scripts/test.sh): setup.sh installs it.
    required = os.environ.get("CI") == "true" or os.environ.get("POLYVIEW_REQUIRE_DATA") == "1"
    print("compare_ssim_skimage: no python3-skimage (scripts/setup.sh installs it); " +
          ("failed: required here" if required else "skipped"))
    sys.exit(1 if required else 77)

W, H = 48, 40


def pattern(x, y, c):
    return (x * 7 + y * 3 + c * 50 + ((x // 8 + y // 8) % 2) * 60) % 256


def perturbed(x, y, c):
    return min(255, max(0, pattern(x, y, c) + (x * 13 + y * 29 + c * 7) % 31 - 15))


def from_formula(f, channels=3):
    return np.array([[[f(x, y, c) for c in range(channels)] for x in range(W)] for y in range(H)], np.uint8)


def write_pnm(path, codes):
    grey = codes.shape[2] == 1
    with open(path, "wb") as out:
        out.write(b"%s\n%d %d\n255\n" % (b"P5" if grey else b"P6", codes.shape[1], codes.shape[0]))
        out.write(codes.tobytes())


def main():
    polyview = sys.argv[1]
    rng = np.random.default_rng(7)
    pairs = [(from_formula(pattern), from_formula(perturbed)),
             (from_formula(pattern, 1), from_formula(perturbed, 1))]
    for shape in [(40, 48, 3), (23, 61, 3), (64, 64, 1)]:
        a = rng.integers(0, 256, shape, dtype=np.uint8)
        noise = rng.integers(-40, 41, shape)
        pairs.append((a, np.clip(a.astype(int) + noise, 0, 255).astype(np.uint8)))
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for i, (a, b) in enumerate(pairs):
            ext = "pgm" if a.shape[2] == 1 else "ppm"
            pa, pb = os.path.join(tmp, "a%d.%s" % (i, ext)), os.path.join(tmp, "b%d.%s" % (i, ext))
            write_pnm(pa, a)
            write_pnm(pb, b)
            out = subprocess.run([polyview, "compare", "--json", "--ssim", pa, pb], capture_output=True, text=True)
            ours = json.loads(out.stdout)["ssim"]
            fa, fb = a.astype(np.float64) / 255.0, b.astype(np.float64) / 255.0
            theirs = structural_similarity(fa, fb, channel_axis=2, gaussian_weights=True, sigma=1.5,
                                           use_sample_covariance=False, data_range=1.0)
            ok = abs(ours - theirs) < 1e-7
            failures += not ok
            print("%s %dx%dx%d: polyview %.10f, skimage %.10f" % ("ok  " if ok else "FAIL", a.shape[1], a.shape[0],
                                                                   a.shape[2], ours, theirs))
    print("%d passed, %d failed" % (len(pairs) - failures, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
