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


FRAME_RANGES = ((-45, 5), (-90, 90), (-30, 30))  # fuzz::camera_state's tilt, pan, roll (degrees)
JOINT_RANGES = ((-90, 45), (-90, 90), (-30, 30))  # kErs1100's joints (fuzz_landmarks)


def camera_state(side, ranges=FRAME_RANGES):
    kind = 0 if side.get("camera", "pinhole") == "pinhole" else 1
    out = u8(kind)
    for key, (lo, hi) in zip(("tilt_deg", "pan_deg", "roll_deg"), ranges):
        out += rng(q16(side[key]), lo * 65536, hi * 65536)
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

# landmarks: corpus frames with pillars (usable ones, one clipped by the border,
# one with too few pixels), the C plane raw (mode byte 224); and one frame of
# painted shapes (fuzz_landmarks.cpp: frame_from) before a level head.
for name in ("random_0041", "random_0062", "random_0111", "random_0113"):
    side = json.load(open(os.path.join(corpus, name + ".json")))
    pam = open(os.path.join(corpus, name + ".pam"), "rb").read()
    write("landmarks", name, camera_state(side, JOINT_RANGES) + u8(224) + planes(pam)[3 * W * H:])
level = camera_state({"tilt_deg": 0, "pan_deg": 0, "roll_deg": 0, "legs_mm": [100, 100, 100]}, JOINT_RANGES)
shapes = u8(4)  # background: the carpet's dark green
# Each pillar: x0, y0, width - 1, rows - 1, flags, slant + 6 (fuzz_landmarks.cpp: paint_pillar).
shapes += u8(0) + bytes([10, 12, 5, 6, 0b00000001, 6])  # pink over sky blue, 6 wide, 7 rows each
shapes += u8(1) + bytes([30, 20, 7, 8, 0b00100010, 6])  # green over pink, 8 x 9, the meeting rows mixed
shapes += u8(2) + bytes([55, 8, 4, 5, 0b01001101, 9])  # pink over yellow: a gap row, 3/8 px a row, yellow wider
shapes += u8(5) + bytes([0x3A, 40]) + u32(12345)  # speckle of the four colours
shapes += u8(6) + bytes([31, 22, 3, 2])  # an occluder in the green band
write("landmarks", "painted", level + shapes)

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
