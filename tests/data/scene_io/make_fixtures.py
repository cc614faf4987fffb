#!/usr/bin/env python3
"""Writes the mesh and texture fixtures of tests/data/scene_io (see README.md). Standard library
only; run from this folder: python3 make_fixtures.py. Every number the tests check is written
here literally, so the tests can quote the files, not the loader."""
import base64
import json
import os
import struct
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from minimal_png import png as png_of_pixels  # noqa: E402


def png(path, width, height, rows):
    """8-bit RGB PNG, no colour chunk (readers take it as sRGB). rows: list of lists of (r,g,b)."""
    png_of_pixels(path, width, height, lambda x, y: rows[y][x])


# 2 x 2 texels, rows from the top: red-ish, green-ish / blue-ish, grey.
TEXELS = [[(200, 40, 30), (30, 180, 60)], [(20, 50, 210), (128, 128, 128)]]
png("texels2x2.png", 2, 2, TEXELS)
# 64 x 64 checkerboard of sRGB codes 50 and 200 (greys), one texel per square.
png("checker64.png", 64, 64,
    [[(50, 50, 50) if (x + y) % 2 == 0 else (200, 200, 200) for x in range(64)] for y in range(64)])
with open("not_an_image.png", "w") as f:
    f.write("this is not a PNG\n")

# --- glTF: a 1 m x 2 m quad (y = 0, normal +y) with normals, UVs and a node translation ---------
positions = [(0, 0, 0), (1, 0, 0), (1, 0, -2), (0, 0, -2)]
normals = [(0, 1, 0)] * 4
uv_gltf = [(0, 1), (1, 1), (1, 0), (0, 0)]  # glTF: origin top-left, v down
indices = [0, 1, 2, 0, 2, 3]
blob = b"".join(struct.pack("<3f", *p) for p in positions)
blob += b"".join(struct.pack("<3f", *n) for n in normals)
blob += b"".join(struct.pack("<2f", *t) for t in uv_gltf)
blob += struct.pack("<6H", *indices) + b"\x00\x00"  # padded to 4 bytes
with open("quad.bin", "wb") as f:
    f.write(blob)


def gltf_doc(buffer_uri, buffer_len, materials, prims):
    return {
        "asset": {"version": "2.0", "generator": "candela tests/data/scene_io/make_fixtures.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "translation": [0, 0.5, 0]}],
        "meshes": [{"primitives": prims}],
        "materials": materials,
        "buffers": [{"uri": buffer_uri, "byteLength": buffer_len}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 48},
            {"buffer": 0, "byteOffset": 48, "byteLength": 48},
            {"buffer": 0, "byteOffset": 96, "byteLength": 32},
            {"buffer": 0, "byteOffset": 128, "byteLength": 12},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [0, 0, -2], "max": [1, 0, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"},
        ],
    }


quad_prim = {"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3, "material": 0}
doc = gltf_doc("quad.bin", len(blob), [{
    "name": "plastic",
    "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.6, 0.4, 1], "metallicFactor": 0,
                             "roughnessFactor": 0.5, "baseColorTexture": {"index": 0}}}], [quad_prim])
doc["textures"] = [{"source": 0}]
doc["images"] = [{"uri": "texels2x2.png"}]
with open("quad.gltf", "w") as f:
    json.dump(doc, f, indent=1)

# The same quad four times (one primitive per material), buffer embedded as base64.
mats = [
    {"name": "plastic", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1],
                                                 "metallicFactor": 0, "roughnessFactor": 0.5}},
    {"name": "gold", "pbrMetallicRoughness": {"baseColorFactor": [1.0, 0.766, 0.336, 1],
                                              "metallicFactor": 1, "roughnessFactor": 0}},
    {"name": "glass", "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1],
                                               "metallicFactor": 0, "roughnessFactor": 0},
     "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1},
                    "KHR_materials_ior": {"ior": 1.45}}},
    {"name": "lamp", "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0},
     "emissiveFactor": [1, 1, 1],
     "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}},
]
prims = [dict(quad_prim, material=i) for i in range(4)]
doc = gltf_doc("data:application/octet-stream;base64," + base64.b64encode(blob).decode(),
               len(blob), mats, prims)
doc["extensionsUsed"] = ["KHR_materials_transmission", "KHR_materials_ior",
                         "KHR_materials_emissive_strength"]
with open("materials.gltf", "w") as f:
    json.dump(doc, f, indent=1)

# --- PLY: a unit square (z = 0, normal +z) as one quad face plus one triangle, with u, v ----------
ply_vertices = [(0, 0, 0, 0, 0), (1, 0, 0, 1, 0), (1, 1, 0, 1, 1), (0, 1, 0, 0, 1), (0.5, 1.5, 0, 0.5, 1.5)]
ply_faces = [(0, 1, 2, 3), (3, 2, 4)]


def ply_header(fmt, nv=len(ply_vertices), nf=len(ply_faces)):
    return (f"ply\nformat {fmt} 1.0\ncomment candela tests/data/scene_io/make_fixtures.py\n"
            f"element vertex {nv}\nproperty float x\nproperty float y\nproperty float z\n"
            f"property float u\nproperty float v\nelement face {nf}\n"
            "property list uchar int vertex_indices\nend_header\n")


with open("square_ascii.ply", "w") as f:
    f.write(ply_header("ascii"))
    for v in ply_vertices:
        f.write(" ".join(f"{x:g}" for x in v) + "\n")
    for face in ply_faces:
        f.write(f"{len(face)} " + " ".join(str(i) for i in face) + "\n")
binary = ply_header("binary_little_endian").encode()
body = b"".join(struct.pack("<5f", *v) for v in ply_vertices)
body += b"".join(struct.pack("<B", len(face)) + struct.pack(f"<{len(face)}i", *face) for face in ply_faces)
with open("square_binary.ply", "wb") as f:
    f.write(binary + body)
with open("truncated_binary.ply", "wb") as f:  # the header promises 5 vertices, 2 faces
    f.write(binary + body[:30])
with open("wrong_count.ply", "w") as f:  # says 7 vertices, has 5
    f.write(ply_header("ascii", nv=7))
    for v in ply_vertices:
        f.write(" ".join(f"{x:g}" for x in v) + "\n")
    for face in ply_faces:
        f.write(f"{len(face)} " + " ".join(str(i) for i in face) + "\n")

# --- GLB: quad.gltf's quad with texels2x2.png embedded (bufferView image) ------------------------
with open("texels2x2.png", "rb") as f:
    image = f.read()
image_padded = image + b"\x00" * (-len(image) % 4)
bin_chunk = blob + image_padded
doc = gltf_doc(None, len(bin_chunk), [{
    "name": "plastic",
    "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.6, 0.4, 1], "metallicFactor": 0,
                             "roughnessFactor": 0.5, "baseColorTexture": {"index": 0}}}], [quad_prim])
del doc["buffers"][0]["uri"]
doc["bufferViews"].append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(image)})
doc["textures"] = [{"source": 0}]
doc["images"] = [{"bufferView": 4, "mimeType": "image/png"}]
json_chunk = json.dumps(doc).encode()
json_chunk += b" " * (-len(json_chunk) % 4)
glb = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(json_chunk) + 8 + len(bin_chunk))
glb += struct.pack("<I4s", len(json_chunk), b"JSON") + json_chunk
glb += struct.pack("<I4s", len(bin_chunk), b"BIN\x00") + bin_chunk
with open("quad.glb", "wb") as f:
    f.write(glb)
