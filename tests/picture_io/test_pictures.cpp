// Pictures through OpenImageIO: PNGs written by picture_io/png_writer.h (pixels exact, the sRGB tag
// and its companion chunks as the PNG specification lists them, atomic), images of any format read
// by picture_io/image_file.h (a PNG and an OpenEXR written here, so every value is known), and the
// false-colour legend's FreeType text (picture_io/falsecolor.h): present, as tall as the picture
// asks, and a clear error when the font file is missing.
#include <sys/resource.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/png_decode.h"  // the tests' PNG decoding (through picture_io/image_file.h) and legend finders
#include "picture_io/falsecolor.h"
#include "picture_io/image_file.h"
#include "picture_io/picture_text.h"
#include "picture_io/png_writer.h"
#include "picture_io/spectral_exr.h"
#include "spectral/error.h"
#include "support/environment_variable.h"
#include "support/scratch_dir.h"

using namespace candela;
namespace fs = std::filesystem;

namespace {

fs::path scratchDir() { return test::processScratchDir("candela-test-io-pictures"); }

Rgb8Image pattern(int width, int height) {
    Rgb8Image img{width, height,
                  std::vector<std::uint8_t>(static_cast<size_t>(width) * height * 3)};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c)
                img.rgb[(static_cast<size_t>(y) * width + x) * 3 + c] =
                    static_cast<std::uint8_t>((37 * x + 11 * y + 101 * c) % 256);
    return img;
}

}  // namespace

TEST_CASE("writePng: every 8-bit code read back, tagged sRGB with gAMA and cHRM", "[io]") {
    const fs::path dir = scratchDir() / "srgb";
    fs::create_directories(dir);
    const fs::path png = dir / "pattern.png";
    const Rgb8Image img = pattern(13, 7);
    writePng(png.string(), img);
    // The atomic write leaves the PNG and nothing else in the folder.
    CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);

    const ImageFile f = readImageFile(png.string());
    CHECK(f.width == 13);
    CHECK(f.height == 7);
    CHECK(f.format == "png");
    CHECK(f.sample_type == "uint8");
    CHECK(f.color_space == "sRGB");
    for (int y = 0; y < 7; ++y)
        for (int x = 0; x < 13; ++x)
            for (int c = 0; c < 3; ++c) {
                const int code = img.rgb[(static_cast<size_t>(y) * 13 + x) * 3 + c];
                CHECK(f.at(x, y)[c] == Approx(code / 255.0).margin(1e-6));
            }
    CHECK(f.at(12, 6)[3] == 1.0f);  // no alpha in the file: opaque

    const std::vector<test::PngChunk> chunks = test::pngChunks(png);
    REQUIRE(chunks.front().type == "IHDR");
    CHECK(test::pngBe32(chunks.front().data, 0) == 13);
    CHECK(test::pngBe32(chunks.front().data, 4) == 7);
    CHECK(int(chunks.front().data[8]) == 8);  // bit depth
    CHECK(int(chunks.front().data[9]) == 2);  // truecolour
    CHECK(chunks.back().type == "IEND");
    // PNG (W3C 2nd edition), the sRGB chunk: one byte, the rendering intent
    // (0..3); an encoder writing it should write gAMA 45455 (1/2.2) and, if cHRM, the sRGB
    // primaries and white point of IEC 61966-2-1 (x, y times 100000).
    const test::PngChunk* srgb = test::findPngChunk(chunks, "sRGB");
    REQUIRE(srgb);
    REQUIRE(srgb->data.size() == 1);
    CHECK(int(srgb->data[0]) <= 3);
    const test::PngChunk* gama = test::findPngChunk(chunks, "gAMA");
    REQUIRE(gama);
    CHECK(test::pngBe32(gama->data, 0) == 45455);
    const test::PngChunk* chrm = test::findPngChunk(chunks, "cHRM");
    REQUIRE(chrm);
    REQUIRE(chrm->data.size() == 32);
    const std::uint32_t chrm_expected[8] = {31270, 32900, 64000, 33000, 30000, 60000, 15000, 6000};
    for (int k = 0; k < 8; ++k) CHECK(test::pngBe32(chrm->data, 4 * k) == chrm_expected[k]);
    // ... and all of them before the image data (PNG section 5.6).
    const auto position = [&](const std::string& type) {
        for (size_t k = 0; k < chunks.size(); ++k)
            if (chunks[k].type == type) return k;
        return chunks.size();
    };
    CHECK(position("sRGB") < position("IDAT"));
    CHECK(position("gAMA") < position("IDAT"));

    // Untagged on request (a picture for a display that is not sRGB).
    const fs::path plain = dir / "plain.png";
    writePng(plain.string(), img, false);
    const std::vector<test::PngChunk> plain_chunks = test::pngChunks(plain);
    CHECK(test::findPngChunk(plain_chunks, "sRGB") == nullptr);
    CHECK(test::findPngChunk(plain_chunks, "gAMA") == nullptr);
    CHECK(test::findPngChunk(plain_chunks, "iCCP") == nullptr);
    // (OIIO still reads it as "sRGB", its assumption for untagged 8-bit PNGs: image_file.h.)
    fs::remove_all(dir);
}

TEST_CASE("writePng: a missing folder or a bad image is an IoError naming the file, no file",
          "[io]") {
    const fs::path missing = scratchDir() / "no-such-folder" / "x.png";
    try {
        writePng(missing.string(), pattern(2, 2));
        FAIL("no error");
    } catch (const IoError& e) {
        CHECK_THAT(e.what(), Catch::Contains("no-such-folder"));
    }
    CHECK_FALSE(fs::exists(missing));
    const fs::path dir = scratchDir() / "bad";
    fs::create_directories(dir);
    Rgb8Image short_image = pattern(4, 4);
    short_image.rgb.resize(10);
    CHECK_THROWS_AS(writePng((dir / "short.png").string(), short_image), IoError);
    CHECK(fs::is_empty(dir));
    fs::remove_all(dir);
}

namespace {

// A file size limit for this process (RLIMIT_FSIZE) with SIGXFSZ ignored, so that a write past
// it fails with EFBIG instead of killing the process; both restored however the scope ends.
class FileSizeLimit {
  public:
    explicit FileSizeLimit(rlim_t bytes) {
        ok_ = getrlimit(RLIMIT_FSIZE, &before_) == 0;
        previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit limited = before_;
        limited.rlim_cur = bytes;
        ok_ = ok_ && setrlimit(RLIMIT_FSIZE, &limited) == 0;
    }
    ~FileSizeLimit() {
        setrlimit(RLIMIT_FSIZE, &before_);
        std::signal(SIGXFSZ, previous_handler_);
    }
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;
    bool ok() const { return ok_; }

  private:
    rlimit before_{};
    void (*previous_handler_)(int) = SIG_DFL;
    bool ok_ = false;
};

}  // namespace

TEST_CASE("writePng: a write that fails partway names the file and the system's reason, no file",
          "[io]") {
    // A 4 KiB file size limit makes fwrite fail with EFBIG, as a full disk would with ENOSPC,
    // where libpng says only "Write Error". The image is 3 MiB of pseudo-random bytes (PNG cannot
    // compress them), more than any stdio buffer, so the failure comes while the rows are being
    // written, not at the final flush. Nothing is asserted while the limit holds: Catch2's own
    // output to a file would fail too.
    const fs::path dir = scratchDir() / "limited";
    fs::create_directories(dir);
    const fs::path path = dir / "big.png";
    Rgb8Image noise = pattern(1024, 1024);
    uint32_t state = 12345;
    for (std::uint8_t& byte : noise.rgb)
        byte = static_cast<std::uint8_t>((state = state * 1664525u + 1013904223u) >> 24);
    std::string message;
    bool limited = false;
    {
        const FileSizeLimit limit(4096);
        limited = limit.ok();
        try {
            if (limited) writePng(path.string(), noise);
        } catch (const IoError& e) {
            message = e.what();
        }
    }
    REQUIRE(limited);
    CHECK_THAT(message, Catch::Contains("big.png") && Catch::Contains("Write Error") &&
                            Catch::Contains(std::strerror(EFBIG)));
    CHECK(fs::is_empty(dir));
    fs::remove_all(dir);
}

TEST_CASE("readImageFile: an OpenEXR's R, G, B, A by name, a Y-only one as grey", "[io]") {
    const fs::path dir = scratchDir();
    const fs::path rgba = dir / "rgba.exr";
    // Floats no 8-bit file could hold: above 1, negative, tiny; alpha not 1.
    const std::vector<float> r = {3.5f, -0.25f, 1e-3f, 0.0f, 2.0f, 0.5f},
                             g = {0.125f, 7.0f, 0.0f, 1.0f, 0.75f, 1e-6f},
                             b = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f},
                             a = {0.5f, 1.0f, 0.0f, 0.25f, 1.0f, 1.0f};
    writePlanesExr(rgba.string(), 3, 2, {{"R", "", r}, {"G", "", g}, {"B", "", b}, {"A", "", a}});
    const ImageFile f = readImageFile(rgba.string());
    CHECK(f.format == "openexr");
    CHECK(f.sample_type == "float");
    CHECK(f.width == 3);
    CHECK(f.height == 2);
    for (int p = 0; p < 6; ++p) {
        INFO("pixel " << p);
        const float* v = f.at(p % 3, p / 3);
        CHECK(v[0] == r[p]);
        CHECK(v[1] == g[p]);
        CHECK(v[2] == b[p]);
        CHECK(v[3] == a[p]);
    }

    const fs::path grey = dir / "y.exr";
    writePlanesExr(grey.string(), 2, 1, {{"Y", "cd/m^2", {12.5f, 0.0625f}}});
    const ImageFile y = readImageFile(grey.string());
    for (int x = 0; x < 2; ++x) {
        const float expected = x == 0 ? 12.5f : 0.0625f;
        CHECK(y.at(x, 0)[0] == expected);
        CHECK(y.at(x, 0)[1] == expected);
        CHECK(y.at(x, 0)[2] == expected);
        CHECK(y.at(x, 0)[3] == 1.0f);
    }
    fs::remove(rgba);
    fs::remove(grey);
}

TEST_CASE("readImageFile bad input: missing, not an image, no colour channels", "[io]") {
    const fs::path dir = scratchDir();
    auto expectInputError = [](const fs::path& path, const std::string& what) {
        try {
            readImageFile(path.string());
            FAIL("no error for " << path);
        } catch (const InputError& e) {
            CHECK_THAT(e.what(), Catch::Contains(path.string()));
            CHECK_THAT(e.what(), Catch::Contains(what));
        }
    };
    expectInputError(dir / "never-written.png", "no such image file");
    const fs::path text = dir / "not-an-image.png";
    std::ofstream(text) << "these are not pixels\n";
    expectInputError(text, "not an image");
    // Two spectral planes and nothing to make RGB of: the message lists what the file has.
    const fs::path spectral = dir / "spectral.exr";
    writePlanesExr(spectral.string(), 1, 1, {{"S0.500nm", "", {1.0f}}, {"S0.600nm", "", {2.0f}}});
    expectInputError(spectral, "S0.500nm");
    fs::remove(text);
    fs::remove(spectral);
}

TEST_CASE("false-colour legend: FreeType text in proportion to the picture, five labels", "[io]") {
    const fs::path dir = scratchDir();
    FalseColorOptions o;
    o.unit = "cd/m2";
    o.max = 1000;  // log scale over 0.1 .. 1000: ticks at five decades
    int previous_glyph_px = 0;
    for (int height : {150, 600, 2400}) {
        INFO("map 16 x " << height);
        const std::vector<float> values(16 * static_cast<size_t>(height), 50.0f);
        const fs::path png = dir / ("legend_" + std::to_string(height) + ".png");
        writePng(png.string(), renderFalseColor(values, 16, height, o));
        const test::Picture p = test::readPng(png);
        CHECK(p.height == height);
        CHECK(test::mapWidth(p) == 16);
        CHECK(p.color_space == "sRGB");

        // The unit's glyphs: "cd/m2" runs from the ascenders of c, d down to the slash's tail.
        // At least 9 px tall on the smallest picture (the 5x7 bitmap font it replaces was 7),
        // and ~3 % of the picture's height on large ones, so it reads at any size.
        const test::TextBand unit = test::unitText(p);
        INFO("unit text " << unit.width << " x " << unit.height << " px");
        CHECK(unit.height >= std::max(9, static_cast<int>(0.025 * height)));
        CHECK(unit.height <= std::max(16, static_cast<int>(0.05 * height)));
        // Five glyphs, each a little over half an em wide and ~0.8 em tall.
        CHECK(unit.width > 2 * unit.height);
        CHECK(unit.width < 5 * unit.height);
        CHECK(unit.height > previous_glyph_px);
        previous_glyph_px = unit.height;

        // Right of the colour bar (the rightmost non-grey column), below the unit: one band of
        // text rows per tick label (0.1, 1, 10, 100, 1000).
        int bar_right = -1;
        for (int y = 0; y < p.height; ++y)
            for (int x = test::mapWidth(p); x < p.width; ++x) {
                const std::uint8_t* c = p.at(x, y);
                if (!(c[0] == c[1] && c[1] == c[2])) bar_right = std::max(bar_right, x);
            }
        REQUIRE(bar_right > test::mapWidth(p));
        int bands = 0;
        bool in_band = false;
        for (int y = unit.top + unit.height; y < p.height; ++y) {
            bool text = false;
            for (int x = bar_right + 1; x < p.width && !text; ++x) text = test::isText(p.at(x, y));
            if (text && !in_band) ++bands;
            in_band = text;
        }
        CHECK(bands == 5);
        fs::remove(png);
    }
}

TEST_CASE("legend text: UTF-8 units drawn as their own glyphs (µ, ²), not folded to ASCII",
          "[io]") {
    // OIIO 2.4.7's render_text drew U+00B5 as '5' and U+00B2 as '2' (picture_text.h). The micro
    // sign has a descender and the superscript two ends above the baseline; the digits they were
    // folded into stand on it. 48 px type in DejaVu Sans: descenders ~0.2 em, ² from ~0.36 em up.
    const TextFont font(legendFontPath(), 48);
    const TextBox micro = font.box("\u00B5"), five = font.box("5");
    const TextBox two_up = font.box("\u00B2"), two = font.box("2");
    INFO("µ " << micro.top << ".." << micro.bottom << ", 5 " << five.top << ".." << five.bottom
              << ", ² " << two_up.top << ".." << two_up.bottom << ", 2 " << two.top << ".."
              << two.bottom);
    CHECK(micro.bottom > 0.15 * 48);
    CHECK(five.bottom <= 2);
    CHECK(two_up.bottom < -0.25 * 48);
    CHECK(two.bottom >= 0);
    CHECK(two_up.height() < 0.7 * two.height());
    // The whole unit: as wide as its nine glyphs, and not the picture of "5mol/m2/s".
    Rgb8Image a{200, 80, std::vector<std::uint8_t>(200 * 80 * 3, 0)}, b = a;
    const std::uint8_t white[3] = {255, 255, 255};
    font.draw(a, 4, 60, "\u00B5mol/m\u00B2/s", white);
    font.draw(b, 4, 60, "5mol/m2/s", white);
    CHECK(a.rgb != b.rgb);
    // Malformed UTF-8 draws the replacement glyph, not nothing and not a crash.
    CHECK(font.box("\xB5").width() > 0);
    CHECK(font.box("").width() == 0);
}

TEST_CASE("false-colour legend: a missing font file is a clear error, not a crash", "[io]") {
    const std::vector<float> values(4, 1.0f);
    FalseColorOptions o;
    o.font_path = "/nonexistent/fonts/DejaVuSans.ttf";
    try {
        renderFalseColor(values, 2, 2, o);
        FAIL("no error");
    } catch (const IoError& e) {
        CHECK_THAT(e.what(), Catch::Contains("/nonexistent/fonts/DejaVuSans.ttf"));
        CHECK_THAT(e.what(), Catch::Contains("fonts-dejavu-core"));
    }
    // A font named by $CANDELA_FONT is the user's input: InputError naming it and the variable.
    o.font_path.clear();
    {
        const test::EnvironmentVariable font("CANDELA_FONT", "/nonexistent/chosen.ttf");
        try {
            renderFalseColor(values, 2, 2, o);
            FAIL("no error");
        } catch (const InputError& e) {
            CHECK_THAT(e.what(), Catch::Contains("/nonexistent/chosen.ttf"));
            CHECK_THAT(e.what(), Catch::Contains("$CANDELA_FONT"));
        }
    }
    // A file that is no font: FreeType refuses it, and the message says so.
    const fs::path not_a_font = scratchDir() / "not-a-font.ttf";
    std::ofstream(not_a_font) << "no glyphs here\n";
    {
        const test::EnvironmentVariable font("CANDELA_FONT", not_a_font.c_str());
        try {
            renderFalseColor(values, 2, 2, o);
            FAIL("no error");
        } catch (const InputError& e) {
            CHECK_THAT(e.what(), Catch::Contains(not_a_font.string()));
            CHECK_THAT(e.what(), Catch::Contains("FreeType"));
        }
    }
    fs::remove(not_a_font);
}
