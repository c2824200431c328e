#!/usr/bin/env python3
"""Writes the binary and base64 test meshes next to this script.

    python3 tests/data/meshes/gen_meshes.py

The text formats in this folder are written by hand; these are the ones a hand
cannot type (binary STL, binary PLY, GLB, and glTF with a data: URI or a .bin).
The geometry is the cube [-1, 1]^3 or the regular tetrahedron with corners
(1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1), both wound counter-clockwise seen
from outside, so mesh_import_test.cpp can state every expected value by hand.
"""

import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

CUBE_CORNERS = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1),
                (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
# Quads (0-based corners) with their outward normal.
CUBE_FACES = [((4, 5, 6, 7), (0, 0, 1)), ((1, 0, 3, 2), (0, 0, -1)),
              ((1, 2, 6, 5), (1, 0, 0)), ((0, 4, 7, 3), (-1, 0, 0)),
              ((3, 7, 6, 2), (0, 1, 0)), ((0, 1, 5, 4), (0, -1, 0))]
QUAD_UV = [(0, 0), (1, 0), (1, 1), (0, 1)]

TETRA = [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]
TETRA_FACES = [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)]


def write(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def cube_triangles():
    for quad, _ in CUBE_FACES:
        a, b, c, d = quad
        yield a, b, c
        yield a, c, d


def cube_face_vertices():
    """24 vertices (4 per face) with normals and uvs, and 36 indices."""
    verts, indices = [], []
    for quad, normal in CUBE_FACES:
        base = len(verts)
        for k, corner in enumerate(quad):
            verts.append((CUBE_CORNERS[corner], normal, QUAD_UV[k]))
        indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return verts, indices


def binary_stl():
    # The header starts with "solid", as many binary writers do: detection must go by
    # the size (84 + 50 * 12 = 684 bytes), not by this word.
    header = b"solid cube, binary STL written by gen_meshes.py".ljust(80, b" ")
    tris = list(cube_triangles())
    out = bytearray(header + struct.pack("<I", len(tris)))
    for tri in tris:
        out += struct.pack("<3f", 0, 0, 0)  # facet normal left zero, as some writers do
        for i in tri:
            out += struct.pack("<3f", *CUBE_CORNERS[i])
        out += struct.pack("<H", 0)
    write("cube_binary.stl", bytes(out))


def binary_ply_le():
    verts, _ = cube_face_vertices()
    header = (
        "ply\nformat binary_little_endian 1.0\n"
        "comment 24 vertices: 4 per face, with the face normal and uvs\n"
        f"element vertex {len(verts)}\n"
        "property float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\n"
        "property float s\nproperty float t\n"
        "element face 6\nproperty list uchar int vertex_indices\n"
        "element edge 2\nproperty int vertex1\nproperty int vertex2\n"
        "end_header\n")
    out = bytearray(header.encode())
    for p, n, uv in verts:
        out += struct.pack("<8f", *p, *n, *uv)
    for f in range(6):
        out += struct.pack("<B4i", 4, 4 * f, 4 * f + 1, 4 * f + 2, 4 * f + 3)
    out += struct.pack("<4i", 0, 1, 1, 2)  # the edge element, skipped by the reader
    write("cube_le.ply", bytes(out))


def binary_ply_be():
    header = (
        "ply\nformat binary_big_endian 1.0\n"
        "element vertex 8\n"
        "property double x\nproperty double y\nproperty double z\n"
        "property float red\nproperty float green\nproperty float blue\n"
        "property float texture_u\nproperty float texture_v\n"
        "element face 6\nproperty uchar flags\nproperty list uint uint vertex_index\n"
        "end_header\n")
    out = bytearray(header.encode())
    for x, y, z in CUBE_CORNERS:
        # colour = corner mapped to [0, 1]; uv = (x, y) mapped to [0, 1]
        out += struct.pack(">3d", x, y, z)
        out += struct.pack(">3f", (x + 1) / 2, (y + 1) / 2, (z + 1) / 2)
        out += struct.pack(">2f", (x + 1) / 2, (y + 1) / 2)
    for quad, _ in CUBE_FACES:
        out += struct.pack(">BI4I", 7, 4, *quad)
    write("cube_be.ply", bytes(out))


def pad4(data, fill=b"\0"):
    return data + fill * (-len(data) % 4)


def tetra_gltf_parts():
    """Binary buffer and JSON for the two-primitive, two-material tetrahedron."""
    buf = bytearray()
    # Primitive 0: faces 0 and 1 as 6 unindexed vertices with flat normals.
    flat = []
    for f in TETRA_FACES[:2]:
        a, b, c = (TETRA[i] for i in f)
        e1 = [b[k] - a[k] for k in range(3)]
        e2 = [c[k] - a[k] for k in range(3)]
        n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
        length = sum(v * v for v in n) ** 0.5
        n = [v / length for v in n]
        for p in (a, b, c):
            flat.append((p, n))
    pos0 = len(buf)
    for p, _ in flat:
        buf += struct.pack("<3f", *p)
    nrm0 = len(buf)
    for _, n in flat:
        buf += struct.pack("<3f", *n)
    # Primitive 1: faces 2 and 3 indexed (UNSIGNED_BYTE) over the 4 corners, no normals.
    pos1 = len(buf)
    for p in TETRA:
        buf += struct.pack("<3f", *p)
    idx1 = len(buf)
    for f in TETRA_FACES[2:]:
        buf += struct.pack("<3B", *f)
    buf = pad4(bytes(buf))
    gltf = {
        "asset": {"version": "2.0", "generator": "gen_meshes.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        # parent: translation; child: 90 degrees about +z and uniform scale 2, so a
        # point p maps to (10, 0, 0) + Rz(90) (2 p), i.e. (x, y, z) -> (10 - 2y, 2x, 2z).
        "nodes": [
            {"name": "parent", "translation": [10, 0, 0], "children": [1]},
            {"name": "child", "rotation": [0, 0, 0.7071067811865476, 0.7071067811865476],
             "scale": [2, 2, 2], "mesh": 0},
        ],
        "meshes": [{"name": "tetra", "primitives": [
            {"attributes": {"POSITION": 0, "NORMAL": 1}, "material": 0},
            {"attributes": {"POSITION": 2}, "indices": 3, "material": 1},
        ]}],
        "materials": [
            {"name": "gold", "alphaMode": "BLEND",
             "pbrMetallicRoughness": {"baseColorFactor": [1.0, 0.8, 0.2, 0.5],
                                      "metallicFactor": 1.0, "roughnessFactor": 0.5}},
            {"name": "plastic", "emissiveFactor": [0.1, 0.2, 0.3],
             "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.4, 0.6, 0.3],
                                      "metallicFactor": 0.0}},
        ],
        "accessors": [
            {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 6, "type": "VEC3"},
            {"bufferView": 0, "byteOffset": nrm0 - pos0, "componentType": 5126, "count": 6, "type": "VEC3"},
            {"bufferView": 0, "byteOffset": pos1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5121, "count": 6, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": idx1},
            {"buffer": 0, "byteOffset": idx1, "byteLength": 6},
        ],
        "buffers": [{"byteLength": len(buf)}],
    }
    return buf, gltf


def gltf_files():
    buf, gltf = tetra_gltf_parts()
    gltf["buffers"][0]["uri"] = ("data:application/octet-stream;base64," +
                                 base64.b64encode(buf).decode())
    write("tetra.gltf", (json.dumps(gltf, indent=1) + "\n").encode())
    buf, gltf = tetra_gltf_parts()
    gltf["buffers"][0]["uri"] = "tetra%20data.bin"  # percent-encoded space
    write("tetra_external.gltf", (json.dumps(gltf, indent=1) + "\n").encode())
    write("tetra data.bin", buf)


def glb():
    verts, indices = cube_face_vertices()
    buf = bytearray()
    for p, n, uv in verts:  # interleaved: position, normal, uv (32-byte stride)
        buf += struct.pack("<8f", *p, *n, *uv)
    idx_off = len(buf)
    for i in indices:
        buf += struct.pack("<H", i)
    buf = pad4(bytes(buf))
    gltf = {
        "asset": {"version": "2.0"},
        "scenes": [{"nodes": [0, 1]}],
        # Node 0: translate by (0, 0, -5) as a column-major matrix. Node 1: mirror in x
        # (scale -1), which reverses the winding, then translate by (5, 0, 0).
        "nodes": [
            {"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1]},
            {"mesh": 0, "translation": [5, 0, 0], "scale": [-1, 1, 1]},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                    "indices": 3, "material": 0}]}],
        "materials": [{"name": "glow", "emissiveFactor": [1.0, 0.5, 0.25],
                       "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2.0}},
                       "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1.0],
                                                "metallicFactor": 0.5, "roughnessFactor": 0.0}}],
        "extensionsUsed": ["KHR_materials_emissive_strength"],
        "accessors": [
            {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 24, "type": "VEC3"},
            {"bufferView": 0, "byteOffset": 12, "componentType": 5126, "count": 24, "type": "VEC3"},
            {"bufferView": 0, "byteOffset": 24, "componentType": 5126, "count": 24, "type": "VEC2"},
            {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": idx_off, "byteStride": 32},
            {"buffer": 0, "byteOffset": idx_off, "byteLength": 72},
        ],
        "buffers": [{"byteLength": len(buf)}],
    }
    js = pad4(json.dumps(gltf, separators=(",", ":")).encode(), b" ")
    body = (struct.pack("<II", len(js), 0x4E4F534A) + js +
            struct.pack("<II", len(buf), 0x004E4942) + buf)
    write("cube.glb", b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body)


if __name__ == "__main__":
    binary_stl()
    binary_ply_le()
    binary_ply_be()
    gltf_files()
    glb()
