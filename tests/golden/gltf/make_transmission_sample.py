#!/usr/bin/env python3
"""Writes glass.glb, the KHR_materials_transmission sample that
tests/render/transmission_golden_test.cpp renders against its reference picture.

A striped, self-lit wall and a grey floor behind three pieces of glass, seen by a camera:
  'clear glass'   a sphere 1 m across (thickness 1: its diameter), ior 1.5, roughness 0, in
                  front of the edge of the white and green stripes: the edge bent and moved
  'frosted'       a thin-walled pane (thickness 0), roughness 0.4: the stripes blurred, not moved
  'amber'         a slab turned 35 degrees, 0.6 thick, attenuationColor amber over 0.3 m:
                  the stripes shifted sideways and tinted, deeper where the light goes further

Run it from this folder; the output is deterministic, so a rerun changes nothing.
"""
import json
import math
import struct
import zlib


def png(w, h, rgba):
    raw = b''.join(b'\x00' + bytes(rgba[y * w * 4:(y + 1) * w * 4]) for y in range(h))

    def chunk(t, d):
        return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)

    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 6, 0, 0, 0))
            + chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b''))


class Bin:
    def __init__(self):
        self.data = b''
        self.views = []
        self.accessors = []

    def add(self, fmt, values, component, kind, count, target, minmax=None):
        while len(self.data) % 4:
            self.data += b'\0'
        blob = struct.pack('<%d%s' % (len(values), fmt), *values)
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(blob)}
        if target:
            view["target"] = target
        self.views.append(view)
        self.data += blob
        acc = {"bufferView": len(self.views) - 1, "componentType": component, "count": count,
               "type": kind}
        if minmax:
            acc["min"], acc["max"] = minmax
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def image(self, blob):
        while len(self.data) % 4:
            self.data += b'\0'
        self.views.append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(blob)})
        self.data += blob
        return len(self.views) - 1


def mesh(b, positions, normals, uvs, indices):
    n = len(positions) // 3
    lo = [min(positions[i::3]) for i in range(3)]
    hi = [max(positions[i::3]) for i in range(3)]
    return {"attributes": {
        "POSITION": b.add('f', positions, 5126, "VEC3", n, 34962, (lo, hi)),
        "NORMAL": b.add('f', normals, 5126, "VEC3", n, 34962),
        "TEXCOORD_0": b.add('f', uvs, 5126, "VEC2", n, 34962)},
        "indices": b.add('H', indices, 5123, "SCALAR", len(indices), 34963)}


def quad(b, sx, sy):
    # The z = 0 plane, facing +z, 2*sx by 2*sy.
    p = [-sx, -sy, 0, sx, -sy, 0, sx, sy, 0, -sx, sy, 0]
    return mesh(b, p, [0, 0, 1] * 4, [0, 1, 1, 1, 1, 0, 0, 0], [0, 1, 2, 0, 2, 3])


def box(b, sx, sy, sz):
    positions, normals, uvs, indices = [], [], [], []
    faces = [((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 1, 0), (0, 0, -1)),
             ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (0, 0, -1), (1, 0, 0)),
             ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0))]
    size = (sx, sy, sz)
    for n, u, v in faces:
        base = len(positions) // 3
        for a, c in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            positions += [size[i] * (n[i] + a * u[i] + c * v[i]) for i in range(3)]
            normals += list(n)
            uvs += [0.5 + 0.5 * a, 0.5 - 0.5 * c]
        indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return mesh(b, positions, normals, uvs, indices)


def sphere(b, radius, rings=24, segments=32):
    positions, normals, uvs, indices = [], [], [], []
    for r in range(rings + 1):
        theta = math.pi * r / rings
        for s in range(segments + 1):
            phi = 2 * math.pi * s / segments
            n = (math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi))
            positions += [round(radius * c, 6) for c in n]
            normals += [round(c, 6) for c in n]
            uvs += [s / segments, r / rings]
    for r in range(rings):
        for s in range(segments):
            a = r * (segments + 1) + s
            c = a + segments + 1
            indices += [a, c, a + 1, a + 1, c, c + 1]
    return mesh(b, positions, normals, uvs, indices)


def main():
    b = Bin()
    # Eight vertical stripes, rows top to bottom.
    colours = [(230, 40, 40), (240, 240, 240), (40, 160, 60), (20, 20, 20),
               (40, 80, 230), (240, 240, 240), (240, 200, 30), (20, 20, 20)]
    px = []
    for _ in range(4):
        for c in colours:
            px += list(c) + [255]
    stripes = b.image(png(8, 4, px))
    meshes = [
        {"name": "wall", "primitives": [dict(quad(b, 3.0, 1.6), material=0)]},
        {"name": "floor", "primitives": [dict(quad(b, 3.0, 2.0), material=1)]},
        {"name": "sphere", "primitives": [dict(sphere(b, 0.5), material=2)]},
        {"name": "pane", "primitives": [dict(quad(b, 0.45, 0.6), material=3)]},
        {"name": "slab", "primitives": [dict(box(b, 0.45, 0.6, 0.3), material=4)]},
    ]
    turn = math.radians(35) / 2
    doc = {
        "asset": {"version": "2.0", "generator": "cliphud tests (make_transmission_sample.py)"},
        "extensionsUsed": ["KHR_materials_transmission", "KHR_materials_volume",
                           "KHR_materials_ior"],
        "scene": 0, "scenes": [{"nodes": [0, 1, 2, 3, 4, 5]}],
        "nodes": [
            {"name": "wall", "mesh": 0, "translation": [0, 0.6, -1.5]},
            {"name": "floor", "mesh": 1, "translation": [0, -1.0, 0.5],
             "rotation": [-math.sin(math.pi / 4), 0, 0, math.cos(math.pi / 4)]},
            {"name": "sphere", "mesh": 2, "translation": [-1.1, -0.2, 0]},
            {"name": "pane", "mesh": 3, "translation": [0, -0.2, 0]},
            {"name": "slab", "mesh": 4, "translation": [1.3, -0.2, 0],
             "rotation": [0, -math.sin(turn), 0, math.cos(turn)]},
            {"name": "camera", "camera": 0, "translation": [0, 0.3, 4.2],
             "rotation": [-math.sin(math.radians(4)), 0, 0, math.cos(math.radians(4))]},
        ],
        "cameras": [{"type": "perspective",
                     "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 100}}],
        "meshes": meshes,
        "materials": [
            {"name": "stripes", "emissiveTexture": {"index": 0}, "emissiveFactor": [1, 1, 1],
             "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0,
                                      "roughnessFactor": 1}},
            {"name": "floor", "pbrMetallicRoughness": {
                "baseColorFactor": [0.12, 0.12, 0.12, 1], "metallicFactor": 0,
                "roughnessFactor": 0.9}},
            {"name": "clear glass", "pbrMetallicRoughness": {"metallicFactor": 0,
                                                             "roughnessFactor": 0},
             "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1},
                            "KHR_materials_volume": {"thicknessFactor": 1},
                            "KHR_materials_ior": {"ior": 1.5}}},
            {"name": "frosted", "doubleSided": True,
             "pbrMetallicRoughness": {"metallicFactor": 0, "roughnessFactor": 0.4},
             "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1}}},
            {"name": "amber", "pbrMetallicRoughness": {"metallicFactor": 0,
                                                       "roughnessFactor": 0.05},
             "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1},
                            "KHR_materials_volume": {"thicknessFactor": 0.6,
                                                     "attenuationDistance": 0.3,
                                                     "attenuationColor": [1.0, 0.6, 0.15]}}},
        ],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"magFilter": 9728, "minFilter": 9728}],
        "images": [{"bufferView": stripes, "mimeType": "image/png"}],
        "buffers": [{"byteLength": 0}],
        "bufferViews": b.views,
        "accessors": b.accessors,
    }
    while len(b.data) % 4:
        b.data += b'\0'
    doc["buffers"][0]["byteLength"] = len(b.data)
    text = json.dumps(doc, separators=(',', ':')).encode()
    while len(text) % 4:
        text += b' '
    glb = (struct.pack('<III', 0x46546C67, 2, 12 + 8 + len(text) + 8 + len(b.data))
           + struct.pack('<II', len(text), 0x4E4F534A) + text
           + struct.pack('<II', len(b.data), 0x004E4942) + b.data)
    with open('glass.glb', 'wb') as f:
        f.write(glb)


if __name__ == '__main__':
    main()
