// Mesh formats through Assimp (scene_io/mesh_file.h): a glTF 2.0 quad (.gltf + .bin, and with an
// embedded base64 buffer) and a PLY square (ASCII and binary little-endian) load with the
// triangle count, bounds, normals and UVs the files state (tests/data/scene_io/make_fixtures.py
// writes them; every expected number below is read off that script), and malformed files are
// InputErrors naming the file.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../geometry/test_util.h"
#include "scene_io/mesh_file.h"
#include "support/scratch_dir.h"

using namespace candela;
using candela::test::requireInputError;
namespace fs = std::filesystem;

namespace {

std::string data(const std::string& name) {
    return std::string(CANDELA_TEST_DATA_DIR) + "/scene_io/" + name;
}

struct Bounds {
    Vec3 lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
};
Bounds bounds(const TriangleMesh& m) {
    Bounds b;
    for (unsigned i : m.indices) b.lo = min(b.lo, m.positions[i]), b.hi = max(b.hi, m.positions[i]);
    return b;
}

// The (u, v) stored at every corner that sits at `p` (all must agree); false if no corner does.
bool uvAt(const TriangleMesh& m, const Vec3& p, double* u, double* v) {
    bool found = false;
    for (size_t c = 0; c < m.indices.size(); ++c) {
        if (length(m.positions[m.indices[c]] - p) > 1e-6) continue;
        if (found) {
            CHECK(m.corner_uv[2 * c] == Approx(*u));
            CHECK(m.corner_uv[2 * c + 1] == Approx(*v));
        }
        *u = m.corner_uv[2 * c];
        *v = m.corner_uv[2 * c + 1];
        found = true;
    }
    return found;
}

double area(const TriangleMesh& m) {
    double a = 0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const Vec3& p0 = m.positions[m.indices[t]];
        a += 0.5 *
             length(cross(m.positions[m.indices[t + 1]] - p0, m.positions[m.indices[t + 2]] - p0));
    }
    return a;
}

void checkGltfQuad(const std::string& file) {
    // quad.gltf: 4 vertices (0,0,0) (1,0,0) (1,0,-2) (0,0,-2), indices 0 1 2 0 2 3, normals +y,
    // glTF UVs (0,1) (1,1) (1,0) (0,0) (top-left origin) and the node translation (0, 0.5, 0).
    const MeshFile f = readMeshFile(data(file));
    REQUIRE(f.parts.size() == 1);
    const TriangleMesh& m = f.parts[0].mesh;
    CHECK(m.indices.size() == 6);  // 2 triangles
    const Bounds b = bounds(m);
    CHECK(b.lo.x == Approx(0).margin(1e-12));
    CHECK(b.hi.x == Approx(1));
    CHECK(b.lo.y == Approx(0.5));  // translated
    CHECK(b.hi.y == Approx(0.5));
    CHECK(b.lo.z == Approx(-2));
    CHECK(b.hi.z == Approx(0).margin(1e-12));
    CHECK(area(m) == Approx(2.0));
    // Candela's v grows upward (bottom-left origin): v = 1 - v_glTF.
    const struct {
        Vec3 p;
        double u, v;
    } corners[] = {
        {{0, 0.5, 0}, 0, 0}, {{1, 0.5, 0}, 1, 0}, {{1, 0.5, -2}, 1, 1}, {{0, 0.5, -2}, 0, 1}};
    REQUIRE(m.corner_uv.size() == 12);
    for (const auto& c : corners) {
        double u = -1, v = -1;
        REQUIRE(uvAt(m, c.p, &u, &v));
        CHECK(u == Approx(c.u).margin(1e-12));
        CHECK(v == Approx(c.v).margin(1e-12));
    }
    REQUIRE(m.corner_normals.size() == 6);
    for (const Vec3& n : m.corner_normals) CHECK(n.y == Approx(1.0));
    // Winding: (p1 - p0) x (p2 - p0) = (1,0,0) x (1,0,-2) = (0, 2, 0), +y like the normals.
    auto shape = makeMesh(m, file);
    CHECK(shape->normalAt({0.5, 0.5, -1}, 0).y == Approx(1.0));
}

void checkPlySquare(const std::string& file) {
    // square_*.ply: vertices (x y z u v) (0 0 0 0 0) (1 0 0 1 0) (1 1 0 1 1) (0 1 0 0 1)
    // (0.5 1.5 0 0.5 1.5); faces 4 0 1 2 3 (a quad: 2 triangles) and 3 3 2 4: 3 triangles,
    // area 1 + 0.25, bounds [0, 1] x [0, 1.5] x {0}, no normals.
    const MeshFile f = readMeshFile(data(file));
    REQUIRE(f.parts.size() == 1);
    const TriangleMesh& m = f.parts[0].mesh;
    CHECK(m.indices.size() == 9);
    CHECK(area(m) == Approx(1.25));
    const Bounds b = bounds(m);
    CHECK(b.lo.x == Approx(0).margin(1e-12));
    CHECK(b.hi.x == Approx(1));
    CHECK(b.lo.y == Approx(0).margin(1e-12));
    CHECK(b.hi.y == Approx(1.5));
    CHECK(b.hi.z == Approx(0).margin(1e-12));
    CHECK(m.corner_normals.empty());
    const double expected[5][5] = {{0, 0, 0, 0, 0},
                                   {1, 0, 0, 1, 0},
                                   {1, 1, 0, 1, 1},
                                   {0, 1, 0, 0, 1},
                                   {0.5, 1.5, 0, 0.5, 1.5}};
    for (const auto& e : expected) {
        double u = -1, v = -1;
        REQUIRE(uvAt(m, {e[0], e[1], e[2]}, &u, &v));
        CHECK(u == Approx(e[3]).margin(1e-12));
        CHECK(v == Approx(e[4]).margin(1e-12));
    }
    auto shape = makeMesh(m, file);
    for (unsigned t = 0; t < 3; ++t) CHECK(shape->normalAt({0.5, 0.5, 0}, t).z == Approx(1.0));
}

}  // namespace

TEST_CASE("glTF quad with an external .bin: triangles, bounds, UVs and normals as written",
          "[io]") {
    checkGltfQuad("quad.gltf");
}

TEST_CASE("glTF with an embedded base64 buffer: the same quad per primitive", "[io]") {
    // materials.gltf: the quad buffer four times, one primitive per material.
    const MeshFile f = readMeshFile(data("materials.gltf"));
    REQUIRE(f.parts.size() == 4);
    for (const MeshFilePart& p : f.parts) {
        CHECK(p.mesh.indices.size() == 6);
        CHECK(area(p.mesh) == Approx(2.0));
        CHECK(bounds(p.mesh).lo.y == Approx(0.5));
    }
    CHECK(mergeParts(f).indices.size() == 24);
}

TEST_CASE("PLY ASCII and binary little-endian: the same square with its u, v", "[io]") {
    checkPlySquare("square_ascii.ply");
    checkPlySquare("square_binary.ply");
}

TEST_CASE("a transform applies to file meshes too", "[io]") {
    const MeshFile f = readMeshFile(data("square_ascii.ply"),
                                    MeshTransform::fromTrs({10, 0, 0}, {0, 0, 0}, {2, 2, 2}));
    const Bounds b = bounds(f.parts[0].mesh);
    CHECK(b.lo.x == Approx(10));
    CHECK(b.hi.y == Approx(3));
}

TEST_CASE("malformed or missing mesh files: InputError naming the file", "[io]") {
    requireInputError([] { readMeshFile(data("no_such_mesh.ply")); },
                      "no_such_mesh.ply: no such mesh file");
    requireInputError([] { readMeshFile(data("truncated_binary.ply")); }, "truncated_binary.ply: ");
    requireInputError([] { readMeshFile(data("wrong_count.ply")); }, "wrong_count.ply: ");
    requireInputError([] { readMeshFile(data("not_an_image.png")); }, "not_an_image.png: ");
}

TEST_CASE("binary PLY data shorter than its header says: InputError at once", "[io]") {
    // A face list of 2^31 - 1 entries in a 60-byte file took Assimp 17 GB and a minute to find
    // the file corrupt.
    const fs::path& dir = test::processScratchDir("candela-test-ply-binary");
    const std::string header =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
        "property float y\nproperty float z\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n";
    const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    // The header (edited by `edit`: a substring and its replacement), the three vertices, then
    // `face_bytes`.
    auto write = [&](const std::string& name, const std::string& face_bytes,
                     const std::string& edit_from = "", const std::string& edit_to = "") {
        std::string h = header;
        if (!edit_from.empty()) h.replace(h.find(edit_from), edit_from.size(), edit_to);
        std::ofstream out((dir / name).string(), std::ios::binary);
        out << h;
        out.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
        out << face_bytes;
        return (dir / name).string();
    };
    const int32_t indices[3] = {0, 1, 2};
    const std::string index_bytes(reinterpret_cast<const char*>(indices), 12);
    const std::string good_face = std::string(1, '\3') + index_bytes;
    // The well-formed file reads (the walk over the data agrees with Assimp).
    CHECK(readMeshFile(write("good.ply", good_face)).parts.at(0).mesh.indices.size() == 3);
    // Its face's list cut short, and missing.
    requireInputError([&] { readMeshFile(write("cut.ply", good_face.substr(0, 9))); },
                      "cut.ply: malformed PLY: item 0 of 'face' has a list of 3 entries, more "
                      "than the file holds");
    requireInputError([&] { readMeshFile(write("noface.ply", "")); },
                      "noface.ply: malformed PLY: its binary data ends before the 1 'face'");
    // A list length of 2^31 - 1 (the header's length type made int).
    const int32_t huge = 0x7fffffff;
    const std::string huge_face =
        std::string(reinterpret_cast<const char*>(&huge), 4) + index_bytes;
    requireInputError(
        [&] { readMeshFile(write("big.ply", huge_face, "list uchar int", "list int int")); },
        "big.ply: malformed PLY: item 0 of 'face' has a list of 2147483647");
    // Two billion faces declared in a file of 49 bytes.
    requireInputError(
        [&] {
            readMeshFile(write("many.ply", good_face, "element face 1", "element face 2000000000"));
        },
        "many.ply: malformed PLY: its binary data ends before the 2000000000 'face'");
}

TEST_CASE("PLY headers Assimp would loop on or misread: InputError, never a hang", "[io]") {
    const fs::path& dir = test::processScratchDir("candela-test-ply-headers");
    auto write = [&](const char* name, const char* text) {
        std::ofstream((dir / name).string(), std::ios::binary) << text;
        return (dir / name).string();
    };
    // Assimp 5.2 never returns on this one (an element with items but no properties).
    const std::string no_properties =
        write("no_properties.ply", "ply\nformat ascii 1.0\nelement vertex 3\nend_header\nhello\n");
    requireInputError([&] { readMeshFile(no_properties); },
                      "malformed PLY: element 'vertex' has 3 items but no properties");
    const std::string no_end = write("no_end.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
    requireInputError([&] { readMeshFile(no_end); }, "malformed PLY: the header has no end_header");
    const std::string no_z = write("no_z.ply",
                                   "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                   "property float y\nend_header\n0 0\n");
    requireInputError([&] { readMeshFile(no_z); }, "malformed PLY: the vertices have no 'z'");
}

TEST_CASE("a .gltf whose .bin is missing: InputError naming the file", "[io]") {
    const fs::path& dir = test::processScratchDir("candela-test-gltf-without-bin");
    fs::copy_file(data("quad.gltf"), dir / "quad.gltf", fs::copy_options::overwrite_existing);
    requireInputError([&] { readMeshFile((dir / "quad.gltf").string()); }, "quad.gltf: ");
}
