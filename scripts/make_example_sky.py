#!/usr/bin/env python3
"""Writes data/environments/example_sky.hdr: a small synthetic sky for the environment-light
example (README "Environment maps"), as a Radiance RGBE file (latitude-longitude, 128 x 64).

Nothing measured: a bluish sky whose radiance follows the CIE 1994/2003 "clear sky" luminance
gradation and indicatrix (CIE S 011/E:2003, sky type 12: a = -1, b = -0.32, c = 10, d = -3,
e = 0.45) with the sun at 35 degrees elevation, a sun disc of 0.53 degrees drawn as one pixel of
the right total (its luminance spread over that pixel's solid angle), and a grey ground of
albedo 0.2 below the horizon. Linear Rec.709; the scale is arbitrary (the scene's amount sets it).
Candela's latlong convention (transport/environment_light.h): top row up, the left edge looks
along the map's -y (world -z for up +y), a quarter across along +x.

Usage: python3 scripts/make_example_sky.py [OUT.hdr]
"""
import math
import struct
import sys

W, H = 128, 64
SUN_ELEV = math.radians(35.0)
SUN_PHI = 2 * math.pi * 0.30  # a little past +x (u = 0.25)
A, B, C, D, E = -1.0, -0.32, 10.0, -3.0, 0.45  # CIE sky type 12


def gradation(z):  # z = zenith angle
    return 1 + A * math.exp(B / max(math.cos(z), 1e-6))


def indicatrix(chi):  # chi = angle to the sun
    return 1 + C * (math.exp(D * chi) - math.exp(D * math.pi / 2)) + E * math.cos(chi) ** 2


def direction(u, v):
    theta, phi = math.pi * v, 2 * math.pi * u
    return (math.sin(theta) * math.sin(phi), -math.sin(theta) * math.cos(phi), math.cos(theta))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "data/environments/example_sky.hdr"
    zs = math.pi / 2 - SUN_ELEV
    sun = direction(SUN_PHI / (2 * math.pi), zs / math.pi)
    norm = gradation(0) * indicatrix(zs)  # zenith luminance 1
    pixels = []
    sky_E = 0.0  # illuminance of the sky on the ground, for the ground's radiance
    for y in range(H):
        row = []
        for x in range(W):
            d = direction((x + 0.5) / W, (y + 0.5) / H)
            if d[2] > 0:
                z = math.acos(d[2])
                chi = math.acos(max(-1.0, min(1.0, sum(a * b for a, b in zip(d, sun)))))
                lum = gradation(z) * indicatrix(chi) / norm
                rgb = (0.55 * lum, 0.75 * lum, 1.15 * lum)  # bluish
                omega = (2 * math.pi / W) * (math.cos(math.pi * y / H) - math.cos(math.pi * (y + 1) / H))
                sky_E += (0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]) * d[2] * omega
            else:
                rgb = None
            row.append(rgb)
        pixels.append(row)
    # The sun: about 70 times the sky's illuminance on a plane facing it, in one pixel.
    sx = int(SUN_PHI / (2 * math.pi) * W)
    sy = int(zs / math.pi * H)
    omega_sun = (2 * math.pi / W) * (math.cos(math.pi * sy / H) - math.cos(math.pi * (sy + 1) / H))
    L_sun = 70 * sky_E / omega_sun
    pixels[sy][sx] = (L_sun, 0.95 * L_sun, 0.85 * L_sun)
    E_total = sky_E + L_sun * omega_sun * math.cos(zs)
    ground = 0.2 * E_total / math.pi
    for y in range(H):
        for x in range(W):
            if pixels[y][x] is None:
                pixels[y][x] = (ground, ground, ground)
    with open(out, "wb") as f:
        f.write(b"#?RADIANCE\n# Candela example sky: scripts/make_example_sky.py\n")
        f.write(b"FORMAT=32-bit_rle_rgbe\n\n")
        f.write(("-Y %d +X %d\n" % (H, W)).encode())
        for row in pixels:
            f.write(rle_scanline([rgbe(p) for p in row]))


def rgbe(rgb):
    m = max(rgb)
    if m < 1e-32:
        return (0, 0, 0, 0)
    mant, ex = math.frexp(m)
    s = mant * 256.0 / m
    return (int(rgb[0] * s), int(rgb[1] * s), int(rgb[2] * s), ex + 128)


def rle_scanline(px):
    # New-style RLE scanline: 2, 2, width; each component as literal runs of up to 128 bytes.
    out = bytearray([2, 2, W >> 8, W & 255])
    for c in range(4):
        comp = [p[c] for p in px]
        for i in range(0, W, 128):
            chunk = comp[i:i + 128]
            out.append(len(chunk))
            out.extend(chunk)
    return bytes(out)


if __name__ == "__main__":
    main()
