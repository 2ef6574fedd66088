"""glTF 2.0 binary (``.glb``), one file per node: an inward-facing unit cube
around the eye, each face a quad with its own ``KHR_materials_unlit``
material and the face as its texture (core glTF has no sky box). glTF is
y-up with -z forward, so our (x, y, z) is its (x, z, -y); the node's
``yaw_offset`` is the cube's rotation about glTF's y axis."""

from __future__ import annotations

import json
import math
import struct

import numpy as np

from .. import geometry as g
from .scenes import slug

#: Our world directions to glTF's (y up, our north along -z).
GLTF_WORLD = np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]], float)


def face_quad(face: str) -> tuple[np.ndarray, np.ndarray]:
    """Positions (glTF coordinates, corners of the cube of half-size 1) and
    texture coordinates (0, 0 the image's top left) of one face, wound
    counter-clockwise as seen from the centre."""
    forward, right, up = (np.asarray(v, float) for v in g.FRAMES[face])
    corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]  # bottom-left, bottom-right, top-right, top-left
    pos = np.array([GLTF_WORLD @ (forward + a * right + b * up) for a, b in corners], np.float32)
    uv = np.array([((a + 1) / 2, (1 - b) / 2) for a, b in corners], np.float32)
    return pos, uv


def glb(node, suffix: str) -> bytes:
    """The node's cube as one .glb."""
    from .folder import encode
    from .hotspots import node_faces

    faces = node_faces(node, "ours")
    mime = "image/png" if suffix == ".png" else "image/jpeg"
    blob = bytearray()
    views, accessors, images, textures, materials, primitives = [], [], [], [], [], []

    def view(data: bytes, target: int | None = None) -> int:
        while len(blob) % 4:
            blob.append(0)
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data),
                      **({"target": target} if target else {})})
        blob.extend(data)
        return len(views) - 1

    indices = view(np.array([0, 1, 2, 0, 2, 3], np.uint16).tobytes(), 34963)
    accessors.append({"bufferView": indices, "componentType": 5123, "count": 6, "type": "SCALAR"})
    for f in g.FACES:
        pos, uv = face_quad(f)
        accessors.append({"bufferView": view(pos.tobytes(), 34962), "componentType": 5126,
                          "count": 4, "type": "VEC3", "min": pos.min(0).tolist(),
                          "max": pos.max(0).tolist()})
        accessors.append({"bufferView": view(uv.tobytes(), 34962), "componentType": 5126,
                          "count": 4, "type": "VEC2"})
        images.append({"bufferView": view(encode(faces[f], suffix, 95)), "mimeType": mime, "name": f})
        textures.append({"source": len(images) - 1, "sampler": 0})
        materials.append({"name": f, "pbrMetallicRoughness": {
            "baseColorTexture": {"index": len(textures) - 1}, "metallicFactor": 0.0,
            "roughnessFactor": 1.0}, "extensions": {"KHR_materials_unlit": {}}})
        primitives.append({"attributes": {"POSITION": len(accessors) - 2,
                                          "TEXCOORD_0": len(accessors) - 1},
                           "indices": 0, "material": len(materials) - 1})
    half = math.radians(-node.yaw_offset) / 2  # clockwise seen from above: about +y by -offset
    doc = {
        "asset": {"version": "2.0", "generator": "tour export"},
        "extensionsUsed": ["KHR_materials_unlit"],
        "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"name": node.id, "mesh": 0, "rotation": [0.0, math.sin(half), 0.0, math.cos(half)]}],
        "meshes": [{"name": node.id, "primitives": primitives}],
        "materials": materials, "textures": textures, "images": images,
        # Clamp to edge, linear: no seams across the faces' edges.
        "samplers": [{"magFilter": 9729, "minFilter": 9729, "wrapS": 33071, "wrapT": 33071}],
        "accessors": accessors, "bufferViews": views,
        "buffers": [{"byteLength": len(blob)}],
    }
    text = json.dumps(doc, separators=(",", ":"), allow_nan=False).encode()
    text += b" " * (-len(text) % 4)
    blob.extend(b"\0" * (-len(blob) % 4))
    body = (struct.pack("<II", len(text), 0x4E4F534A) + text
            + struct.pack("<II", len(blob), 0x004E4942) + bytes(blob))
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def write(t, out) -> None:
    from .hotspots import face_suffix

    for i, (nid, n) in enumerate(t.nodes.items()):
        out.put(f"{slug(nid, i)}.glb", glb(n, face_suffix(n)))
