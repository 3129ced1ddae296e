#!/usr/bin/env python3
"""Writes sim/models/grill_top.png, the look of the kitchen grill's top face.

A commercial char-grill seen from above: parallel cast-iron grate bars with
dark gaps between them, brushed wear along the bars, and grease: soft,
irregular, slightly brown stains, darker drips along the gaps and a few
polished patches where the scraper goes. Plain Python (zlib), no packages;
deterministic (fixed seed), so the committed file is reproducible:

    python3 scripts/make_grill_texture.py sim/models/grill_top.png

MuJoCo stretches the image over the box's top face (0.6 x 1.0 m); seen by
the overhead camera the bars run across the grill, along world y.
"""
import math
import random
import struct
import sys
import zlib

WIDTH, HEIGHT = 400, 240      # px: a few mm per pixel on the grill
BARS = 22                     # grate bars
GAP_FRACTION = 0.22           # of each bar's pitch: the dark gap between bars
SEED = 20240611


def clamp(v):
    return 0 if v < 0 else 255 if v > 255 else int(round(v))


def main(path):
    rng = random.Random(SEED)
    # Base luminance per pixel (0..1) and a multiplicative tint (r, g, b).
    lum = [[0.0] * WIDTH for _ in range(HEIGHT)]
    tint = [[[1.0, 1.0, 1.0] for _ in range(WIDTH)] for _ in range(HEIGHT)]
    pitch = WIDTH / BARS
    # Brushed wear: a streak value per bar column, slowly varying along it.
    streak = [rng.uniform(-0.02, 0.02) for _ in range(WIDTH)]
    for v in range(HEIGHT):
        for u in range(WIDTH):
            phase = (u % pitch) / pitch
            if phase < GAP_FRACTION:
                # The gap: deep and dark, a little lighter at its middle.
                depth = math.sin(math.pi * phase / GAP_FRACTION)
                lum[v][u] = 0.05 + 0.03 * (1 - depth)
            else:
                # The bar's rounded top: lighter along its crown.
                x = (phase - GAP_FRACTION) / (1 - GAP_FRACTION)
                crown = math.sin(math.pi * x)
                lum[v][u] = 0.13 + 0.07 * crown + streak[u] + rng.gauss(0, 0.008)
    # Grease stains: soft irregular blobs, brown and darker; some large.
    for _ in range(70):
        cu, cv = rng.uniform(0, WIDTH), rng.uniform(0, HEIGHT)
        radius = rng.choice([rng.uniform(3, 8), rng.uniform(8, 20)])
        lobes = [(rng.uniform(0, 2 * math.pi), rng.uniform(0.1, 0.35), rng.randint(2, 5)) for _ in range(3)]
        dark = rng.uniform(0.55, 0.85)
        brown = rng.uniform(0.03, 0.10)
        r0 = int(radius * 1.6) + 2
        for v in range(max(0, int(cv) - r0), min(HEIGHT, int(cv) + r0)):
            for u in range(max(0, int(cu) - r0), min(WIDTH, int(cu) + r0)):
                ang = math.atan2(v - cv, u - cu)
                edge = radius * (1 + sum(a * math.sin(k * ang + p) for p, a, k in lobes))
                d = math.hypot(u - cu, v - cv) / max(edge, 1.0)
                if d >= 1.3:
                    continue
                w = 1.0 if d < 0.8 else (1.3 - d) / 0.5
                lum[v][u] *= 1 - w * (1 - dark)
                t = tint[v][u]
                t[0] *= 1 + w * brown
                t[2] *= 1 - w * brown
    # Polished patches where the scraper passes: lighter, neutral.
    for _ in range(6):
        cu, cv = rng.uniform(0, WIDTH), rng.uniform(0, HEIGHT)
        ru, rv = rng.uniform(20, 60), rng.uniform(10, 30)
        for v in range(max(0, int(cv - rv)), min(HEIGHT, int(cv + rv))):
            for u in range(max(0, int(cu - ru)), min(WIDTH, int(cu + ru))):
                d = ((u - cu) / ru) ** 2 + ((v - cv) / rv) ** 2
                if d < 1:
                    lum[v][u] *= 1 + 0.25 * (1 - d)
    rows = []
    for v in range(HEIGHT):
        row = bytearray([0])  # PNG filter: none
        for u in range(WIDTH):
            g = 255 * lum[v][u]
            t = tint[v][u]
            row += bytes((clamp(g * t[0]), clamp(g * t[1] * 0.99), clamp(g * t[2] * 1.02)))
        rows.append(bytes(row))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", WIDTH, HEIGHT, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(b"".join(rows), 9))
    png += chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "sim/models/grill_top.png")
