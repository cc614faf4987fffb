#include "scene_io/image_texture.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "picture_io/image_file.h"
#include "picture_io/image_primaries.h"
#include "picture_io/image_pyramid.h"
#include "spectral/color_encoding.h"
#include "spectral/error.h"
#include "spectral/rgb_to_spectrum.h"

namespace candela {
namespace {

thread_local ImageTextureStats t_stats;

struct Coefficients {
    float c0, c1, c2;  // the sigmoid's quadratic in t (rgb_to_spectrum.h); c2 may be +-inf
};

// One MIP level: w x h texels of sigmoid coefficients, rows from the top.
struct Level {
    int w = 0, h = 0;
    std::vector<Coefficients> texels;
    const Coefficients& texel(int x, int y) const { return texels[static_cast<size_t>(y) * w + x]; }
};

// A texel and its filter weight.
struct Tap {
    const Coefficients* c;
    float weight;
};
constexpr int kMaxTaps = 8;  // trilinear: 4 texels in each of 2 levels

class ImageTexture final : public SpectrumTexture {
  public:
    ImageTexture(std::vector<Level> levels, TextureFilter filter)
        : levels_(std::move(levels)), filter_(filter) {}

    SampledSpectrum evaluate(const ShadingPoint& at, const SampledWavelengths& wl) const override {
        Tap taps[kMaxTaps];
        const int n_taps = gather(at, taps);
        // S(c0 t^2 + c1 t + c2) at t = (lambda - 595) / 235 for each tap x N wavelengths, laid out
        // flat and branch-free so they vectorise. The argument is held to |x| <= 1e18 (x^2 stays
        // finite in float), where S is 0 or 1 to float precision: the constant spectra 0 and 1
        // (c2 = -+inf from the fit, stored as -+1e18) come out exact.
        constexpr int N = SampledSpectrum::N;
        float t[N];
        for (int i = 0; i < N; ++i)
            t[i] = static_cast<float>((wl.lambda_nm(i) - kSigmoidCentre_nm) / kSigmoidHalfWidth_nm);
        SampledSpectrum out(0.0f);
        for (int k = 0; k < n_taps; ++k) {
            const Coefficients& c = *taps[k].c;
            for (int i = 0; i < N; ++i) {
                const float arg = std::clamp((c.c0 * t[i] + c.c1) * t[i] + c.c2, -1e18f, 1e18f);
                out[i] += taps[k].weight * (0.5f + arg / (2.0f * std::sqrt(1.0f + arg * arg)));
            }
        }
        return out;
    }

    double evaluate(const ShadingPoint& at, double lambda_nm) const override {
        Tap taps[kMaxTaps];
        const int n_taps = gather(at, taps);
        double r = 0;
        for (int k = 0; k < n_taps; ++k)
            r += taps[k].weight *
                 sigmoidReflectance({taps[k].c->c0, taps[k].c->c1, taps[k].c->c2}, lambda_nm);
        return r;
    }

    bool isConstantInWavelength() const override { return false; }

  private:
    // The MIP level lambda for a footprint of uv_width (see the header), in [0, levels - 1].
    double level(double uv_width) const {
        if (filter_ == TextureFilter::Bilinear || !(uv_width > 0)) return 0.0;
        const double texels = uv_width * std::max(levels_[0].w, levels_[0].h);
        const double top = static_cast<double>(levels_.size() - 1);
        return std::isfinite(texels) ? std::clamp(std::log2(texels), 0.0, top) : top;
    }

    // The texels and weights of the lookup at `at`; returns how many (4 or 8).
    int gather(const ShadingPoint& at, Tap* taps) const {
        const double lambda = level(at.uv_width);
        const int l0 = static_cast<int>(std::floor(lambda));
        const float f = static_cast<float>(lambda - l0);
        if (f == 0 || l0 + 1 >= static_cast<int>(levels_.size())) {
            bilinear(levels_[l0], at, 1.0f, taps);
            return 4;
        }
        bilinear(levels_[l0], at, 1 - f, taps);
        bilinear(levels_[l0 + 1], at, f, taps + 4);
        return 8;
    }

    // The four texels of `level` around (u, v) (repeating), with their bilinear weights times
    // `scale`.
    static void bilinear(const Level& level, const ShadingPoint& at, float scale, Tap* taps) {
        const double fx = at.u * level.w - 0.5;
        const double fy = (1.0 - at.v) * level.h - 0.5;  // rows from the top, v upward
        const double x0 = std::floor(fx), y0 = std::floor(fy);
        const float wx = static_cast<float>(fx - x0), wy = static_cast<float>(fy - y0);
        auto wrap = [](double i, int n) {
            // i - n floor(i / n), exact for the integers i of any texture size.
            const double m = i - n * std::floor(i / n);
            const int k = static_cast<int>(m);
            return k >= n ? k - n : k;
        };
        const int xa = wrap(x0, level.w), xb = wrap(x0 + 1, level.w);
        const int ya = wrap(y0, level.h), yb = wrap(y0 + 1, level.h);
        taps[0] = {&level.texel(xa, ya), scale * (1 - wx) * (1 - wy)};
        taps[1] = {&level.texel(xb, ya), scale * wx * (1 - wy)};
        taps[2] = {&level.texel(xa, yb), scale * (1 - wx) * wy};
        taps[3] = {&level.texel(xb, yb), scale * wx * wy};
    }

    std::vector<Level> levels_;
    TextureFilter filter_;
};

struct RgbKey {
    float r, g, b;
};

// The distinct colours of a texture, each numbered once: open addressing with linear probing at a
// load of at most 1/2, each slot holding its colour and number, so a lookup touches one cache
// line (std::unordered_map chases a node per lookup: a third of a photograph's load time went
// there). Colours compare by their bits (-0 is made +0 first).
class DistinctColours {
  public:
    DistinctColours() : slots_(1u << 16), mask_(slots_.size() - 1) {}

    uint32_t numberOf(RgbKey key) {
        key.r += 0.0f, key.g += 0.0f, key.b += 0.0f;  // -0 -> +0
        for (size_t i = hash(key) & mask_;; i = (i + 1) & mask_) {
            Slot& slot = slots_[i];
            if (slot.number == kEmpty) {
                slot = {key, static_cast<uint32_t>(colours.size())};
                colours.push_back(key);
                if (2 * colours.size() > slots_.size()) grow();
                return static_cast<uint32_t>(colours.size() - 1);
            }
            if (std::memcmp(&slot.key, &key, sizeof key) == 0) return slot.number;
        }
    }

    std::vector<RgbKey> colours;  // in order of first appearance

  private:
    static constexpr uint32_t kEmpty = 0xFFFFFFFFu;
    struct Slot {
        RgbKey key{};
        uint32_t number = kEmpty;
    };
    // The three floats' bits through the splitmix64 finaliser: neighbouring colours (a
    // photograph's texels differ in a few low mantissa bits) spread over all slots.
    static uint64_t mix(uint64_t z) {
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    static uint64_t hash(const RgbKey& k) {
        uint32_t a, b, c;
        std::memcpy(&a, &k.r, 4), std::memcpy(&b, &k.g, 4), std::memcpy(&c, &k.b, 4);
        return mix(mix((static_cast<uint64_t>(a) << 32) | b) ^ c);
    }
    void grow() {
        std::vector<Slot> old(slots_.size() * 2);
        old.swap(slots_);
        mask_ = slots_.size() - 1;
        for (const Slot& slot : old) {
            if (slot.number == kEmpty) continue;
            size_t i = hash(slot.key) & mask_;
            while (slots_[i].number != kEmpty) i = (i + 1) & mask_;
            slots_[i] = slot;
        }
    }
    std::vector<Slot> slots_;
    size_t mask_;
};

SpectrumTextureRef textureFromImage(const ImageFile& image, const std::string& path,
                                    TextureEncoding encoding, const std::array<double, 3>& factor,
                                    TextureFilter filter) {
    if (image.width <= 0 || image.height <= 0) throw InputError(path + ": texture has no pixels");
    if (encoding == TextureEncoding::Auto)
        encoding = image.sample_type == "half" || image.sample_type == "float"
                       ? TextureEncoding::Linear
                       : TextureEncoding::Srgb;
    // The file's primaries, when they are not Rec.709's (image_primaries.h).
    const std::optional<ImagePrimaries> primaries = imagePrimaries(image, path);
    // Linear RGB per texel, checked.
    RgbLevel finest;
    finest.width = image.width, finest.height = image.height;
    finest.rgb.resize(static_cast<size_t>(image.width) * image.height * 3);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const float* px = image.at(x, y);
            Vec3d lin;
            for (int k = 0; k < 3; ++k) {
                const double code = px[k];
                lin[k] = encoding == TextureEncoding::Srgb
                             ? transferToLinear(TransferFunction::Srgb, code)
                             : code;
            }
            // The file's linear RGB -> linear Rec.709, before the factor (a glTF or MTL colour,
            // given in Rec.709).
            if (primaries) lin = primaries->to_rec709 * lin;
            for (int k = 0; k < 3; ++k) {
                double rgb = lin[k] * factor[k];
                // 8-bit sRGB 255 decodes to 1 within rounding; keep such values, reject the rest.
                if (rgb > 1 && rgb < 1 + 1e-6) rgb = 1;
                if (!(rgb >= 0 && rgb <= 1)) {
                    std::ostringstream s;
                    s << path << ": texel (" << x << ", " << y << ") from the top left has linear "
                      << (primaries ? "Rec.709 " : "") << "RGB channel "
                      << "RGB"[k] << " = " << rgb;
                    if (primaries)
                        s << " (the texel, stored as (" << px[0] << ", " << px[1] << ", " << px[2]
                          << "), came from the file's " << primaries->description()
                          << ", outside Rec.709's gamut)";
                    s << ", outside [0, 1]; a reflectance texture must stay in [0, 1] (it is "
                         "not clamped)";
                    throw InputError(s.str());
                }
                finest.rgb[(static_cast<size_t>(y) * image.width + x) * 3 + k] =
                    static_cast<float>(rgb);
            }
        }
    }
    // The MIP pyramid of the linear RGB (box means stay in [0, 1] but for float rounding).
    std::vector<RgbLevel> pyramid;
    if (filter == TextureFilter::Bilinear)
        pyramid.push_back(std::move(finest));
    else
        pyramid = buildBoxPyramid(std::move(finest));
    // One fit per distinct colour over all levels (spread over the cores: a fit costs ~2 us,
    // bench/bench_textures), then each texel takes its colour's fit.
    size_t n_texels = 0;
    for (const RgbLevel& l : pyramid) n_texels += static_cast<size_t>(l.width) * l.height;
    std::vector<uint32_t> colour_of(n_texels);
    DistinctColours distinct;
    size_t texel = 0;
    for (const RgbLevel& l : pyramid) {
        for (size_t i = 0; i < static_cast<size_t>(l.width) * l.height; ++i) {
            const float* px = &l.rgb[3 * i];
            colour_of[texel++] =
                distinct.numberOf({std::clamp(px[0], 0.0f, 1.0f), std::clamp(px[1], 0.0f, 1.0f),
                                   std::clamp(px[2], 0.0f, 1.0f)});
        }
    }
    const std::vector<RgbKey>& colours = distinct.colours;
    std::vector<Coefficients> fitted(colours.size());
    const unsigned workers =
        std::max(1u, std::min<unsigned>(std::thread::hardware_concurrency(),
                                        static_cast<unsigned>(colours.size() / 64 + 1)));
    std::atomic<size_t> next{0};
    auto work = [&] {
        for (size_t i; (i = next.fetch_add(256)) < colours.size();) {
            for (size_t j = i; j < std::min(colours.size(), i + 256); ++j) {
                const SigmoidCoefficients c =
                    fitSigmoidToRgb(colours[j].r, colours[j].g, colours[j].b, path).coefficients;
                // Greys 0 and 1 have c2 = -+inf: stored as -+1e18 (see reflectance()).
                const double c2 = std::clamp(c.c2, -1e18, 1e18);
                fitted[j] = {static_cast<float>(c.c0), static_cast<float>(c.c1),
                             static_cast<float>(c2)};
            }
        }
    };
    std::vector<std::thread> pool;
    for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    std::vector<Level> levels(pyramid.size());
    texel = 0;
    for (size_t k = 0; k < pyramid.size(); ++k) {
        levels[k].w = pyramid[k].width, levels[k].h = pyramid[k].height;
        levels[k].texels.resize(static_cast<size_t>(levels[k].w) * levels[k].h);
        for (Coefficients& c : levels[k].texels) c = fitted[colour_of[texel++]];
    }
    t_stats = {image.width, image.height, static_cast<int>(levels.size()), n_texels,
               colours.size()};
    return std::make_shared<ImageTexture>(std::move(levels), filter);
}

}  // namespace

SpectrumTextureRef loadImageTexture(const std::string& path, TextureEncoding encoding,
                                    const std::array<double, 3>& factor, TextureFilter filter) {
    // Textures shared by many materials (an atlas in a glTF, one tile image in several scene
    // materials) are read and fitted once while any of them is alive: a cache of weak references
    // keyed by file (with its size and modification time), encoding and factor.
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    const auto time = std::filesystem::last_write_time(path, ec);
    if (ec) return textureFromImage(readImageFile(path), path, encoding, factor, filter);
    std::ostringstream key;
    key.precision(17);
    key << std::filesystem::absolute(path).lexically_normal().string() << '|' << size << '|'
        << time.time_since_epoch().count() << '|' << static_cast<int>(encoding) << '|' << factor[0]
        << ',' << factor[1] << ',' << factor[2] << '|' << static_cast<int>(filter);
    static std::mutex mutex;
    static std::map<std::string, std::weak_ptr<const SpectrumTexture>> cache;
    {
        std::lock_guard<std::mutex> lock(mutex);
        if (SpectrumTextureRef hit = cache[key.str()].lock()) return hit;
    }
    SpectrumTextureRef texture =
        textureFromImage(readImageFile(path), path, encoding, factor, filter);
    std::lock_guard<std::mutex> lock(mutex);
    cache[key.str()] = texture;
    return texture;
}

SpectrumTextureRef loadImageTexture(const std::string& name,
                                    const std::vector<unsigned char>& bytes,
                                    TextureEncoding encoding, const std::array<double, 3>& factor,
                                    TextureFilter filter) {
    return textureFromImage(readImageMemory(name, bytes), name, encoding, factor, filter);
}

ImageTextureStats lastImageTextureStats() { return t_stats; }

}  // namespace candela
