#!/usr/bin/env python3
"""Writes the fuzz targets' seed inputs into tests/fuzz/<target>/seeds/.

Text seeds are small valid (and a few nearly valid) files of each format; binary ones
(PNG, BMP, GLB, binary PLY and STL, GL programs) are built here with the standard
library only, so the seeds can be regenerated and reviewed. Copies of the project's
test meshes are added as they are. Run from anywhere: python3 tests/fuzz/make_seeds.py
"""
import base64
import json
import os
import shutil
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DATA = os.path.join(ROOT, "tests", "data")


def write(target, name, data):
    d = os.path.join(HERE, target, "seeds")
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def copy(target, *paths):
    for p in paths:
        src = os.path.join(DATA, p)
        if os.path.exists(src):
            write(target, os.path.basename(p).replace(" ", "_"), open(src, "rb").read())


# ---- OBJ + MTL (split at the first NUL) -------------------------------------------

TETRA_OBJ = """mtllib model.mtl
v 0 0 0
v 1 0 0
v 0 1 0
v 0 0 1
vt 0 0
vt 1 0
vt 0 1
vn 0 0 -1
vn 0 -1 0
vn -1 0 0
vn 0.577 0.577 0.577
usemtl green
f 1/1/1 3/3/1 2/2/1
f 1//2 2//2 4//2
usemtl red
f 1 4 3
f -3 -2 -1
"""
TETRA_MTL = """newmtl green
Ka 0.1 0.2 0.1
Kd 0.2 0.8 0.2
Ks 1 1 1
Ns 64
d 1
illum 2
newmtl red
Kd 0.8 0.1 0.1
Tr 0.25
illum 1
map_Kd -s 1 1 1 -o 0 0 0 textures/red diffuse.png
map_Bump -bm 0.5 bump.png
"""


def obj_seeds():
    write("obj", "tetra_mtl", TETRA_OBJ + "\0" + TETRA_MTL)
    write("obj", "quad_no_mtl", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")
    write("obj", "colours", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\nl 1 2\np 3\n"
                            "o thing\ng group\ns 1\n")
    write("obj", "weights_crlf", "v 0 0 0 1\r\nv 1 0 0 1\r\nv 0 1 0 1\r\nvt 0.5\r\nf 1/1 2/1 3/1\r\n")
    write("obj", "illum0", "mtllib model.mtl\nusemtl glow\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n\0"
                           "newmtl glow\nKd 1 1 0\nKe 0.1 0.1 0.1\nillum 0\n")
    # Texture maps of every kind with their options; the harness gives each named map a
    # fixture texture rather than reading the file.
    quad = ("mtllib model.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 4 0\nvt 4 4\nvt 0 4\n"
            "vn 0 0 1\nusemtl maps\nf 1/1/1 2/2/1 3/3/1\nusemtl bumpy\nf 1/1/1 3/3/1 4/4/1\n"
            "usemtl maps\nf 1//1 3//1 4//1\n")
    write("obj", "texture_maps", quad + "\0" +
          "newmtl maps\nKd 1 1 1\nKs 0.5 0.5 0.5\nNs 20\nKe 0.2 0.2 0.2\nd 0.75\n"
          "map_Kd -clamp on -s 2 2 1 -o 0.5 0.5 0 diffuse.png\nmap_Ks -mm 0 1 spec.jpg\n"
          "map_Ke -blendu off -blendv on emission map.bmp\nmap_d -imfchan r alpha.png\nnorm normal.png\n"
          "newmtl bumpy\nKd 0.5 0.5 0.5\nbump -bm 2.5 -texres 64 bump.png\n")
    write("obj", "bump_variants", quad.replace("usemtl bumpy", "usemtl other") + "\0" +
          "newmtl maps\nmap_Bump -bm -1 -boost 2 -cc on height.png\nmap_Kn -type sphere n.png\n"
          "newmtl other\nmap_bump -t 0.1 0.1 -bm 1e-3 /absolute/bump.png\nmap_Kd ../up/a folder/with spaces.png   \n")
    write("obj", "map_errors", quad + "\0" + "newmtl maps\nbump -bm\n")
    write("obj", "map_unknown_option", quad + "\0" + "newmtl maps\nmap_Kd -sharpen 2 x.png\n")
    write("obj", "map_no_file", quad + "\0" + "newmtl maps\nmap_d -bm 1\n")
    copy("obj", "meshes/cube.obj", "meshes/tetra.obj", "cli/tetra.obj", "cli/bad_face.obj",
         "scenes/models/two_parts.obj")


# ---- PLY -------------------------------------------------------------------------

def ply_binary(endian):
    fmt = "<" if endian == "little" else ">"
    header = ("ply\nformat binary_%s_endian 1.0\ncomment seed\n"
              "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
              "property uchar red\nproperty uchar green\nproperty uchar blue\n"
              "element face 2\nproperty list uchar int vertex_indices\n"
              "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n" % endian)
    body = b""
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        body += struct.pack(fmt + "fffBBB", x, y, 0, 255, 128, 0)
    body += struct.pack(fmt + "Biii", 3, 0, 1, 2) + struct.pack(fmt + "Biii", 3, 0, 2, 3)
    body += struct.pack(fmt + "ii", 0, 1)
    return header.encode() + body


def ply_seeds():
    write("ply", "quad_ascii", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                               "property float y\nproperty float z\nproperty float nx\nproperty float ny\n"
                               "property float nz\nproperty float u\nproperty float v\n"
                               "element face 1\nproperty list uchar uint vertex_indices\nend_header\n"
                               "0 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n1 1 0 0 0 1 1 1\n0 1 0 0 0 1 0 1\n"
                               "4 0 1 2 3\n")
    write("ply", "quad_le", ply_binary("little"))
    write("ply", "quad_be", ply_binary("big"))
    copy("ply", "meshes/cube_ascii.ply", "meshes/cube_le.ply", "meshes/cube_be.ply")


# ---- STL -------------------------------------------------------------------------

def stl_binary(triangles, header=b"binary seed"):
    out = header.ljust(80, b" ") + struct.pack("<I", len(triangles))
    for n, a, b, c in triangles:
        out += struct.pack("<12fH", *n, *a, *b, *c, 0)
    return out


def stl_seeds():
    tri = ((0, 0, 1), (0, 0, 0), (1, 0, 0), (0, 1, 0))
    write("stl", "one_binary", stl_binary([tri]))
    write("stl", "solid_header_binary", stl_binary([tri, tri], header=b"solid but binary"))
    write("stl", "ascii", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                          "vertex 0 1 0\nendloop\nendfacet\nendsolid t\nsolid u\nendsolid u\n")
    copy("stl", "meshes/cube_binary.stl", "meshes/tetra_ascii.stl", "cli/empty.stl")


# ---- OFF -------------------------------------------------------------------------

def off_seeds():
    write("off", "quad", "OFF\n# a comment\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3 255 0 0\n")
    write("off", "stoff", "STCNOFF\n3 1\n0 0 0 0 0 1 1 0 0 1 0 0\n1 0 0 0 0 1 0 1 0 1 1 0\n"
                          "0 1 0 0 0 1 0 0 1 1 0 1\n3 0 1 2\n")
    write("off", "keywordless", "3 1 3\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    copy("off", "meshes/cube.off", "meshes/tetra_coff.off", "meshes/tetra_noff.off")


# ---- glTF / GLB ------------------------------------------------------------------

def gltf_doc(uri, with_indices=True):
    positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    normals = struct.pack("<9f", 0, 0, 1, 0, 0, 1, 0, 0, 1)
    indices = struct.pack("<3H", 0, 1, 2) + b"\0\0"
    blob = positions + normals + indices
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "translation": [0, 0, 0], "rotation": [0, 0, 0, 1], "scale": [1, 1, 1],
                   "children": [1]}, {"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "mode": 4, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0, 1], "metallicFactor": 0.5,
                                                "roughnessFactor": 0.5}, "emissiveFactor": [0, 0, 0]}],
        "buffers": [{"byteLength": len(blob)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 72},
                        {"buffer": 0, "byteOffset": 72, "byteLength": 8}],
        "accessors": [
            {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 0, "byteOffset": 36, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
    }
    if with_indices:
        doc["meshes"][0]["primitives"][0]["indices"] = 2
    if uri is not None:
        doc["buffers"][0]["uri"] = uri(blob)
    return doc, blob


def glb(doc, blob):
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    blob += b"\0" * (-len(blob) % 4)
    body = struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(blob), b"BIN\0") + blob
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


def gltf_seeds():
    doc, _ = gltf_doc(lambda b: "data:application/octet-stream;base64," + base64.b64encode(b).decode())
    write("gltf", "data_uri", json.dumps(doc, indent=1))
    doc, blob = gltf_doc(lambda b: "data.bin", with_indices=False)
    write("gltf", "external_bin", json.dumps(doc).encode() + b"\0" + blob)
    doc, blob = gltf_doc(None)
    write("gltf", "binary.glb", glb(doc, blob))
    copy("gltf", "meshes/cube.glb", "meshes/tetra.gltf")


# ---- scene files -----------------------------------------------------------------

def scene_seeds():
    write("scene", "every_key", json.dumps({
        "image": {"width": 64, "height": 48, "background": [0.1, 0.1, 0.1, 1], "gamma": "srgb"},
        "camera": {"type": "perspective", "position": [0, 1, 5], "target": [0, 0, 0], "up": [0, 1, 0],
                   "fov_y": 40, "near": 0.1, "far": 50},
        "shading": {"mode": "phong", "reflection": "phong", "viewer": "infinite", "two_sided": True,
                    "separate_specular": True, "cull": "back", "flat_point": "provoking"},
        "ambient": [0.1, 0.1, 0.1],
        "lights": [{"type": "directional", "direction": [0, -1, -1]},
                   {"type": "point", "position": [2, 2, 2], "attenuation": {"inverse_square": 3}},
                   {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "cutoff": 30,
                    "exponent": 8, "attenuation": [1, 0.1, 0.01]}],
        "materials": {"red": {"diffuse": [0.8, 0.1, 0.1], "specular": [1, 1, 1], "shininess": 32}},
        "objects": [
            {"sphere": {"radius": 0.5, "segments": 12}, "material": "red",
             "transform": {"translate": [1, 0, 0], "rotate": [0, 1, 0, 30], "scale": 0.5}},
            {"plane": {"size": [4, 4], "divisions": [2, 2]}, "normals": "flat"},
            {"cube": {"size": 1}, "back_material": {"diffuse": [0, 0, 1, 0.5]},
             "transform": {"matrix": [1, 0, 0, -1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}},
            {"cylinder": {"radius": 0.3, "height": 1, "segments": 8}},
            {"cone": {"segments": 6}, "normals": "smooth"},
            {"torus": {"major_segments": 8, "minor_segments": 4}},
            {"mesh": "tetra.obj", "material": {"emission": [0.2, 0, 0]}}]}, indent=1))
    write("scene", "ortho", '{"camera": {"type": "orthographic", "height": 3}, "image": {"width": 16, '
                            '"height": 16}, "objects": [{"cube": {}}], "lights": [{"type": "point", '
                            '"position": [1, 1, 1], "attenuation": "none"}]}')
    write("scene", "empty", "{}")
    # Texture maps: the fixtures of fuzz_scene.cpp's scratch folder (tex.png 4x4, odd.png 3x5,
    # textured.obj whose MTL names every kind of map).
    maps = {"diffuse_map": "tex.png", "specular_map": "odd.png", "emission_map": "tex.png",
            "alpha_map": "odd.png", "normal_map": "tex.png", "bump_map": "odd.png", "bump_scale": -2.5}
    write("scene", "texture_maps", json.dumps({
        "image": {"width": 32, "height": 24, "gamma": "srgb"},
        "lights": [{"type": "point", "position": [1, 2, 3]}],
        "materials": {
            "all": dict(maps, diffuse=[1, 1, 1, 0.5], specular=[0.5, 0.5, 0.5], shininess=16,
                        emission=[0.1, 0, 0], texture_filter="trilinear", texture_wrap="mirror"),
            "nearest": {"diffuse_map": "tex.png", "texture_filter": "nearest", "texture_wrap": "clamp"},
            "linear": {"bump_map": "tex.png", "bump_scale": 1000, "texture_filter": "linear",
                       "texture_wrap": "repeat"}},
        "objects": [{"plane": {"size": [3, 3]}, "material": "all"},
                    {"sphere": {"radius": 0.5}, "material": "nearest", "transform": {"translate": [1, 0, 0]}},
                    {"torus": {}, "material": "linear"},
                    {"mesh": "textured.obj"},
                    {"mesh": "textured.obj", "material": {"normal_map": "odd.png"}}]}, indent=1))
    # Area lights (rectangle and disc), global illumination, anti-aliasing and SSAO.
    write("scene", "area_lights", json.dumps({
        "image": {"width": 24, "height": 18},
        "shading": {"energy_conserving": True, "reflection": "phong"},
        "lights": [{"type": "area", "shape": "rectangle", "position": [0, 2, 0], "half_u": [0.5, 0, 0],
                    "half_v": [0, 0, 0.5], "diffuse": [2, 2, 2], "specular": [1, 1, 1], "ambient": [0.1, 0.1, 0.1],
                    "attenuation": {"inverse_square": 2}, "samples": [3, 5], "seed": 7},
                   {"type": "area", "shape": "disc", "position": [1, 1, 1], "normal": [-1, -1, -1],
                    "radius": 0.25, "samples": 4, "attenuation": [1, 0.5, 0.25]},
                   {"type": "area", "position": [0, 0, 3], "half_u": [1, 0, 0], "half_v": [0.5, 1, 0],
                    "samples": 64}],
        "materials": {"shiny": {"specular": [0.8, 0.8, 0.8], "shininess": 128}},
        "objects": [{"sphere": {}, "material": "shiny"}, {"plane": {}, "transform": {"translate": [0, -1, 0]}}]},
        indent=1))
    write("scene", "global_illumination", json.dumps({
        "image": {"width": 24, "height": 18},
        "ambient": [0, 0, 0],
        "global_illumination": {"enabled": True, "vpl_count": 64, "clamp": 0.1, "bounce": True, "seed": 3},
        "lights": [{"type": "directional", "direction": [0, -1, 0]}],
        "objects": [{"cube": {}, "material": {"emission": [4, 2, 1]}, "transform": {"scale": 0.3}},
                    {"plane": {"size": [4, 4]}, "transform": {"translate": [0, -0.5, 0]}}]}, indent=1))
    write("scene", "gi_off", '{"global_illumination": {"enabled": false, "vpl_count": 4096}, '
                             '"objects": [{"sphere": {}, "material": {"emission": [1, 1, 1]}}]}')
    write("scene", "antialiasing_ssao", json.dumps({
        "image": {"width": 24, "height": 18, "samples": 16, "sample_pattern": "ordered", "filter": "tent",
                  "ssao": {"enabled": True, "radius": 0.3, "samples": 256, "strength": 16, "blur": False}},
        "shading": {"energy_conserving": False, "mode": "gouraud"},
        "lights": [{"type": "spot", "position": [0, 3, 3], "direction": [0, -1, -1], "cutoff": 40}],
        "objects": [{"cube": {}}, {"plane": {"size": [5, 5]}, "transform": {"translate": [0, -0.5, 0]}}]},
        indent=1))
    write("scene", "ssao_defaults", '{"image": {"samples": 4, "sample_pattern": "rotated", "filter": "box", '
                                    '"ssao": {}}, "objects": [{"torus": {}}, {"cube": {"size": 0.5}}]}')
    # Many area-light samples and VPLs: the harness lowers them before rendering.
    write("scene", "heavy_lighting", json.dumps({
        "image": {"samples": 16},
        "global_illumination": {"vpl_count": 4096, "bounce": True},
        "ambient": [0, 0, 0],
        "lights": [{"type": "area", "position": [0, 2, 0], "half_u": [1, 0, 0], "half_v": [0, 0, 1],
                    "samples": 64}] * 4,
        "objects": [{"sphere": {}, "material": {"emission": [1, 1, 1]}}, {"plane": {}}]}))
    # Files the texture and mesh readers must refuse at once, neither blocking (a FIFO
    # with no writer) nor reading without end (/dev/zero): special files named directly,
    # and the fixtures fifo.*, zero.* (symlinks to /dev/zero), dir.png, empty.png.
    for name, path in (("dev_zero", "/dev/zero"), ("dev_null", "/dev/null"), ("dev_urandom", "/dev/urandom"),
                       ("proc_self_mem", "/proc/self/mem"), ("proc_self_maps", "/proc/self/maps"),
                       ("root_dir", "/"), ("fifo", "fifo.png"), ("zero_symlink", "zero.png"),
                       ("directory", "dir.png"), ("empty_file", "empty.png"), ("not_an_image", "not_an_image.png"),
                       ("missing", "missing.png")):
        write("scene", "texture_" + name, json.dumps(
            {"objects": [{"plane": {}, "material": {"diffuse_map": path}}]}))
    for name, path in (("dev_zero", "/dev/zero"), ("proc_self_mem", "/proc/self/mem"), ("fifo", "fifo.obj"),
                       ("zero_symlink", "zero.obj"), ("directory", "/dev")):
        write("scene", "mesh_" + name, json.dumps({"objects": [{"mesh": path}]}))
    write("scene", "outside_paths", json.dumps(
        {"objects": [{"mesh": "../tetra.obj"}, {"plane": {}, "material": {"bump_map": "/etc/hostname"}}]}))
    copy("scene", "scenes/full.json", "scenes/bad_cutoff.json", "cli/spheres.json", "cli/broken.json",
         "cli/huge.json")


# ---- PNG and textures ------------------------------------------------------------

def png(width, height, colour_type, bit_depth, rows, interlace=0, extra=b""):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, interlace)
    raw = b"".join(b"\0" + r for r in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + extra + chunk(b"IDAT", zlib.compress(raw)) +
            chunk(b"IEND", b""))


def png_seeds(target):
    write(target, "rgba8.png", png(2, 2, 6, 8, [b"\xff\0\0\xff\0\xff\0\x80", b"\0\0\xff\xff\xff\xff\xff\0"]))
    write(target, "grey1.png", png(8, 2, 0, 1, [b"\xaa", b"\x55"]))
    write(target, "grey16.png", png(2, 1, 0, 16, [b"\x12\x34\xff\xff"]))
    plte = struct.pack(">I", 6) + b"PLTE" + b"\xff\0\0\0\0\xff"
    plte += struct.pack(">I", zlib.crc32(b"PLTE\xff\0\0\0\0\xff"))
    trns = struct.pack(">I", 1) + b"tRNS\x80" + struct.pack(">I", zlib.crc32(b"tRNS\x80"))
    write(target, "palette.png", png(4, 1, 3, 2, [b"\x1b"], extra=plte + trns))
    write(target, "rgb16_interlaced.png", png(3, 3, 2, 16, [b"\x10" * 18] * 3, interlace=1))
    write(target, "grey_alpha.png", png(1, 1, 4, 8, [b"\x40\xc0"]))


def bmp(width, height, bpp=24):
    row = (width * bpp // 8 + 3) & ~3
    pixels = b"".join((b"\x10\x80\xf0" * width if bpp == 24 else b"\x10\x80\xf0\x7f" * width).ljust(row, b"\0")
                      for _ in range(height))
    header = struct.pack("<2sIHHI", b"BM", 54 + len(pixels), 0, 0, 54)
    info = struct.pack("<IiiHHIIiiII", 40, width, height, 1, bpp, 0, len(pixels), 2835, 2835, 0, 0)
    return header + info + pixels


def texture_seeds():
    png_seeds("texture")
    write("texture", "rgb24.bmp", bmp(3, 2))
    write("texture", "rgba32.bmp", bmp(2, 2, 32))
    for name in ("grey.jpg", "quadrants.jpg", "quadrants_progressive.jpg", "quadrants_cmyk.jpg"):
        copy("texture", "textures/" + name)


# ---- GL programs -------------------------------------------------------------------
# The byte code of tests/fuzz/gl/fuzz_gl.cpp: a header (format, type, depth bits,
# width, height), then opcode bytes with their arguments. Values below 128 in a float
# or int slot pick from the interpreter's tables; see fuzz_gl.cpp.

def gl_seeds():
    F1, F0, FM1 = 2, 0, 3  # kFloats indices: 1, 0, -1
    F_HALF = 4

    def f(i):
        return bytes([i])

    header = bytes([0, 1, 2, 63, 47])  # RGBA, float, 24-bit depth, 64x48
    tri = bytes([22, 4])  # glBegin(GL_TRIANGLES)
    for x, y in ((FM1, FM1), (F1, FM1), (F0, F1)):
        tri += bytes([33]) + f(F0) + f(F0) + f(F1)  # glNormal3f(0, 0, 1)
        tri += bytes([25]) + f(x) + f(y) + f(F0)    # glVertex3f
    tri += bytes([24])  # glEnd
    def enum(name):  # an enum argument: a table entry, by its index in kEnums
        return bytes([0]) + struct.pack("<H", gl_enum_index(name))

    lit = bytes([0]) + enum("GL_LIGHTING") + bytes([0]) + enum("GL_LIGHT0")  # glEnable
    write("gl", "triangle", header + tri + bytes([86]))
    # glShadeModel(GL_SMOOTH), the triangle, glReadPixels(0, 0, 8, 8, GL_RGBA, GL_FLOAT)
    write("gl", "lit_triangle", header + lit + bytes([21]) + enum("GL_SMOOTH") + tri +
          bytes([86, 83, 0, 0, 8, 8]) + enum("GL_RGBA") + bytes([1]))
    quad = bytes([93, 0, F_HALF, 12, 12])  # gluSphere(0.5, 12, 12)
    write("gl", "sphere_bytes", bytes([1, 0, 1, 31, 31]) + quad + bytes([86]))
    lists = bytes([51, 2, 52, 1, 1]) + tri + bytes([53, 54, 1, 55, 2, 1, 1, 86])
    write("gl", "display_list", header + lists)
    arrays = bytes([43, 0, 0, 36]) + struct.pack("<9f", -1, -1, 0, 1, -1, 0, 0, 1, 0)
    arrays += bytes([41, 0, 0, 44, 3]) + enum("GL_FLOAT") + bytes([12, 0])  # glEnableClientState(VERTEX), glVertexPointer(3, GL_FLOAT, 12)
    arrays += bytes([48, 4, 0, 0, 3])  # glDrawArrays(GL_TRIANGLES, 0, 3)
    write("gl", "vertex_arrays", header + arrays + bytes([86]))
    hostile = header + bytes([22, 4]) + bytes([25, 23, 23, 23, 25, 21, 2, 0, 25, 19, 20, 0, 24])
    hostile += bytes([70, 26, 26, 24, 24, 29, 0x80 + 0, 0, 0, 0, 86])
    write("gl", "hostile_values", hostile)
    texture_seeds_gl(header, tri)


def gl_enum_index(name):
    """Index of a GL enum in the interpreter's kEnums table (every #define of gl.h,
    glu.h and osmesa.h with a hex value, in that order, as tests/fuzz/CMakeLists.txt
    collects them)."""
    import re
    values = []
    for h in ("gl.h", "glu.h", "osmesa.h"):
        for line in open(os.path.join(ROOT, "include", "GL", h)):
            m = re.match(r"#define ((?:GL|GLU|OSMESA)_[A-Za-z0-9_]+)[ \t]+0x[0-9A-Fa-f]+", line)
            if m:
                values.append(m.group(1))
    return values.index(name)


def texture_seeds_gl(header, tri):
    F0, F1, FM1, F2 = 0, 2, 3, 5  # kFloats indices: 0, 1, -1, 2
    RGBA, RGB, LUMINANCE_ALPHA, BGRA = 8, 6, 5, 9  # kPixelFormats
    UBYTE, USHORT, FLOAT = 0, 2, 6  # kPixelTypes
    I_RGBA, I_RGB, I_LUMINANCE, I_ALPHA8 = 9, 8, 5, 10  # kInternalFormats
    MIN, MAG, WRAP_S, WRAP_T = 0, 1, 2, 3  # kTexParameterNames
    NEAREST, LINEAR, LINEAR_MIPMAP_LINEAR, REPEAT, CLAMP_TO_EDGE, MIRRORED = 0, 1, 5, 6, 8, 9
    MODULATE, DECAL, REPLACE = 160, 161, 163  # texture_int bytes for kTexEnvModes
    side = {0: 0, 1: 1, 2: 2, 4: 3, 8: 4, 16: 5, 32: 6, 64: 7}  # pixel_side bytes

    def fill(at, data):  # pixel contents
        return bytes([112]) + struct.pack("<H", at) + bytes([len(data)]) + data

    def image(level, w, h, ifmt=I_RGBA, fmt=RGBA, typ=UBYTE, src=0):
        return bytes([102, 0, level, ifmt, side[w], side[h], 0, fmt, typ, src])

    def param(pname, value):  # glTexParameteri
        return bytes([105, 0, pname, 1, value])

    def env(mode):  # glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)
        return bytes([107, 0, 1, 1, mode])

    def quad(st):  # glBegin(GL_QUADS), four glTexCoord2f + glVertex2f
        out = bytes([114, 7])
        for (s_, t), (x, y) in zip(st, ((FM1, FM1), (F1, FM1), (F1, F1), (FM1, F1))):
            out += bytes([s_, t, x, y])
        return out

    checker = bytes([255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 128, 255, 255, 255, 0] * 4)
    setup = bytes([96, 4, 97, 0, 0]) + fill(0, checker)  # glGenTextures(4), bind the first
    unit = ((F0, F0), (F1, F0), (F1, F1), (F0, F1))
    beyond = ((FM1, FM1), (F2, FM1), (F2, F2), (FM1, F2))

    # A 4x4 RGBA texture, linear filtering, modulated over a lit quad.
    write("gl", "textured_quad", header + setup + image(0, 4, 4) + param(MIN, LINEAR) + param(MAG, NEAREST) +
          bytes([100]) + env(MODULATE) + quad(unit) + bytes([86]))
    # A full mipmap chain (4x4, 2x2, 1x1) with the default trilinear filter, texture
    # coordinates beyond [0, 1] with each wrap mode, and hostile coordinates.
    mip = header + setup + image(0, 4, 4) + image(1, 2, 2, src=3) + image(2, 1, 1, src=5)
    mip += param(MIN, LINEAR_MIPMAP_LINEAR) + bytes([100]) + env(REPLACE)
    for wrap in (REPEAT, CLAMP_TO_EDGE, MIRRORED):
        mip += param(WRAP_S, wrap) + param(WRAP_T, wrap) + quad(beyond)
    mip += quad(((21, 23), (23, 23), (19, 20), (17, 18))) + bytes([86])  # inf, NaN, FLT_MAX, 1e30
    write("gl", "mipmapped_wraps", mip)
    # Texture state and a textured triangle compiled into a display list, called twice,
    # then the texture deleted and the list called again.
    lst = header + setup + bytes([52, 1, 1]) + bytes([97, 0, 1]) + image(0, 2, 2, ifmt=I_LUMINANCE)
    lst += param(MIN, NEAREST) + env(DECAL) + bytes([100]) + bytes([39, F0, F0]) + tri + bytes([53])
    lst += bytes([54, 1, 65, 4, 0, 0, 54, 1, 98, 4, 54, 1, 86])
    write("gl", "display_list_texture", lst)
    # Sub-images through the unpack state: row length, skipped rows and pixels,
    # alignment, swapped bytes; 16-bit and float sources, BGRA and luminance-alpha.
    sub = header + setup + image(0, 8, 8, ifmt=I_RGB, fmt=BGRA, typ=USHORT) + param(MIN, LINEAR)
    sub += bytes([113, 2, 64 + 12, 113, 3, 64 + 1, 113, 4, 64 + 2, 113, 5, 2, 113, 0, 1])
    sub += bytes([104, 0, 0, 4 + 2, 4 + 1, 4, 3, LUMINANCE_ALPHA, FLOAT, 1])
    sub += bytes([104, 0, 0, 4 + 7, 4 + 7, 2, 2, RGBA, UBYTE, 0])  # beyond the level: refused
    sub += bytes([104, 0, 3, 4, 4, 1, 1, RGBA, UBYTE, 0])  # an unspecified level: refused
    sub += bytes([100]) + quad(unit) + bytes([86])
    write("gl", "sub_image_unpack", sub)
    # Images without pixels, sizes the GL refuses, and an 8192 x 1 texture.
    null = header + bytes([96, 2, 97, 0, 0])
    null += bytes([103, 0, 0, I_RGBA, 3, 3, 0, RGBA, UBYTE])  # 4x4, undefined contents
    null += bytes([103, 0, 0, I_ALPHA8, 11, 11, 0, RGBA, UBYTE])  # 8192 x 8192: GL_OUT_OF_MEMORY
    null += bytes([103, 0, 0, I_RGBA, 14, 1, 0, RGBA, UBYTE])  # 16384 x 1: beyond GL_MAX_TEXTURE_SIZE
    null += bytes([103, 0, 0, I_RGBA, 12, 2, 0, RGBA, UBYTE])  # 3 x 2: not a power of two
    null += bytes([103, 0, 15, I_RGBA, 1, 1, 0, RGBA, UBYTE])  # level 15
    null += bytes([103, 0, 0, I_RGBA, 11, 1, 224, 1, RGBA, UBYTE])  # border 1
    null += bytes([103, 0, 0, I_RGBA, 11, 1, 0, RGBA, UBYTE]) + param(MIN, LINEAR)  # 8192 x 1
    null += bytes([100]) + quad(beyond) + bytes([86])
    write("gl", "null_images", null)
    # Queries: parameters, level parameters, the environment, bindings and names.
    q = header + setup + image(0, 4, 4) + bytes([108, 0, 1, 1]) + bytes([2, 4] * 16) + bytes([0])
    for pname in range(7):
        q += bytes([109, 0, pname])
    for level in (0, 1, 14, 15):
        for pname in range(5):
            q += bytes([110, 0, level, pname])
    q += bytes([111, 0, 1, 111, 0, 0, 1, 99, 0, 99, 1, 99, 200])
    q += bytes([5, 0]) + struct.pack("<H", gl_enum_index("GL_TEXTURE_BINDING_2D")) + bytes([86])
    write("gl", "texture_queries", q)
    # A textured sphere (gluQuadricTexture) and textured vertex arrays.
    sph = bytes([1, 0, 1, 31, 31]) + setup + image(0, 4, 4) + param(MIN, LINEAR) + bytes([100, 92, 3, 1])
    sph += bytes([93, 0, 4, 12, 12])
    coords = struct.pack("<6f", 0, 0, 1, 0, 0, 1) + struct.pack("<9f", -1, -1, 0, 1, -1, 0, 0, 1, 0)
    sph += bytes([43, 0, 0, len(coords)]) + coords
    sph += bytes([41, 0, 0, 41, 0, 4])  # glEnableClientState(GL_VERTEX_ARRAY), (GL_TEXTURE_COORD_ARRAY)
    fl = struct.pack("<H", gl_enum_index("GL_FLOAT"))
    sph += bytes([47, 2, 0]) + fl + bytes([8, 0])  # glTexCoordPointer(2, GL_FLOAT, 8, arrays)
    sph += bytes([44, 3, 0]) + fl + bytes([12, 24])  # glVertexPointer(3, GL_FLOAT, 12, arrays + 24)
    sph += bytes([48, 4, 0, 0, 3, 86])
    write("gl", "textured_sphere_arrays", sph)


if __name__ == "__main__":
    for target in ("obj", "ply", "stl", "off", "gltf", "scene", "png", "texture", "gl"):
        shutil.rmtree(os.path.join(HERE, target, "seeds"), ignore_errors=True)
    obj_seeds()
    ply_seeds()
    stl_seeds()
    off_seeds()
    gltf_seeds()
    scene_seeds()
    png_seeds("png")
    texture_seeds()
    gl_seeds()
