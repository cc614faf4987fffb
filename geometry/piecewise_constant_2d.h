// A piecewise-constant probability density on the unit square [0,1]^2 (pbrt-v4's
// PiecewiseConstant2D idea; our own code): nx x ny cells, cell (ix, iy) covering
// [ix/nx, (ix+1)/nx) x [iy/ny, (iy+1)/ny), with probability proportional to its weight.
//
// sample(u1, u2) picks a row by the marginal (u1) and a cell in it by the row's conditional
// (u2), and places the point inside the cell by the leftover fractions of u1 and u2, so two
// uniform numbers give a continuous point whose density is exactly
//     pdf(x, y) = P(cell) nx ny,   P(cell) = weight / total weight,
// where P(cell) is taken from the very CDF differences the search uses, so sample() and pdf()
// agree to the last bit. Cells of weight 0 are never chosen (pdf 0 there).
// Memory: (nx + 1) ny + ny + 1 doubles (64 MB for a 4096 x 2048 map).
#pragma once

#include <vector>

namespace candela {

class PiecewiseConstant2D {
  public:
    PiecewiseConstant2D() = default;
    // weights: nx * ny finite, non-negative values, row by row (index iy * nx + ix).
    // std::invalid_argument on a wrong size or a negative or non-finite weight.
    PiecewiseConstant2D(const std::vector<double>& weights, int nx, int ny);

    struct Sample {
        double x = 0, y = 0;    // the point in [0,1)^2
        int ix = 0, iy = 0;     // its cell
        double fx = 0, fy = 0;  // its position inside the cell, each in [0, 1)
        double pdf = 0;         // density on the unit square
    };
    // Only when !empty().
    Sample sample(double u1, double u2) const;
    double pdf(double x, double y) const;
    double cellPdf(int ix, int iy) const;  // the density in that cell (P(cell) nx ny)
    // True when every weight is 0: nothing to sample.
    bool empty() const { return total_ == 0; }
    double totalWeight() const { return total_; }
    int nx() const { return nx_; }
    int ny() const { return ny_; }

  private:
    int nx_ = 0, ny_ = 0;
    double total_ = 0;
    std::vector<double> marginal_cdf_;     // ny + 1 values, 0 ... 1
    std::vector<double> conditional_cdf_;  // per row nx + 1 values, 0 ... 1
};

}  // namespace candela
