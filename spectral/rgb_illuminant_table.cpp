#include "spectral/rgb_illuminant_table.h"

#include <algorithm>
#include <cmath>

namespace candela {

RgbIlluminantTable::RgbIlluminantTable() {
    nodes_.resize(3 * kGrid * kGrid);
    for (int c = 0; c < 3; ++c)
        for (int ib = 0; ib < kGrid; ++ib)
            for (int ia = 0; ia < kGrid; ++ia) {
                double rgb[3];
                rgb[c] = 0.5;
                rgb[(c + 1) % 3] = 0.5 * ia / (kGrid - 1);
                rgb[(c + 2) % 3] = 0.5 * ib / (kGrid - 1);
                nodes_[(c * kGrid + ib) * kGrid + ia] =
                    fitSigmoidToRgb(rgb[0], rgb[1], rgb[2], "rgb illuminant table").coefficients;
            }
}

const RgbIlluminantTable& RgbIlluminantTable::instance() {
    static const RgbIlluminantTable table;
    return table;
}

RgbIlluminantBlend RgbIlluminantTable::blend(float r, float g, float b) const {
    RgbIlluminantBlend out;
    const float rgb[3] = {r, g, b};
    const int c = (r >= g && r >= b) ? 0 : (g >= b ? 1 : 2);
    const float m = rgb[c];
    if (!(m > 0)) return out;
    out.scale = 2 * m;
    // Grid coordinates of the two ratios, in [0, kGrid - 1].
    const float xa = std::clamp(rgb[(c + 1) % 3] / m, 0.0f, 1.0f) * (kGrid - 1);
    const float xb = std::clamp(rgb[(c + 2) % 3] / m, 0.0f, 1.0f) * (kGrid - 1);
    const int ia = std::min(static_cast<int>(xa), kGrid - 2);
    const int ib = std::min(static_cast<int>(xb), kGrid - 2);
    const float ta = xa - ia, tb = xb - ib;
    const int base = (c * kGrid + ib) * kGrid + ia;
    out.node = {base, base + 1, base + kGrid, base + kGrid + 1};
    out.weight = {(1 - ta) * (1 - tb), ta * (1 - tb), (1 - ta) * tb, ta * tb};
    return out;
}

double RgbIlluminantTable::reflectanceFactor(const RgbIlluminantBlend& b, double lambda_nm) const {
    if (b.scale == 0) return 0.0;
    // sigmoidReflectance for the four nodes, the normalised wavelength computed once.
    const double t = sigmoidNormalisedWavelength(lambda_nm);
    double s = 0;
    for (int i = 0; i < 4; ++i) {
        if (b.weight[i] == 0) continue;
        s += b.weight[i] * sigmoid(sigmoidQuadratic(nodes_[b.node[i]], t));
    }
    return b.scale * s;
}

}  // namespace candela
