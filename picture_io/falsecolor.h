// False-colour pictures of a photometric quantity (luminance in cd/m2, or illuminance in lx for
// sensor grids) with a labelled legend, for `candela convert --to falsecolor`.
//
// Colour scale: viridis (van der Walt and Smith, matplotlib 2015; CC0), perceptually uniform and
// readable in greyscale and by colour-blind viewers, sampled at 9 anchors and interpolated
// linearly in sRGB. Log scale: colour ~ log10(v) over [min, max] (default max: the image's
// largest value, min: max / 10^4); linear: colour ~ v over [min, max] (default min 0). Values
// below min take the bottom colour, above max the top one; non-finite or negative are black.
// The legend, on a grey (40, 40, 40) panel right of the map, is a bar with ticks at decades (or 5
// even steps) and the unit on top, its text in (235, 235, 235) drawn with a TrueType font by
// FreeType (picture_io/picture_text.h), anti-aliased. The type's em is 1/24 of the map's height, at least
// 12 px, so a legend is as legible on a 4K picture as on a thumbnail; the picture is at least
// 12.5 em tall to hold it. The unit is UTF-8 (cd/m2, lx, µmol/m²/s, "lx (melanopic EDI)").
#pragma once

#include <string>
#include <vector>

#include "picture_io/png_writer.h"

namespace candela {

enum class FalseColorScale { Log, Linear };

struct FalseColorOptions {
    FalseColorScale scale = FalseColorScale::Log;
    double max = 0;              // <= 0: the image's largest finite value
    double min = 0;              // <= 0: max / 1e4 (log) or 0 (linear)
    std::string unit = "cd/m2";  // UTF-8, drawn above the legend bar
    std::string font_path;       // TrueType font of the legend; empty: legendFontPath()
};

// values: width * height photometric values (rows from the top). InputError on a bad range
// (min >= max, or log scale with max <= 0); a missing font as picture_text.h says.
Rgb8Image renderFalseColor(const std::vector<float>& values, int width, int height,
                           const FalseColorOptions& options);

// The colour scale at t in [0, 1] (clamped), sRGB 8-bit.
void falseColorAt(double t, std::uint8_t rgb[3]);

}  // namespace candela
