// OpenImageIO, loaded when first needed. Debian's libOpenImageIO links some 260 libraries
// (GDAL, OpenCV, OpenVDB, FFmpeg, DCMTK, ...) whose loading and static constructors cost about
// 0.4 s at every process start, so no Candela binary links it: image reading and MIP resizing
// live in the module libcandela_oiio.so (oiio_module/), which is dlopen'ed on the first call and
// kept for the process. A scene without image files never pays for it. PNG output goes through
// libpng directly (png_writer.h).
//
// The module is looked up next to the executable, then at the path it was built at
// (CANDELA_OIIO_MODULE_PATH); CANDELA_OIIO_MODULE in the environment overrides both.
#pragma once

#include <string>
#include <vector>

#include "picture_io/image_file.h"

namespace candela {

// The module's entry points. Each returns "" on success, else the error message (the caller
// adds the kind of error). Built by the same compiler and standard library as its callers.
struct OiioModuleApi {
    static constexpr int kAbiVersion = 2;  // 2: the MIP step moved out (image_pyramid.cpp)
    int abi_version = kAbiVersion;
    // An image file (bytes null) or an encoded image in memory named `path`, as image_file.h
    // describes.
    std::string (*read_image)(const std::string& path, const std::vector<unsigned char>* bytes,
                              ImageFile* out) = nullptr;
};

// The entry points, loading the module on the first call (thread-safe). IoError naming the
// module's path and dlerror() if it cannot be loaded or is of another ABI version.
const OiioModuleApi& oiioModule();

// The module's entry, exported by libcandela_oiio.so with C linkage under this name.
using OiioModuleEntry = const OiioModuleApi* (*)();
inline constexpr const char* kOiioEntrySymbol = "candela_oiio_module";

}  // namespace candela
