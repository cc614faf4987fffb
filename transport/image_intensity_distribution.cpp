// Goniometric intensity grids over the sphere (see image_intensity_distribution.h).
#include "transport/image_intensity_distribution.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "geometry/equal_area_sphere.h"
#include "spectral/constants.h"
#include "spectral/error.h"

namespace candela {
namespace {

// Exact integrals of ramps times sin(pi v) over [a, b] (v in [0, 1] is theta / pi):
//   int sin(pi v) dv = -cos(pi v) / pi,  int v sin(pi v) dv = -v cos(pi v) / pi + sin(pi v) / pi^2.
double primitiveSin(double v) { return -std::cos(kPi * v) / kPi; }
double primitiveVSin(double v) {
    return -v * std::cos(kPi * v) / kPi + std::sin(kPi * v) / (kPi * kPi);
}
// int_a^b (v - a) / (b - a) sin(pi v) dv: the ramp rising from 0 at a to 1 at b.
double risingRampSin(double a, double b) {
    return (primitiveVSin(b) - primitiveVSin(a) - a * (primitiveSin(b) - primitiveSin(a))) /
           (b - a);
}
// int_a^b (b - v) / (b - a) sin(pi v) dv: the ramp falling from 1 at a to 0 at b.
double fallingRampSin(double a, double b) {
    return (b * (primitiveSin(b) - primitiveSin(a)) - (primitiveVSin(b) - primitiveVSin(a))) /
           (b - a);
}

bool orthonormal(const GridFrame& f) {
    auto unit = [](const Vec3& v) { return std::abs(length(v) - 1.0) <= 1e-6; };
    return unit(f.x) && unit(f.y) && unit(f.z) && std::abs(dot(f.x, f.y)) <= 1e-6 &&
           std::abs(dot(f.y, f.z)) <= 1e-6 && std::abs(dot(f.z, f.x)) <= 1e-6;
}

}  // namespace

ImageIntensityDistribution::ImageIntensityDistribution(IntensityGrid grid, SphereMapping mapping,
                                                       PixelInterpolation interpolation,
                                                       const GridFrame& frame)
    : grid_(std::move(grid)), mapping_(mapping), interpolation_(interpolation), frame_(frame) {
    if (grid_.width <= 0 || grid_.height <= 0 ||
        grid_.values.size() != static_cast<size_t>(grid_.width) * grid_.height)
        throw InputError("the intensity image has no pixels");
    if (mapping_ == SphereMapping::EqualArea && grid_.width != grid_.height) {
        std::ostringstream s;
        s << "the intensity image is " << grid_.width << " x " << grid_.height
          << " pixels; an equal-area (octahedral) image must be square";
        throw InputError(s.str());
    }
    for (int j = 0; j < grid_.height; ++j)
        for (int i = 0; i < grid_.width; ++i) {
            const double p = grid_.at(i, j);
            if (!(std::isfinite(p) && p >= 0)) {
                std::ostringstream s;
                s << "pixel (" << i << ", " << j << ") from the top left has intensity " << p
                  << "; relative intensities must be finite and >= 0";
                throw InputError(s.str());
            }
            peak_ = std::max(peak_, p);
        }
    if (!(peak_ > 0)) throw InputError("the intensity image is zero everywhere");
    if (!orthonormal(frame_))
        throw InputError(
            "the intensity image's frame (axis, x and y directions) is not orthonormal");
    flux_per_peak_sr_ = integral_sr() / peak_;
}

void ImageIntensityDistribution::gridCoordinates(const Vec3& d, double* u, double* v) const {
    const Vec3 local(dot(d, frame_.x), dot(d, frame_.y), dot(d, frame_.z));
    if (mapping_ == SphereMapping::EqualArea) {
        const SquarePoint p = equalAreaSphereToSquare(local);
        *u = p.u, *v = p.v;
        return;
    }
    const double len = length(local);
    const double cos_theta = std::clamp(local.z / len, -1.0, 1.0);
    double phi = std::atan2(local.y, local.x);  // (-pi, pi]; 0 at the poles
    if (phi < 0) phi += 2 * kPi;
    *u = phi / (2 * kPi);
    *v = std::acos(cos_theta) / kPi;
}

double ImageIntensityDistribution::pixel(int i, int j) const {
    const int w = grid_.width, h = grid_.height;
    if (mapping_ == SphereMapping::EqualArea) {
        wrapEqualAreaPixel(&i, &j, w, h);
    } else {
        i = ((i % w) + w) % w;  // azimuth repeats
        j = std::clamp(j, 0, h - 1);
    }
    return grid_.at(i, j);
}

double ImageIntensityDistribution::relative(const Vec3& direction) const {
    double u, v;
    gridCoordinates(direction, &u, &v);
    const int w = grid_.width, h = grid_.height;
    if (interpolation_ == PixelInterpolation::Nearest) {
        // The pixel containing (u, v); u = 1 or v = 1 belong to the last column or row.
        const int i = std::clamp(static_cast<int>(u * w), 0, w - 1);
        const int j = std::clamp(static_cast<int>(v * h), 0, h - 1);
        return grid_.at(i, j);
    }
    const double x = u * w - 0.5, y = v * h - 0.5;  // pixel centres at integers
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double dx = x - x0, dy = y - y0;
    const int i = static_cast<int>(x0), j = static_cast<int>(y0);
    return (1 - dx) * (1 - dy) * pixel(i, j) + dx * (1 - dy) * pixel(i + 1, j) +
           (1 - dx) * dy * pixel(i, j + 1) + dx * dy * pixel(i + 1, j + 1);
}

double ImageIntensityDistribution::integral_sr() const {
    const int w = grid_.width, h = grid_.height;
    if (mapping_ == SphereMapping::EqualArea) {
        if (interpolation_ == PixelInterpolation::Nearest) {
            double sum = 0;
            for (double p : grid_.values) sum += p;
            return 4 * kPi * sum / (static_cast<double>(w) * h);  // 4 pi / (w h) sr per pixel
        }
        // Tent weights clipped to the square, ghost columns/rows -1 and n (see the header).
        auto weight = [](int k, int n) {
            if (k < 0 || k >= n) return 1.0 / 8.0;
            if (n == 1) return 3.0 / 4.0;
            return (k == 0 || k == n - 1) ? 7.0 / 8.0 : 1.0;
        };
        double sum = 0;
        for (int j = -1; j <= h; ++j)
            for (int i = -1; i <= w; ++i) sum += weight(i, w) * weight(j, h) * pixel(i, j);
        return 4 * kPi * sum / (static_cast<double>(w) * h);
    }
    // LatLong: dw = 2 pi^2 sin(pi v) du dv; each column integrates to 1 / w in u.
    std::vector<double> row_weight(h);
    for (int j = 0; j < h; ++j) {
        const double top = static_cast<double>(j) / h, bottom = static_cast<double>(j + 1) / h;
        if (interpolation_ == PixelInterpolation::Nearest) {
            row_weight[j] = primitiveSin(bottom) - primitiveSin(top);
            continue;
        }
        const double c = (j + 0.5) / h;  // this row's centre
        double wgt = 0;
        // Above the centre: the ramp up from the previous centre, or constant to the pole.
        if (j == 0)
            wgt += primitiveSin(c) - primitiveSin(0.0);
        else
            wgt += risingRampSin(c - 1.0 / h, c);
        // Below the centre: the ramp down to the next centre, or constant to the pole.
        if (j == h - 1)
            wgt += primitiveSin(1.0) - primitiveSin(c);
        else
            wgt += fallingRampSin(c, c + 1.0 / h);
        row_weight[j] = wgt;
    }
    double sum = 0;
    for (int j = 0; j < h; ++j) {
        double row = 0;
        for (int i = 0; i < w; ++i) row += grid_.at(i, j);
        sum += row_weight[j] * row / w;
    }
    return 2 * kPi * kPi * sum;
}

}  // namespace candela
