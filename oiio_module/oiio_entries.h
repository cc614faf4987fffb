// The entry points of libcandela_oiio.so (picture_io/oiio_module.h loads it), one per file.
#pragma once

#include <string>
#include <vector>

#include "picture_io/image_file.h"

namespace candela {

// oiio_read.cpp
std::string oiioReadImage(const std::string& path, const std::vector<unsigned char>* bytes,
                          ImageFile* out);

}  // namespace candela
