// Display pictures of a rendered image through OpenColorIO: the image's relative X, Y, Z
// (CIE 1931, D65 white) enter the config through its interchange role (ocio_config.h) and leave
// through a display and view, 8-bit. Exposure (EV) scales the scene-linear values by 2^EV
// before the view; "auto" exposure maps the log-average relative luminance to 18% grey
// (Reinhard et al. 2002's key value 0.18).
#pragma once

#include <string>
#include <vector>

#include "picture_io/png_writer.h"
#include "picture_io/spectral_image.h"

namespace candela {

// EV that maps the log-average of the positive finite values of Y to 0.18 (0 if none).
double autoExposure_EV(const std::vector<float>& Y);

// Empty display / view: the config's defaults. Empty config path: $OCIO, else the shipped one.
Rgb8Image displayPicture(const SpectralImage& image, double exposure_EV,
                         const std::string& config_path = "", const std::string& display = "",
                         const std::string& view = "");

}  // namespace candela
