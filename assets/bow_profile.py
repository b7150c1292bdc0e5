#!/usr/bin/env python3
"""The rainbow of a render of water_drop.gltf as a strip: each column the mean colour of the
pixels whose angle from the antisolar point (seen from the drops, 1 unit in front of the eye)
lies in that column's 0.25-degree bin, 36 to 58 degrees left to right, ticks every 5 degrees
(longer at 42 and 51). The drops each send the sun's light to the eye from a dot of their own,
so the image itself is a field of glints; averaged along the circles about the antisolar point
they are the bows.

Run: radlab render assets/water_drop.gltf --mode raytrace --diffuse direct --size 600x300
     --spp 128 -o drops.pfm && python3 assets/bow_profile.py drops.pfm docs/water_drop_bows.png
"""
import math, struct, sys, zlib

def read_pfm(path):
    with open(path, "rb") as f:
        assert f.readline().strip() == b"PF", "a colour PFM"
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        data = struct.unpack(("<" if scale < 0 else ">") + "%df" % (w * h * 3), f.read(w * h * 12))
    return w, h, data  # rows bottom to top

def write_png(path, w, h, rows):
    raw = b"".join(b"\0" + bytes(r) for r in rows)
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))

def srgb(v):
    v = min(1.0, max(0.0, v))
    return int(255 * (12.92 * v if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055) + 0.5)

def main(src, dst, yfov_deg=20.0, view_deg=47.0, lo=36.0, hi=58.0, step=0.25, px=4):
    w, h, d = read_pfm(src)
    t = math.radians(view_deg)
    sun = (0.0, 150.0 * math.sin(t), 150.0 * math.cos(t))
    tn = math.tan(math.radians(yfov_deg) / 2)
    n = int(round((hi - lo) / step))
    sums = [[0.0, 0.0, 0.0, 0] for _ in range(n)]
    for j in range(h):
        for i in range(w):
            x, y = (2 * (i + 0.5) / w - 1) * tn * w / h, (2 * (j + 0.5) / h - 1) * tn
            p = (x, y, -1.0)  # where the pixel's ray meets the curtain's plane
            v = tuple(a - b for a, b in zip(p, sun))
            c = (x * v[0] + y * v[1] - v[2]) / (math.sqrt(x * x + y * y + 1) * math.sqrt(sum(a * a for a in v)))
            b = int((math.degrees(math.acos(c)) - lo) / step)
            if 0 <= b < n:
                k = (j * w + i) * 3
                s = sums[b]
                s[0] += d[k]; s[1] += d[k + 1]; s[2] += d[k + 2]; s[3] += 1
    raw = [[s[c] / max(s[3], 1) for c in range(3)] for s in sums]
    # A little smoothing over the neighbouring bins (the glints are few), then the brightest
    # bin's largest channel is white.
    means = [[sum(raw[k][c] for k in range(max(0, b - 1), min(n, b + 2))) /
              (min(n, b + 2) - max(0, b - 1)) for c in range(3)] for b in range(n)]
    peak = max(max(m) for m in means)
    strip_h, tick_h = 48, 10
    rows = []
    for r in range(strip_h):
        rows.append([srgb(m[c] / peak) for m in means for _ in range(px) for c in range(3)])
    for r in range(tick_h):
        row = []
        for b in range(n):
            for q in range(px):
                deg = lo + (b * px + q + 0.5) * step / px
                on = any(abs(deg - a) < step / px for a in range(40, 60, 5)) and r < 5
                on = on or (any(abs(deg - a) < step / px for a in (42.0, 51.0)))
                row += [255 if on else 0] * 3
        rows.append(row)
    write_png(dst, n * px, strip_h + tick_h, rows)

if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
