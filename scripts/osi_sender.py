#!/usr/bin/env python3
"""A scripted ASAM OSI sender, to try `cliphud view --feed osi+udp:PORT` without a simulator
and to check cliphud against other encoders.

It drives a small scene in OSI's axes (x forward, y left, z up): the host vehicle (id 1)
going along +x at 20 m/s, a truck (id 7) overtaking it in the lane to its left, a pedestrian
(id 9) crossing ahead, and a pole (id 40) at the roadside, and sends each frame as a
GroundTruth (or a SensorView around one, --message sv)
  - over UDP to 127.0.0.1:PORT, one message per datagram, or in esmini's chunks (--chunked:
    int32 counter from 1, negated on the last chunk; uint32 size; at most 8192 data bytes),
  - or into an OSI trace file (--trace FILE.osi: each message after its 4-byte little-endian
    length).

The messages come from protoc-generated Python classes (Debian's python3-protobuf and
protobuf-compiler): by default of cliphud's subset (app/tracking/osi/proto), or, with
--proto-path DIR, of the official OSI .proto files in DIR (osi_version.proto made from
osi_version.proto.in), so cliphud's reading of the official encoding can be checked.

  scripts/osi_sender.py --udp 48198 --rate 20 --seconds 30
  scripts/osi_sender.py --trace /tmp/drive.osi --frames 200 --message sv
"""

import argparse
import glob
import importlib
import math
import os
import socket
import struct
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SUBSET = os.path.join(HERE, "..", "app", "tracking", "osi", "proto")


def load_classes(proto_path):
    out = tempfile.mkdtemp(prefix="osi_py_")
    protos = sorted(glob.glob(os.path.join(proto_path, "*.proto")))
    if not protos:
        sys.exit("osi_sender: no .proto files in " + proto_path)
    subprocess.run(["protoc", "-I", proto_path, "--python_out", out] + protos, check=True)
    sys.path.insert(0, out)
    if os.path.exists(os.path.join(out, "osi_sensorview_pb2.py")):
        gt = importlib.import_module("osi_groundtruth_pb2")
        sv = importlib.import_module("osi_sensorview_pb2")
        obj = importlib.import_module("osi_object_pb2")
        return gt.GroundTruth, sv.SensorView, obj.MovingObject, obj.StationaryObject
    m = importlib.import_module("osi3_subset_pb2")
    return m.GroundTruth, m.SensorView, m.MovingObject, m.StationaryObject


def set_base(base, pos, lwh, yaw=0.0, vel=None):
    base.position.x, base.position.y, base.position.z = pos
    base.dimension.length, base.dimension.width, base.dimension.height = lwh
    base.orientation.roll, base.orientation.pitch, base.orientation.yaw = 0.0, 0.0, yaw
    if vel is not None:
        base.velocity.x, base.velocity.y, base.velocity.z = vel


def frame(classes, t, message):
    GroundTruth, SensorView, MovingObject, StationaryObject = classes
    gt = GroundTruth()
    gt.version.version_major, gt.version.version_minor, gt.version.version_patch = 3, 8, 0
    gt.timestamp.seconds = int(math.floor(t))
    gt.timestamp.nanos = int(round((t - math.floor(t)) * 1e9)) % 1000000000
    gt.host_vehicle_id.value = 1
    ego_x = 20.0 * t
    ego = gt.moving_object.add()
    ego.id.value = 1
    ego.type = MovingObject.TYPE_VEHICLE
    ego.vehicle_classification.type = MovingObject.VehicleClassification.TYPE_MEDIUM_CAR
    set_base(ego.base, (ego_x, 0.0, 0.75), (4.5, 1.8, 1.5), 0.0, (20.0, 0.0, 0.0))
    truck = gt.moving_object.add()
    truck.id.value = 7
    truck.type = MovingObject.TYPE_VEHICLE
    truck.vehicle_classification.type = MovingObject.VehicleClassification.TYPE_HEAVY_TRUCK
    set_base(truck.base, (ego_x - 20.0 + 3.0 * t, 3.5, 1.8), (12.0, 2.5, 3.6), 0.0,
             (23.0, 0.0, 0.0))
    walker = gt.moving_object.add()
    walker.id.value = 9
    walker.type = MovingObject.TYPE_PEDESTRIAN
    walk_y = -6.0 + 1.2 * (t % 10.0)
    # Kept 35 m ahead of the host, so its velocity carries the host's 20 m/s too: a receiver
    # that interpolates with velocities follows the positions only if the two agree.
    set_base(walker.base, (ego_x + 35.0, walk_y, 0.9), (0.4, 0.6, 1.8), math.pi / 2,
             (20.0, 1.2, 0.0))
    pole = gt.stationary_object.add()
    pole.id.value = 40
    pole.classification.type = StationaryObject.Classification.TYPE_POLE
    set_base(pole.base, (60.0 * (1 + int(ego_x // 60.0)), -6.0, 3.0), (0.2, 0.2, 6.0))
    if message == "sv":
        sv = SensorView()
        sv.timestamp.CopyFrom(gt.timestamp)
        sv.host_vehicle_id.value = 1
        sv.sensor_id.value = 100
        sv.global_ground_truth.CopyFrom(gt)
        return sv.SerializeToString()
    return gt.SerializeToString()


def chunks(data, size=8192):
    parts = [data[i:i + size] for i in range(0, len(data), size)] or [b""]
    for i, part in enumerate(parts, 1):
        counter = -i if i == len(parts) else i
        yield struct.pack("<iI", counter, len(part)) + part


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    where = ap.add_mutually_exclusive_group(required=True)
    where.add_argument("--udp", type=int, metavar="PORT", help="send to 127.0.0.1:PORT")
    where.add_argument("--trace", metavar="FILE.osi", help="write an OSI trace file")
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--chunked", action="store_true", help="esmini's chunked datagrams")
    ap.add_argument("--message", choices=["gt", "sv"], default="gt")
    ap.add_argument("--rate", type=float, default=20.0, help="frames per second (20)")
    ap.add_argument("--frames", type=int, help="how many frames (default: --seconds)")
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--start", type=float, default=0.0, help="timestamp of the first frame")
    ap.add_argument("--proto-path", default=SUBSET,
                    help="directory of the .proto files (default: cliphud's OSI subset)")
    args = ap.parse_args()
    classes = load_classes(args.proto_path)
    n = args.frames if args.frames is not None else int(args.seconds * args.rate)
    if args.trace:
        with open(args.trace, "wb") as f:
            for i in range(n):
                data = frame(classes, args.start + i / args.rate, args.message)
                f.write(struct.pack("<I", len(data)) + data)
        return
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    begin = time.monotonic()
    for i in range(n):
        data = frame(classes, args.start + i / args.rate, args.message)
        for datagram in (chunks(data) if args.chunked else [data]):
            sock.sendto(datagram, (args.host, args.udp))
        delay = begin + (i + 1) / args.rate - time.monotonic()
        if delay > 0:
            time.sleep(delay)


if __name__ == "__main__":
    main()
