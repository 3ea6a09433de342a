#!/usr/bin/env python3
# Writes scenes/textures/smoke_4x4.png (run from the repository root).
# A 4 x 4 flipbook of a smoke puff billowing out and thinning (256 x 256 RGBA),
# made with a fixed seed so the file is the same every time.
import math, random, struct, zlib
random.seed(15)
W = H = 256
T = 64
px = bytearray(W * H * 4)
blobs = [(random.uniform(-0.35, 0.35), random.uniform(-0.35, 0.35), random.uniform(0.18, 0.32),
          random.uniform(0.0, math.tau)) for _ in range(9)]
for f in range(16):
    age = f / 15.0
    spread = 0.45 + 0.55 * age
    density = 1.0 - 0.75 * age
    ox, oy = (f % 4) * T, (f // 4) * T
    for y in range(T):
        for x in range(T):
            u = (x + 0.5) / T * 2 - 1
            v = (y + 0.5) / T * 2 - 1
            a = 0.0
            for (bx, by, br, ph) in blobs:
                cx = bx * spread + 0.06 * math.sin(ph + 3.0 * age)
                cy = by * spread + 0.06 * math.cos(ph + 2.0 * age)
                r = br * (0.7 + 0.6 * age)
                d2 = ((u - cx) ** 2 + (v - cy) ** 2) / (r * r)
                a += math.exp(-d2)
            edge = max(0.0, 1.0 - (u * u + v * v))  # nothing at the frame's border
            a = min(1.0, 0.55 * a) * density * edge
            i = ((oy + y) * W + ox + x) * 4
            shade = int(200 + 55 * (1 - age))
            px[i:i + 4] = bytes((shade, shade, shade, int(round(255 * a))))
raw = b"".join(b"\x00" + bytes(px[y * W * 4:(y + 1) * W * 4]) for y in range(H))
def chunk(t, d):
    return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 6, 0, 0, 0)) + \
      chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
open("scenes/textures/smoke_4x4.png", "wb").write(png)
