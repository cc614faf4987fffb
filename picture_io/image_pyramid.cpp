#include "picture_io/image_pyramid.h"

#include <string>

#include "picture_io/oiio_module.h"
#include "spectral/error.h"

namespace candela {

std::vector<RgbLevel> buildBoxPyramid(RgbLevel finest) {
    const OiioModuleApi& oiio = oiioModule();
    std::vector<RgbLevel> levels;
    levels.push_back(std::move(finest));
    while (levels.back().width > 1 || levels.back().height > 1) {
        RgbLevel above;
        const std::string error = oiio.box_halve(levels.back(), &above);
        if (!error.empty())
            throw IoError("MIP level " + std::to_string(levels.size()) + ": " + error);
        levels.push_back(std::move(above));
    }
    return levels;
}

}  // namespace candela
