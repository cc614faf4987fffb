// The module's one exported symbol: the table of its entry points.
#include "oiio_module/oiio_entries.h"
#include "picture_io/oiio_module.h"

extern "C" __attribute__((visibility("default"))) const candela::OiioModuleApi*
candela_oiio_module() {
    static const candela::OiioModuleApi api = [] {
        candela::OiioModuleApi a;
        a.read_image = &candela::oiioReadImage;
        return a;
    }();
    return &api;
}
