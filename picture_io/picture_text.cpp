#include "picture_io/picture_text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <filesystem>

#include "spectral/error.h"

namespace candela {
namespace {

constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

bool fromEnvironment(const std::string& font_path) {
    const char* env = std::getenv("CANDELA_FONT");
    return env && *env && font_path == env;
}

// FreeType reports a missing file as a bare error code; check it first so the message says what
// to do.
void requireFont(const std::string& font_path) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(font_path, ec)) return;
    if (fromEnvironment(font_path))
        throw InputError(font_path + " ($CANDELA_FONT): no such font file for picture legends");
    throw IoError("font file " + font_path +
                  " for picture legends not found: install Debian's fonts-dejavu-core "
                  "(scripts/install-deps.sh) or set CANDELA_FONT to a TrueType font file");
}

[[noreturn]] void unreadableFont(const std::string& font_path, FT_Error error) {
    const char* why = FT_Error_String(error);  // null unless FreeType was built with the strings
    const std::string message = font_path + (fromEnvironment(font_path) ? " ($CANDELA_FONT)" : "") +
                                ": FreeType cannot draw text with this font (" +
                                (why ? why : "FreeType error " + std::to_string(error)) + ")";
    if (fromEnvironment(font_path)) throw InputError(message);
    throw IoError(message);
}

// The code points of UTF-8 text (units such as "µmol/m²/s"); a malformed byte becomes U+FFFD.
std::u32string codePoints(const std::string& text) {
    std::u32string out;
    std::size_t i = 0;
    while (i < text.size()) {
        const auto b = static_cast<unsigned char>(text[i]);
        int extra = -1;  // continuation bytes after the lead byte
        char32_t c = 0;
        if (b < 0x80)
            extra = 0, c = b;
        else if ((b & 0xE0) == 0xC0)
            extra = 1, c = b & 0x1F;
        else if ((b & 0xF0) == 0xE0)
            extra = 2, c = b & 0x0F;
        else if ((b & 0xF8) == 0xF0)
            extra = 3, c = b & 0x07;
        bool ok = extra >= 0 && i + extra < text.size();
        for (int k = 1; ok && k <= extra; ++k) {
            const auto cont = static_cast<unsigned char>(text[i + k]);
            ok = (cont & 0xC0) == 0x80;
            c = (c << 6) | (cont & 0x3F);
        }
        out.push_back(ok ? c : U'\uFFFD');
        i += ok ? extra + 1 : 1;
    }
    return out;
}

}  // namespace

struct TextFont::Face {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    ~Face() {
        if (face) FT_Done_Face(face);
        if (library) FT_Done_FreeType(library);
    }

    // Lays out `text` from the pen origin and hands each rendered glyph to
    // visit(bitmap, left, top): its top-left pixel relative to the origin.
    template <class Visit>
    void layout(const std::string& text, Visit&& visit) const {
        FT_Pos pen_x = 0;  // 26.6 fixed point, 1/64 px
        FT_UInt previous = 0;
        for (char32_t c : codePoints(text)) {
            const FT_UInt glyph = FT_Get_Char_Index(face, c);  // 0: the missing-glyph box
            if (FT_HAS_KERNING(face) && previous && glyph) {
                FT_Vector kern;
                if (FT_Get_Kerning(face, previous, glyph, FT_KERNING_DEFAULT, &kern) == 0)
                    pen_x += kern.x;
            }
            if (FT_Load_Glyph(face, glyph, FT_LOAD_RENDER) != 0) continue;  // leave a gap
            const FT_GlyphSlot slot = face->glyph;
            visit(slot->bitmap, static_cast<int>((pen_x + 32) >> 6) + slot->bitmap_left,
                  -slot->bitmap_top);
            pen_x += slot->advance.x;
            previous = glyph;
        }
    }
};

std::string legendFontPath() {
    if (const char* env = std::getenv("CANDELA_FONT"); env && *env) return env;
    return kDefaultFont;
}

TextFont::TextFont(const std::string& font_path, int size_px) : face_(std::make_unique<Face>()) {
    requireFont(font_path);
    if (const FT_Error e = FT_Init_FreeType(&face_->library))
        throw IoError("FreeType cannot start (FreeType error " + std::to_string(e) + ")");
    if (const FT_Error e = FT_New_Face(face_->library, font_path.c_str(), 0, &face_->face))
        unreadableFont(font_path, e);
    if (const FT_Error e = FT_Set_Pixel_Sizes(face_->face, 0, static_cast<FT_UInt>(size_px)))
        unreadableFont(font_path, e);
}

TextFont::~TextFont() = default;

TextBox TextFont::box(const std::string& text) const {
    TextBox b{INT_MAX, INT_MIN, INT_MAX, INT_MIN};
    face_->layout(text, [&](const FT_Bitmap& bitmap, int left, int top) {
        if (bitmap.width == 0 || bitmap.rows == 0) return;  // a space
        b.left = std::min(b.left, left), b.top = std::min(b.top, top);
        b.right = std::max(b.right, left + static_cast<int>(bitmap.width));
        b.bottom = std::max(b.bottom, top + static_cast<int>(bitmap.rows));
    });
    return b.left > b.right ? TextBox{} : b;
}

void TextFont::draw(Rgb8Image& picture, int x, int baseline_y, const std::string& text,
                    const std::uint8_t rgb[3]) const {
    face_->layout(text, [&](const FT_Bitmap& bitmap, int left, int top) {
        for (int r = 0; r < static_cast<int>(bitmap.rows); ++r) {
            const int py = baseline_y + top + r;
            if (py < 0 || py >= picture.height) continue;
            const unsigned char* row =
                bitmap.buffer + static_cast<std::ptrdiff_t>(r) * bitmap.pitch;
            for (int k = 0; k < static_cast<int>(bitmap.width); ++k) {
                const int px = x + left + k;
                if (px < 0 || px >= picture.width) continue;
                // Coverage 0..255: 8-bit grey (anti-aliased) or 1 bit a pixel (a bitmap font).
                const int coverage = bitmap.pixel_mode == FT_PIXEL_MODE_MONO
                                         ? ((row[k >> 3] >> (7 - (k & 7))) & 1) * 255
                                         : row[k] * 255 / std::max(1, bitmap.num_grays - 1);
                if (coverage == 0) continue;
                std::uint8_t* p =
                    &picture.rgb[(static_cast<std::size_t>(py) * picture.width + px) * 3];
                for (int c = 0; c < 3; ++c)
                    p[c] = static_cast<std::uint8_t>(
                        (p[c] * (255 - coverage) + rgb[c] * coverage + 127) / 255);
            }
        }
    });
}

}  // namespace candela
