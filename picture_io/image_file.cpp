#include "picture_io/image_file.h"

#include <filesystem>

#include "picture_io/oiio_module.h"
#include "spectral/error.h"

namespace candela {

ImageFile readImageFile(const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such image file");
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
