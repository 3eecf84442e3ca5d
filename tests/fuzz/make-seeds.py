#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpora into corpus/<target>/ (small, deterministic).

The seeds are tiny but complete files of each format, in the layouts the targets expect
(FuzzInput.h): COLMAP text files joined by NUL bytes; binary files led by uint32 sizes.
They mirror what tessera-bake writes (a synthetic capture's sparse model, a densify
output), shrunk to a few views and points. Re-run after a format change:
    python3 tests/fuzz/make-seeds.py
"""
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def write(target, name, data):
    folder = os.path.join(HERE, "corpus", target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


# --- A small COLMAP model: 2 cameras, 3 images, 4 points -----------------------------------
CAMERAS = [  # id, model name, model id, width, height, params
    (1, "PINHOLE", 1, 64, 48, [60.0, 61.0, 32.0, 24.0]),
    (2, "SIMPLE_RADIAL", 2, 64, 48, [58.5, 32.0, 24.0, -0.01]),
]
IMAGES = [  # id, qvec, tvec, camera, name, observations (x, y, point id or -1)
    (1, (1, 0, 0, 0), (0, 0, 0), 1, "view_000.png", [(10.5, 12.0, 1), (30.0, 20.0, 2), (5.0, 5.0, -1)]),
    (2, (0.9988, 0, 0.0499, 0), (-0.5, 0, 0.1), 1, "view_001.png", [(12.0, 11.5, 1), (33.0, 21.0, 3)]),
    (3, (0.9950, 0, 0.0998, 0), (-1.0, 0.1, 0.2), 2, "view_002.png", [(14.0, 12.5, 2), (36.0, 22.0, 4), (20.0, 30.0, 4)]),
]
POINTS = [  # id, xyz, rgb, error, track (image id, observation index)
    (1, (0.1, 0.2, 3.0), (200, 10, 10), 0.5, [(1, 0), (2, 0)]),
    (2, (-0.3, 0.1, 4.0), (10, 200, 10), 0.25, [(1, 1), (3, 0)]),
    (3, (0.4, -0.2, 3.5), (10, 10, 200), 0.75, [(2, 1)]),
    (4, (1.0, 0.5, 5.0), (128, 128, 128), 1.0, [(3, 1), (3, 2)]),
]


def cameras_txt(cameras):
    lines = ["# Camera list with one line of data per camera:",
             "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]"]
    for cid, name, _, w, h, params in cameras:
        lines.append(" ".join([str(cid), name, str(w), str(h)] + [repr(p) for p in params]))
    return "\n".join(lines) + "\n"


def images_txt(images):
    lines = ["# Image list with two lines of data per image:"]
    for iid, q, t, cam, name, obs in images:
        lines.append(" ".join(str(v) for v in (iid, *q, *t, cam, name)))
        lines.append(" ".join(f"{x} {y} {p}" for x, y, p in obs))
    return "\n".join(lines) + "\n"


def points_txt(points):
    lines = ["# 3D point list with one line of data per point:"]
    for pid, xyz, rgb, err, track in points:
        lines.append(" ".join(str(v) for v in (pid, *xyz, *rgb, err)) + "".join(f" {i} {k}" for i, k in track))
    return "\n".join(lines) + "\n"


def colmap_text(cameras, images, points):
    return (cameras_txt(cameras) + "\0" + images_txt(images) + "\0" + points_txt(points)).encode()


def cameras_bin(cameras):
    out = struct.pack("<Q", len(cameras))
    for cid, _, model, w, h, params in cameras:
        out += struct.pack("<IiQQ", cid, model, w, h) + struct.pack(f"<{len(params)}d", *params)
    return out


def images_bin(images):
    out = struct.pack("<Q", len(images))
    for iid, q, t, cam, name, obs in images:
        out += struct.pack("<I4d3dI", iid, *q, *t, cam) + name.encode() + b"\0"
        out += struct.pack("<Q", len(obs))
        for x, y, p in obs:
            out += struct.pack("<ddQ", x, y, p & 0xFFFFFFFFFFFFFFFF)
    return out


def points_bin(points):
    out = struct.pack("<Q", len(points))
    for pid, xyz, rgb, err, track in points:
        out += struct.pack("<Q3d3Bd", pid, *xyz, *rgb, err) + struct.pack("<Q", len(track))
        for i, k in track:
            out += struct.pack("<II", i, k)
    return out


def sized(*parts):
    """All parts but the last are announced by uint32 sizes up front (FuzzInput.h)."""
    return b"".join(struct.pack("<I", len(p)) for p in parts[:-1]) + b"".join(parts)


def colmap_binary(cameras, images, points):
    return sized(cameras_bin(cameras), images_bin(images), points_bin(points))


one_image = [(1, (1, 0, 0, 0), (0, 0, 0), 1, "a.png", [])]
write("fuzz_colmap_text", "model", colmap_text(CAMERAS, IMAGES, POINTS))
write("fuzz_colmap_text", "empty-model", colmap_text(CAMERAS[:1], one_image, []))
write("fuzz_colmap_text", "every-model", colmap_text(
    [(1, "SIMPLE_PINHOLE", 0, 8, 8, [5.0, 4, 4]),
     (2, "RADIAL", 3, 8, 8, [5.0, 4, 4, 0.1, 0.01]),
     (3, "OPENCV", 4, 8, 8, [5.0, 5, 4, 4, 0.1, 0.01, 0.001, 0.001]),
     (4, "OPENCV_FISHEYE", 5, 8, 8, [5.0, 5, 4, 4, 0.1, 0.01, 0.001, 0.001]),
     (5, "FULL_OPENCV", 6, 8, 8, [5.0, 5, 4, 4, 0.1, 0.01, 0.001, 0.001, 0.1, 0.01, 0.001, 0.001]),
     (6, "FOV", 7, 8, 8, [5.0, 5, 4, 4, 0.5]),
     (7, "SIMPLE_RADIAL_FISHEYE", 8, 8, 8, [5.0, 4, 4, 0.1]),
     (8, "RADIAL_FISHEYE", 9, 8, 8, [5.0, 4, 4, 0.1, 0.01]),
     (9, "THIN_PRISM_FISHEYE", 10, 8, 8, [5.0, 5, 4, 4, 0.1, 0.01, 0.001, 0.001, 0.1, 0.01, 0.001, 0.001])],
    [(i, (1, 0, 0, 0), (0, 0, 0), i, f"v{i}.png", [(4.0, 4.0, 1)]) for i in range(1, 10)],
    [(1, (0.0, 0.0, 2.0), (1, 2, 3), 0.1, [(i, 0) for i in range(1, 10)])]))
write("fuzz_colmap_binary", "model", colmap_binary(CAMERAS, IMAGES, POINTS))
write("fuzz_colmap_binary", "empty-model", colmap_binary(CAMERAS[:1], one_image, []))
write("fuzz_colmap_binary", "fisheye", colmap_binary(
    [(3, "OPENCV_FISHEYE", 5, 16, 16, [9.0, 9, 8, 8, 0.1, 0.01, 0.001, 0.001])],
    [(7, (0.7071, 0.7071, 0, 0), (1, 2, 3), 3, "fish.jpg", [(8.0, 8.0, 9)])],
    [(9, (0.5, 0.5, 6.0), (9, 9, 9), 0.3, [(7, 0)])]))

# --- Dense points: PLY (ascii and binary) and the .vis beside it -------------------------
DENSE = [((0.1, 0.2, 3.0), [0, 1]), ((-0.3, 0.1, 4.0), [1, 2]), ((0.4, -0.2, 3.5), [0, 1, 2])]


def vis(points):
    out = struct.pack("<Q", len(points))
    for _, seen in points:
        out += struct.pack(f"<I{len(seen)}I", len(seen), *seen)
    return out


def ply_binary(points):
    header = ("ply\nformat binary_little_endian 1.0\ncomment written by tessera-bake densify\n"
              f"element vertex {len(points)}\nproperty float x\nproperty float y\nproperty float z\n"
              "property float nx\nproperty float ny\nproperty float nz\n"
              "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n").encode()
    return header + b"".join(struct.pack("<6f3B", *p, 0, 0, -1, 128, 128, 128) for p, _ in points)


def ply_ascii(points):
    header = (f"ply\nformat ascii 1.0\nelement vertex {len(points)}\nproperty double x\n"
              "property double y\nproperty double z\nproperty uchar red\nend_header\n")
    return (header + "".join(f"{p[0]} {p[1]} {p[2]} 7\n" for p, _ in points)).encode()


write("fuzz_dense_points", "binary", sized(ply_binary(DENSE), vis(DENSE)))
write("fuzz_dense_points", "ascii", sized(ply_ascii(DENSE), vis(DENSE)))
write("fuzz_dense_points", "empty", sized(ply_binary([]), vis([])))

# --- Camera paths (docs/camera-paths.md) --------------------------------------------------
def keyframe(t, pos, q, fov):
    return {"time": t, "position": pos, "orientation": q, "fov_y": fov}


write("fuzz_camera_path", "docs-example", json.dumps({"version": 1, "keyframes": [
    keyframe(0.0, [0.0, 1.5, -4.0], [1.0, 0.0, 0.0, 0.0], 60.0),
    keyframe(2.0, [1.0, 1.5, -4.2], [0.995, 0.0, 0.0998, 0.0], 55.0)]}, indent=2))
write("fuzz_camera_path", "one-keyframe", json.dumps({"keyframes": [
    keyframe(0.5, [0, 0, 0], [0.0, 0.0, 1.0, 0.0], 90)]}))
write("fuzz_camera_path", "walkthrough", json.dumps({"version": 1, "keyframes": [
    keyframe(2.0 * i, [0.25 * i, 0.0, 0.1 * i * i], [1.0, 0.0, -0.05 * i, 0.0], 50.0 + i)
    for i in range(6)]}, indent=1))

# --- Editor replay scripts (editor/app/src/ReplayScript.h) --------------------------------
write("fuzz_replay", "edit-labels", json.dumps({"events": [
    {"wait": 3},
    {"move": {"panel": "overlay", "image_px": [10, 12]}},
    {"click": {"panel": "overlay", "image_px": [10, 12]}, "button": "left"},
    {"key": "2"},
    {"key": "ctrl+z", "hold": 2},
    {"dump": "state.json"}]}, indent=1))
write("fuzz_replay", "brush-and-path", json.dumps({"events": [
    {"key": "b"},
    {"drag": {"from": {"panel": "overlay", "image_px": [2, 2]},
              "to": {"panel": "overlay", "image_px": [30, 20]}, "steps": 4}},
    {"click": {"widget": "path.add"}},
    {"click": {"widget": "package.save-as"}, "frame": 40},
    {"text": "out.tpk"}, {"key": "enter"},
    {"down": "right"}, {"move": {"screen": [100, 80]}}, {"up": "right"},
    {"screenshot": "shot.png"}]}))
write("fuzz_replay", "bare-list", json.dumps([{"move": {"screen": [1.5, 2.5]}}, {"wait": 1}]))

# --- Package round trip: edit scripts for FuzzedDataProvider (PackageRoundTripFuzz.cpp) ----
# Arbitrary bytes are valid scripts; these few reach different chunks from the start.
write("fuzz_package_roundtrip", "nothing", b"")
write("fuzz_package_roundtrip", "bytes-0", bytes(range(0, 64)))
write("fuzz_package_roundtrip", "bytes-1", bytes((i * 37 + 11) % 256 for i in range(96)))
write("fuzz_package_roundtrip", "bytes-2", bytes((i * 101 + 3) % 256 for i in range(160)))
