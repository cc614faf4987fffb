#include "transport/environment_light.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/equal_area_sphere.h"
#include "geometry/sin_cos.h"
#include "spectral/named_spectra.h"
#include "spectral/photometry.h"
#include "spectral/rgb_colorspace.h"

namespace candela {
namespace {

// Rec.709 luminance of a linear rgb, the Y row of rec709().rgb_to_xyz (the importer's weights
// too): the sampling weight.
double luminance709(const float* rgb) {
    static const Mat3& m = rec709().rgb_to_xyz;
    return m.m[1][0] * rgb[0] + m.m[1][1] * rgb[1] + m.m[1][2] * rgb[2];
}

// The image's shape only: its pixels are validated once, by the scene loader
// (scene_io/scene_environment.cpp), which names the file, key and pixel.
void checkShape(const EnvironmentImage& image, EnvironmentMapping mapping) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3)
        throw std::invalid_argument("environment image is empty or its size is inconsistent");
    if (mapping == EnvironmentMapping::EqualArea && image.width != image.height)
        throw std::invalid_argument("an equal_area environment image must be square, not " +
                                    std::to_string(image.width) + " x " +
                                    std::to_string(image.height));
}

// cos theta at the latlong row boundaries theta = pi j / height, j = 0 ... height.
std::vector<double> rowBoundaryCosines(int height) {
    std::vector<double> c(height + 1);
    for (int j = 0; j <= height; ++j) c[j] = std::cos(kPi * j / height);
    c[0] = 1.0, c[height] = -1.0;
    return c;
}

Vec3 rotateAbout(const Vec3& v, const Vec3& axis, double angle_rad) {
    // Rodrigues' formula (axis unit).
    const double c = std::cos(angle_rad), s = std::sin(angle_rad);
    return v * c + cross(axis, v) * s + axis * (dot(axis, v) * (1 - c));
}

}  // namespace

EnvironmentFrame environmentFrameFromUp(const Vec3& up_in, double rotate_deg) {
    const Vec3 up = normalize(up_in);
    const Vec3 ref = std::abs(up.z) > 0.9 ? Vec3(-1, 0, 0) : Vec3(0, 0, -1);
    Vec3 f0 = normalize(ref - up * dot(ref, up));  // the left edge, on the horizon
    f0 = rotateAbout(f0, up, rotate_deg * kRadiansPerDegree);
    EnvironmentFrame f;
    f.z = up;
    f.y = -f0;
    f.x = cross(f0, up);
    return f;
}

EnvironmentLight::EnvironmentLight(EnvironmentImage image, EnvironmentMapping mapping,
                                   const EnvironmentFrame& frame, double radiance_scale_W_m2_sr_nm,
                                   double min_nm, double max_nm)
    : image_(std::move(image)),
      mapping_(mapping),
      frame_(frame),
      table_(RgbIlluminantTable::instance()),
      d65_times_factor_(namedSpectrum("D65").scaled(radiance_scale_W_m2_sr_nm), min_nm, max_nm) {
    checkShape(image_, mapping_);
    if (mapping_ == EnvironmentMapping::LatLong) row_cos_ = rowBoundaryCosines(image_.height);
    // Luminance x solid angle per pixel: the radiance the light sends through that pixel.
    std::vector<double> w(static_cast<size_t>(image_.width) * image_.height);
    for (int y = 0; y < image_.height; ++y) {
        const double omega = pixelSolidAngle_sr(y);
        for (int x = 0; x < image_.width; ++x) {
            const double Y = luminance709(image_.at(x, y));
            // A cheap guard (a NaN or inf channel makes Y so); the loader checks each channel.
            if (!(Y >= 0) || !std::isfinite(Y))
                throw std::invalid_argument("environment image pixel (" + std::to_string(x) + ", " +
                                            std::to_string(y) +
                                            ") has a negative or non-finite luminance");
            w[static_cast<size_t>(y) * image_.width + x] = Y * omega;
        }
    }
    distribution_ = PiecewiseConstant2D(w, image_.width, image_.height);
}

double EnvironmentLight::pixelSolidAngle_sr(int y) const {
    if (mapping_ == EnvironmentMapping::EqualArea)
        return 4 * kPi / (static_cast<double>(image_.width) * image_.height);
    return 2 * kPi / image_.width * (row_cos_[y] - row_cos_[y + 1]);
}

EnvironmentPixel EnvironmentLight::pixelOf(const Vec3& w_map) const {
    double u, v;
    if (mapping_ == EnvironmentMapping::EqualArea) {
        const SquarePoint p = equalAreaSphereToSquare(w_map);
        u = p.u, v = p.v;
    } else {
        // phi from w_map = (sin theta sin phi, -sin theta cos phi, cos theta).
        double phi = std::atan2(w_map.x, -w_map.y);
        if (phi < 0) phi += 2 * kPi;
        u = phi / (2 * kPi);
        v = std::acos(std::clamp(w_map.z / length(w_map), -1.0, 1.0)) / kPi;
    }
    EnvironmentPixel px;
    px.x = std::clamp(static_cast<int>(u * image_.width), 0, image_.width - 1);
    px.y = std::clamp(static_cast<int>(v * image_.height), 0, image_.height - 1);
    return px;
}

Vec3 EnvironmentLight::directionIn(int x, int y, double fx, double fy) const {
    if (mapping_ == EnvironmentMapping::EqualArea)
        return equalAreaSquareToSphere(
            SquarePoint{(x + fx) / image_.width, (y + fy) / image_.height});
    // Uniform in phi and in cos theta across the pixel: uniform in solid angle.
    const double phi = 2 * kPi * (x + fx) / image_.width;
    const double cos_theta =
        std::clamp(row_cos_[y] + fy * (row_cos_[y + 1] - row_cos_[y]), -1.0, 1.0);
    const double sin_theta = std::sqrt(std::max(0.0, 1 - cos_theta * cos_theta));
    double sin_phi, cos_phi;
    sinCos(phi, &sin_phi, &cos_phi);
    return {sin_theta * sin_phi, -sin_theta * cos_phi, cos_theta};
}

SampledSpectrum EnvironmentLight::radianceOfPixel(const EnvironmentPixel& px,
                                                  const SampledWavelengths& wl) const {
    const float* rgb = image_.at(px.x, px.y);
    const RgbIlluminantBlend b = table_.blend(rgb[0], rgb[1], rgb[2]);
    SampledSpectrum L(0.0f);
    if (b.scale == 0) return L;
    for (int i = 0; i < SampledSpectrum::N; ++i) {
        const double l = wl.lambda_nm(i);
        L[i] = static_cast<float>(d65_times_factor_(l) * table_.reflectanceFactor(b, l));
    }
    return L;
}

double EnvironmentLight::pdfOfPixel(const EnvironmentPixel& px) const {
    if (distribution_.empty()) return 0.0;
    // Density on the image square / (sr per unit square area of this pixel).
    const double sr_per_unit_area =
        pixelSolidAngle_sr(px.y) * static_cast<double>(image_.width) * image_.height;
    return distribution_.cellPdf(px.x, px.y) / sr_per_unit_area;
}

SampledSpectrum EnvironmentLight::radiance(const Vec3& wi, const SampledWavelengths& wl) const {
    return radianceOfPixel(pixelOf(frame_.toMap(wi)), wl);
}

double EnvironmentLight::pdf(const Vec3& wi) const {
    if (distribution_.empty()) return 0.0;
    return pdfOfPixel(pixelOf(frame_.toMap(wi)));
}

LightSample EnvironmentLight::sample(const Vec3&, const Vec3&, const SampledWavelengths& wl,
                                     double u1, double u2, LightSampling) const {
    LightSample s;
    if (distribution_.empty()) return s;
    const PiecewiseConstant2D::Sample d = distribution_.sample(u1, u2);
    s.wi = normalize(frame_.toWorld(directionIn(d.ix, d.iy, d.fx, d.fy)));
    // Radiance and pdf from the direction itself, as an escaped ray would see them, so the two
    // MIS strategies agree even where rounding puts the direction in the neighbouring pixel.
    const EnvironmentPixel px = pixelOf(frame_.toMap(s.wi));
    s.pdf = pdfOfPixel(px);
    if (!(s.pdf > 0)) return LightSample{};
    s.radiance = radianceOfPixel(px, wl);
    return s;
}

EnvironmentIlluminance environmentUpperIlluminance(const EnvironmentImage& image,
                                                   EnvironmentMapping mapping, double min_nm,
                                                   double max_nm) {
    checkShape(image, mapping);
    const RgbIlluminantTable& table = RgbIlluminantTable::instance();
    // Per table node: the integrals of R_i(lambda) D65(lambda).
    const Spectrum d65 = namedSpectrum("D65");
    std::vector<double> node_lx(table.nodeCount()), node_W(table.nodeCount());
    for (int i = 0; i < table.nodeCount(); ++i) {
        const Spectrum s = sigmoidSpectrum(table.node(i)).times(d65);
        node_lx[i] = photometricIntegral(s, min_nm, max_nm);
        node_W[i] = radiometricIntegral(s, min_nm, max_nm);
    }
    // The cosine-weighted solid angle of each pixel above the horizon (z > 0), sr.
    const int w = image.width, h = image.height;
    // Latlong rows: int cos theta sin theta dtheta dphi over the row, clipped at theta = pi/2.
    std::vector<double> row_g(mapping == EnvironmentMapping::LatLong ? h : 0, 0.0);
    for (size_t y = 0; y < row_g.size(); ++y) {
        const double t0 = kPi * y / h, t1 = std::min(kPi * (y + 1) / h, kPi / 2);
        if (t0 >= kPi / 2) continue;
        const double s0 = std::sin(t0), s1 = std::sin(t1);
        row_g[y] = 2 * kPi / w * 0.5 * (s1 * s1 - s0 * s0);
    }
    auto projectedSolidAngle = [&](int x, int y) -> double {
        if (mapping == EnvironmentMapping::LatLong) return row_g[y];
        const double omega = 4 * kPi / (static_cast<double>(w) * h);
        const double zc = equalAreaSquareToSphere(SquarePoint{(x + 0.5) / w, (y + 0.5) / h}).z;
        // A pixel spans about sqrt(omega) radians; the horizon crosses only those this near it.
        if (std::abs(zc) > 3 * std::sqrt(omega)) return zc > 0 ? zc * omega : 0.0;
        constexpr int kSub = 8;
        double sum = 0;
        for (int j = 0; j < kSub; ++j)
            for (int i = 0; i < kSub; ++i) {
                const double z = equalAreaSquareToSphere(SquarePoint{(x + (i + 0.5) / kSub) / w,
                                                                     (y + (j + 0.5) / kSub) / h})
                                     .z;
                sum += std::max(0.0, z);
            }
        return sum / (kSub * kSub) * omega;
    };
    EnvironmentIlluminance e;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float* rgb = image.at(x, y);
            const RgbIlluminantBlend b = table.blend(rgb[0], rgb[1], rgb[2]);
            if (b.scale == 0) continue;
            const double g = projectedSolidAngle(x, y);
            if (g == 0) continue;
            double lx = 0, W = 0;
            for (int k = 0; k < 4; ++k) {
                lx += b.weight[k] * node_lx[b.node[k]];
                W += b.weight[k] * node_W[b.node[k]];
            }
            e.photometric_lx += b.scale * lx * g;
            e.radiometric_W_m2 += b.scale * W * g;
        }
    return e;
}

}  // namespace candela
