#include "picture_io/oiio_module.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "spectral/error.h"

namespace candela {
namespace {

const char* kModuleFile = "libcandela_oiio.so";

// Next to the executable, else where the build put it.
std::string modulePath() {
    if (const char* env = std::getenv("CANDELA_OIIO_MODULE"); env && *env) return env;
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const std::filesystem::path beside = exe.parent_path() / kModuleFile;
        if (std::filesystem::is_regular_file(beside, ec)) return beside.string();
    }
    return CANDELA_OIIO_MODULE_PATH;
}

const OiioModuleApi* load(std::string* error) {
    const std::string path = modulePath();
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* e = dlerror();
        *error = "cannot load the OpenImageIO module " + path + ": " + (e ? e : "unknown error");
        return nullptr;
    }
    dlerror();  // clear, so the one below is dlsym's
    const auto entry = reinterpret_cast<OiioModuleEntry>(dlsym(handle, kOiioEntrySymbol));
    if (!entry) {
        const char* e = dlerror();
        *error = "the OpenImageIO module " + path + " has no entry " + kOiioEntrySymbol + ": " +
                 (e ? e : "null symbol");
        dlclose(handle);
        return nullptr;
    }
    const OiioModuleApi* api = entry();
    if (!api || api->abi_version != OiioModuleApi::kAbiVersion || !api->read_image) {
        *error = "the OpenImageIO module " + path + " is of another version (rebuild it)";
        dlclose(handle);
        return nullptr;
    }
    return api;  // the handle is kept for the process: image readers may run until exit
}

}  // namespace

const OiioModuleApi& oiioModule() {
    static std::once_flag once;
    static const OiioModuleApi* api = nullptr;
    static std::string error;
    std::call_once(once, [] { api = load(&error); });
    if (!api) throw IoError(error);
    return *api;
}

}  // namespace candela
