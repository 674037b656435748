#!/usr/bin/env python3
"""Writes the small glTF samples that tests/render/gltf_import_test.cpp loads from disk.

  textured_quad.gltf + textured_quad.bin + checker.png: a 1x1 m quad with a 4x4 checker
      texture in external files, so the import goes through app/'s file reader.
  animated_cube.glb: a unit cube "truck" driving 10 m along -Z in 4 s (LINEAR translation,
      CUBICSPLINE rotation), tracked in extras, lit by a spot light, seen by a chase camera.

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


def textured_quad():
    # Top-left texel dark, then alternating: rows are written top to bottom.
    px = []
    for y in range(4):
        for x in range(4):
            v = 60 if (x + y) % 2 == 0 else 200
            px += [v, v, v, 255]
    with open('checker.png', 'wb') as f:
        f.write(png(4, 4, px))
    pos = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]
    uv = [0, 1, 1, 1, 1, 0, 0, 0]
    idx = [0, 1, 2, 0, 2, 3]
    binary = struct.pack('<12f', *pos) + struct.pack('<8f', *uv) + struct.pack('<6H', *idx) + b'\0\0'
    with open('textured_quad.bin', 'wb') as f:
        f.write(binary)
    doc = {
        "asset": {"version": "2.0", "generator": "cliphud tests (hand-written sample)"},
        "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "quad", "mesh": 0}],
        "meshes": [{"name": "quad", "primitives": [
            {"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"name": "checker", "pbrMetallicRoughness": {
            "baseColorTexture": {"index": 0}, "metallicFactor": 0.0, "roughnessFactor": 0.8}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"magFilter": 9728, "minFilter": 9728}],
        "images": [{"uri": "checker.png"}],
        "buffers": [{"uri": "textured_quad.bin", "byteLength": len(binary)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                        {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                        {"buffer": 0, "byteOffset": 80, "byteLength": 12}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
                      {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
    }
    with open('textured_quad.gltf', 'w') as f:
        f.write(json.dumps(doc, indent=2) + '\n')


def animated_cube():
    positions, normals, indices = [], [], []
    faces = [((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 1, 0), (0, 0, -1)),
             ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (0, 0, -1), (1, 0, 0)),
             ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0))]
    for n, u, v in faces:
        # u x v == n, so these corners are counter-clockwise seen from outside.
        base = len(positions) // 3
        for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            positions += [0.5 * (n[i] + a * u[i] + b * v[i]) for i in range(3)]
            normals += list(n)
        indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    times = [0.0, 2.0, 4.0]
    moves = [0, 0.5, 0, 0, 0.5, -5, 0, 0.5, -10]

    def about_y(deg):  # (x, y, z, w)
        r = math.radians(deg) / 2
        return [0, math.sin(r), 0, math.cos(r)]

    zero = [0, 0, 0, 0]
    turn = zero + about_y(0) + zero + zero + about_y(30) + zero + zero + about_y(0) + zero
    chunks = [struct.pack('<%df' % len(positions), *positions),
              struct.pack('<%df' % len(normals), *normals),
              struct.pack('<%dH' % len(indices), *indices), struct.pack('<3f', *times),
              struct.pack('<%df' % len(moves), *moves), struct.pack('<%df' % len(turn), *turn)]
    views, binary = [], b''
    for c in chunks:
        while len(binary) % 4:
            binary += b'\0'
        views.append({"buffer": 0, "byteOffset": len(binary), "byteLength": len(c)})
        binary += c
    while len(binary) % 4:
        binary += b'\0'
    doc = {
        "asset": {"version": "2.0", "generator": "cliphud tests (hand-written sample)"},
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "spot", "name": "street lamp", "intensity": 300.0, "color": [1.0, 0.85, 0.6],
             "range": 40.0, "spot": {"innerConeAngle": 0.3, "outerConeAngle": 0.7}}]}},
        "scene": 0, "scenes": [{"nodes": [0, 1, 2]}],
        "nodes": [{"name": "truck", "mesh": 0, "translation": [0, 0.5, 0],
                   "extras": {"cliphud": {"track": {"label": "Truck 12", "kind": "vehicle",
                                                    "priority": 2,
                                                    "colour": [1.0, 0.6, 0.1, 1.0]}}}},
                  {"name": "lamp", "translation": [3, 6, -5],
                   "rotation": [-0.7071068, 0, 0, 0.7071068],
                   "extensions": {"KHR_lights_punctual": {"light": 0}}},
                  {"name": "chase", "camera": 0, "translation": [0, 3, 8]}],
        "cameras": [{"name": "chase", "type": "perspective",
                     "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 500.0}}],
        "meshes": [{"name": "cube", "primitives": [
            {"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"name": "paint", "pbrMetallicRoughness": {
            "baseColorFactor": [0.8, 0.1, 0.05, 1.0], "metallicFactor": 0.6,
            "roughnessFactor": 0.3}}],
        "animations": [{"name": "drive",
                        "samplers": [{"input": 3, "output": 4, "interpolation": "LINEAR"},
                                     {"input": 3, "output": 5, "interpolation": "CUBICSPLINE"}],
                        "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}},
                                     {"sampler": 1, "target": {"node": 0, "path": "rotation"}}]}],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": views,
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 24, "type": "VEC3",
                       "min": [-0.5] * 3, "max": [0.5] * 3},
                      {"bufferView": 1, "componentType": 5126, "count": 24, "type": "VEC3"},
                      {"bufferView": 2, "componentType": 5123, "count": 36, "type": "SCALAR"},
                      {"bufferView": 3, "componentType": 5126, "count": 3, "type": "SCALAR",
                       "min": [0.0], "max": [4.0]},
                      {"bufferView": 4, "componentType": 5126, "count": 3, "type": "VEC3"},
                      {"bufferView": 5, "componentType": 5126, "count": 9, "type": "VEC4"}],
    }
    js = json.dumps(doc, separators=(',', ':')).encode()
    while len(js) % 4:
        js += b' '
    glb = struct.pack('<III', 0x46546C67, 2, 12 + 8 + len(js) + 8 + len(binary))
    glb += struct.pack('<II', len(js), 0x4E4F534A) + js
    glb += struct.pack('<II', len(binary), 0x004E4942) + binary
    with open('animated_cube.glb', 'wb') as f:
        f.write(glb)


if __name__ == '__main__':
    textured_quad()
    animated_cube()
