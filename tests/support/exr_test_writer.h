// Test-only: writes OpenEXR files the way other programs might, so tests can read foreign
// layouts without checking binary fixtures in (OpenEXR is private to candela_io, so tests
// cannot call it directly). Not used by the `candela` command.
//
// Each part is width x height pixels at data-window origin (x0, y0); each channel holds
// width * height values row by row, stored as half or float; string and float attributes are
// added to the part's header. One scanline part is a plain scanline file, one tiled part a plain
// tiled file (tile x tile pixels, one level); several parts make a multi-part file (parts named
// "part0", "part1", ... unless named). Throws IoError on failure; not atomic.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace candela {

struct ExrTestChannel {
    std::string name;
    std::vector<float> values;
    bool half = false;
};

struct ExrTestPart {
    int width = 1, height = 1;
    int x0 = 0, y0 = 0;  // data window origin
    std::vector<ExrTestChannel> channels;
    std::map<std::string, std::string> attributes;
    // Numeric attributes: "chromaticities" with 8 values is OpenEXR's own chromaticities
    // attribute (red, green, blue, white x, y); any other is a floatvector attribute.
    std::map<std::string, std::vector<float>> float_attributes;
    bool tiled = false;
    int tile = 16;
    std::string name;
};

void writeTestExr(const std::string& path, const std::vector<ExrTestPart>& parts);

}  // namespace candela
