#include "picture_io/image_file.h"

#include "picture_io/oiio_module.h"
#include "spectral/error.h"
#include "spectral/input_file.h"

namespace candela {

ImageFile readImageFile(const std::string& path) {
    requireInputFile(path, "image file");
    ImageFile img;
    const std::string error = oiioModule().read_image(path, nullptr, &img);
    if (!error.empty()) throw InputError(error);
    return img;
}

ImageFile readImageMemory(const std::string& name, const std::vector<unsigned char>& bytes) {
    ImageFile img;
    const std::string error = oiioModule().read_image(name, &bytes, &img);
    if (!error.empty()) throw InputError(error);
    return img;
}

}  // namespace candela
