#!/usr/bin/env python3
"""scenes/schema.json is a JSON Schema (Draft 2020-12) that accepts every good scene and rejects
bad ones: checked against the metaschema with a real validator (Debian's python3-jsonschema),
then the shipped and test scenes, then mutated copies of real scenes. With POLYVIEW given, each
mutation also goes through `polyview validate`, which must agree: a scene the schema rejects, the
loader rejects at a JSON pointer of that scene; a variant the schema accepts, the loader accepts.

Usage: check_schema.py SOURCE_DIR [POLYVIEW]   (exit 0: all agree; 1: a check failed)"""
import concurrent.futures
import copy
import glob
import json
import os
import re
import subprocess
import sys
import tempfile

try:
    from jsonschema import Draft202012Validator
    from jsonschema.exceptions import best_match
except ImportError:  # a missing validator is a failure, not a skip
    print("check_schema: python3-jsonschema is not installed (apt-get install python3-jsonschema; "
          "scripts/setup.sh lists it)", file=sys.stderr)
    sys.exit(1)

SRC = os.path.abspath(sys.argv[1])
POLYVIEW = os.path.abspath(sys.argv[2]) if len(sys.argv) > 2 else None
failures = []


def fail(message):
    failures.append(message)
    print("FAIL: " + message)


def load(rel):
    with open(os.path.join(SRC, rel)) as f:
        return json.load(f)


with open(os.path.join(SRC, "scenes/schema.json")) as f:
    schema = json.load(f)
Draft202012Validator.check_schema(schema)  # raises SchemaError: the schema itself is malformed
validator = Draft202012Validator(schema)
print("schema.json: a valid Draft 2020-12 schema")


def errors(doc):
    return list(validator.iter_errors(doc))


def describe(errs):
    e = best_match(errs)
    return "%s: %s" % (e.json_path, e.message[:200])


# --- files that must be accepted --------------------------------------------------------------
scene_files = sorted(p for p in glob.glob("scenes/*.json", root_dir=SRC) if p != "scenes/schema.json")
if len(scene_files) < 30:  # the shipped scenes (37 today): a wrong SOURCE_DIR must not pass
    fail("only %d scenes found under %s/scenes; expected the shipped ones" % (len(scene_files), SRC))
# Golden cases whose scene.json is their own file (the others link into scenes/, checked above).
golden_files = sorted(p for p in glob.glob("tests/golden/*/scene.json", root_dir=SRC)
                      if not os.path.islink(os.path.join(SRC, p)))
good_files = scene_files + golden_files + ["tests/bad_inputs/scenes/good.json", "tests/bad_inputs/scenes/mesh.json"]
for rel in good_files:
    errs = errors(load(rel))
    if errs:
        fail("%s is a good scene but the schema rejects it (%d errors): %s" % (rel, len(errs), describe(errs)))
print("%d good scene files checked: %s" % (len(good_files), " ".join(good_files)))

# The bad-input suite's scenes whose defect a schema can see (the others are bad only for the
# loader: missing files, unordered keys, pointers to nothing, values out of range after a track).
bad_files = ["fov_out_of_range", "width_out_of_range", "wrong_type", "unknown_key", "unknown_nested_key",
             "not_an_object", "nested_too_deep", "track_not_pointer", "aug_no_panorama", "aug_bad_point",
             "crease_angle_out_of_range"]
for name in bad_files:
    if not errors(load("tests/bad_inputs/scenes/%s.json" % name)):
        fail("tests/bad_inputs/scenes/%s.json is bad but the schema accepts it" % name)
print("%d bad scene files of tests/bad_inputs/scenes rejected" % len(bad_files))

# --- mutations of real scenes -----------------------------------------------------------------
BASES = {
    "demo": "scenes/demo.json",                                   # camera, meshes, lights, ambient
    "singh": "scenes/singh_fig9_head_panorama.json",              # cameras: viewport, drop-offs
    "widgets": "scenes/widgets_fig19_clip_child_fisheye.json",    # clip boxes, a fisheye sphere
    "unwrap": "scenes/widgets_fig13_unwrap_fisheye.json",         # unwrap sphere, fisheye
    "orbit": "scenes/widgets_fig4_orbit.json",                    # unwrap box, animation orbits
    "panorama": "scenes/panorama_fig16_bunny_three.json",         # keyframes
    "augmented": "scenes/augmented_desk_hop.json",                # srfs, placements, close-ups, hop, tracks
    "good": "tests/bad_inputs/scenes/good.json",                  # the smallest scene
}
bases = {name: load(rel) for name, rel in BASES.items()}
cases = []  # (name, base, mutate(doc), schema and loader should accept)


def reject(name, base, mutate):
    cases.append((name, base, mutate, False))


def accept(name, base, mutate):
    cases.append((name, base, mutate, True))


def put(path, value):
    """A mutation setting doc[path...] = value (path is a JSON pointer)."""
    tokens = path.strip("/").split("/")

    def mutate(doc):
        node = doc
        for t in tokens[:-1]:
            node = node[int(t)] if isinstance(node, list) else node[t]
        last = tokens[-1]
        if isinstance(node, list):
            node[int(last)] = value
        else:
            node[last] = value
    return mutate


def drop(path):
    tokens = path.strip("/").split("/")

    def mutate(doc):
        node = doc
        for t in tokens[:-1]:
            node = node[int(t)] if isinstance(node, list) else node[t]
        del node[tokens[-1]]
    return mutate


def both(*mutations):
    def mutate(doc):
        for m in mutations:
            m(doc)
    return mutate


# Unknown keys, at every level the loader checks.
for base, path in [
    ("demo", "/bogus"), ("demo", "/output/bogus"), ("demo", "/camera/fov"), ("demo", "/meshes/0/colour"),
    ("demo", "/meshes/1/transform/rotation"), ("widgets", "/meshes/3/transform/rotate/angle"),
    ("demo", "/lights/0/bogus"), ("singh", "/cameras/0/fovy"), ("singh", "/cameras/0/viewport/bogus"),
    ("singh", "/cameras/0/directional/bogus"), ("singh", "/cameras/2/positional/bogus"),
    ("widgets", "/widgets/0/bogus"), ("widgets", "/widgets/0/box/bogus"), ("widgets", "/widgets/2/sphere/bogus"),
    ("orbit", "/widgets/0/box/rotate/bogus"), ("panorama", "/panorama/bogus"),
    ("panorama", "/panorama/keyframes/0/bogus"), ("augmented", "/augmented_panorama/bogus"),
    ("augmented", "/augmented_panorama/view/bogus"), ("augmented", "/augmented_panorama/srfs/0/bogus"),
    ("augmented", "/augmented_panorama/srfs/0/view/bogus"), ("augmented", "/augmented_panorama/placements/0/bogus"),
    ("augmented", "/augmented_panorama/placements/0/shadow/bogus"),
    ("augmented", "/augmented_panorama/close_ups/0/bogus"), ("augmented", "/augmented_panorama/close_ups/0/view/bogus"),
    ("augmented", "/augmented_panorama/hop/bogus"), ("augmented", "/animation/bogus"),
    ("augmented", "/animation/tracks/0/bogus"), ("augmented", "/animation/tracks/0/keys/0/bogus"),
    ("orbit", "/animation/orbits/0/bogus"),
]:
    reject("unknown key " + path, base, put(path, 1))
# Keys that exist, but not there.
reject("a browsing view has no width", "augmented", put("/augmented_panorama/view/width", 640))
reject("a clip box has no falloff", "widgets", put("/widgets/0/box/falloff", 0.1))
reject("camera keys are not widget keys", "widgets", put("/widgets/0/eye", [0, 0, 1]))
reject("viewport keys are not camera keys", "demo", put("/camera/sx", 1))
reject("a subdivide_adaptive object", "demo", put("/meshes/0/subdivide_adaptive", {"tolerance": 1, "levels": 2}))
reject("a painted object", "singh", put("/cameras/0/painted", {"attribute": "q", "weight": 1}))
reject("a destination object", "unwrap", put("/widgets/0/destination", {"center": [0, 0], "zoom": 2}))
reject("a panorama path", "panorama", lambda d: d["panorama"].update(
    path={"cameras": d["panorama"].pop("keyframes"), "samples": 3, "bogus": 1}))
reject("a path camera", "panorama", lambda d: d["panorama"].update(
    path={"cameras": d["panorama"].pop("keyframes") + [{"eye": [0, 0, 1], "bogus": 1}], "samples": 3}))
reject("$schema is a string", "demo", put("/$schema", 3))

# Types and ranges: output.
for path, value in [("/output/width", 0), ("/output/width", 16385), ("/output/width", 64.5), ("/output/width", "64"),
                    ("/output/height", -1), ("/output/samples", 0), ("/output/samples", 65),
                    ("/output/background", [0, 0, 0]), ("/output/path", "out/demo.jpg"), ("/output/path", "out/.png"),
                    ("/output/format", "tiff"), ("/output/format", "exr"), ("/output/bit_depth", 32),
                    ("/output/bit_depth", 12), ("/output/aovs", ["weights"])]:
    reject("%s = %s" % (path, json.dumps(value)), "demo", put(path, value))
reject("EXR at 8 bits", "demo", both(put("/output/path", "out/x.exr"), put("/output/bit_depth", 8)))
reject("aovs of a PNG", "singh", put("/output/aovs", ["weights"]))
reject("an unknown aov", "singh", both(put("/output/path", "out/x.exr"), put("/output/aovs", ["depth"])))
# Cameras.
for path, value in [("/camera/fov_y", 180), ("/camera/fov_y", 0), ("/camera/fov_y", "38"), ("/camera/near", 0),
                    ("/camera/far", -1), ("/camera/eye", [1, 2]), ("/camera/up", [0, 0, 0]), ("/camera/cop", [0, 0, 0]),
                    ("/camera", [1, 2, 3])]:
    reject("%s = %s" % (path, json.dumps(value)), "demo", put(path, value))
for path, value in [("/cameras", []), ("/master", 16), ("/master", -1), ("/master", 0.5), ("/blend", "average"),
                    ("/lighting", "flat"), ("/cameras/0/base", -1), ("/cameras/0/directional/radius", 0),
                    ("/cameras/0/directional/decay", -2), ("/cameras/2/positional/intensity", -1),
                    ("/cameras/0/viewport/sx", 0), ("/cameras/0/viewport/ty", "up"),
                    ("/cameras/0/painted", {"attribute": "q", "file": "w.txt"}), ("/cameras/0/painted", {}),
                    ("/cameras/0/painted", {"attribute": ""})]:
    reject("%s = %s" % (path, json.dumps(value)), "singh", put(path, value))
reject("17 cameras", "singh", lambda d: d["cameras"].extend([d["cameras"][0]] * 14))
reject("cameras and camera", "singh", put("/camera", {"fov_y": 30}))
reject("cameras and widgets", "singh", put("/widgets", [{"type": "fisheye", "id": "f", "sphere": {}}]))
reject("master without cameras", "demo", put("/master", 0))
reject("blend without cameras", "demo", put("/blend", "points"))
reject("lighting without cameras, widgets or panorama", "demo", put("/lighting", "blended"))
# Meshes and lights.
for path, value in [("/meshes", []), ("/meshes/0/procedural", "cube"), ("/meshes/0/file", "x.ply"),
                    ("/meshes/0/subdivide", 9), ("/meshes/0/subdivide", -1), ("/meshes/0/back_faces", "front"),
                    ("/meshes/0/color", [1, 0]), ("/meshes/1/transform/scale", 0), ("/meshes/3/transform/scale", [1, 0, 1]),
                    ("/meshes/1/transform/matrix", [1] * 15), ("/meshes/0/subdivide_adaptive", {"max_levels": 0}),
                    ("/meshes/0/subdivide_adaptive", {"tolerance": 0}), ("/lights/0/intensity", -1),
                    ("/lights/0/type", "spot"), ("/lights/0/direction", [0, 0, 0]), ("/ambient", 0.1)]:
    reject("%s = %s" % (path, json.dumps(value)), "demo", put(path, value))
for value in [-1, 180.5, "sharp", [30]]:
    reject("/meshes/0/crease_angle = %s" % json.dumps(value), "panorama", put("/meshes/0/crease_angle", value))
reject("a crease_angle on a procedural mesh", "demo", put("/meshes/0/crease_angle", 30))
reject("a mesh without file or procedural", "demo", drop("/meshes/0/procedural"))
reject("a matrix and translate", "demo", put("/meshes/1/transform/matrix", [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]))
reject("9 lights", "demo", lambda d: d["lights"].extend([d["lights"][0]] * 6))
reject("no meshes", "good", drop("/meshes"))
# Widgets.
for path, value in [("/widgets/0/type", "zoom"), ("/widgets/0/id", ""), ("/widgets/0/sphere", {"r_in": 0.1}),
                    ("/widgets/2/normal", [0, 0, 1]), ("/widgets/0/magnification", 2), ("/widgets/2/magnification", 0),
                    ("/widgets/2/destination", "left"), ("/widgets/2/destination", {"scale": 0}),
                    ("/widgets/2/sphere/r_in", -1), ("/widgets/0/box/size", [1, 0, 1]), ("/widgets/2/parent", 3),
                    ("/widgets", [])]:
    reject("%s = %s" % (path, json.dumps(value)), "widgets", put(path, value))
for value in [{"width": 0}, {"width": 65}, {"color": [1, 0]}, {"color": [1, -1, 0]}, {"colour": [1, 0, 0]}, True]:
    reject("destination_frames = %s" % json.dumps(value), "unwrap", put("/destination_frames", value))
reject("destination_frames without widgets", "demo", put("/destination_frames", {}))
reject("a widget without type", "widgets", drop("/widgets/0/type"))
reject("a widget without id", "widgets", drop("/widgets/0/id"))
reject("a widget without a volume", "widgets", drop("/widgets/0/box"))
reject("an unwrap box falloff 0", "orbit", put("/widgets/0/box/falloff", 0))
reject("an unwrap box with a zero rotation axis", "orbit", put("/widgets/0/box/rotate/axis", [0, 0, 0]))
reject("16 widgets", "widgets", lambda d: d["widgets"].extend(
    [{"type": "clip", "id": "c%d" % i, "box": {"center": [5, 5, 5]}} for i in range(13)]))
# Keyframe panorama.
for path, value in [("/panorama/blend", "smooth"), ("/panorama/r_out", 0), ("/panorama/r_in", -0.1),
                    ("/panorama/occlusion", "yes"), ("/panorama/destinations", [[0, 0]]),
                    ("/panorama/keyframes/0/fov_y", 200), ("/camera", {"fov_y": 30})]:
    reject("%s = %s" % (path, json.dumps(value)), "panorama", put(path, value))
reject("one keyframe", "panorama", lambda d: d["panorama"]["keyframes"].pop() and d["panorama"]["keyframes"].pop())
reject("17 keyframes", "panorama", lambda d: d["panorama"]["keyframes"].extend([d["panorama"]["keyframes"][0]] * 14))
reject("keyframes and path", "panorama", put("/panorama/path", {"cameras": [{}, {}], "samples": 2}))
reject("a path without samples", "panorama", lambda d: d["panorama"].update(path={"cameras": d["panorama"].pop("keyframes")}))
reject("a path of 17 samples", "panorama", lambda d: d["panorama"].update(
    path={"cameras": d["panorama"].pop("keyframes"), "samples": 17}))
# Augmented panorama.
A = "/augmented_panorama"
for path, value in [(A + "/view/tilt", 91), (A + "/view/pan", -361), (A + "/view/fov_y", 0), (A + "/view/focal_px", 800),
                    (A + "/vfov", 30), (A + "/exposure", 65), (A + "/projection", "fisheye"), (A + "/panorama", ""),
                    (A + "/srfs/0/points", [[1, 1], [2, 2], [3, 3]]), (A + "/srfs/0/points/0", [-1, 5]),
                    (A + "/srfs/0/solution", "both"), (A + "/srfs/0/view/width", 0), (A + "/srfs/0/id", ""),
                    (A + "/placements/0/scale", 0), (A + "/placements/0/views", "best"),
                    (A + "/placements/0/position", [1, 2, 3]), (A + "/placements/0/rotation", {"axis": [0, 0, 0]}),
                    (A + "/placements/0/shadow/opacity", 1.5), (A + "/placements/0/shadow/softness", 0.6),
                    (A + "/placements/0/shadow/plane", "z-x"), (A + "/placements/0/shadow/light", [0, 0, 0]),
                    (A + "/close_ups/0/image_points/0", [16384, 5]), (A + "/srfs", {}),
                    ("/meshes", [{"procedural": "sphere"}]), ("/lights", []), ("/ambient", [0, 0, 0]),
                    ("/camera", {"fov_y": 30}), ("/lighting", "blended")]:
    reject("%s = %s" % (path, json.dumps(value)), "augmented", put(path, value))
for path in [A + "/panorama", A + "/view", A + "/srfs/0/view/height", A + "/srfs/0/points", A + "/placements/0/srf",
             A + "/placements/0/object_movie", A + "/close_ups/0/image", A + "/close_ups/0/view", A + "/hop/close_up"]:
    reject("without " + path, "augmented", drop(path))
reject("hop progress 2", "augmented", both(drop("/animation"), put(A + "/hop/progress", 2)))  # (the track sets it)
reject("65 SRFs", "augmented", lambda d: d[A[1:]]["srfs"].extend(
    [dict(d[A[1:]]["srfs"][0], id="s%d" % i) for i in range(64)]))
# Animation.
for path, value in [("/animation/start", -1), ("/animation/tracks/0/target", "augmented_panorama/hop/progress"),
                    ("/animation/tracks/0/target", "/output/width"), ("/animation/tracks/0/target", "/output"),
                    ("/animation/tracks/0/target", "/animation/start"), ("/animation/tracks/0/target", "/a~2b"),
                    ("/animation/tracks/0/interpolation", "cubic"), ("/animation/tracks/0/keys", []),
                    ("/animation/tracks/0/keys/0/frame", -1), ("/animation/tracks/0/keys/0/frame", 1.5),
                    ("/animation/tracks", {})]:
    reject("%s = %s" % (path, json.dumps(value)), "augmented", put(path, value))
reject("start without end", "augmented", drop("/animation/end"))
reject("a key without value", "augmented", drop("/animation/tracks/0/keys/0/value"))
reject("a track without target", "augmented", drop("/animation/tracks/0/target"))
reject("no tracks or orbits", "augmented", put("/animation/tracks", []))
for path, value in [("/animation/orbits/0/axis", [0, 0, 0]), ("/animation/orbits/0/camera", "/meshes/0"),
                    ("/animation/orbits/0/degrees", "half"), ("/animation/orbits/0/end", -3)]:
    reject("%s = %s" % (path, json.dumps(value)), "orbit", put(path, value))
reject("an orbit without camera", "orbit", drop("/animation/orbits/0/camera"))
reject("an orbit without frames", "orbit", both(drop("/animation/start"), drop("/animation/end")))
reject("mesh files cannot be animated", "demo", put("/animation", {"tracks": [
    {"target": "/meshes/0/procedural", "keys": [{"frame": 0, "value": "box"}]}]}))
reject("painted sources cannot be animated", "singh", both(put("/cameras/0/painted", {"attribute": "q"}), put("/animation", {
    "tracks": [{"target": "/cameras/0/painted/attribute", "keys": [{"frame": 0, "value": "r"}]}]})))

# Variants that are valid: the schema must not be stricter than the loader.
accept("aovs may repeat", "singh", both(put("/output/path", "out/x.EXR"), put("/output/aovs", ["weights", "weights"])))
accept("aovs may be empty on a PNG", "demo", put("/output/aovs", []))
accept("aovs of widgets", "widgets", both(put("/output/path", "out/x.exr"), put("/output/aovs", ["dominant"])))
accept("whole numbers written as reals", "demo", both(put("/output/width", 64.0), put("/output/bit_depth", 16.0)))
accept("format agrees with the path", "demo", both(put("/output/format", "exr"), put("/output/path", "out/x.exr"),
                                                   put("/output/bit_depth", 32)))
accept("no lights", "demo", put("/lights", []))
accept("a headlight with a zero direction", "demo", put("/lights/2/direction", [0, 0, 0]))
accept("a transform matrix", "demo", put("/meshes/1/transform", {"matrix": [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 0, 0, 1]}))
accept("subdivide_adaptive defaults", "demo", put("/meshes/0/subdivide_adaptive", {}))
accept("every key of a camera", "singh", put("/cameras/0/cop", [0.1, 0]))
accept("master, blend and lighting", "singh", both(put("/master", 2), put("/blend", "points"), put("/lighting", "blended")))
accept("a painted attribute", "singh", put("/cameras/1/painted", {"attribute": "quality", "intensity": 0.5}))
accept("painted intensity can be animated", "singh", both(put("/cameras/1/painted", {"attribute": "quality"}), put(
    "/animation", {"tracks": [{"target": "/cameras/1/painted/intensity", "keys": [{"frame": 0, "value": 1}]}]})))
accept("lighting with widgets", "widgets", put("/lighting", "blended"))
accept("lighting with a panorama", "panorama", put("/lighting", "blended"))
accept("parent and chain may be empty", "widgets", both(put("/widgets/0/parent", ""), put("/widgets/1/chain", "")))
accept("an explicit destination", "unwrap", put("/widgets/0/destination", {"center": [0.5, -0.2], "scale": 1.5}))
accept("an unwrap normal", "unwrap", put("/widgets/0/normal", [0, 1, 0]))
accept("destination frames with defaults", "unwrap", put("/destination_frames", {}))
accept("destination frames", "widgets", put("/destination_frames", {"color": [0, 0.2, 1], "width": 3.5}))
accept("a crease angle", "panorama", put("/meshes/0/crease_angle", 0))
accept("the largest crease angle", "panorama", put("/meshes/0/crease_angle", 180))
accept("a panorama path", "panorama", lambda d: d["panorama"].update(
    path={"cameras": d["panorama"].pop("keyframes"), "samples": 5}, blend="paper", r_out=0.3, r_in=0.1,
    destinations=[[-0.6, 0], [-0.3, 0], [0, 0], [0.3, 0], [0.6, 0]], occlusion=True))
accept("a focal length", "augmented", both(drop(A + "/view/fov_y"), put(A + "/view/focal_px", 700)))
accept("a cylindrical panorama", "augmented", both(put(A + "/projection", "cylindrical"), put(A + "/vfov", 90)))
accept("vfov 0 on an equirectangular panorama", "augmented", put(A + "/vfov", 0))
accept("a placement's every key", "augmented", lambda d: d[A[1:]]["placements"][0].update(
    rotation={"axis": [0, 0, 1], "degrees": 10}, base_z=0.1, views="nearest", shadow={"plane": "y-z", "light": [1, 0, 0.2]}))
accept("the browsing view can be animated", "augmented", lambda d: d["animation"]["tracks"].append(
    {"target": "/augmented_panorama/view/pan", "interpolation": "smooth", "keys": [{"frame": 0, "value": -60}]}))
accept("the background can be animated", "demo", put("/animation", {"start": 0, "end": 2, "tracks": [
    {"target": "/output/background", "interpolation": "step", "keys": [{"frame": 0, "value": [0, 0, 0, 1]}]}]}))
accept("an orbit with its own frames", "orbit", both(drop("/animation/start"), drop("/animation/end"),
                                                    put("/animation/orbits/0/start", 2), put("/animation/orbits/0/end", 5)))
accept("a $schema", "good", put("/$schema", "../../../scenes/schema.json"))

for name, base, _, _ in cases:
    if base not in bases:
        fail("case %r: no base scene %r" % (name, base))


# --- the loader's verdict ----------------------------------------------------------------------
INPUT_KEYS = {"file", "panorama", "object_movie", "image"}
# Cases polyview gets wrong today, each with the message it gives; printed, not failed, until fixed.
KNOWN_LOADER_BUGS = {}


def stand_in_inputs(node, folder):
    """Input paths replaced by empty files (folders for object movies) in `folder`: the loader
    checks they exist; `validate --skip-meshes` reads none but the object movies."""
    if isinstance(node, dict):
        for k in list(node):
            if k in INPUT_KEYS and isinstance(node[k], str) and node[k]:
                path = os.path.join(folder, "inputs", re.sub(r"[^A-Za-z0-9._-]", "_", node[k]))
                os.makedirs(path if k == "object_movie" else os.path.dirname(path), exist_ok=True)
                if k != "object_movie":
                    open(path, "a").close()
                node[k] = path
            else:
                stand_in_inputs(node[k], folder)
    elif isinstance(node, list):
        for item in node:
            stand_in_inputs(item, folder)


def loader_verdict(doc, folder, name):
    """'accept', 'reject' (an error located in the scene) or 'inputs' (the scene passed; a
    stand-in object movie did not), with polyview's message."""
    doc = copy.deepcopy(doc)
    stand_in_inputs(doc, folder)
    path = os.path.join(folder, "%s.json" % re.sub(r"[^A-Za-z0-9]+", "_", name))
    with open(path, "w") as f:
        json.dump(doc, f)
    run = subprocess.run([POLYVIEW, "validate", "--skip-meshes", path], capture_output=True, text=True, timeout=120)
    message = (run.stderr.strip().splitlines() or [run.stdout.strip()])[-1]
    if run.returncode == 0:
        return "accept", message
    if run.returncode == 2 and message.startswith(path + ": /"):
        return "reject", message
    if run.returncode == 2 and message.startswith(os.path.join(folder, "inputs")) and "object movie" in message:
        return "inputs", message
    return "fails (exit %d)" % run.returncode, message


def check_case(case, folder):
    """The failures of one case: the schema's verdict, then (with POLYVIEW) the loader's."""
    name, base, mutate, valid = case
    doc = copy.deepcopy(bases[base])
    mutate(doc)
    errs = errors(doc)
    out = []
    if valid and errs:
        out.append("%s (%s): valid, but the schema rejects it: %s" % (name, base, describe(errs)))
    if not valid and not errs:
        out.append("%s (%s): invalid, but the schema accepts it" % (name, base))
    if POLYVIEW:
        verdict, message = loader_verdict(doc, folder, "%s_%s" % (base, name))
        agrees = verdict in ("accept", "inputs") if valid else verdict == "reject"
        if not agrees and KNOWN_LOADER_BUGS.get(name, "\0") in message:
            print("KNOWN: %s (%s): polyview %s: %s" % (name, base, verdict, message))
        elif not agrees:
            out.append("%s (%s): the schema %s it but polyview %s: %s" %
                       (name, base, "accepts" if valid else "rejects", verdict, message))
    return out


with tempfile.TemporaryDirectory() as folder:
    if POLYVIEW:  # the bases pass the loader, else the cases prove nothing
        for name, doc in bases.items():
            verdict, message = loader_verdict(doc, folder, "base_" + name)
            if verdict not in ("accept", "inputs"):
                fail("base %s: polyview validate %s: %s" % (name, verdict, message))
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        for problems in pool.map(lambda case: check_case(case, folder), cases):
            for problem in problems:
                fail(problem)
    rejected = sum(1 for case in cases if not case[3])
    print("%d mutations the schema rejects and %d valid variants it accepts%s" %
          (rejected, len(cases) - rejected, ", as polyview validate does" if POLYVIEW else ""))

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("ok")
