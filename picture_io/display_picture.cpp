#include "picture_io/display_picture.h"

#include <cmath>

#include "picture_io/ocio_config.h"
#include "spectral/error.h"

namespace candela {

double autoExposure_EV(const std::vector<float>& Y) {
    double sum = 0;
    size_t n = 0;
    for (float y : Y)
        if (y > 0 && std::isfinite(y)) sum += std::log(y), ++n;
    if (n == 0) return 0.0;
    return std::log2(0.18 / std::exp(sum / n));
}

Rgb8Image displayPicture(const SpectralImage& image, double exposure_EV,
                         const std::string& config_path, const std::string& display_name,
                         const std::string& view_name) {
    const ImagePlane *X = image.findPlane("X"), *Y = image.findPlane("Y"),
                     *Z = image.findPlane("Z");
    if (!X || !Y || !Z) throw IoError("display picture: the image has no X, Y, Z planes");
    const OcioConfig config = OcioConfig::load(config_path);
    const std::string display = display_name.empty() ? config.defaultDisplay() : display_name;
    const std::string view = view_name.empty() ? config.defaultView(display) : view_name;
    const OcioProcessor processor = config.xyzD65ToDisplay(display, view, exposure_EV);
    const size_t n = image.pixelCount();
    std::vector<float> rgb(3 * n);
    for (size_t p = 0; p < n; ++p)
        rgb[3 * p] = X->values[p], rgb[3 * p + 1] = Y->values[p], rgb[3 * p + 2] = Z->values[p];
    processor.apply(rgb.data(), n);
    Rgb8Image out;
    out.width = image.width(), out.height = image.height();
    out.rgb.resize(3 * n);
    for (size_t i = 0; i < 3 * n; ++i) out.rgb[i] = quantise8(rgb[i]);
    return out;
}

}  // namespace candela
