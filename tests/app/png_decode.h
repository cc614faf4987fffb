// Reading back the PNGs the `candela` binary writes, for tests: decoded through OpenImageIO by
// picture_io/image_file.h (the reader textures will use) and turned back into 8-bit codes; the
// IEC 61966-2-1 sRGB transfer function both ways; and helpers that find the parts of a
// false-colour picture (picture_io/falsecolor.h): the map on the left, the legend panel on the right with
// its bar and its anti-aliased text.
#pragma once

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "picture_io/image_file.h"

namespace candela::test {

struct Picture {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // rows from the top
    std::string color_space;        // the file's tag ("sRGB" from the PNG sRGB chunk)
    const std::uint8_t* at(int x, int y) const {
        return &rgb[(static_cast<size_t>(y) * width + x) * 3];
    }
};

// An 8-bit RGB PNG, opaque: OIIO reads code c as c / 255 exactly, so c comes back by rounding.
inline Picture readPng(const std::filesystem::path& path) {
    INFO(path.string());
    const ImageFile f = readImageFile(path.string());
    REQUIRE(f.format == "png");
    REQUIRE(f.sample_type == "uint8");
    REQUIRE(f.channel_names == std::vector<std::string>{"R", "G", "B"});
    Picture p;
    p.width = f.width, p.height = f.height, p.color_space = f.color_space;
    p.rgb.resize(static_cast<size_t>(p.width) * p.height * 3);
    for (size_t i = 0; i < static_cast<size_t>(p.width) * p.height; ++i)
        for (int c = 0; c < 3; ++c)
            p.rgb[3 * i + c] = static_cast<std::uint8_t>(std::lround(f.rgba[4 * i + c] * 255));
    return p;
}

// The PNG's chunks in file order (PNG section 5.3: length, type, data, CRC), walked byte by byte
// so a test need not take OIIO's word for what the file holds (its colour tags, for one).
struct PngChunk {
    std::string type, data;
};
inline std::uint32_t pngBe32(const std::string& s, size_t at) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
    return v;
}
inline std::vector<PngChunk> pngChunks(const std::filesystem::path& path) {
    INFO(path.string());
    std::ifstream in(path, std::ios::binary);
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    REQUIRE(file.size() > 8);
    REQUIRE(file.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
    std::vector<PngChunk> chunks;
    for (size_t at = 8; at + 12 <= file.size();) {
        const std::uint32_t length = pngBe32(file, at);
        chunks.push_back({file.substr(at + 4, 4), file.substr(at + 8, length)});
        at += 12 + length;
    }
    return chunks;
}
inline const PngChunk* findPngChunk(const std::vector<PngChunk>& chunks, const std::string& type) {
    for (const PngChunk& c : chunks)
        if (c.type == type) return &c;
    return nullptr;
}
// The PNG sRGB chunk is there: the picture says it is sRGB-encoded.
inline bool pngTaggedSrgb(const std::filesystem::path& path) {
    return findPngChunk(pngChunks(path), "sRGB") != nullptr;
}

// IEC 61966-2-1 (sRGB): linear light in [0, 1] to the encoded value in [0, 1], and back.
inline double srgbEncode(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
}
inline double srgbDecode(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}
// An 8-bit code back to linear light.
inline double srgbDecode8(std::uint8_t code) { return srgbDecode(code / 255.0); }
// How far the decoded nearest 8-bit code may lie from `linear`: half a step (0.5 / 255) times
// dL/dV there, 10 % added for the curve's bend within the step.
inline double srgbHalfStep8(double linear) {
    const double dL_dV =
        linear <= 0.0031308 ? 1 / 12.92 : 2.4 * linear / (1.055 * std::pow(linear, 1 / 2.4));
    return 1.1 * 0.5 / 255 * dL_dV;
}

// ------------------------------------------------------------------ false-colour pictures

// picture_io/falsecolor.cpp draws the legend's text and ticks in (235, 235, 235) on a (40, 40, 40) panel
// right of the map; anti-aliased glyph edges are greys in between. A text pixel is a grey at
// least half-way to the text colour (glyph coverage >= 1/2); the bar's viridis is never grey.
inline bool isPanel(const std::uint8_t* c) { return c[0] == 40 && c[1] == 40 && c[2] == 40; }
inline bool isText(const std::uint8_t* c) {
    return c[0] == c[1] && c[1] == c[2] && c[0] >= (40 + 235 + 1) / 2;
}

// The map's width: the first column whose top pixel is the panel.
inline int mapWidth(const Picture& p) {
    for (int x = 0; x < p.width; ++x)
        if (isPanel(p.at(x, 0))) return x;
    return p.width;
}

// The ink box of the unit above the legend bar: the topmost band of rows holding text pixels
// right of the map (empty when the legend has no text). Its height is the glyphs' height.
struct TextBand {
    int left = 0, top = 0, width = 0, height = 0;
};
inline TextBand unitText(const Picture& p) {
    const int x0 = mapWidth(p);
    auto rowHasText = [&](int y) {
        for (int x = x0; x < p.width; ++x)
            if (isText(p.at(x, y))) return true;
        return false;
    };
    int y = 0;
    while (y < p.height && !rowHasText(y)) ++y;
    const int top = y;
    int left = p.width, right = -1;
    for (; y < p.height && rowHasText(y); ++y)
        for (int x = x0; x < p.width; ++x)
            if (isText(p.at(x, y))) left = std::min(left, x), right = std::max(right, x);
    if (right < 0) return {};
    return {left, top, right - left + 1, y - top};
}
inline int unitTextWidth(const Picture& p) { return unitText(p).width; }

// What the legend strip (the columns right of the map) holds besides the panel: text pixels and
// other (the bar's colours, and the glyphs' faint edges).
struct LegendCensus {
    int text = 0, colour = 0;
};
inline LegendCensus legendCensus(const Picture& p) {
    LegendCensus n;
    for (int y = 0; y < p.height; ++y)
        for (int x = mapWidth(p); x < p.width; ++x) {
            const std::uint8_t* c = p.at(x, y);
            if (isText(c))
                ++n.text;
            else if (!isPanel(c))
                ++n.colour;
        }
    return n;
}

// True when colour c is within `tolerance` of (r, g, b) in every channel.
inline bool colourNear(const std::uint8_t* c, int r, int g, int b, int tolerance) {
    return std::abs(c[0] - r) <= tolerance && std::abs(c[1] - g) <= tolerance &&
           std::abs(c[2] - b) <= tolerance;
}

}  // namespace candela::test
