#!/usr/bin/env bash
# A private CPU-only pbrt-v4 build for bench_equal_error --pbrt: for comparisons only, outside
# the repository, never in CI or tests (pbrt's sources are not part of Candela). For machines
# without network access to pbrt-v4's git submodules: they (src/ext/*) are replaced by Debian
# packages and small shims of our own. With a full `git clone --recursive` of pbrt-v4 none of this
# is needed: cmake + make as pbrt's README says. Installs the extra -dev packages with apt-get.
#   PBRT_GIT=<a pbrt-v4 git directory> FILESYSTEM_GIT=<wjakob/filesystem git directory> \
#     SRC=/work/pbrt-src BUILD=/work/pbrt-build bash bench/pbrt/build_pbrt.sh
set -euo pipefail
PBRT_GIT=${PBRT_GIT:-/work/.mirror/mmp+pbrt-v4/repo}
SRC=${SRC:-/work/pbrt-src}
BUILD=${BUILD:-/work/pbrt-build}
FILESYSTEM_GIT=${FILESYSTEM_GIT:-/work/.mirror/wjakob+filesystem/repo}  # github wjakob/filesystem

apt-get update
DEBIAN_FRONTEND=noninteractive apt-get install -y libdouble-conversion-dev libstb-dev \
  libdeflate-dev libutf8proc-dev libopenvdb-dev libnanovdb-dev liblodepng-dev libqoi-dev \
  libglfw3-dev libopenexr-dev libimath-dev zlib1g-dev

# Sources. The snapshot used here lacked two large table blobs (src/pbrt/util/bluenoise.cpp,
# pmj02tables.cpp), so every other file is exported and the two are zero-table stubs below.
mkdir -p "$SRC"
git -C "$PBRT_GIT" ls-tree -r HEAD --name-only | grep -v -e bluenoise.cpp -e pmj02tables.cpp \
  > /tmp/pbrt_files.txt
git -C "$PBRT_GIT" archive HEAD $(cat /tmp/pbrt_files.txt) | tar -x -C "$SRC" || true
cd "$SRC"
for f in src/pbrt/util/bluenoise.cpp src/pbrt/util/pmj02tables.cpp; do
  git -C "$PBRT_GIT" cat-file -e HEAD:$f 2>/dev/null && git -C "$PBRT_GIT" show HEAD:$f > $f
done
[ -s src/pbrt/util/bluenoise.cpp ] || cat > src/pbrt/util/bluenoise.cpp <<'EOF'
// Private build: the real blue-noise table blob was absent from the snapshot. Zero table;
// only the PMJ02BN sampler and 8-bit output dithering read it, neither is used here.
#include <pbrt/util/bluenoise.h>
namespace pbrt {
PBRT_CONST uint16_t BlueNoiseTextures[NumBlueNoiseTextures][BlueNoiseResolution][BlueNoiseResolution] = {};
}
EOF
[ -s src/pbrt/util/pmj02tables.cpp ] || cat > src/pbrt/util/pmj02tables.cpp <<'EOF'
// Private build: the real PMJ02BN table blob was absent from the snapshot. Zero table;
// the PMJ02BN sampler is unusable in this build (not used by the comparison).
#include <pbrt/util/pmj02tables.h>
namespace pbrt {
PBRT_CONST uint32_t pmj02bnSamples[nPMJ02bnSets][nPMJ02bnSamples][2] = {};
}
EOF

# Include shims: pbrt includes <qoi/qoi.h>, <lodepng/lodepng.h>, <utf8proc/utf8proc.h>,
# <stb/...>, <filesystem/path.h> and <Ptexture.h>.
S=src/extshim
mkdir -p $S/qoi $S/lodepng $S/utf8proc
ln -sf /usr/include/qoi.h $S/qoi/qoi.h
ln -sf /usr/include/lodepng.h $S/lodepng/lodepng.h
ln -sf /usr/include/utf8proc.h $S/utf8proc/utf8proc.h
ln -sfn /usr/include/stb $S/stb
git -C "$FILESYSTEM_GIT" archive HEAD filesystem | tar -x -C $S/   # header-only, 3 files
# Ptex is not packaged in Debian 12: a stub API (any Ptex texture fails at run time).
cat > $S/Ptexture.h <<'EOF'
// Stub of the Ptex API for a private pbrt-v4 build without the Ptex submodule.
// Ptex textures are not used by the comparison scenes; any use fails at run time.
#pragma once
#include <cstddef>
#include <cstdint>
#include <ostream>
struct PtexErrorHandler {
    virtual ~PtexErrorHandler() {}
    virtual void reportError(const char *error) = 0;
};
namespace Ptex {
struct String {
    const char *c_str() const { return "Ptex support is stubbed out in this build"; }
};
inline std::ostream &operator<<(std::ostream &os, const String &s) { return os << s.c_str(); }
struct PtexInfo { int numFaces = 0; };
class PtexTexture {
  public:
    int numChannels() const { return 0; }
    PtexInfo getInfo() const { return {}; }
    void release() {}
};
class PtexCache {
  public:
    struct Stats {
        uint64_t memUsed = 0, peakMemUsed = 0, filesOpen = 0, peakFilesOpen = 0,
                 filesAccessed = 0, fileReopens = 0, blockReads = 0;
    };
    static PtexCache *create(int, size_t, bool, void *, PtexErrorHandler *) {
        static PtexCache c;
        return &c;
    }
    PtexTexture *get(const char *, String &) { return nullptr; }
    void getStats(Stats &) {}
};
class PtexFilter {
  public:
    enum FilterType { f_point, f_bilinear, f_box, f_gaussian, f_bicubic, f_bspline, f_catmullrom, f_mitchell };
    struct Options { Options(FilterType) {} };
    static PtexFilter *getFilter(PtexTexture *, const Options &) { return nullptr; }
    void eval(float *, int, int, int, float, float, float, float, float, float) {}
    void release() {}
};
}  // namespace Ptex
EOF

# src/ext/CMakeLists.txt: system libraries and the shims instead of the submodules.
cat > src/ext/CMakeLists.txt <<'EOF'
# Private build: third-party submodules replaced by Debian packages / shims in src/extshim.
cmake_minimum_required (VERSION 3.12)
set (SHIM ${CMAKE_CURRENT_SOURCE_DIR}/../extshim)
set (STB_INCLUDE ${SHIM} PARENT_SCOPE)
set (FILESYSTEM_INCLUDE ${SHIM} PARENT_SCOPE)
set (LIBDEFLATE_INCLUDE_DIRS /usr/include PARENT_SCOPE)
set (LIBDEFLATE_LIBRARIES deflate PARENT_SCOPE)
find_package (ZLIB REQUIRED)
set (ZLIB_INCLUDE_DIRS ${ZLIB_INCLUDE_DIRS} PARENT_SCOPE)
set (ZLIB_LIBRARIES ${ZLIB_LIBRARIES} PARENT_SCOPE)
find_package(OpenEXR)
set (PTEX_INCLUDE ${SHIM} PARENT_SCOPE)
set (DOUBLE_CONVERSION_INCLUDE /usr/include PARENT_SCOPE)
set (NANOVDB_INCLUDE /usr/include PARENT_SCOPE)
set (FLIP_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/flip PARENT_SCOPE)
add_library (flip_lib STATIC ${CMAKE_CURRENT_SOURCE_DIR}/flip/flip.cpp)
set (UTF8PROC_INCLUDE ${SHIM} PARENT_SCOPE)
set (QOI_INCLUDE ${SHIM} PARENT_SCOPE)
set (GLFW_INCLUDE /usr/include PARENT_SCOPE)
set (GLAD_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/glad/include PARENT_SCOPE)
add_subdirectory (glad)
EOF
# Top CMakeLists.txt: no submodule checks, lodepng and Ptex from the system / the stub.
python3 - "$SRC/CMakeLists.txt" <<'EOF'
import re, sys
p = sys.argv[1]
s = open(p).read()
s = re.sub(r'check_ext \([^\n]*\n', '', s)
s = s.replace("  src/ext/lodepng/lodepng.cpp\n", "")
s = s.replace("  Ptex_static\n", "")
s = s.replace("  double-conversion\n", "  double-conversion\n  lodepng\n")
open(p, 'w').write(s)
EOF

# CPU only (CUDA is found but disabled without PBRT_OPTIX_PATH).
cmake -S "$SRC" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release
nice cmake --build "$BUILD" -j2 --target pbrt_exe   # ~20 min on 2 shared cores
"$BUILD/pbrt" --help 2>&1 | head -1
