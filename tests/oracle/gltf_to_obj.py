#!/usr/bin/env python3
"""Converts a glTF 2.0 model (.gltf + its .bin buffers) to a Wavefront OBJ for glscript's `mesh`.

    python3 tests/oracle/gltf_to_obj.py [--no-normals] MODEL.gltf OUT.obj

Written for the oracle, independently of baft (Python 3 + numpy, no glTF library). It reads the
JSON, the buffers (files or base64 `data:` URIs), the accessors through their bufferViews
(byteOffset, byteStride, componentType, `normalized`), and walks the node hierarchy of the default
scene (`scene`, else scene 0) from its roots, multiplying each node's `matrix` or its TRS
(T * R * S, rotation a unit quaternion x, y, z, w) down the tree. Every triangle primitive
(mode 4, 5 or 6; default 4) of every mesh node becomes OBJ faces in world space:

* `v`  world position  (M * p)
* `vt` TEXCOORD_0 as (u, 1 - v): glTF's v = 0 is the image's top row, GL's t = 0 the bottom row
* `vn` NORMAL through the inverse transpose of M's 3x3 part, normalised (left out with --no-normals)

Values are written with 9 significant digits, so glscript's strtof gets the float32 back. Faces
keep the primitives' order (strips alternate their winding, fans turn around their first index).
Points and lines are skipped; sparse accessors, KHR_mesh_quantization and .glb are not supported.
"""
import base64
import json
import sys
from pathlib import Path

import numpy as np

COMPONENT = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
COUNT = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
# normalized integers -> [0, 1] or [-1, 1] (glTF 2.0 §3.11)
NORM = {np.int8: 127.0, np.uint8: 255.0, np.int16: 32767.0, np.uint16: 65535.0}


def load_buffers(gltf, base):
    out = []
    for b in gltf["buffers"]:
        uri = b["uri"]
        if uri.startswith("data:"):
            data = base64.b64decode(uri.split(",", 1)[1])
        else:
            data = (base / uri).read_bytes()
        if len(data) < b["byteLength"]:
            sys.exit(f"buffer {uri}: {len(data)} bytes, byteLength says {b['byteLength']}")
        out.append(data)
    return out


def accessor(gltf, buffers, index):
    """The accessor's elements as a float64 (or integer, for indices) array of shape (count, n)."""
    a = gltf["accessors"][index]
    if "sparse" in a:
        sys.exit(f"accessor {index}: sparse accessors are not supported")
    dtype = np.dtype(COMPONENT[a["componentType"]]).newbyteorder("<")
    n = COUNT[a["type"]]
    count = a["count"]
    if "bufferView" not in a:
        return np.zeros((count, n))
    view = gltf["bufferViews"][a["bufferView"]]
    data = buffers[view["buffer"]]
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    elem = dtype.itemsize * n
    stride = view.get("byteStride", elem)
    rows = np.empty((count, n), dtype=dtype)
    for k in range(count):
        at = start + k * stride
        rows[k] = np.frombuffer(data, dtype=dtype, count=n, offset=at)
    if a.get("normalized") and dtype.type in NORM:
        return np.maximum(rows.astype(np.float64) / NORM[dtype.type], -1.0)
    return rows


def node_matrix(node):
    if "matrix" in node:
        return np.array(node["matrix"], dtype=np.float64).reshape(4, 4).T  # column-major
    t = np.eye(4)
    t[:3, 3] = node.get("translation", [0, 0, 0])
    x, y, z, w = node.get("rotation", [0, 0, 0, 1])
    r = np.eye(4)
    r[:3, :3] = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ]
    s = np.diag(list(node.get("scale", [1, 1, 1])) + [1])
    return t @ r @ s


def triangles(mode, idx):
    if mode == 4:
        return [tuple(idx[i : i + 3]) for i in range(0, len(idx) - len(idx) % 3, 3)]
    if mode == 5:
        return [
            (idx[i], idx[i + 1], idx[i + 2]) if i % 2 == 0 else (idx[i + 1], idx[i], idx[i + 2])
            for i in range(len(idx) - 2)
        ]
    if mode == 6:
        return [(idx[0], idx[i], idx[i + 1]) for i in range(1, len(idx) - 1)]
    return []


def main(src, dst, normals=True):
    src = Path(src)
    gltf = json.loads(src.read_text())
    buffers = load_buffers(gltf, src.parent)
    scene = gltf["scenes"][gltf.get("scene", 0)]
    out = [f"# {src.name} converted by tests/oracle/gltf_to_obj.py: world-space positions, t = 1 - v"]
    nv = nvt = nvn = 0
    ntri = 0
    # depth-first from the roots, children in the order listed
    stack = [(n, np.eye(4)) for n in reversed(scene["nodes"])]
    while stack:
        ni, parent = stack.pop()
        node = gltf["nodes"][ni]
        world = parent @ node_matrix(node)
        for c in reversed(node.get("children", [])):
            stack.append((c, world))
        if "mesh" not in node:
            continue
        normal_m = np.linalg.inv(world[:3, :3]).T
        mesh = gltf["meshes"][node["mesh"]]
        for pi, prim in enumerate(mesh["primitives"]):
            mode = prim.get("mode", 4)
            if mode not in (4, 5, 6):
                continue
            attrs = prim["attributes"]
            pos = accessor(gltf, buffers, attrs["POSITION"]).astype(np.float64)
            count = len(pos)
            wp = (world @ np.c_[pos, np.ones(count)].T).T
            wp = wp[:, :3] / wp[:, 3:4]
            tc = accessor(gltf, buffers, attrs["TEXCOORD_0"]).astype(np.float64) if "TEXCOORD_0" in attrs else None
            nrm = accessor(gltf, buffers, attrs["NORMAL"]).astype(np.float64) if normals and "NORMAL" in attrs else None
            if "indices" in prim:
                idx = [int(i) for i in accessor(gltf, buffers, prim["indices"])[:, 0]]
            else:
                idx = list(range(count))
            if any(i >= count for i in idx):
                sys.exit(f"mesh {node['mesh']} primitive {pi}: index out of range")
            out.append(f"# node {ni} mesh {node['mesh']} primitive {pi}: {count} vertices")
            for p in wp.astype(np.float32):
                out.append("v %.9g %.9g %.9g" % tuple(p))
            if tc is not None:
                for u, v in tc.astype(np.float32).astype(np.float64):
                    out.append("vt %.9g %.9g" % (u, np.float32(1.0 - v)))
            if nrm is not None:
                wn = (normal_m @ nrm.T).T
                wn /= np.maximum(np.linalg.norm(wn, axis=1, keepdims=True), 1e-30)
                for n in wn.astype(np.float32):
                    out.append("vn %.9g %.9g %.9g" % tuple(n))
            # one texcoord and normal per glTF vertex
            for tri in triangles(mode, idx):
                corners = []
                for i in tri:
                    c = str(nv + i + 1)
                    if tc is not None or nrm is not None:
                        c += "/" + (str(nvt + i + 1) if tc is not None else "")
                    if nrm is not None:
                        c += "/" + str(nvn + i + 1)
                    corners.append(c)
                out.append("f " + " ".join(corners))
                ntri += 1
            nv += count
            nvt += count if tc is not None else 0
            nvn += count if nrm is not None else 0
    if ntri == 0:
        sys.exit(f"{src}: the scene has no triangles")
    Path(dst).write_text("\n".join(out) + "\n")
    print(f"{dst}: {nv} vertices, {ntri} triangles")


if __name__ == "__main__":
    args = sys.argv[1:]
    keep_normals = "--no-normals" not in args
    args = [a for a in args if a != "--no-normals"]
    if len(args) != 2:
        sys.exit(__doc__)
    main(args[0], args[1], keep_normals)
