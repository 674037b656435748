#!/usr/bin/env python3
"""Writes the seed corpora in corpus/<target>/: small valid inputs and typical broken ones, so
the fuzzers start from inputs that reach deep into each parser. Regression inputs (crash-*
files, named after what they broke) are added by hand and never rewritten here.

Run it from this folder; the output is deterministic, so a rerun changes nothing. The draco and
meshopt corpora need those libraries' encoders: make_compressed_seeds.cpp writes them.
"""
import base64
import copy
import json
import os
import struct

GOLDEN = os.path.join('..', 'golden', 'gltf')


def write(target, name, data):
    os.makedirs(os.path.join('corpus', target), exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join('corpus', target, name), 'wb') as f:
        f.write(data)


def data_uri(path, mime):
    with open(os.path.join(GOLDEN, path), 'rb') as f:
        return 'data:%s;base64,%s' % (mime, base64.b64encode(f.read()).decode())


def gltf_seeds():
    with open(os.path.join(GOLDEN, 'textured_quad.gltf')) as f:
        quad = json.load(f)
    write('gltf', 'external_quad.gltf', json.dumps(quad))  # external URIs: an error here
    quad['buffers'][0]['uri'] = data_uri('textured_quad.bin', 'application/octet-stream')
    quad['images'][0]['uri'] = data_uri('checker.png', 'image/png')
    write('gltf', 'embedded_quad.gltf', json.dumps(quad))

    broken = copy.deepcopy(quad)
    broken['accessors'][0]['count'] = 4000000000
    write('gltf', 'accessor_count_huge.gltf', json.dumps(broken))
    broken = copy.deepcopy(quad)
    broken['meshes'][0]['primitives'][0]['indices'] = 7
    write('gltf', 'index_out_of_range.gltf', json.dumps(broken))
    broken = copy.deepcopy(quad)
    broken['nodes'] = [{'children': [1]}, {'children': [0], 'mesh': 0}]
    write('gltf', 'node_cycle.gltf', json.dumps(broken))
    broken = copy.deepcopy(quad)
    broken['nodes'][0]['translation'] = [1e39, 0, 0]
    write('gltf', 'translation_overflow.gltf', json.dumps(broken))
    broken = copy.deepcopy(quad)
    broken['bufferViews'][2]['byteOffset'] = 90
    write('gltf', 'view_past_buffer.gltf', json.dumps(broken))
    # Sparse accessors: positions overridden at two vertices, and indices without a buffer view.
    sparse = copy.deepcopy(quad)
    raw = base64.b64decode(sparse['buffers'][0]['uri'].split(',', 1)[1])
    extra = struct.pack('<BBxx', 1, 3) + struct.pack('<6f', 0, 0, 1, 1, 1, 1)
    sparse['buffers'][0]['uri'] = ('data:application/octet-stream;base64,' +
                                   base64.b64encode(raw + extra).decode())
    sparse['buffers'][0]['byteLength'] = len(raw) + len(extra)
    sparse['bufferViews'] += [{'buffer': 0, 'byteOffset': len(raw), 'byteLength': 2},
                              {'buffer': 0, 'byteOffset': len(raw) + 4, 'byteLength': 24}]
    views = len(sparse['bufferViews'])
    sparse['accessors'][0]['sparse'] = {
        'count': 2, 'indices': {'bufferView': views - 2, 'componentType': 5121},
        'values': {'bufferView': views - 1}}
    write('gltf', 'sparse_positions.gltf', json.dumps(sparse))
    zeros = copy.deepcopy(sparse)
    index_accessor = zeros['meshes'][0]['primitives'][0]['indices']
    del zeros['accessors'][index_accessor]['bufferView']
    write('gltf', 'indices_without_view.gltf', json.dumps(zeros))
    # MSFT_lod: the quad with two coarser levels outside the scene (the second under the first's
    # parent), then a level nested in a level and a level that is its own object.
    lod = copy.deepcopy(quad)
    lod['nodes'] = [{'children': [1]},
                    {'mesh': 0, 'extensions': {'MSFT_lod': {'ids': [2, 3]}},
                     'extras': {'MSFT_screencoverage': [0.5, 0.1, 0.01]}},
                    {'mesh': 0, 'scale': [0.5, 0.5, 0.5]},
                    {'mesh': 0, 'children': [4]}, {'mesh': 0}]
    lod['scenes'] = [{'nodes': [0]}]
    lod['extensionsUsed'] = lod.get('extensionsUsed', []) + ['MSFT_lod']
    write('gltf', 'lod_levels.gltf', json.dumps(lod))
    lod['nodes'][3]['extensions'] = {'MSFT_lod': {'ids': [1, 4]}}
    lod['nodes'][1]['extensions']['MSFT_lod']['ids'] = [3, 1]
    write('gltf', 'lod_nested.gltf', json.dumps(lod))
    write('gltf', 'empty_object.gltf', '{}')
    write('gltf', 'not_json.gltf', '{"asset": {"version": "2.0"}, "nodes": [')

    with open(os.path.join(GOLDEN, 'animated_cube.glb'), 'rb') as f:
        glb = f.read()
    write('gltf', 'animated_cube.glb', glb)
    write('gltf', 'truncated.glb', glb[:200])
    # Header claims a JSON chunk far longer than the file.
    write('gltf', 'chunk_too_long.glb', glb[:12] + struct.pack('<I', 0x7fffffff) + glb[16:])


def skin_morph_seed():
    """A quad on a two-joint skin with one morph target, its joint and weights animated: the
    importer's skin, joints, weights, targets and weights-channel paths all reached."""
    parts = []

    def view(data):
        while sum(len(p) for p in parts) % 4:
            parts.append(b'\0')
        offset = sum(len(p) for p in parts)
        parts.append(data)
        return {'buffer': 0, 'byteOffset': offset, 'byteLength': len(data)}

    def floats(values):
        return struct.pack('<%df' % len(values), *values)

    views, accessors = [], []

    def accessor(data, component, kind, count):
        views.append(view(data))
        accessors.append({'bufferView': len(views) - 1, 'componentType': component,
                          'type': kind, 'count': count})
        return len(accessors) - 1

    pos = accessor(floats([-1, -0.25, 0, 1, -0.25, 0, 1, 0.25, 0, -1, 0.25, 0]), 5126, 'VEC3', 4)
    joints = accessor(bytes([1, 0, 0, 0] * 2 + [0, 1, 0, 0] * 2), 5121, 'VEC4', 4)
    weights = accessor(floats([1, 0, 0, 0] * 2 + [0.5, 0.5, 0, 0] * 2), 5126, 'VEC4', 4)
    delta = accessor(floats([0, 0.5, 0] * 4), 5126, 'VEC3', 4)
    indices = accessor(struct.pack('<6H', 0, 1, 2, 0, 2, 3), 5123, 'SCALAR', 6)
    ibm = accessor(floats([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                           1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -0.5, 0, 0, 1]), 5126, 'MAT4', 2)
    times = accessor(floats([0, 1]), 5126, 'SCALAR', 2)
    turns = accessor(floats([0, 0, 0, 1, 0, 0, 0.7071, 0.7071]), 5126, 'VEC4', 2)
    morph = accessor(floats([0, 1]), 5126, 'SCALAR', 2)
    doc = {
        'asset': {'version': '2.0'}, 'scene': 0, 'scenes': [{'nodes': [0, 2]}],
        'nodes': [{'name': 'root', 'children': [1]},
                  {'name': 'arm', 'translation': [0.5, 0, 0]},
                  {'name': 'quad', 'mesh': 0, 'skin': 0, 'weights': [0.25]}],
        'skins': [{'joints': [0, 1], 'inverseBindMatrices': ibm, 'skeleton': 0}],
        'meshes': [{'weights': [0.0], 'primitives': [{
            'attributes': {'POSITION': pos, 'JOINTS_0': joints, 'WEIGHTS_0': weights},
            'indices': indices, 'targets': [{'POSITION': delta}]}]}],
        'animations': [{'samplers': [{'input': times, 'output': turns},
                                     {'input': times, 'output': morph,
                                      'interpolation': 'STEP'}],
                        'channels': [{'sampler': 0, 'target': {'node': 1, 'path': 'rotation'}},
                                     {'sampler': 1, 'target': {'node': 2, 'path': 'weights'}}]}],
        'accessors': accessors, 'bufferViews': views}
    data = b''.join(parts)
    doc['buffers'] = [{'byteLength': len(data), 'uri': 'data:application/octet-stream;base64,' +
                       base64.b64encode(data).decode()}]
    write('gltf', 'skinned_morphed_quad.gltf', json.dumps(doc))


def tracks_seeds():
    write('tracks_file', 'two_objects.json', json.dumps({'objects': [
        {'id': 'exit4', 'label': 'Exit 4', 'kind': 'waypoint', 'position': [1.9, 0, -320],
         'colour': [0.2, 1, 0.4], 'priority': 2},
        {'id': 'car red', 'label': 'Car 12 (tracked)', 'priority': 5}]}))
    write('tracks_file', 'empty.json', '{"objects": []}')
    write('tracks_file', 'bad_position.json',
          '{"objects": [{"id": "a", "position": [1, "x", 3]}]}')
    write('tracks_file', 'duplicate_id.json',
          '{"objects": [{"id": "a", "position": [0,0,0]}, {"id": "a", "position": [1,0,0]}]}')
    write('tracks_file', 'unknown_field.json', '{"objects": [], "extra": 1}')
    write('tracks_file', 'not_object.json', '[1, 2, 3]')
    write('tracks_file', 'truncated.json', '{"objects": [{"id": "a", "position": [1, 2')


def feed_seeds():
    lines = {
        'full.jsonl': '{"id": "car7", "position": [1.5, 0, -40], "label": "Car 7", '
                      '"kind": "vehicle"}',
        'partial.jsonl': '{"id": "car7", "position": [1.5, 0, -42]}',
        'remove.jsonl': '{"id": "car7", "remove": true}',
        'blank.jsonl': ' \t\r',
        'not_object.jsonl': '"car7"',
        'bad_colour.jsonl': '{"id": "x", "colour": [2, 0]}',
        'nan.jsonl': '{"id": "x", "position": [NaN, 0, 0]}',
        'huge_number.jsonl': '{"id": "x", "position": [1e400, 0, 0], "priority": 1e30}',
    }
    for name, line in lines.items():
        write('feed_line', name, line)


def settings_seeds():
    write('settings', 'valid.txt', 'ssr.maxSteps=32\nssr.enabled=false\nssr.method=linear\n'
          'render.exposure=1.5\noverlay.opacity=0.5')
    write('settings', 'bad_values.txt', 'ssr.maxSteps=abc\nssr.enabled=maybe\nnokey=1\n=\n'
          'ssr.maxSteps=1e400\nrender.exposure=nan\nssr.stride=-0')
    write('settings', 'no_equals.txt', 'ssr.maxSteps')


def path_seeds():
    for name in ('default_drive.json', 'ssr_toggle.json'):
        with open(os.path.join('..', '..', 'assets', 'paths', name)) as f:
            write('path_file', name, f.read())
    readme = {'version': 1, 'loop': False, 'speed': 1, 'keys': [
        {'t': 0, 'eye': [0.5, 2.0, -4.0], 'target': [-0.5, 0.3, 24.0], 'fov': 55},
        {'t': 2, 'eye': [0.5, 2.0, -4.0], 'target': [-0.5, 0.3, 24.0], 'ease': 'ease-in-out'},
        {'t': 5, 'eye': [1.9, 1.5, 6.0], 'orientation': [0, 0, 0, 1], 'fov': 60}],
        'events': [{'t': 1, 'set': {'ssr.enabled': False}},
                   {'t': 3, 'set': {'ssr.enabled': True, 'ssr.method': 'dda'}}]}
    write('path_file', 'readme_example.json', json.dumps(readme))
    loop = copy.deepcopy(readme)
    loop['loop'] = True
    loop['period'] = 8
    loop['speed'] = 2.5
    write('path_file', 'loop.json', json.dumps(loop))
    cut = copy.deepcopy(readme)
    cut['keys'][1]['t'] = 0
    cut['keys'][2]['ease'] = 'hold'
    write('path_file', 'cut_and_hold.json', json.dumps(cut))
    far = copy.deepcopy(readme)
    for k in far['keys']:
        k['eye'][0] += 1e7
    write('path_file', 'far_from_origin.json', json.dumps(far))
    write('path_file', 'bad_eye.json', '{"version": 1, "keys": [{"t": 0, "eye": [1, 2]}]}')
    write('path_file', 'unsorted.json', '{"version": 1, "keys": [{"t": 2, "eye": [0, 0, 0]}, '
          '{"t": 1, "eye": [1, 0, 0]}]}')
    write('path_file', 'bad_event.json', '{"version": 1, "keys": [{"t": 0, "eye": [0, 0, 0]}], '
          '"events": [{"t": 0, "set": {"render.msaa": 3}}]}')
    write('path_file', 'no_keys.json', '{"version": 1, "keys": []}')


def hdr_header(width, height):
    return b'#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n' % (height, width)


def hdr_seeds():
    # Flat RGBE texels (what stb reads when a row does not start with 2, 2), a run-length row
    # per scanline as most tools write them, and the usual ways to get one wrong.
    def texel(x, y):
        return bytes([(x * 16) & 255, (y * 32) & 255, 128, 129 + (x + y) % 3])
    w, h = 16, 8
    flat = hdr_header(w, h) + b''.join(texel(x, y) for y in range(h) for x in range(w))
    write('hdr', 'flat_16x8.hdr', flat)
    rle = bytearray(hdr_header(w, h))
    for y in range(h):
        rle += bytes([2, 2, 0, w])
        for channel in range(4):
            values = [texel(x, y)[channel] for x in range(w)]
            rle += bytes([128 + 8, values[0]])  # a run of 8 equal values
            rle += bytes([8]) + bytes(values[8:])  # 8 literal values
    write('hdr', 'rle_16x8.hdr', bytes(rle))
    write('hdr', 'header_only.hdr', hdr_header(w, h))
    write('hdr', 'square.hdr', hdr_header(8, 8) + bytes(4 * 64))
    write('hdr', 'no_format.hdr', b'#?RADIANCE\n\n-Y 4 +X 8\n' + bytes(4 * 32))
    write('hdr', 'huge_claim.hdr', hdr_header(16384, 8192) + bytes(64))


def foxglove_seeds():
    def pose(x, y, z, w=1.0):
        return {'position': {'x': x, 'y': y, 'z': z},
                'orientation': {'x': 0, 'y': 0, 'z': 0, 'w': w}}
    car = {'timestamp': {'sec': 1700000000, 'nsec': 250000000}, 'frame_id': 'map', 'id': 'car',
           'lifetime': {'sec': 2, 'nsec': 0}, 'frame_locked': False,
           'metadata': [{'key': 'kind', 'value': 'vehicle'}],
           'cubes': [{'pose': pose(30, -2, 0.75), 'size': {'x': 4.5, 'y': 1.8, 'z': 1.5},
                      'color': {'r': 1, 'g': 0.3, 'b': 0.2, 'a': 1}}],
           'texts': [{'pose': pose(30, -2, 2.2), 'text': 'Car 1', 'billboard': True}],
           'arrows': [{'pose': pose(0, 0, 0), 'shaft_length': 3, 'shaft_diameter': 0.2,
                       'head_length': 1, 'head_diameter': 0.5}],
           'spheres': [], 'cylinders': [], 'lines': [], 'triangles': [], 'models': []}
    updates = {
        'car.json': {'deletions': [], 'entities': [car]},
        'deletions.json': {'deletions': [{'timestamp': {'sec': 1, 'nsec': 0}, 'type': 0,
                                          'id': 'car'}, {'type': 1}], 'entities': []},
        'arrow_only.json': {'entities': [{'id': 'a', 'arrows': car['arrows']}]},
        'bad_size.json': {'entities': [dict(car, cubes=[{'size': {'x': -1}}])]},
        'zero_quaternion.json': {'entities': [dict(car, cubes=[{'pose': pose(0, 0, 0, 0)}])]},
        'bad_stamp.json': {'entities': [dict(car, timestamp={'sec': -1, 'nsec': 2e9})]},
    }
    for name, update in updates.items():
        write('foxglove_scene_update', name, json.dumps(update))
    write('foxglove_scene_update', 'huge_number.json',
          '{"entities": [{"cubes": [{"pose": {"position": {"x": 1e400}}}]}]}')

    # The ws target: messages separated by 0xff, each led by 't' (text) or 'b' (binary).
    def data(sub, body):
        return b'b' + struct.pack('<BIQ', 1, sub, 1700000000000000000) + body.encode()
    channels = [{'id': 1, 'topic': '/scene', 'encoding': 'json',
                 'schemaName': 'foxglove.SceneUpdate', 'schema': '{}',
                 'schemaEncoding': 'jsonschema'},
                {'id': 2, 'topic': '/scene', 'encoding': 'protobuf',
                 'schemaName': 'foxglove.SceneUpdate', 'schema': '', 'schemaEncoding': 'protobuf'}]
    session = [b't' + json.dumps({'op': 'serverInfo', 'name': 'seed', 'capabilities': []}).encode(),
               b't' + json.dumps({'op': 'advertise', 'channels': channels}).encode(),
               data(1, json.dumps({'entities': [car]})),
               b't' + json.dumps({'op': 'unadvertise', 'channelIds': [1]}).encode(),
               data(1, '{}'),
               b't' + json.dumps({'op': 'advertise', 'channels': channels[:1]}).encode(),
               data(2, '{}')]
    write('foxglove_ws', 'session.bin', b'\xff'.join(session))
    write('foxglove_ws', 'short_frame.bin', b'b\x01\x01\x00')
    write('foxglove_ws', 'time_frame.bin', b'b' + struct.pack('<BQ', 2, 5))
    write('foxglove_ws', 'status.bin',
          b't' + json.dumps({'op': 'status', 'level': 2, 'message': 'a\nb'}).encode())
    write('foxglove_ws', 'bad_advertise.bin',
          b't' + json.dumps({'op': 'advertise', 'channels': [{'id': -1}]}).encode())


# OSI messages written with a few lines of protobuf wire format (no protobuf package needed):
# field numbers as in app/tracking/osi/proto/osi3_subset.proto.
def pb_varint(n):
    n &= (1 << 64) - 1
    out = b''
    while True:
        b = n & 0x7f
        n >>= 7
        if n:
            out += bytes([b | 0x80])
        else:
            return out + bytes([b])


def pb_len(field, payload):
    return pb_varint(field << 3 | 2) + pb_varint(len(payload)) + payload


def pb_uint(field, n):
    return pb_varint(field << 3) + pb_varint(n)


def pb_double(field, x):
    return pb_varint(field << 3 | 1) + struct.pack('<d', x)


def osi_vector(x, y, z):
    return pb_double(1, x) + pb_double(2, y) + pb_double(3, z)


def osi_moving(oid, pos, lwh, yaw, vel, otype=2, vclass=4):
    base = (pb_len(1, osi_vector(*lwh)) + pb_len(2, osi_vector(*pos)) +
            pb_len(3, osi_vector(0.0, 0.0, yaw)) + pb_len(4, osi_vector(*vel)))
    return (pb_len(1, pb_uint(1, oid)) + pb_len(2, base) + pb_uint(3, otype) +
            pb_len(6, pb_uint(1, vclass)))


def osi_ground_truth(seconds, nanos, host=1):
    stamp = pb_uint(1, seconds) + pb_uint(2, nanos)
    pole_base = pb_len(1, osi_vector(0.2, 0.2, 6.0)) + pb_len(2, osi_vector(25.0, -6.0, 3.0))
    pole = pb_len(1, pb_uint(1, 40)) + pb_len(2, pole_base) + pb_len(3, pb_uint(1, 4))
    return (pb_len(1, pb_uint(1, 3) + pb_uint(2, 8)) + pb_len(2, stamp) +
            pb_len(3, pb_uint(1, host)) + pb_len(4, pole) +
            pb_len(5, osi_moving(1, (10.0, 0.0, 0.75), (4.5, 1.8, 1.5), 0.0, (20.0, 0.0, 0.0))) +
            pb_len(5, osi_moving(7, (40.0, 3.5, 1.8), (12.0, 2.5, 3.6), 1.57, (0.0, 5.0, 0.0),
                                 vclass=7)) +
            pb_len(5, osi_moving(9, (15.0, -4.0, 0.9), (0.4, 0.6, 1.8), 0.0, (0.0, 0.0, 0.0),
                                 otype=3)))


def osi_sensor_view(seconds):
    return (pb_len(2, pb_uint(1, seconds)) + pb_len(3, pb_uint(1, 100)) +
            pb_len(7, osi_ground_truth(seconds, 0)) + pb_len(8, pb_uint(1, 7)))


def esmini_chunks(message, size):
    parts = [message[i:i + size] for i in range(0, len(message), size)] or [b'']
    return [struct.pack('<iI', -i if i == len(parts) else i, len(p)) + p
            for i, p in enumerate(parts, 1)]


def osi_seeds():
    gt = osi_ground_truth(12, 250000000)
    sv = osi_sensor_view(100)
    write('osi_message', 'ground_truth.pb', gt)
    write('osi_message', 'sensor_view.pb', sv)
    write('osi_message', 'empty.pb', b'')
    write('osi_message', 'truncated.pb', gt[:len(gt) // 2])
    write('osi_message', 'traffic_light_field7.pb',
          pb_len(2, pb_uint(1, 3)) +
          pb_len(7, pb_len(1, pb_uint(1, 5)) + pb_len(2, pb_len(2, osi_vector(1.0, 0.0, 0.0)))))
    write('osi_message', 'nan_position.pb',
          pb_len(5, osi_moving(3, (float('nan'), 0.0, 0.0), (1.0, 1.0, 1.0), 0.0, (0.0, 0.0, 0.0))))
    write('osi_message', 'json.pb', '{"id": "car", "position": [0, 0, 0]}')

    def stream(datagrams):
        return b''.join(struct.pack('<H', len(d)) + d for d in datagrams)
    write('osi_datagrams', 'whole.bin', stream([gt, sv]))
    chunks = esmini_chunks(gt, 64)
    write('osi_datagrams', 'chunks.bin', stream(chunks))
    write('osi_datagrams', 'lost_chunk.bin', stream(chunks[:1] + chunks[2:] + chunks))
    write('osi_datagrams', 'reordered.bin', stream([chunks[1], chunks[0]] + chunks[2:]))
    write('osi_datagrams', 'single_chunk.bin', stream(esmini_chunks(sv, 8192)))

    def trace(messages):
        return b''.join(struct.pack('<I', len(m)) + m for m in messages)
    write('osi_trace', 'two_messages.osi', trace([gt, osi_ground_truth(13, 0)]))
    write('osi_trace', 'sensor_views.osi', trace([sv, osi_sensor_view(101)]))
    write('osi_trace', 'truncated.osi', trace([gt])[:40])
    write('osi_trace', 'huge_length.osi', b'\xff\xff\xff\x7f' + gt)
    write('osi_trace', 'gzip.osi', b'\x1f\x8b\x08\x00' + bytes(16))


gltf_seeds()
skin_morph_seed()
path_seeds()
tracks_seeds()
feed_seeds()
settings_seeds()
hdr_seeds()
foxglove_seeds()
osi_seeds()
