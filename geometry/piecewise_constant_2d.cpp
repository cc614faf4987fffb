#include "geometry/piecewise_constant_2d.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace candela {
namespace {

// Normalised running sums of w[0..n) into cdf[0..n] (cdf[0] = 0, cdf[n] = 1); returns the sum.
// An all-zero w gives the uniform CDF (never used for sampling: its row has probability 0).
double buildCdf(const double* w, int n, double* cdf) {
    cdf[0] = 0;
    for (int i = 0; i < n; ++i) cdf[i + 1] = cdf[i] + w[i];
    const double sum = cdf[n];
    for (int i = 1; i <= n; ++i) cdf[i] = sum > 0 ? cdf[i] / sum : static_cast<double>(i) / n;
    cdf[n] = 1.0;
    return sum;
}

// The bin i with cdf[i] <= u < cdf[i+1] and cdf[i+1] > cdf[i], and the fraction of the way
// through it. u is clamped into [0, 1).
int findBin(const double* cdf, int n, double u, double* fraction) {
    u = std::clamp(u, 0.0, std::nextafter(1.0, 0.0));
    int i = static_cast<int>(std::upper_bound(cdf, cdf + n + 1, u) - cdf) - 1;
    i = std::clamp(i, 0, n - 1);
    // Zero-width bins cannot contain u; rounding at the ends can still land on one.
    while (i > 0 && !(cdf[i + 1] > cdf[i])) --i;
    while (i < n - 1 && !(cdf[i + 1] > cdf[i])) ++i;
    const double width = cdf[i + 1] - cdf[i];
    *fraction = width > 0 ? std::clamp((u - cdf[i]) / width, 0.0, std::nextafter(1.0, 0.0)) : 0.0;
    return i;
}

}  // namespace

PiecewiseConstant2D::PiecewiseConstant2D(const std::vector<double>& weights, int nx, int ny)
    : nx_(nx), ny_(ny) {
    if (nx <= 0 || ny <= 0 || weights.size() != static_cast<size_t>(nx) * ny)
        throw std::invalid_argument("PiecewiseConstant2D: weights do not match nx x ny");
    for (double w : weights)
        if (!(w >= 0) || !std::isfinite(w))
            throw std::invalid_argument("PiecewiseConstant2D: a weight is negative or not finite");
    conditional_cdf_.resize(static_cast<size_t>(nx + 1) * ny);
    std::vector<double> row_sums(ny);
    for (int iy = 0; iy < ny; ++iy)
        row_sums[iy] = buildCdf(&weights[static_cast<size_t>(iy) * nx], nx,
                                &conditional_cdf_[static_cast<size_t>(iy) * (nx + 1)]);
    marginal_cdf_.resize(ny + 1);
    total_ = buildCdf(row_sums.data(), ny, marginal_cdf_.data());
}

double PiecewiseConstant2D::cellPdf(int ix, int iy) const {
    if (empty() || ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return 0.0;
    const double* c = &conditional_cdf_[static_cast<size_t>(iy) * (nx_ + 1)];
    const double p_row = marginal_cdf_[iy + 1] - marginal_cdf_[iy];
    return p_row * (c[ix + 1] - c[ix]) * nx_ * ny_;
}

double PiecewiseConstant2D::pdf(double x, double y) const {
    const int ix = std::clamp(static_cast<int>(std::floor(x * nx_)), 0, nx_ - 1);
    const int iy = std::clamp(static_cast<int>(std::floor(y * ny_)), 0, ny_ - 1);
    return cellPdf(ix, iy);
}

PiecewiseConstant2D::Sample PiecewiseConstant2D::sample(double u1, double u2) const {
    Sample s;
    s.iy = findBin(marginal_cdf_.data(), ny_, u1, &s.fy);
    s.ix = findBin(&conditional_cdf_[static_cast<size_t>(s.iy) * (nx_ + 1)], nx_, u2, &s.fx);
    s.x = (s.ix + s.fx) / nx_;
    s.y = (s.iy + s.fy) / ny_;
    s.pdf = cellPdf(s.ix, s.iy);
    return s;
}

}  // namespace candela
