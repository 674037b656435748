#!/usr/bin/env python3
"""Pushes moving tracked objects into a running cliphud over UDP (the live feed).

    build/release/app/cliphud view --feed udp:9000 &
    scripts/feed_demo.py --port 9000            # Ctrl-C to stop

Every tick it sends one JSON line per object (a datagram each): a drone circling above the
road, a cyclist riding along the verge, a blinking hazard that is created and removed again
every few seconds, and an oncoming truck whose lines carry their time ("t"), velocity,
heading and size, sent at 20 Hz like a simulator's object list (the viewer interpolates it
to its own frame rate and frames the truck's oriented box). Standard library only.
"""
import argparse
import json
import math
import socket
import time


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--port", type=int, default=9000)
    parser.add_argument("--rate", type=float, default=30.0, help="updates per second")
    parser.add_argument("--seconds", type=float, default=0.0, help="stop after (0: never)")
    args = parser.parse_args()

    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    target = ("127.0.0.1", args.port)

    def send(obj):
        sock.sendto((json.dumps(obj) + "\n").encode(), target)

    send({"id": "drone", "label": "Drone", "kind": "drone", "priority": 2,
          "colour": [0.3, 0.8, 1.0], "position": [0, 12, -40]})
    send({"id": "cyclist", "label": "Cyclist", "kind": "pedestrian", "priority": 3,
          "colour": [1.0, 0.9, 0.2], "position": [4.6, 0.9, -10],
          "halfExtent": [0.3, 0.9, 0.9]})
    start = time.monotonic()
    hazard_on = False
    try:
        while args.seconds <= 0 or time.monotonic() - start < args.seconds:
            t = time.monotonic() - start
            send({"id": "drone", "position": [12 * math.cos(t * 0.5), 12 + 2 * math.sin(t),
                                              -40 + 12 * math.sin(t * 0.5)]})
            send({"id": "cyclist", "position": [4.6, 0.9, -10 - (t * 5.0) % 200]})
            if int(t * 20) != int((t - 1.0 / args.rate) * 20):  # 20 Hz, on the sender's clock
                ride = (t * 12.0) % 140.0
                send({"id": "truck", "label": "Truck", "kind": "vehicle", "t": time.time(),
                      "position": [-3.6, 1.6, -120 + ride], "velocity": [0, 0, 12],
                      "heading": 180 + 6 * math.sin(t), "size": [2.5, 3.2, 12.0]})
            want = int(t / 3.0) % 2 == 0
            if want and not hazard_on:
                send({"id": "pothole", "label": "Pothole", "kind": "hazard", "priority": 4,
                      "colour": [1.0, 0.3, 0.0], "position": [-2.0, 0.0, -30.0]})
            elif hazard_on and not want:
                send({"id": "pothole", "remove": True})
            hazard_on = want
            time.sleep(1.0 / args.rate)
    except KeyboardInterrupt:
        pass
    for obj_id in ("drone", "cyclist", "pothole", "truck"):
        send({"id": obj_id, "remove": True})


if __name__ == "__main__":
    main()
