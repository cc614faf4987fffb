#include "picture_io/png_writer.h"

#include <png.h>

#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>

#include "picture_io/atomic_file.h"
#include "spectral/error.h"

namespace candela {
namespace {

// libpng's error callback must not return: it keeps the message and jumps back to the setjmp in
// writePngFile (no C++ object lives between the two). Writes go through writeBytes, which keeps
// the reason of a failed fwrite (a full disk, a file size limit: libpng's own message is just
// "Write Error") for the message.
struct PngErrorMessage {
    char text[256] = "";
    int write_errno = 0;  // of the fwrite that failed, else 0
};
[[noreturn]] void keepPngError(png_structp png, png_const_charp message) {
    auto* m = static_cast<PngErrorMessage*>(png_get_error_ptr(png));
    std::snprintf(m->text, sizeof m->text, "%s%s%s", message ? message : "libpng error",
                  m->write_errno ? ": " : "", m->write_errno ? std::strerror(m->write_errno) : "");
    png_longjmp(png, 1);
}
void ignorePngWarning(png_structp, png_const_charp) {}
void writeBytes(png_structp png, png_bytep data, png_size_t length) {
    errno = 0;
    if (std::fwrite(data, 1, length, static_cast<std::FILE*>(png_get_io_ptr(png))) != length) {
        static_cast<PngErrorMessage*>(png_get_error_ptr(png))->write_errno = errno ? errno : EIO;
        png_error(png, "Write Error");
    }
}
// writePng flushes and checks the file itself after the last row.
void flushBytes(png_structp) {}

// Writes the whole PNG to `file`; false with *error set if libpng fails.
bool writePngFile(std::FILE* file, const Rgb8Image& image, bool srgb_chunk,
                  PngErrorMessage* error) {
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, error, keepPngError, ignorePngWarning);
    if (!png) {
        std::snprintf(error->text, sizeof error->text, "out of memory");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info) {
        std::snprintf(error->text, sizeof error->text, "out of memory");
        png_destroy_write_struct(&png, nullptr);
        return false;
    }
    // setjmp alone in the condition (C11 7.13.1.1 allows no other use of its value).
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_set_write_fn(png, file, writeBytes, flushBytes);
    png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // The sRGB chunk (absolute colorimetric) with the gAMA (45455) and cHRM (Rec. 709, D65)
    // values PNG's specification gives for it, all before the image data.
    if (srgb_chunk) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
    png_write_info(png, info);
    const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 3;
    for (int y = 0; y < image.height; ++y)
        png_write_row(png, image.rgb.data() + static_cast<std::size_t>(y) * row_bytes);
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

std::uint8_t quantise8(float v) {
    if (!(v > 0.0f)) return 0;  // also NaN
    if (v >= 1.0f) return 255;
    return static_cast<std::uint8_t>(std::lround(v * 255.0f));
}

void writePng(const std::string& path, const Rgb8Image& image, bool srgb_chunk) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
        throw IoError(path + ": PNG image has inconsistent dimensions");

    AtomicFile out(path);
    std::FILE* file = std::fopen(out.tempPath().c_str(), "wb");
    if (!file)
        throw IoError(path + ": cannot write PNG file: " + std::string(std::strerror(errno)));
    PngErrorMessage error;
    const bool written = writePngFile(file, image, srgb_chunk, &error);
    const bool flushed = std::fflush(file) == 0 && !std::ferror(file);
    const int flush_errno = errno;
    const bool closed = std::fclose(file) == 0;
    const int close_errno = errno;
    if (!written) throw IoError(path + ": cannot write PNG file: " + error.text);
    if (!flushed || !closed)
        throw IoError(path + ": cannot write PNG file: " +
                      std::string(std::strerror(!flushed ? flush_errno : close_errno)));
    out.commit();
}

}  // namespace candela
