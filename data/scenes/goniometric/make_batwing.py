#!/usr/bin/env python3
"""Writes the example goniometric light's intensity images (see README.md), single-channel float
PFMs next to this script: batwing.pfm, 64 x 64 over pbrt-v4's equal-area (octahedral) square,
whose centre is the light's axis, and batwing_latlong.pfm, 64 x 32 in latitude-longitude (top row
about the axis, columns from the image's +X toward +Y). Each pixel holds the relative intensity
toward its centre's direction,

    I(theta, phi) = cos(theta) (0.4 + 2.4 sin^2(theta) (0.5 + 0.5 cos^2(phi)))  for theta < 90 deg,
                    0 beyond,

theta from the axis, phi from the image's +X (its right edge): a "batwing" office downlight,
brightest 51.4 degrees off the axis in the plane of X (relative 1.164), wider along X than along
Y. Its flux per unit relative intensity is 1.3 pi sr (int of the formula over the sphere).
Standard library only: python3 make_batwing.py."""
import math
import os
import struct

N = 64


def equal_area_square_to_sphere(u, v):
    # Clarberg's map as pbrt-v4 orients it (geometry/equal_area_sphere.h): centre -> +Z.
    a, b = 2 * u - 1, 2 * v - 1
    d = 1 - (abs(a) + abs(b))
    r = 1 - abs(d)
    phi = (math.pi / 4) * ((abs(b) - abs(a)) / r + 1) if r > 0 else math.pi / 4
    z = math.copysign(1 - r * r, d)
    ring = r * math.sqrt(max(0.0, 2 - r * r))
    return (math.copysign(math.cos(phi), a) * ring, math.copysign(math.sin(phi), b) * ring, z)


def batwing(x, y, z):
    if z <= 0:
        return 0.0
    sin2 = 1 - z * z
    cos2phi = x * x / sin2 if sin2 > 0 else 1.0
    return z * (0.4 + 2.4 * sin2 * (0.5 + 0.5 * cos2phi))


def write_pfm(name, rows):
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), name), "wb") as f:
        f.write(b"Pf\n%d %d\n-1.0\n" % (len(rows[0]), len(rows)))  # negative: little-endian
        for row in reversed(rows):  # PFM stores the bottom row first
            f.write(struct.pack("<%df" % len(row), *row))


def latlong_to_sphere(u, v):
    phi, theta = 2 * math.pi * u, math.pi * v
    return (math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta))


write_pfm("batwing.pfm", [[batwing(*equal_area_square_to_sphere((i + 0.5) / N, (j + 0.5) / N))
                           for i in range(N)] for j in range(N)])  # row j = 0 is the top
write_pfm("batwing_latlong.pfm", [[batwing(*latlong_to_sphere((i + 0.5) / N, (j + 0.5) / (N // 2)))
                                   for i in range(N)] for j in range(N // 2)])
