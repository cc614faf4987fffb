// Spectral OpenEXR files in the layout of Fichet, Pacanowski and Wilkie, "An OpenEXR Layout for
// Spectral Images", JCGT 10(3), 2021 (https://jcgt.org/published/0010/03/01/). The only code
// that includes OpenEXR headers.
//
// Channel names:  <layer>.<value><prefix><unit>
//   layer   S0 (emissive, Stokes component 0 = radiance; S1..S3 polarisation) or T (reflective)
//   value   a decimal number, ',' as the decimal separator (we also accept '.'), optional exponent
//   prefix  an SI prefix: Y Z E P T G M k h da d c m u n p f a z y (we also accept UTF-8 µ / μ)
//   unit    m (a wavelength) or Hz (a frequency, lambda = c / f)
// e.g. S0.555,000000nm (what we write: six decimals), S0.374,688nm (pbrt-v4), T.0,5um, S0.540THz.
// Emissive values are spectral radiance in the unit of the `emissiveUnits` header string
// ("W.m^-2.sr^-1", per nm of wavelength); reflective values are dimensionless.
//
// Writer: one part, scanlines (or tiles), 32-bit float, uncompressed unless
// SpectralExrWriteOptions asks for a lossless compression, written by OpenEXR's thread pool
// straight from the image's own buffers (no copy of the image is made): the spectral channels at
// the bin centres, every extra plane of the image, `spectralLayoutVersion` = "1.0", `emissiveUnits`
// (for emissive images), "<plane>Units" for each plane with a unit, the image's string attributes,
// and `chromaticities` (Rec.709, D65) when the image says its R, G, B are Rec.709. The file is
// written to a temporary in the same folder and renamed into place (atomic_file.h).
//
// Reader: the spectral channels (half, float or uint pixels) plus every other channel as an
// extra plane. What other writers put in files is handled as follows:
//  - channels sorted by wavelength, not by name (EXR lists them alphabetically); any spacing;
//  - S1..S3 (polarisation), bispectral reradiation "T.<l>nm.<l>nm" and the Mueller channels
//    M01..M33 of early reference-library versions are skipped; that layout's M00 reads as T
//    when the file has no T channels;
//  - `emissiveUnits` absent (pbrt-v4 may omit it) means W.m^-2.sr^-1 per nm; a prefixed unit
//    is rescaled into W (emissiveUnitsScale) and the image's attribute then says
//    "W.m^-2.sr^-1", the file's original in "emissiveUnitsInFile";
//  - scanline or tiled (the full-resolution level), half/float/uint, any data window (the image
//    is the data window); multi-part files: the first flat part with S0 or T channels.
// Errors are InputError naming the file: not an OpenEXR file or truncated, deep data, no
// spectral channels, a wavelength given twice in a layer, both S0 and T with different
// wavelengths, both with the same wavelengths and no `choose`, an emissiveUnits we cannot read.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "picture_io/spectral_image.h"
#include "spectral/rgb_colorspace.h"

namespace candela {

// The channel name for a bin centre: "S0.555,000000nm" (emissive) or "T.555,000000nm".
std::string spectralChannelName(SpectralKind kind, double lambda_nm);

// Parses one channel name. Returns false for a channel that is not spectral; otherwise sets the
// Stokes component (0..3, or -1 for T) and the wavelength in nm.
bool parseSpectralChannelName(const std::string& name, int& stokes, double& lambda_nm);

// The factor taking values in an `emissiveUnits` unit to W/m2/sr/nm: "W.m^-2.sr^-1" (per nm
// implied, the layout's default) -> 1, "mW.m^-2.sr^-1" -> 1e-3, "W.m^-2.sr^-1.nm^-1" -> 1,
// "W.m^-2.sr^-1.m^-1" -> 1e-9, "W/m^2/sr/nm" -> 1. False for anything else.
bool emissiveUnitsScale(const std::string& units, double& to_W_m2_sr_nm);

struct SpectralExrReadOptions {
    // Which layer to read when a file holds both emissive (S0) and reflective (T) channels.
    std::optional<SpectralKind> choose;
};

SpectralImage readSpectralExr(const std::string& path, const SpectralExrReadOptions& options = {});

// OpenEXR's lossless compressions (a spectral file must round-trip bit-exactly, so the lossy
// PXR24, B44 and DWA are not offered). Zip and Zips are zlib over 16 scanlines or one scanline;
// Piz is a wavelet transform plus Huffman coding; Rle is run-length coding.
enum class ExrCompression { None, Rle, Zips, Zip, Piz };
const char* exrCompressionName(ExrCompression c);  // "none", "rle", "zips", "zip", "piz"

// How writeSpectralExr writes. The default, uncompressed scanlines copied out by one thread per
// core, is what bench/bench_exr_write.cpp measured as the best trade: a 16-spp render's bins are
// noisy down to the low mantissa bits, and on a 1920x1080 render of 470 one-nm bins (3.97 GB of
// floats, data/scenes/cornell.json) None took 6-13 s on two cores, Rle 8-22 s for a file 1%
// smaller, Piz 21-71 s for 14% smaller, Zip and Zips 110-220 s for 4% smaller. At 10 nm bins
// the ratios are alike (Zip 4% smaller, 40 times the CPU time of None).
struct SpectralExrWriteOptions {
    ExrCompression compression = ExrCompression::None;
    // zlib level for Zip and Zips, 1 (fastest) .. 9 (smallest); 4 is OpenEXR's default.
    int zip_level = 4;
    // Threads OpenEXR copies and compresses chunks with (its global pool,
    // Imf::setGlobalThreadCount); 0 means one per hardware thread.
    int threads = 0;
    // 0: scanlines. Otherwise square tiles of this many pixels a side (one level).
    int tile_size = 0;
};

// What the writer holds besides the image while it writes `channels` float channels of rows
// `width` pixels wide: 2 chunks in flight per thread (OpenEXR's line or tile buffers), each
// with its uncompressed data, the compressed data and the compressor's scratch, about 3 times
// the chunk (chunk: 1 scanline for None, Rle and Zips, 16 for Zip, 32 for Piz, or one tile).
uint64_t exrWriterBufferBytes(int width, std::size_t channels,
                              const SpectralExrWriteOptions& options = {});

// Throws IoError when the file cannot be written (the temporary is removed).
void writeSpectralExr(const std::string& path, const SpectralImage& image,
                      const SpectralExrWriteOptions& options = {});

// A plain float EXR of named planes (no spectral channels), e.g. `convert --to luminance`.
// Each plane's unit goes to "<plane>Units"; `attributes` are added as header strings.
void writePlanesExr(const std::string& path, int width, int height,
                    const std::vector<ImagePlane>& planes,
                    const std::map<std::string, std::string>& attributes = {},
                    bool rec709_chromaticities = false);
// The same, with the `chromaticities` attribute of an RGB space's primaries and white (so generic
// readers know what R, G, B mean: ACEScg, Rec.2020, ...).
void writePlanesExr(const std::string& path, int width, int height,
                    const std::vector<ImagePlane>& planes,
                    const std::map<std::string, std::string>& attributes,
                    const RgbColorSpace& rgb_space);

// Every channel of any scanline or tiled EXR as float planes (units from "<name>Units"), with
// its string attributes: for reading back what writePlanesExr wrote. InputError as above.
struct ExrPlanes {
    int width = 0, height = 0;
    std::vector<ImagePlane> planes;
    std::map<std::string, std::string> attributes;
    // The `chromaticities` attribute if present: red, green, blue, white xy.
    std::optional<std::array<Chromaticity, 4>> chromaticities;
    const ImagePlane* find(const std::string& name) const;
};
ExrPlanes readExrPlanes(const std::string& path);

}  // namespace candela
