#!/usr/bin/env python3
"""Hand-derived numbers for the chromaticities tests (tests/spectral/test_rgb_colorspace.cpp,
tests/picture_io/test_image_primaries.cpp, tests/scene_io/test_image_chromaticities.cpp), from
published matrices only, so the expectations are not computed by Candela's code:

  AP1 -> XYZ (ACES white)  Academy S-2014-004 (ACEScg), section 4.1.2 (also in TB-2014-004's notes)
  AP0 -> XYZ (ACES white)  SMPTE ST 2065-1:2012 section 4.1.4 (ACES2065-1; Academy TB-2014-004)
  Bradford response        K. M. Lam (1985), as tabulated by Lindbloom and ICC.1 Annex E
  Rec.709 RGB -> XYZ       IEC 61966-2-1:1999 section 5.2 (4 decimals; BT.709-6's primaries, D65)
  BT.2020 -> BT.709        ITU-R BT.2087-0, section 2 (4 decimals; linear RGB, both D65)
  whites                   D65 xy (0.3127, 0.3290) (BT.709-6), ACES xy (0.32168, 0.33767)

Usage: python3 scripts/chromaticities_expected.py   (plain Python 3, no packages)
"""


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mv(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def inv(m):
    (a, b, c), (d, e, f), (g, h, i) = m
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    return [[(e * i - f * h) / det, (c * h - b * i) / det, (b * f - c * e) / det],
            [(f * g - d * i) / det, (a * i - c * g) / det, (c * d - a * f) / det],
            [(d * h - e * g) / det, (b * g - a * h) / det, (a * e - b * d) / det]]


def white(x, y):
    return [x / y, 1.0, (1 - x - y) / y]


AP1_TO_XYZ = [[0.6624541811, 0.1340042065, 0.1561876870],
              [0.2722287168, 0.6740817658, 0.0536895174],
              [-0.0055746495, 0.0040607335, 1.0103391003]]
AP0_TO_XYZ = [[0.9525523959, 0.0, 0.0000936786],
              [0.3439664498, 0.7281660966, -0.0721325464],
              [0.0, 0.0, 1.0088251844]]
BRADFORD = [[0.8951, 0.2664, -0.1614], [-0.7502, 1.7135, 0.0367], [0.0389, -0.0685, 1.0296]]
REC709_TO_XYZ = [[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]]
BT2020_TO_BT709 = [[1.6605, -0.5876, -0.0728], [-0.1246, 1.1329, -0.0083],
                   [-0.0182, -0.1006, 1.1187]]

# Bradford: M^-1 diag(rho_d / rho_s) M, ACES white -> D65.
s = mv(BRADFORD, white(0.32168, 0.33767))
d = mv(BRADFORD, white(0.3127, 0.3290))
diag = [[d[i] / s[i] if i == j else 0.0 for j in range(3)] for i in range(3)]
CAT = mul(inv(BRADFORD), mul(diag, BRADFORD))
ACESCG_TO_XYZ_D65 = mul(CAT, AP1_TO_XYZ)


def show(name, m):
    print(name)
    for row in m:
        print("   " + ", ".join("%.7f" % x for x in row))


show("Bradford, ACES white -> D65", CAT)
show("ACEScg RGB -> XYZ (D65 frame) = Bradford x AP1->XYZ", ACESCG_TO_XYZ_D65)
for rgb in ([1, 1, 1], [0.2, 0.5, 0.8], [0.6, 0.4, 0.25], [0.1, 0.8, 0.1]):
    print("ACEScg", rgb, "-> XYZ (D65)", ", ".join("%.7f" % x for x in mv(ACESCG_TO_XYZ_D65, rgb)))
ACES2065_TO_XYZ_D65 = mul(CAT, AP0_TO_XYZ)
for rgb in ([0.3, 0.2, 0.1],):
    print("ACES2065-1", rgb, "-> XYZ (D65)",
          ", ".join("%.7f" % x for x in mv(ACES2065_TO_XYZ_D65, rgb)))
for rgb in ([0.5, 0.4, 0.3], [0.1, 0.6, 0.3]):
    r709 = mv(BT2020_TO_BT709, rgb)
    print("BT.2020", rgb, "-> BT.709", ", ".join("%.7f" % x for x in r709), " XYZ",
          ", ".join("%.7f" % x for x in mv(REC709_TO_XYZ, r709)))
