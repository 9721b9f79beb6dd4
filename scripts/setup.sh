#!/usr/bin/env bash
# Installs polyview's build dependencies from Debian (non-interactive, idempotent: only what is
# missing), then configures and builds Release into build/. Usage: scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake ninja-build g++ pkg-config git ca-certificates
  libegl-dev libegl-mesa0 libgl1-mesa-dri libgl-dev libosmesa6-dev   # EGL + OSMesa (Mesa llvmpipe)
  libglm-dev nlohmann-json3-dev libtinygltf-dev libcli11-dev zlib1g-dev
  libopenimageio-dev openimageio-tools libopenexr-dev libopencv-dev   # OIIO's CMake config names OpenCV's headers
  libassimp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libembree-dev   # Embree 3: ray casting (the keyframe panorama's ROI centers)
  libssl-dev      # OpenSSL libcrypto: sha256 of outputs for the per-frame records
  time            # GNU time: the bad-input suite's peak memory of each case (tests/bad_inputs)
  chromium   # the golden HTML report is tested in headless Chromium (tests/golden/run_check_report.sh)
  # tests/slurm: a real single-node Slurm cluster (scripts/slurm/local-cluster.sh). No debconf
  # questions; their services are not started (slurmctld/slurmd need /etc/slurm/slurm.conf, which
  # is not installed; under systemd munge would start its own munged on /run/munge, unused here).
  slurmctld slurmd slurm-client munge
  libqhull-dev    # Qhull: the spherical triangulation of object movie views
  libopencv-contrib-dev   # ximgproc: the global smoother of the disparity refinement (lib/ibr)
  opencv-doc      # Middlebury Aloe stereo pair (disparity benchmark and test) and the bunny
  blender-data    # equirectangular HDR panoramas (studiolights/world/*.exr): the dewarp and SRF tests
  python3-jsonschema   # tests/schema: scenes/schema.json under a real JSON Schema validator
  python3-skimage # scikit-image's SSIM: the reference for compare --ssim (tests/unit/compare_ssim_skimage.py)
  # The Python module (python/, docs/PYTHON.md): built with pybind11 against Debian's python3,
  # whose numpy it returns frames in; its tests run under pytest (tests/python).
  pybind11-dev python3-dev python3-numpy python3-pytest
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
