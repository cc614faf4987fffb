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
#include <unordered_map>
#include <vector>

#include "picture_io/image_file.h"
#include "spectral/color_encoding.h"
#include "spectral/error.h"
#include "spectral/rgb_to_spectrum.h"

namespace candela {
namespace {

thread_local ImageTextureStats t_stats;

struct Coefficients {
    float c0, c1, c2;  // the sigmoid's quadratic in t (rgb_to_spectrum.h); c2 may be +-inf
};

class ImageTexture final : public SpectrumTexture {
  public:
    ImageTexture(int w, int h, std::vector<Coefficients> texels)
        : w_(w), h_(h), texels_(std::move(texels)) {}

    SampledSpectrum evaluate(const ShadingPoint& at, const SampledWavelengths& wl) const override {
        int x[2], y[2];
        float wx, wy;
        footprint(at, x, y, &wx, &wy);
        const float weight[4] = {(1 - wx) * (1 - wy), wx * (1 - wy), (1 - wx) * wy, wx * wy};
        const Coefficients* c[4] = {&texel(x[0], y[0]), &texel(x[1], y[0]), &texel(x[0], y[1]),
                                    &texel(x[1], y[1])};
        // S(c0 t^2 + c1 t + c2) at t = (lambda - 595) / 235 for 4 texels x N wavelengths, laid out
        // flat and branch-free so they vectorise. The argument is held to |x| <= 1e18 (x^2 stays
        // finite in float), where S is 0 or 1 to float precision: the constant spectra 0 and 1
        // (c2 = -+inf from the fit, stored as -+1e18) come out exact.
        constexpr int N = SampledSpectrum::N;
        float t[N], arg[4 * N], r[4 * N];
        for (int i = 0; i < N; ++i)
            t[i] = static_cast<float>((wl.lambda_nm(i) - kSigmoidCentre_nm) / kSigmoidHalfWidth_nm);
        for (int k = 0; k < 4; ++k)
            for (int i = 0; i < N; ++i)
                arg[k * N + i] =
                    std::clamp((c[k]->c0 * t[i] + c[k]->c1) * t[i] + c[k]->c2, -1e18f, 1e18f);
        for (int j = 0; j < 4 * N; ++j)
            r[j] = 0.5f + arg[j] / (2.0f * std::sqrt(1.0f + arg[j] * arg[j]));
        SampledSpectrum out(0.0f);
        for (int i = 0; i < N; ++i)
            out[i] = weight[0] * r[i] + weight[1] * r[N + i] + weight[2] * r[2 * N + i] +
                     weight[3] * r[3 * N + i];
        return out;
    }

    double evaluate(const ShadingPoint& at, double lambda_nm) const override {
        int x[2], y[2];
        float wx, wy;
        footprint(at, x, y, &wx, &wy);
        const double weight[4] = {(1.0 - wx) * (1 - wy), wx * (1.0 - wy), (1.0 - wx) * wy,
                                  static_cast<double>(wx) * wy};
        const Coefficients* c[4] = {&texel(x[0], y[0]), &texel(x[1], y[0]), &texel(x[0], y[1]),
                                    &texel(x[1], y[1])};
        double r = 0;
        for (int k = 0; k < 4; ++k)
            r += weight[k] * sigmoidReflectance({c[k]->c0, c[k]->c1, c[k]->c2}, lambda_nm);
        return r;
    }

    bool isConstantInWavelength() const override { return false; }

  private:
    const Coefficients& texel(int x, int y) const {
        return texels_[static_cast<size_t>(y) * w_ + x];
    }
    // The four texels around (u, v) (repeating) and the bilinear weights of the second ones.
    void footprint(const ShadingPoint& at, int* x, int* y, float* wx, float* wy) const {
        const double fx = at.u * w_ - 0.5;
        const double fy = (1.0 - at.v) * h_ - 0.5;  // rows from the top, v upward
        const double x0 = std::floor(fx), y0 = std::floor(fy);
        *wx = static_cast<float>(fx - x0);
        *wy = static_cast<float>(fy - y0);
        auto wrap = [](double i, int n) {
            // i - n floor(i / n), exact for the integers i of any texture size.
            const double m = i - n * std::floor(i / n);
            const int k = static_cast<int>(m);
            return k >= n ? k - n : k;
        };
        x[0] = wrap(x0, w_), x[1] = wrap(x0 + 1, w_);
        y[0] = wrap(y0, h_), y[1] = wrap(y0 + 1, h_);
    }

    int w_, h_;
    std::vector<Coefficients> texels_;
};

struct RgbKey {
    float r, g, b;
    bool operator==(const RgbKey& o) const { return r == o.r && g == o.g && b == o.b; }
};
struct RgbKeyHash {
    size_t operator()(const RgbKey& k) const {
        uint32_t a, b, c;
        std::memcpy(&a, &k.r, 4), std::memcpy(&b, &k.g, 4), std::memcpy(&c, &k.b, 4);
        return (static_cast<size_t>(a) * 0x9E3779B1u) ^ (static_cast<size_t>(b) * 0x85EBCA77u) ^
               (static_cast<size_t>(c) * 0xC2B2AE3Du);
    }
};

SpectrumTextureRef textureFromImage(const ImageFile& image, const std::string& path,
                                    TextureEncoding encoding, const std::array<double, 3>& factor) {
    if (image.width <= 0 || image.height <= 0) throw InputError(path + ": texture has no pixels");
    if (encoding == TextureEncoding::Auto)
        encoding = image.sample_type == "half" || image.sample_type == "float"
                       ? TextureEncoding::Linear
                       : TextureEncoding::Srgb;
    // Linear RGB per texel, checked; then one fit per distinct colour (spread over the cores:
    // a fit costs ~15 us, bench/bench_textures), then the texels take their colour's fit.
    const size_t n = static_cast<size_t>(image.width) * image.height;
    std::vector<uint32_t> colour_of(n);
    std::vector<RgbKey> colours;
    std::unordered_map<RgbKey, uint32_t, RgbKeyHash> index;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const float* px = image.at(x, y);
            double rgb[3];
            for (int k = 0; k < 3; ++k) {
                const double code = px[k];
                const double lin = encoding == TextureEncoding::Srgb
                                       ? transferToLinear(TransferFunction::Srgb, code)
                                       : code;
                rgb[k] = lin * factor[k];
                // 8-bit sRGB 255 decodes to 1 within rounding; keep such values, reject the rest.
                if (rgb[k] > 1 && rgb[k] < 1 + 1e-6) rgb[k] = 1;
                if (!(rgb[k] >= 0 && rgb[k] <= 1)) {
                    std::ostringstream s;
                    s << path << ": texel (" << x << ", " << y << ") from the top left has linear "
                      << "RGB channel "
                      << "RGB"[k] << " = " << rgb[k]
                      << ", outside [0, 1]; a reflectance texture must stay in [0, 1] (it is "
                         "not clamped)";
                    throw InputError(s.str());
                }
            }
            const RgbKey key{static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
                             static_cast<float>(rgb[2])};
            auto [it, added] = index.emplace(key, static_cast<uint32_t>(colours.size()));
            if (added) colours.push_back(key);
            colour_of[static_cast<size_t>(y) * image.width + x] = it->second;
        }
    }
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
    std::vector<Coefficients> texels(n);
    for (size_t i = 0; i < n; ++i) texels[i] = fitted[colour_of[i]];
    t_stats = {image.width, image.height, colours.size()};
    return std::make_shared<ImageTexture>(image.width, image.height, std::move(texels));
}

}  // namespace

SpectrumTextureRef loadImageTexture(const std::string& path, TextureEncoding encoding,
                                    const std::array<double, 3>& factor) {
    // Textures shared by many materials (an atlas in a glTF, one tile image in several scene
    // materials) are read and fitted once while any of them is alive: a cache of weak references
    // keyed by file (with its size and modification time), encoding and factor.
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    const auto time = std::filesystem::last_write_time(path, ec);
    if (ec) return textureFromImage(readImageFile(path), path, encoding, factor);
    std::ostringstream key;
    key.precision(17);
    key << std::filesystem::absolute(path).lexically_normal().string() << '|' << size << '|'
        << time.time_since_epoch().count() << '|' << static_cast<int>(encoding) << '|' << factor[0]
        << ',' << factor[1] << ',' << factor[2];
    static std::mutex mutex;
    static std::map<std::string, std::weak_ptr<const SpectrumTexture>> cache;
    {
        std::lock_guard<std::mutex> lock(mutex);
        if (SpectrumTextureRef hit = cache[key.str()].lock()) return hit;
    }
    SpectrumTextureRef texture = textureFromImage(readImageFile(path), path, encoding, factor);
    std::lock_guard<std::mutex> lock(mutex);
    cache[key.str()] = texture;
    return texture;
}

SpectrumTextureRef loadImageTexture(const std::string& name,
                                    const std::vector<unsigned char>& bytes,
                                    TextureEncoding encoding, const std::array<double, 3>& factor) {
    return textureFromImage(readImageMemory(name, bytes), name, encoding, factor);
}

ImageTextureStats lastImageTextureStats() { return t_stats; }

}  // namespace candela
