#!/usr/bin/env python3
"""Copies the named spectra of pbrt-v4 that Candela has no identical table for (metal-*-eta/k,
glass-*, illum-acesD60) from pbrt-v4's src/pbrt/util/spectrum.cpp into plain CSV files in
data/pbrt/ (nm,value), digit for digit, so `candela import` gives them exactly the values pbrt-v4
uses. Run once; the CSV files are committed. Sources: see data/pbrt/README.md.

Usage: scripts/convert_pbrt_spectra.py PATH/TO/pbrt-v4/src/pbrt/util/spectrum.cpp [--out data/pbrt]
"""
import argparse
import pathlib
import re

# pbrt-v4 array name -> pbrt-v4 spectrum name (as in its namedSpectra table)
ARRAYS = {
    "Ag_eta": "metal-Ag-eta", "Ag_k": "metal-Ag-k",
    "Al_eta": "metal-Al-eta", "Al_k": "metal-Al-k",
    "Au_eta": "metal-Au-eta", "Au_k": "metal-Au-k",
    "Cu_eta": "metal-Cu-eta", "Cu_k": "metal-Cu-k",
    "CuZn_eta": "metal-CuZn-eta", "CuZn_k": "metal-CuZn-k",
    "MgO_eta": "metal-MgO-eta", "MgO_k": "metal-MgO-k",
    "TiO2_eta": "metal-TiO2-eta", "TiO2_k": "metal-TiO2-k",
    "GlassBK7_eta": "glass-BK7", "GlassBAF10_eta": "glass-BAF10",
    "GlassFK51A_eta": "glass-FK51A", "GlassLASF9_eta": "glass-LASF9",
    "GlassSF5_eta": "glass-F5", "GlassSF10_eta": "glass-F10", "GlassSF11_eta": "glass-F11",
    "ACES_Illum_D60": "illum-acesD60",
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("spectrum_cpp")
    ap.add_argument("--out", default="data/pbrt")
    args = ap.parse_args()
    text = pathlib.Path(args.spectrum_cpp).read_text()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for array, name in ARRAYS.items():
        m = re.search(r"const Float " + re.escape(array) + r"\[\] = \{(.*?)\};", text, re.S)
        if not m:
            raise SystemExit(f"{array} not found")
        numbers = [t for t in re.split(r"[\s,]+", m.group(1)) if t]
        if len(numbers) % 2:
            raise SystemExit(f"{array}: odd number of values")
        rows = [f"{numbers[i]},{numbers[i + 1]}" for i in range(0, len(numbers), 2)]
        header = (f"# {name}: pbrt-v4 named spectrum, array {array} in src/pbrt/util/spectrum.cpp\n"
                  "# (mmp/pbrt-v4 commit 5f7a606), values copied digit for digit; see README.md\n"
                  "nm,value\n")
        (out / f"{name}.csv").write_text(header + "\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
