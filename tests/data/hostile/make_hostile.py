#!/usr/bin/env python3
"""Writes the hostile-input corpus: one file per known bug class of mesh, scene and
image readers. `softlight render FILE` must refuse each mesh and scene file with exit
status 1 and a message naming the file and the problem, and read_png each PNG
(tests/robustness/cli_robustness_test.cpp, limits_test.cpp, docs/robustness.md).

expected.txt lists, for every file written here, a piece of the message that says
what is wrong; the test fails for a file without an entry, so a new class comes with
its expectation. Run: python3 tests/data/hostile/make_hostile.py
"""
import base64
import json
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
expected = []


def write(name, data, message):
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)
    expected.append((name, message))


TRI = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"

# ---- OBJ -------------------------------------------------------------------------
write("obj_index_zero.obj", TRI + "f 0 1 2\n", "index 0")
write("obj_index_negative_before_first.obj", TRI + "f -4 -1 -2\n", "points before the first")
write("obj_index_out_of_range.obj", TRI + "f 1 2 4\n", "out of range")
write("obj_index_forward_reference.obj", "v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\n", "out of range")
write("obj_index_overflow_int64.obj", TRI + "f 1 2 99999999999999999999\n", "vertex index")
write("obj_index_wraps_uint32.obj", TRI + "f 1 2 4294967297\n", "out of range")
write("obj_index_int_min.obj", TRI + "f 1 2 -9223372036854775808\n", "points before the first")
write("obj_line_only.obj", "v 0 0 0\nl 1\n", "no triangles")
write("obj_points_and_lines.obj", TRI + "l 1 2\np 3\nl 1\n", "no triangles")
write("obj_two_corner_face.obj", TRI + "f 1 2\n", "corner")
write("obj_vertical_tab.obj", "v 0\v0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "control character")
write("obj_nul_byte.obj", TRI + "f 1 2 3\0\n", "NUL byte")
write("obj_1e999.obj", "v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "out of range")
write("obj_nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "not a finite number")
write("obj_inf_normal.obj", TRI + "vn inf 0 0\nf 1//1 2//1 3//1\n", "not a finite number")
write("obj_empty.obj", "", "no triangles")
write("obj_truncated.obj", TRI + "f 1/1/", "")
write("obj_mtllib_escapes.obj", "mtllib ../../../../etc/passwd\n" + TRI + "f 1 2 3\n", "mtllib")
write("obj_mtllib_itself.obj", "mtllib obj_mtllib_itself.obj\n" + TRI + "f 1 2 3\n", "mtllib")
write("obj_mtl_nan.obj", "mtllib obj_mtl_nan.mtl\nusemtl bad\n" + TRI + "f 1 2 3\n", "obj_mtl_nan.mtl")
with open(os.path.join(HERE, "obj_mtl_nan.mtl"), "w") as f:
    f.write("newmtl bad\nKd nan 0 0\n")
write("obj_usemtl_undefined.obj", "usemtl nowhere\n" + TRI + "f 1 2 3\n", "nowhere")

# ---- PLY -------------------------------------------------------------------------
PLY_HEAD = "ply\nformat %s 1.0\nelement vertex %s\nproperty float x\nproperty float y\nproperty float z\n"
PLY_FACE = "element face %s\nproperty list uchar int vertex_indices\nend_header\n"
write("ply_vertex_count_2pow32m1.ply", PLY_HEAD % ("ascii", "4294967295") + PLY_FACE % 1 + "0 0 0\n", "4294967295")
write("ply_vertex_count_2pow64.ply", PLY_HEAD % ("ascii", "18446744073709551616") + PLY_FACE % 1, "vertex")
write("ply_face_count_2pow32m1.ply",
      PLY_HEAD % ("binary_little_endian", "3") + PLY_FACE % "4294967295" + "\0" * 36, "4294967295")
write("ply_list_count_exceeds_file.ply",
      (PLY_HEAD % ("binary_little_endian", "3")).replace("uchar int", "uint int") +
      "element face 1\nproperty list uint int vertex_indices\nend_header\n" +
      "\0" * 36 + "\xff\xff\xff\xff", "")
write("ply_index_out_of_range.ply", PLY_HEAD % ("ascii", "3") + PLY_FACE % 1 + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
      "out of range")
write("ply_index_negative.ply", PLY_HEAD % ("ascii", "3") + PLY_FACE % 1 + "0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n", "")
write("ply_nan_binary.ply", (PLY_HEAD % ("binary_little_endian", "3") + PLY_FACE % 1).encode() +
      struct.pack("<9f", float("nan"), 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<Biii", 3, 0, 1, 2),
      "not a finite number")
write("ply_1e999.ply", PLY_HEAD % ("ascii", "3") + PLY_FACE % 1 + "1e999 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "out of range")
write("ply_truncated_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", "")
write("ply_truncated_binary.ply", (PLY_HEAD % ("binary_little_endian", "3") + PLY_FACE % 1).encode() +
      struct.pack("<7f", 0, 0, 0, 1, 0, 0, 0), "")
write("ply_truncated_ascii.ply", PLY_HEAD % ("ascii", "3") + PLY_FACE % 1 + "0 0 0\n1 0 0\n", "")
write("ply_vertical_tab.ply", PLY_HEAD % ("ascii", "3") + PLY_FACE % 1 + "0\v0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      "control character")
write("ply_unknown_format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", "binary_middle_endian")

# ---- STL -------------------------------------------------------------------------


def stl(count, triangles, header=b"hostile"):
    body = b"".join(struct.pack("<12fH", *t, 0) for t in triangles)
    return header.ljust(80, b"\0") + struct.pack("<I", count) + body


T = (0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0)
write("stl_count_exceeds_size.stl", stl(1000000, [T]), "1000000")
write("stl_count_2pow32m1.stl", stl(0xFFFFFFFF, [T, T]), "4294967295")
write("stl_count_zero.stl", stl(0, []), "no triangles")
write("stl_nan_binary.stl", stl(1, [(0, 0, 1, float("nan"), 0, 0, 1, 0, 0, 0, 1, 0)]), "non-finite")
write("stl_inf_binary.stl", stl(1, [(0, 0, 1, float("inf"), 0, 0, 1, 0, 0, 0, 1, 0)]), "non-finite")
write("stl_truncated_binary.stl", stl(2, [T])[:-7], "")
write("stl_truncated_ascii.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "")
write("stl_ascii_1e999.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 1e999 0 0\nvertex 1 0 0\n"
      "vertex 0 1 0\nendloop\nendfacet\nendsolid x\n", "out of range")
write("stl_empty.stl", "", "")
write("stl_nul_in_ascii.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\0\nvertex 1 0 0\n"
      "vertex 0 1 0\nendloop\nendfacet\nendsolid x\n", "")

# ---- OFF -------------------------------------------------------------------------
write("off_count_2pow32m1.off", "OFF\n4294967295 1 0\n0 0 0\n", "4294967295")
write("off_face_count_huge.off", "OFF\n3 999999999999 0\n0 0 0\n1 0 0\n0 1 0\n", "")
write("off_index_out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "out of range")
write("off_index_negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n", "")
write("off_corner_count_huge.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4294967295 0 1 2\n", "")
write("off_1e999.off", "OFF\n3 1 0\n1e999 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "out of range")
write("off_nan.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "finite")
write("off_truncated.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "")
write("off_binary.off", "OFF BINARY\n", "binary OFF")

# ---- glTF / GLB ------------------------------------------------------------------


def gltf(**over):
    positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    doc = {
        "asset": {"version": "2.0"},
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "buffers": [{"byteLength": 36,
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(positions).decode()}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
    }
    for k, v in over.items():
        doc[k] = v
    return json.dumps(doc)


write("gltf_references_itself.gltf",
      gltf(buffers=[{"byteLength": 36, "uri": "gltf_references_itself.gltf"}]), "itself")
write("gltf_uri_escapes.gltf", gltf(buffers=[{"byteLength": 36, "uri": "../../../../etc/passwd"}]), "buffers[0]")
write("gltf_node_cycle.gltf", gltf(nodes=[{"mesh": 0, "children": [1]}, {"children": [0]}],
                                   scenes=[{"nodes": [0]}]), "node")
write("gltf_node_own_child.gltf", gltf(nodes=[{"mesh": 0, "children": [0]}], scenes=[{"nodes": [0]}]), "node")
write("gltf_accessor_count_overflow.gltf",
      gltf(accessors=[{"bufferView": 0, "componentType": 5126, "count": 9007199254740991, "type": "VEC3"}]),
      "accessors[0]")
write("gltf_accessor_offset_overflow.gltf",
      gltf(accessors=[{"bufferView": 0, "byteOffset": 18446744073709551615, "componentType": 5126, "count": 3,
                       "type": "VEC3"}]), "accessors[0]")
write("gltf_view_outside_buffer.gltf", gltf(bufferViews=[{"buffer": 0, "byteOffset": 32, "byteLength": 36}]),
      "bufferViews[0]")
write("gltf_index_out_of_range.gltf",
      gltf(meshes=[{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
           buffers=[{"byteLength": 44, "uri": "data:application/octet-stream;base64," + base64.b64encode(
               struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<4H", 0, 1, 7, 0)).decode()}],
           bufferViews=[{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
           accessors=[{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]), "")
write("gltf_nan_position.gltf",
      gltf(buffers=[{"byteLength": 36, "uri": "data:application/octet-stream;base64," + base64.b64encode(
          struct.pack("<9f", float("nan"), 0, 0, 1, 0, 0, 0, 1, 0)).decode()}]), "not finite")
write("gltf_nested_100000.gltf", '{"asset": {"version": "2.0"}, "extras": ' + "[" * 100000 + "]" * 100000 + "}",
      "nest")
write("gltf_draco_required.gltf", gltf(extensionsRequired=["KHR_draco_mesh_compression"]),
      "KHR_draco_mesh_compression")
write("gltf_version_1.gltf", gltf(asset={"version": "1.0"}), "version")
write("gltf_truncated.gltf", gltf()[:60], "")
write("gltf_1e999.gltf", gltf()[:-1] + ', "extras": 1e999}', "")


def glb(js, bin_chunk=b"", length=None):
    js = js.encode()
    js += b" " * (-len(js) % 4)
    body = struct.pack("<I4s", len(js), b"JSON") + js
    if bin_chunk:
        body += struct.pack("<I4s", len(bin_chunk), b"BIN\0") + bin_chunk
    total = 12 + len(body) if length is None else length
    return struct.pack("<4sII", b"glTF", 2, total) + body


write("glb_length_mismatch.glb", glb(gltf(), length=1 << 31), "")
write("glb_chunk_length_huge.glb", struct.pack("<4sII", b"glTF", 2, 28) + struct.pack("<I4s", 0xFFFFFFF0, b"JSON") +
      b"{}  ", "")
write("glb_truncated.glb", glb(gltf())[:40], "")
write("glb_empty.glb", "", "")

# ---- scene files -------------------------------------------------------------------
write("scene_nested_100000.json", "[" * 100000 + "]" * 100000, "nest")
write("scene_nested_objects_100000.json", '{"a":' * 100000 + "1" + "}" * 100000, "nest")
write("scene_1e999.json", '{"ambient": [1e999, 0, 0]}', "")
write("scene_float_overflow.json", '{"ambient": [1e39, 0, 0]}', "float range")
write("scene_nan.json", '{"ambient": [nan, 0, 0]}', "syntax error")
write("scene_truncated.json", '{"objects": [{"sphere": {"radius": ', "syntax error")
write("scene_nul_byte.json", '{"objects": []\0}', "")
write("scene_vertical_tab.json", '{"objects":\v[]}', "syntax error")
write("scene_invalid_utf8.json", b'{"materials": {"\xff\xfe": {}}}', "")
write("scene_huge_image.json", '{"image": {"width": 100000, "height": 100000}}', "width")
write("scene_negative_size.json", '{"image": {"width": -1}}', "width")
write("scene_mesh_is_itself.json", '{"objects": [{"mesh": "scene_mesh_is_itself.json"}]}', "scene_mesh_is_itself")
write("scene_mesh_missing.json", '{"objects": [{"mesh": "no_such_file.obj"}]}', "no_such_file.obj")
write("scene_mesh_hostile.json", '{"objects": [{"mesh": "stl_count_exceeds_size.stl"}]}', "stl_count_exceeds_size")
write("scene_shape_too_detailed.json", '{"objects": [{"sphere": {"segments": 67108864, "rings": 67108864}}]}',
      "limit")
write("scene_shapes_exhaust_memory.json",
      json.dumps({"objects": [{"sphere": {"segments": 4000, "rings": 4000 + i}} for i in range(50)]}),
      "building the scene's shapes needs about")
write("scene_too_many_lights.json", json.dumps({"lights": [{"type": "point", "position": [0, 0, 0]}] * 4097}),
      "4096")
write("scene_singular_matrix.json", '{"objects": [{"cube": {}, "transform": {"matrix": [0,0,0,0, 0,0,0,0, 0,0,0,0, '
      '0,0,0,1]}}]}', "singular")
write("scene_duplicate_key.json", '{"ambient": [0, 0, 0], "ambient": [1, 1, 1]}', "duplicate")
write("scene_empty.json", "", "")

# ---- PNG (no command reads images yet: robustness_api_test decodes these) -----------


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png_file(width, height, extra=b"", idat=True):
    ihdr = png_chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
    body = extra + (png_chunk(b"IDAT", zlib.compress(b"\0" + b"\0" * 4 * min(width, 4))) if idat else b"")
    return b"\x89PNG\r\n\x1a\n" + ihdr + body + png_chunk(b"IEND", b"")


write("png_2pow31_square.png", png_file(1 << 31, 1 << 31), "2147483648x2147483648")
write("png_16384_square_tiny.png", png_file(16384, 16384), "truncated PNG data")
write("png_text_chunk_2GiB.png", png_file(1, 1, extra=struct.pack(">I", 0x7FFFFFF0) + b"tEXtkey\0"), "claims")
write("png_truncated.png", png_file(1, 1)[:40], "truncated")
write("png_zero_width.png", png_file(0, 1), "")
write("png_not_png.png", b"GIF89a", "not a PNG file")

with open(os.path.join(HERE, "expected.txt"), "w") as f:
    f.write("# file<TAB>text the error message must contain besides the file's name (may be empty).\n"
            "# Written by make_hostile.py.\n")
    for name, message in expected:
        f.write("%s\t%s\n" % (name, message))
