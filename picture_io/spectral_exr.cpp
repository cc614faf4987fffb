#include "picture_io/spectral_exr.h"

#include <ImfChannelList.h>
#include <ImfChromaticities.h>
#include <ImfChromaticitiesAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfInputPart.h>
#include <ImfMultiPartInputFile.h>
#include <ImfOutputFile.h>
#include <ImfPartType.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <ImfTestFile.h>
#include <ImfThreading.h>
#include <ImfTiledOutputFile.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <thread>

#include "picture_io/atomic_file.h"
#include "picture_io/image_primaries.h"
#include "spectral/constants.h"
#include "spectral/error.h"
#include "spectral/input_file.h"

namespace candela {
namespace {

// SI prefixes of the layout, longest first so "da" is tried before "d".
struct Prefix {
    const char* text;
    double factor;
};
constexpr Prefix kPrefixes[] = {
    {"da", 1e1},
    {"\xC2\xB5", 1e-6} /* µ micro sign */,
    {"\xCE\xBC", 1e-6} /* μ Greek mu */,
    {"Y", 1e24},
    {"Z", 1e21},
    {"E", 1e18},
    {"P", 1e15},
    {"T", 1e12},
    {"G", 1e9},
    {"M", 1e6},
    {"k", 1e3},
    {"h", 1e2},
    {"d", 1e-1},
    {"c", 1e-2},
    {"m", 1e-3},
    {"u", 1e-6},
    {"n", 1e-9},
    {"p", 1e-12},
    {"f", 1e-15},
    {"a", 1e-18},
    {"z", 1e-21},
    {"y", 1e-24},
};

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// "555,000000" / "555.0" / "1,5e2": digits with at most one separator and an optional exponent.
bool parseNumber(std::string text, double& value) {
    if (text.empty()) return false;
    bool seen_separator = false, seen_digit = false;
    std::size_t i = 0;
    for (; i < text.size(); ++i) {
        char& c = text[i];
        if (c >= '0' && c <= '9') {
            seen_digit = true;
        } else if ((c == ',' || c == '.') && !seen_separator) {
            seen_separator = true;
            c = '.';
        } else {
            break;
        }
    }
    if (!seen_digit) return false;
    if (i < text.size()) {
        if (text[i] != 'e' && text[i] != 'E') return false;
        std::size_t j = i + 1;
        if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
        if (j == text.size()) return false;
        for (; j < text.size(); ++j)
            if (text[j] < '0' || text[j] > '9') return false;
    }
    // from_chars is locale-independent, unlike strtod.
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

std::string kindName(SpectralKind k) {
    return k == SpectralKind::Emissive ? "emissive (S0)" : "reflective (T)";
}

Imf::Chromaticities rec709Chromaticities() {
    // ITU-R BT.709 primaries, D65 white (OpenEXR's default chromaticities), from the colour space
    // every Rec.709 test uses.
    const RgbColorSpace& r = rec709();
    auto v2 = [](const Chromaticity& c) {
        return Imath::V2f(static_cast<float>(c.x), static_cast<float>(c.y));
    };
    return Imf::Chromaticities(v2(r.red), v2(r.green), v2(r.blue), v2(r.white));
}

bool isRec709(const Imf::Chromaticities& c) {
    return isRec709Chromaticities(
        {c.red.x, c.red.y, c.green.x, c.green.y, c.blue.x, c.blue.y, c.white.x, c.white.y});
}

struct ChannelRef {
    std::string name;
    double lambda_nm;
};

Imf::Compression toImf(ExrCompression c) {
    switch (c) {
        case ExrCompression::None:
            return Imf::NO_COMPRESSION;
        case ExrCompression::Rle:
            return Imf::RLE_COMPRESSION;
        case ExrCompression::Zips:
            return Imf::ZIPS_COMPRESSION;
        case ExrCompression::Zip:
            return Imf::ZIP_COMPRESSION;
        case ExrCompression::Piz:
            return Imf::PIZ_COMPRESSION;
    }
    return Imf::ZIP_COMPRESSION;
}

int threadCount(int requested) {
    const int cores = static_cast<int>(std::thread::hardware_concurrency());
    return std::max(1, requested > 0 ? requested : cores);
}

// OpenEXR compresses the chunks of one writePixels/writeTiles call on its global thread pool;
// the pool is resized only when the count changes (resizing joins the old workers).
int useThreads(int requested) {
    const int n = threadCount(requested);
    if (Imf::globalThreadCount() != n) Imf::setGlobalThreadCount(n);
    return n;
}

// A few planes (`convert` outputs): small files matter more than speed, ZIP as before.
SpectralExrWriteOptions planesOptions() {
    SpectralExrWriteOptions o;
    o.compression = ExrCompression::Zip;
    return o;
}

void writeExr(const std::string& path, int width, int height, const SpectralImage* spectral,
              const std::vector<ImagePlane>& planes,
              const std::map<std::string, std::string>& attributes, bool chromaticities,
              const RgbColorSpace* rgb_space, const SpectralExrWriteOptions& options) {
    if (options.zip_level < 1 || options.zip_level > 9)
        throw IoError(path + ": zip level must be 1..9");
    if (options.tile_size < 0) throw IoError(path + ": tile size must not be negative");
    Imf::Header header(width, height);
    header.compression() = toImf(options.compression);
    header.zipCompressionLevel() = options.zip_level;
    if (options.tile_size > 0)
        header.setTileDescription(
            Imf::TileDescription(options.tile_size, options.tile_size, Imf::ONE_LEVEL));
    for (const auto& [key, value] : attributes) header.insert(key, Imf::StringAttribute(value));
    for (const auto& p : planes)
        if (!p.unit.empty()) header.insert(p.name + "Units", Imf::StringAttribute(p.unit));
    if (chromaticities) Imf::addChromaticities(header, rec709Chromaticities());
    if (rgb_space) {
        auto v = [](const Chromaticity& c) { return Imath::V2f(float(c.x), float(c.y)); };
        Imf::addChromaticities(
            header, Imf::Chromaticities(v(rgb_space->red), v(rgb_space->green), v(rgb_space->blue),
                                        v(rgb_space->white)));
    }

    Imf::FrameBuffer fb;
    const std::size_t row = static_cast<std::size_t>(width);
    if (spectral && spectral->binCount() > 0) {
        header.insert("spectralLayoutVersion", Imf::StringAttribute("1.0"));
        if (spectral->kind() == SpectralKind::Emissive)
            header.insert("emissiveUnits", Imf::StringAttribute("W.m^-2.sr^-1"));
        const std::size_t n = spectral->binCount();
        char* base = reinterpret_cast<char*>(const_cast<float*>(spectral->spectralData().data()));
        for (std::size_t b = 0; b < n; ++b) {
            const std::string name =
                spectralChannelName(spectral->kind(), spectral->bins().centre_nm[b]);
            header.channels().insert(name, Imf::Channel(Imf::FLOAT));
            fb.insert(name, Imf::Slice(Imf::FLOAT, base + b * sizeof(float), n * sizeof(float),
                                       n * row * sizeof(float)));
        }
    }
    for (const auto& p : planes) {
        if (p.values.size() != row * height)
            throw IoError(path + ": plane " + p.name + " has the wrong number of pixels");
        header.channels().insert(p.name, Imf::Channel(Imf::FLOAT));
        fb.insert(p.name, Imf::Slice(Imf::FLOAT,
                                     reinterpret_cast<char*>(const_cast<float*>(p.values.data())),
                                     sizeof(float), row * sizeof(float)));
    }

    // The slices above point into the image's own buffers: OpenEXR reads the pixels from there
    // chunk by chunk (16 scanlines for Zip), so writing holds no second copy of the image.
    AtomicFile out(path);
    try {
        const int threads = useThreads(options.threads);
        if (options.tile_size > 0) {
            Imf::TiledOutputFile file(out.tempPath().c_str(), header, threads);
            file.setFrameBuffer(fb);
            file.writeTiles(0, file.numXTiles() - 1, 0, file.numYTiles() - 1);
        } else {
            Imf::OutputFile file(out.tempPath().c_str(), header, threads);
            file.setFrameBuffer(fb);
            file.writePixels(height);
        }
    } catch (const std::exception& e) {
        throw IoError(path + ": cannot write OpenEXR file: " + e.what());
    }
    out.commit();
}

}  // namespace

std::string spectralChannelName(SpectralKind kind, double lambda_nm) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6f", lambda_nm);
    std::string value(buf);
    std::replace(value.begin(), value.end(), '.', ',');  // the layout's decimal separator
    return (kind == SpectralKind::Emissive ? "S0." : "T.") + value + "nm";
}

bool parseSpectralChannelName(const std::string& name, int& stokes, double& lambda_nm) {
    std::string rest;
    if (name.size() > 3 && name[0] == 'S' && name[1] >= '0' && name[1] <= '3' && name[2] == '.') {
        stokes = name[1] - '0';
        rest = name.substr(3);
    } else if (name.size() > 2 && name[0] == 'T' && name[1] == '.') {
        stokes = -1;
        rest = name.substr(2);
    } else {
        return false;
    }
    bool frequency = false;
    if (endsWith(rest, "Hz")) {
        frequency = true;
        rest.resize(rest.size() - 2);
    } else if (endsWith(rest, "m")) {
        rest.resize(rest.size() - 1);
    } else {
        return false;
    }
    // The prefix is optional ("S0.5,55e-7m").
    double factor = 1.0;
    for (const Prefix& p : kPrefixes) {
        const std::string text = p.text;
        double v;
        // Longest prefix first, and only where what is left is a number ("5dam" is 5 dam).
        if (endsWith(rest, text) && rest.size() > text.size() &&
            parseNumber(rest.substr(0, rest.size() - text.size()), v)) {
            factor = p.factor;
            rest.resize(rest.size() - text.size());
            break;
        }
    }
    double value = 0;
    if (!parseNumber(rest, value) || !(value > 0)) return false;
    const double quantity = value * factor;  // metres, or hertz
    lambda_nm = frequency ? kSpeedOfLight_m_s / quantity * 1e9 : quantity * 1e9;
    return std::isfinite(lambda_nm) && lambda_nm > 0;
}

namespace {

// The SI prefix at the start of a unit token ("mW" -> 1e-3, "W" -> 1): `unit` must follow it.
bool splitPrefix(const std::string& token, const std::string& unit, double& factor) {
    if (token == unit) {
        factor = 1.0;
        return true;
    }
    if (!endsWith(token, unit)) return false;
    const std::string prefix = token.substr(0, token.size() - unit.size());
    for (const Prefix& p : kPrefixes)
        if (prefix == p.text) {
            factor = p.factor;
            return true;
        }
    return false;
}

// Channels whose spectral values the layout does not hold in a plain S0 or T channel, and which
// we therefore neither read nor keep as extra planes: bispectral reradiation "T.<l>nm.<l>nm"
// (Fichet et al. section 3.3) and the Mueller-matrix layout "Mij.<l>nm" of early versions of
// the reference library except M00 (handled by the caller).
bool isSkippedSpectralChannel(const std::string& name) {
    int stokes;
    double nm;
    const auto dot = name.find('.', 2);
    if (name.starts_with("T.") && dot != std::string::npos &&
        parseSpectralChannelName(name.substr(0, dot), stokes, nm))
        return true;  // reradiation
    return name.size() > 4 && name[0] == 'M' && name[1] >= '0' && name[1] <= '3' &&
           name[2] >= '0' && name[2] <= '3' && name[3] == '.';
}

// A spectral channel: the layout's S0..S3 and T, or M00 (the reflective layer of the early
// Mueller layout), read as T.
bool parseAnySpectralChannel(const std::string& name, int& stokes, double& lambda_nm) {
    if (parseSpectralChannelName(name, stokes, lambda_nm)) return true;
    if (name.starts_with("M00.") &&
        parseSpectralChannelName("T." + name.substr(4), stokes, lambda_nm))
        return true;
    return false;
}

bool hasSpectralChannel(const Imf::Header& header) {
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
        int stokes;
        double nm;
        if (parseAnySpectralChannel(it.name(), stokes, nm) && stokes <= 0) return true;
    }
    return false;
}

}  // namespace

bool emissiveUnitsScale(const std::string& units_text, double& to_W_m2_sr_nm) {
    // The middle dot U+00B7 (UTF-8 C2 B7) as a separator. Copied char by char: GCC 12 warns
    // falsely (-Wrestrict) on std::string::replace here.
    std::string units;
    for (std::size_t k = 0; k < units_text.size(); ++k) {
        if (units_text[k] == '\xC2' && k + 1 < units_text.size() && units_text[k + 1] == '\xB7') {
            units.push_back('.');
            ++k;
        } else {
            units.push_back(units_text[k]);
        }
    }
    // Tokens separated by '.', '*', ' ' or '/' (a '/' negates the exponent of what follows):
    // "W.m^-2.sr^-1", "mW.m^-2.sr^-1.nm^-1", "W/m^2/sr/nm", "W.sr^-1.m^-2".
    double scale = 1.0;
    int watts = 0, steradians = 0, metres = 0;  // summed exponents
    std::size_t i = 0;
    bool divide = false;
    while (i < units.size()) {
        const char c = units[i];
        if (c == '.' || c == '*' || c == ' ') {
            ++i;
            continue;
        }
        if (c == '/') {
            divide = true;
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < units.size() && units[j] != '.' && units[j] != '*' && units[j] != ' ' &&
               units[j] != '/')
            ++j;
        std::string token = units.substr(i, j - i);
        i = j;
        int exponent = 1;
        if (const auto caret = token.find('^'); caret != std::string::npos) {
            const std::string e = token.substr(caret + 1);
            int v = 0;
            const auto r = std::from_chars(e.data(), e.data() + e.size(), v);
            if (r.ec != std::errc() || r.ptr != e.data() + e.size() || v == 0) return false;
            exponent = v;
            token.resize(caret);
        }
        if (divide) exponent = -exponent, divide = false;
        double f = 1.0;
        if (splitPrefix(token, "W", f)) {
            watts += exponent;
        } else if (token == "sr") {
            steradians += exponent;
        } else if (splitPrefix(token, "m", f)) {
            metres += exponent;
        } else {
            return false;
        }
        scale *= std::pow(f, exponent);
    }
    // W m^-2 sr^-1 (per nm implied, as the layout says), or with the per-wavelength m^-1 given.
    if (watts != 1 || steradians != -1) return false;
    // `scale` takes the file's value to SI base units. With the per-wavelength metre given
    // ("nm^-1" contributed 1e9 above), that is per metre of wavelength: 1e-9 makes it per nm.
    if (metres == -3) {
        scale *= 1e-9;  // W/m2/sr/m -> W/m2/sr/nm
    } else if (metres != -2) {
        return false;
    }
    to_W_m2_sr_nm = scale;
    return std::isfinite(scale) && scale > 0;
}

SpectralImage readSpectralExr(const std::string& path, const SpectralExrReadOptions& options) {
    requireInputFile(path, "file");
    bool tiled = false, deep = false, multipart = false;
    if (!Imf::isOpenExrFile(path.c_str(), tiled, deep, multipart))
        throw InputError(path + ": not an OpenEXR file");
    if (deep && !multipart) throw InputError(path + ": deep OpenEXR data is not a spectral image");

    try {
        // Any file, single- or multi-part, scanline or tiled, opens as parts; we read the first
        // flat part that has spectral channels (InputPart reads tiled parts as scanlines, the
        // full-resolution level of a mipmapped one).
        Imf::MultiPartInputFile parts(path.c_str());
        int part = -1;
        for (int i = 0; i < parts.parts() && part < 0; ++i) {
            const Imf::Header& h = parts.header(i);
            const bool deep_part = h.hasType() && Imf::isDeepData(h.type());
            if (!deep_part && hasSpectralChannel(h)) part = i;
        }
        if (part < 0)
            throw InputError(path +
                             ": no spectral channels (expected S0.<wavelength>nm or "
                             "T.<wavelength>nm, Fichet et al. 2021)" +
                             (parts.parts() > 1
                                  ? " in any of its " + std::to_string(parts.parts()) + " parts"
                                  : std::string()));
        Imf::InputPart file(parts, part);
        const Imf::Header& header = parts.header(part);
        const Imath::Box2i dw = header.dataWindow();
        const int width = dw.max.x - dw.min.x + 1;
        const int height = dw.max.y - dw.min.y + 1;

        // Sort the channels: S0 and T by wavelength (the file lists channels alphabetically, so
        // "S0.1000,0nm" comes before "S0.400,0nm"), the rest as extra planes.
        std::map<int, std::vector<ChannelRef>> layers;  // stokes (-1 = T) -> channels
        std::vector<std::string> extra;
        bool has_layout_t = false;
        for (auto it = header.channels().begin(); it != header.channels().end(); ++it)
            has_layout_t = has_layout_t || std::string(it.name()).starts_with("T.");
        for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
            int stokes;
            double lambda_nm;
            const std::string name = it.name();
            const bool m00 = name.starts_with("M00.");
            if (m00 && has_layout_t) continue;  // T wins over the old layout's M00
            if (parseAnySpectralChannel(name, stokes, lambda_nm)) {
                if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
                    throw InputError(path + ": spectral channel " + name + " is subsampled");
                layers[stokes].push_back({name, lambda_nm});
            } else if (isSkippedSpectralChannel(name)) {
                continue;
            } else if (it.channel().xSampling == 1 && it.channel().ySampling == 1) {
                extra.push_back(name);
            }
        }
        for (auto& [stokes, chans] : layers) {
            std::sort(chans.begin(), chans.end(), [](const ChannelRef& a, const ChannelRef& b) {
                return a.lambda_nm < b.lambda_nm;
            });
            for (std::size_t i = 1; i < chans.size(); ++i)
                if (std::abs(chans[i].lambda_nm - chans[i - 1].lambda_nm) < 1e-6)
                    throw InputError(path + ": channels " + chans[i - 1].name + " and " +
                                     chans[i].name + " give the same wavelength");
        }
        const bool has_s0 = layers.count(0) > 0, has_t = layers.count(-1) > 0;
        if (!has_s0 && !has_t)
            throw InputError(path +
                             ": no spectral channels (expected S0.<wavelength>nm or "
                             "T.<wavelength>nm, Fichet et al. 2021)");
        SpectralKind kind = has_s0 ? SpectralKind::Emissive : SpectralKind::Reflective;
        if (has_s0 && has_t) {
            const auto& s = layers[0];
            const auto& t = layers[-1];
            bool same = s.size() == t.size();
            for (std::size_t i = 0; same && i < s.size(); ++i)
                same = std::abs(s[i].lambda_nm - t[i].lambda_nm) < 1e-6;
            if (!same)
                throw InputError(path +
                                 ": inconsistent wavelengths: the emissive (S0) and reflective (T) "
                                 "channels sample different wavelengths");
            if (!options.choose)
                throw InputError(path +
                                 ": holds both emissive (S0) and reflective (T) channels; "
                                 "say which to use");
            kind = *options.choose;
        } else if (options.choose && *options.choose != kind) {
            throw InputError(path + ": has no " + kindName(*options.choose) + " channels, only " +
                             kindName(kind));
        }
        const auto& chans = layers[kind == SpectralKind::Emissive ? 0 : -1];
        // Emissive values in the unit of `emissiveUnits`, W.m^-2.sr^-1 (per nm) when absent, as
        // pbrt-v4 and the reference library write it; a prefixed unit ("mW.m^-2.sr^-1") is
        // rescaled into W, a unit we cannot read is an error rather than a silent factor.
        double to_W = 1.0;
        const auto* units_attr = header.findTypedAttribute<Imf::StringAttribute>("emissiveUnits");
        if (kind == SpectralKind::Emissive && units_attr &&
            !emissiveUnitsScale(units_attr->value(), to_W))
            throw InputError(path + ": emissiveUnits \"" + units_attr->value() +
                             "\" is not a spectral radiance unit we read (expected "
                             "W.m^-2.sr^-1, optionally with an SI prefix on W or nm^-1)");
        std::vector<double> centres;
        for (const auto& c : chans) centres.push_back(c.lambda_nm);
        SpectralImage image(width, height, SpectralBins::fromCentres(centres, path), kind);

        // Slices are addressed by absolute pixel coordinates: shift the base by the data window.
        const std::size_t n = chans.size();
        const std::ptrdiff_t origin = static_cast<std::ptrdiff_t>(dw.min.y) * width + dw.min.x;
        Imf::FrameBuffer fb;
        char* base = reinterpret_cast<char*>(image.spectralData().data() -
                                             origin * static_cast<std::ptrdiff_t>(n));
        for (std::size_t b = 0; b < n; ++b)
            fb.insert(chans[b].name, Imf::Slice(Imf::FLOAT, base + b * sizeof(float),
                                                n * sizeof(float), n * width * sizeof(float)));
        // Units of extra planes come from "<name>Units" strings (what we write).
        for (const auto& name : extra) {
            std::string unit;
            if (const auto* a = header.findTypedAttribute<Imf::StringAttribute>(name + "Units"))
                unit = a->value();
            image.addPlane(name, unit);
        }
        for (const auto& name : extra) {
            ImagePlane& plane = *image.findPlane(name);
            fb.insert(name,
                      Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(plane.values.data() - origin),
                                 sizeof(float), width * sizeof(float)));
        }
        file.setFrameBuffer(fb);
        file.readPixels(dw.min.y, dw.max.y);
        if (to_W != 1.0)
            for (float& v : image.spectralData()) v = static_cast<float>(v * to_W);

        for (auto it = header.begin(); it != header.end(); ++it)
            if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
                image.attributes()[it.name()] = s->value();
        if (kind == SpectralKind::Emissive) {
            // The values now are W.m^-2.sr^-1 per nm, whatever the file said.
            if (units_attr && units_attr->value() != "W.m^-2.sr^-1")
                image.attributes()["emissiveUnitsInFile"] = units_attr->value();
            image.attributes()["emissiveUnits"] = "W.m^-2.sr^-1";
        }
        if (Imf::hasChromaticities(header))
            image.rec709Chromaticities = isRec709(Imf::chromaticities(header));
        return image;
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        // Iex exceptions: a truncated or corrupt file (its content, hence InputError).
        throw InputError(path + ": cannot read OpenEXR file (truncated or corrupt?): " + e.what());
    }
}

const ImagePlane* ExrPlanes::find(const std::string& name) const {
    for (const auto& p : planes)
        if (p.name == name) return &p;
    return nullptr;
}

ExrPlanes readExrPlanes(const std::string& path) {
    requireInputFile(path, "file");
    if (!Imf::isOpenExrFile(path.c_str())) throw InputError(path + ": not an OpenEXR file");
    try {
        Imf::InputFile file(path.c_str());
        const Imf::Header& header = file.header();
        const Imath::Box2i dw = header.dataWindow();
        ExrPlanes out;
        out.width = dw.max.x - dw.min.x + 1;
        out.height = dw.max.y - dw.min.y + 1;
        const std::size_t count = static_cast<std::size_t>(out.width) * out.height;
        for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
            std::string unit;
            if (const auto* a = header.findTypedAttribute<Imf::StringAttribute>(
                    std::string(it.name()) + "Units"))
                unit = a->value();
            out.planes.push_back({it.name(), unit, std::vector<float>(count, 0.0f)});
        }
        const std::ptrdiff_t origin = static_cast<std::ptrdiff_t>(dw.min.y) * out.width + dw.min.x;
        Imf::FrameBuffer fb;
        for (auto& p : out.planes)
            fb.insert(p.name,
                      Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(p.values.data() - origin),
                                 sizeof(float), out.width * sizeof(float)));
        file.setFrameBuffer(fb);
        file.readPixels(dw.min.y, dw.max.y);
        for (auto it = header.begin(); it != header.end(); ++it)
            if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
                out.attributes[it.name()] = s->value();
        if (Imf::hasChromaticities(header)) {
            const Imf::Chromaticities& c = Imf::chromaticities(header);
            auto xy = [](const Imath::V2f& v) { return Chromaticity{v.x, v.y}; };
            out.chromaticities =
                std::array<Chromaticity, 4>{xy(c.red), xy(c.green), xy(c.blue), xy(c.white)};
        }
        return out;
    } catch (const std::exception& e) {
        throw InputError(path + ": cannot read OpenEXR file (truncated or corrupt?): " + e.what());
    }
}

const char* exrCompressionName(ExrCompression c) {
    switch (c) {
        case ExrCompression::None:
            return "none";
        case ExrCompression::Rle:
            return "rle";
        case ExrCompression::Zips:
            return "zips";
        case ExrCompression::Zip:
            return "zip";
        case ExrCompression::Piz:
            return "piz";
    }
    return "?";
}

uint64_t exrWriterBufferBytes(int width, std::size_t channels,
                              const SpectralExrWriteOptions& options) {
    uint64_t chunk_pixels = 0;
    if (options.tile_size > 0) {
        chunk_pixels = static_cast<uint64_t>(options.tile_size) * options.tile_size;
    } else {
        const uint64_t rows = options.compression == ExrCompression::Zip   ? 16
                              : options.compression == ExrCompression::Piz ? 32
                                                                           : 1;
        chunk_pixels = rows * static_cast<uint64_t>(std::max(width, 0));
    }
    const uint64_t chunks_in_flight = 2 * static_cast<uint64_t>(threadCount(options.threads));
    return chunks_in_flight * 3 * chunk_pixels * channels * sizeof(float);
}

void writeSpectralExr(const std::string& path, const SpectralImage& image,
                      const SpectralExrWriteOptions& options) {
    writeExr(path, image.width(), image.height(), &image, image.planes(), image.attributes(),
             image.rec709Chromaticities, nullptr, options);
}

void writePlanesExr(const std::string& path, int width, int height,
                    const std::vector<ImagePlane>& planes,
                    const std::map<std::string, std::string>& attributes,
                    bool rec709_chromaticities) {
    writeExr(path, width, height, nullptr, planes, attributes, rec709_chromaticities, nullptr,
             planesOptions());
}

void writePlanesExr(const std::string& path, int width, int height,
                    const std::vector<ImagePlane>& planes,
                    const std::map<std::string, std::string>& attributes,
                    const RgbColorSpace& rgb_space) {
    writeExr(path, width, height, nullptr, planes, attributes, false, &rgb_space, planesOptions());
}

}  // namespace candela
