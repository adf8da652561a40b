#!/usr/bin/env python3
"""tests/fuzz/make_seeds.py CORPUS_DIR: writes the fuzz targets' seeds
(tests/fuzz/seeds/TARGET/) from a few frames of the rendered corpus, the
example log and hand-made edge cases, in the byte layouts the targets read
(tests/fuzz/fuzz_input.hpp: Input::in is a mode byte < 240 and a
little-endian offset from the range's low end). Run once by a developer
(python3); the seeds are committed, make fuzz only reads them."""
import json
import os
import struct
import sys

here = os.path.dirname(os.path.abspath(__file__))
corpus = sys.argv[1] if len(sys.argv) > 1 else "build/corpus"
FRAMES = ["table51_d100_p+00_t-15", "line400_t-15_p+00", "robot_d0300_t+05_p+00"]
W, H = 88, 60


def u8(v):
    return struct.pack("<B", v & 0xFF)


def u32(v):
    return struct.pack("<I", v & 0xFFFFFFFF)


def rng(v, lo, hi):  # Input::in(lo, hi) giving exactly v
    assert lo <= v <= hi, (v, lo, hi)
    return u8(0) + u32(v - lo)


def q16(deg):
    return int(round(deg * 65536))


def camera_state(side):
    kind = 0 if side.get("camera", "pinhole") == "pinhole" else 1
    out = u8(kind)
    out += rng(q16(side["tilt_deg"]), -45 * 65536, 5 * 65536)
    out += rng(q16(side["pan_deg"]), -90 * 65536, 90 * 65536)
    out += rng(q16(side["roll_deg"]), -30 * 65536, 30 * 65536)
    out += u8(250)  # raw legs
    for h in side["legs_mm"]:
        out += rng(int(round(h * 16)), 16, 3200)
    return out


def planes(pam):
    pixels = pam[-W * H * 4:]
    return b"".join(bytes(pixels[c::4]) for c in range(4))  # Frame: the Y, U, V, C planes


def write(target, name, data):
    d = os.path.join(here, "seeds", target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


for name in FRAMES:
    side = json.load(open(os.path.join(corpus, name + ".json")))
    pam = open(os.path.join(corpus, name + ".pam"), "rb").read()
    frame = planes(pam)
    cam = camera_state(side)
    write("lines", name, cam + u8(0) + frame)
    write("robots", name, cam + u8(0) + frame)
    odometry = rng(0, -1100 * 16, 1100 * 16) + rng(60 * 16, -1100 * 16, 1100 * 16) + u32(0)
    landmarks = rng(1, -1, 5)
    for k in range(4):
        landmarks += rng(k, -1, 6) + rng(900 * 16, 0, 4000 * 16) + u32(0x10000000 * k)
    write("process_frame", name, cam + u8(0) + u8(0) + u8(0) + odometry + landmarks + u8(2) + u32(7) + frame)
    write("side_file", name + ".json", open(os.path.join(corpus, name + ".json"), "rb").read())

write("frame_pam", "canonical.pam", open(os.path.join(corpus, FRAMES[0] + ".pam"), "rb").read())
write("frame_pam", "header_only", b"P7\n# a comment\nHEIGHT 60\nWIDTH 88\nDEPTH 4\nMAXVAL 255\nTUPLTYPE TURF_YUVC\nENDHDR\n")

# camera: the ERS-1100's model, Table 5.1's head, a posture, four image points.
seed = u8(0) + u8(0) + rng(q16(-15), -90 * 65536, 90 * 65536) + rng(0, -120 * 65536, 120 * 65536)
seed += rng(0, -45 * 65536, 45 * 65536) + rng(80 * 16, 1, 3200) + rng(75 * 16, 1, 3200) + rng(125 * 16, 1, 3200)
for x, y in ((43.5, 29.5), (0, 59), (87, 59), (43.5, 0)):
    seed += rng(int(x * 256), -512, 88 * 256 + 512) + rng(int(y * 256), -512, 60 * 256 + 512)
write("camera", "table51_head", seed)
write("camera", "straight_down", u8(1) + u8(0) + rng(q16(-90), -90 * 65536, 90 * 65536) + rng(0, -120 * 65536, 120 * 65536) +
      rng(0, -45 * 65536, 45 * 65536) + rng(80 * 16, 1, 3200) + rng(80 * 16, 1, 3200) + rng(80 * 16, 1, 3200))

# srl: default parameters, a uniform start, then each operation once.
ops = b""
ops += u8(0) + rng(0, -1100 * 16, 1100 * 16) + rng(80 * 16, -1100 * 16, 1100 * 16) + u32(0x02000000)  # predict
ops += u8(1) + u8(1) + rng(400 * 16, 0, 4000 * 16) + u32(0)  # weigh + reset, a painted line
ops += u8(2) + rng(2, 0, 5) + rng(1200 * 16, 1, 4000 * 16) + u32(0x20000000)  # weigh + reset, a landmark
ops += u8(6)  # estimate
write("srl", "every_step", u8(0) + u8(0) + u32(1) + ops)
write("srl", "thesis_rules", u8(100) + u8(0) + u8(0) + rng(65536, 1, 65536) + u8(0) + u32(2) + ops)

# localize_log: each line of the example log.
for i, line in enumerate(open(os.path.join(here, "..", "..", "docs", "examples", "walk.jsonl"))):
    if i < 4:
        write("localize_log", "walk_%d.jsonl" % i, line.strip().encode())
write("localize_log", "landmark.jsonl",
      b'{"odometry":{"dx_mm":0,"dy_mm":0,"dtheta_deg":0},"observations":[{"type":"landmark","name":"' +
      b'pink/green","distance_mm":900,"bearing_deg":10}]}')
