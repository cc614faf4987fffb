#include "spectral/input_file.h"

#include <filesystem>

#include "spectral/error.h"

namespace candela {

void requireInputFile(const std::string& path, const std::string& kind) {
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::status(path, ec);
    if (std::filesystem::is_regular_file(st)) return;
    const bool vowel =
        !kind.empty() && std::string("aeiouAEIOU").find(kind[0]) != std::string::npos;
    const std::string a_kind = (vowel ? "an " : "a ") + kind;
    if (std::filesystem::is_directory(st)) throw InputError(path + ": is a folder, not " + a_kind);
    if (std::filesystem::exists(st)) return;  // a pipe (render <(...)) is read as a file is
    throw InputError(path + ": no such " + kind);
}

}  // namespace candela
