// Text on 8-bit pictures (legends of false-colour and lux maps), drawn with FreeType from a
// TrueType font file: anti-aliased, hinted glyphs at any pixel size, UTF-8 text, pair kerning
// where the font has it. A font file rather than a system lookup, so a picture looks the same on
// every machine that has the file.
//
// Why FreeType and not OpenImageIO's ImageBufAlgo::render_text (which wraps FreeType too):
// Debian 12's OIIO 2.4.7 decodes UTF-8 wrongly, keeping only the low 6 bits of each non-ASCII
// code point (Strutil::utf8_to_unicode resets the code point at every byte; OpenImageIO issue
// #3933, fixed in later releases), so "µmol/m²/s" came out as "5mol/m2/s".
//
// Sizes: size_px is the font's nominal height (its em) in pixels; DejaVu Sans's digits are
// 0.73 em tall, its ascenders 0.76 em. Coordinates are pixels, x to the right, y down; a pen
// origin is on the baseline.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "picture_io/png_writer.h"

namespace candela {

// The font legends are drawn with: $CANDELA_FONT if set and not empty, else Debian's DejaVu Sans
// (/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf, package fonts-dejavu-core, installed by
// scripts/install-deps.sh). Not checked here; TextFont checks it.
std::string legendFontPath();

// An ink box relative to the pen's origin: left..right, top..bottom, exclusive ends; top < 0 is
// above the baseline. Empty text has an empty box.
struct TextBox {
    int left = 0, right = 0, top = 0, bottom = 0;
    int width() const { return right - left; }
    int height() const { return bottom - top; }
};

// One font file at one pixel size.
class TextFont {
  public:
    // A missing or unreadable font file is an error naming it: InputError when it came from
    // $CANDELA_FONT (as $OCIO's config, ocio_config.h), IoError naming the package to install
    // for the default.
    TextFont(const std::string& font_path, int size_px);
    ~TextFont();
    TextFont(const TextFont&) = delete;
    TextFont& operator=(const TextFont&) = delete;

    // The ink box of UTF-8 `text` (malformed bytes read as U+FFFD; code points the font lacks
    // draw its missing-glyph box).
    TextBox box(const std::string& text) const;
    // Draws `text` with its pen origin at (x, baseline_y), blending `rgb` over the picture by
    // the glyphs' coverage (in the picture's encoded values); what falls outside is clipped.
    void draw(Rgb8Image& picture, int x, int baseline_y, const std::string& text,
              const std::uint8_t rgb[3]) const;

  private:
    struct Face;
    std::unique_ptr<Face> face_;
};

}  // namespace candela
