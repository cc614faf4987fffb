#include "picture_io/spectral_image.h"

#include <algorithm>
#include <sstream>
#include <string>
#include <utility>

#include "spectral/error.h"

namespace candela {

SpectralBins SpectralBins::fromCentres(std::vector<double> centre_nm, const std::string& what) {
    for (std::size_t i = 0; i < centre_nm.size(); ++i) {
        if (!(centre_nm[i] > 0)) {
            std::ostringstream m;
            m << what << ": wavelength " << centre_nm[i] << " nm is not positive";
            throw InputError(m.str());
        }
        if (i > 0 && !(centre_nm[i] > centre_nm[i - 1])) {
            std::ostringstream m;
            m << what << ": wavelengths must strictly increase (" << centre_nm[i - 1] << " nm then "
              << centre_nm[i] << " nm)";
            throw InputError(m.str());
        }
    }
    SpectralBins b;
    const std::size_t n = centre_nm.size();
    b.width_nm.resize(n, 1.0);
    if (n >= 2) {
        // Each bin reaches halfway to its neighbours (the cell of a midpoint rule); the end bins
        // take the same half-width on their outer side as on their inner side.
        for (std::size_t i = 0; i < n; ++i) {
            const double lower = i > 0 ? 0.5 * (centre_nm[i] - centre_nm[i - 1])
                                       : 0.5 * (centre_nm[1] - centre_nm[0]);
            const double upper = i + 1 < n ? 0.5 * (centre_nm[i + 1] - centre_nm[i])
                                           : 0.5 * (centre_nm[n - 1] - centre_nm[n - 2]);
            // The bin stays symmetric about its centre (a width is all we store), so where the
            // spacing changes neighbouring bins overlap or gap by a quarter of the change; on a
            // uniform grid, the usual case, they tile the range exactly.
            b.width_nm[i] = lower + upper;
        }
    }
    b.centre_nm = std::move(centre_nm);
    return b;
}

SpectralBins SpectralBins::uniform(double min_nm, double max_nm, double bin_nm) {
    if (!(bin_nm > 0) || !(max_nm > min_nm) || !(min_nm > 0))
        throw InputError("spectral bins: need 0 < min_nm < max_nm and bin_nm > 0");
    SpectralBins b;
    for (double lo = min_nm; lo < max_nm - 1e-9; lo += bin_nm) {
        const double hi = std::min(lo + bin_nm, max_nm);
        b.centre_nm.push_back(0.5 * (lo + hi));
        b.width_nm.push_back(hi - lo);
    }
    return b;
}

SpectralImage::SpectralImage(int width, int height, SpectralBins bins, SpectralKind kind)
    : width_(width), height_(height), bins_(std::move(bins)), kind_(kind) {
    if (width <= 0 || height <= 0)
        throw InputError("spectral image: width and height must be positive");
    spectral_.assign(pixelCount() * bins_.size(), 0.0f);
}

SpectralImage::SpectralImage(int width, int height, SpectralBins bins, SpectralKind kind,
                             std::vector<float>&& spectral)
    : width_(width), height_(height), bins_(std::move(bins)), kind_(kind) {
    if (width <= 0 || height <= 0)
        throw InputError("spectral image: width and height must be positive");
    if (spectral.size() != pixelCount() * bins_.size())
        throw InputError("spectral image: the spectral buffer has " +
                         std::to_string(spectral.size()) + " values, not width x height x bins = " +
                         std::to_string(pixelCount() * bins_.size()));
    spectral_ = std::move(spectral);
}

ImagePlane& SpectralImage::addPlane(const std::string& name, const std::string& unit) {
    for (auto& p : planes_)
        if (p.name == name) {
            p.unit = unit;
            p.values.assign(pixelCount(), 0.0f);
            return p;
        }
    planes_.push_back({name, unit, std::vector<float>(pixelCount(), 0.0f)});
    return planes_.back();
}

const ImagePlane* SpectralImage::findPlane(const std::string& name) const {
    for (const auto& p : planes_)
        if (p.name == name) return &p;
    return nullptr;
}

ImagePlane* SpectralImage::findPlane(const std::string& name) {
    for (auto& p : planes_)
        if (p.name == name) return &p;
    return nullptr;
}

}  // namespace candela
