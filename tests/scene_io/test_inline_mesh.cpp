// The inline mesh form and the "matrix" transform (Candela extensions, scene_io/scene_meshes.h):
// positions, indices, per-vertex UVs and normals as given, the matrix applied as p' = M p with
// normals by the inverse transpose, mirrors keeping the outward winding, and every bad array an
// InputError naming the file, the line and the key path.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "scene_io/scene_loader.h"
#include "spectral/error.h"

using namespace candela;
using Catch::Contains;

namespace {

LoadedScene load(const std::string& text) {
    return loadSceneFromText(text, "inline.json", CANDELA_TEST_DATA_DIR "/scene_io");
}

// One mesh shape (the JSON object's keys after "type") in a minimal scene; the shape starts on
// line 4.
std::string withMesh(const std::string& keys) {
    return "{\"format\": \"candela/1\",\n"
           "\"materials\": {\"w\": {\"type\": \"diffuse\", \"albedo\": 0.5}},\n"
           "\"shapes\": [\n"
           "{\"type\": \"mesh\", \"material\": \"w\", " +
           keys + "}\n]}";
}

const char* kQuad =
    R"("positions": [0, 0, 0,  2, 0, 0,  2, 0, 1,  0, 0, 1], "indices": [0, 2, 1, 0, 3, 2])";

const TriangleMesh& meshOf(const LoadedScene& s, unsigned id = 0) {
    return *s.scene->shape(id).shape->triangles();
}

// `line`: where the offending value is (the shape starts on line 4).
void requireError(const std::string& text, const std::string& a, const std::string& b,
                  int line = 4) {
    try {
        load(text);
        FAIL("no InputError for: " << text);
    } catch (const InputError& e) {
        INFO(e.what());
        CHECK_THAT(e.what(), Contains("inline.json:" + std::to_string(line) + ": ") &&
                                 Contains(a) && Contains(b));
    }
}

}  // namespace

TEST_CASE("inline mesh: positions and indices as written", "[io]") {
    const LoadedScene s = load(withMesh(kQuad));
    const Shape& quad = *s.scene->shape(0).shape;
    // A 2 m x 1 m quad in the y = 0 plane, wound (0, 2, 1): normal (2,0,1)x(2,0,0) = +y.
    CHECK(quad.area_m2() == Approx(2.0));
    CHECK(quad.normalAt({1, 0, 0.5}, 0).y == Approx(1.0));
    CHECK(meshOf(s).positions.size() == 4);
    CHECK(meshOf(s).indices == std::vector<unsigned>{0, 2, 1, 0, 3, 2});
    CHECK_FALSE(quad.hasUv());
}

TEST_CASE("inline mesh: per-vertex UVs and normals become per-corner, interpolated", "[io]") {
    const LoadedScene s = load(withMesh(
        std::string(kQuad) +
        R"(, "uv": [0, 0,  1, 0,  1, 1,  0, 1], "normals": [0, 1, 0,  1, 1, 0,  1, 1, 0,  0, 1, 0])"));
    const Shape& quad = *s.scene->shape(0).shape;
    REQUIRE(quad.hasUv());
    // Triangle 0 is vertices (0, 2, 1): at barycentrics (b1, b2) = (0.5, 0.25) the point is
    // 0.25 p0 + 0.5 p2 + 0.25 p1 = (1.5, 0, 0.5) with u = 0.5 * 1 + 0.25 * 1 = 0.75,
    // v = 0.5 * 1 = 0.5, and the normal 0.25 (0,1,0) + 0.75 (1,1,0)/sqrt 2 normalised.
    const ShadingDetail d = quad.shadingAt({1.5, 0, 0.5}, 0, 0.5, 0.25);
    CHECK(d.u == Approx(0.75));
    CHECK(d.v == Approx(0.5));
    const double nx = 0.75 / std::sqrt(2.0), ny = 0.25 + 0.75 / std::sqrt(2.0);
    CHECK(d.normal.x == Approx(nx / std::hypot(nx, ny)));
    CHECK(d.normal.y == Approx(ny / std::hypot(nx, ny)));
    // The u tangent is dp/du: u grows along +x.
    CHECK(quad.tangentAt({1, 0, 0.5}, 0).x == Approx(1.0));
}

TEST_CASE("transform matrix: p' = M p (row-major), normals by the inverse transpose", "[io]") {
    // M scales x by 2 and translates by (1, 2, 3): vertex (2, 0, 1) -> (5, 2, 4). A normal
    // (1, 1, 0) goes to M^-T (1, 1, 0) = (0.5, 1, 0), normalised.
    const LoadedScene s = load(withMesh(std::string(kQuad) +
                                        R"(, "normals": [1, 1, 0,  1, 1, 0,  1, 1, 0,  1, 1, 0],
             "transform": {"matrix": [2, 0, 0, 1,  0, 1, 0, 2,  0, 0, 1, 3,  0, 0, 0, 1]})"));
    const TriangleMesh& m = meshOf(s);
    CHECK(m.positions[2].x == Approx(5.0));
    CHECK(m.positions[2].y == Approx(2.0));
    CHECK(m.positions[2].z == Approx(4.0));
    CHECK(s.scene->shape(0).shape->area_m2() == Approx(4.0));
    CHECK(m.corner_normals[0].x == Approx(0.5 / std::sqrt(1.25)));
    CHECK(m.corner_normals[0].y == Approx(1.0 / std::sqrt(1.25)));
}

TEST_CASE("a mirroring matrix keeps the geometric normal pointing the same way out", "[io]") {
    // y -> -y mirrors the quad onto itself (it lies in y = 0); a mirror flips windings, which
    // the loader undoes, so the normal stays the mirror image of +y... which for a mirror of
    // the plane y = 0 is -y: the surface's outside is mirrored too.
    const LoadedScene s = load(withMesh(
        std::string(kQuad) +
        R"(, "transform": {"matrix": [1, 0, 0, 0,  0, -1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]})"));
    CHECK(s.scene->shape(0).shape->normalAt({1, 0, 0.5}, 0).y == Approx(-1.0));
    // Mirrored in x instead (the plane maps to itself, outside stays +y).
    const LoadedScene t = load(withMesh(
        std::string(kQuad) +
        R"(, "transform": {"matrix": [-1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]})"));
    CHECK(t.scene->shape(0).shape->normalAt({-1, 0, 0.5}, 0).y == Approx(1.0));
}

TEST_CASE("translate / rotate_deg / scale still work on inline meshes", "[io]") {
    const LoadedScene s = load(
        withMesh(std::string(kQuad) + R"(, "transform": {"translate": [0, 5, 0], "scale": 3})"));
    CHECK(meshOf(s).positions[1].x == Approx(6.0));
    CHECK(meshOf(s).positions[1].y == Approx(5.0));
}

TEST_CASE("bad inline meshes: InputError with file, line and key path", "[io]") {
    requireError(withMesh(R"("positions": [0, 0, 0, 1, 0], "indices": [0, 1, 2])"),
                 "shapes[0].positions", "multiple of 3");
    requireError(withMesh(R"("positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1, 3])"),
                 "shapes[0].indices[2]", "out of range");
    requireError(withMesh(R"("positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, -1, 2])"),
                 "shapes[0].indices[1]", "out of range");
    requireError(withMesh(R"("positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1])"),
                 "shapes[0].indices", "multiple of 3");
    requireError(withMesh(R"("positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1.5, 2])"),
                 "shapes[0].indices[1]", "integer");
    // JSON has no NaN; an overflowing literal is infinite and as bad.
    requireError(withMesh(R"("positions": [0, 0, 0, 1e999, 0, 0, 0, 1, 0], "indices": [0, 1, 2])"),
                 "shapes[0].positions[3]", "finite");
    requireError(withMesh(R"("positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1, 2],
                             "uv": [0, 0, 1, 0])"),
                 "shapes[0].uv", "expected 6", 5);
    requireError(withMesh(R"("positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1, 2],
                             "normals": [0, 0, 1, 0, 0, 1])"),
                 "shapes[0].normals", "expected 9", 5);
    requireError(withMesh(R"("positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1, 2],
                             "normals": [0, 0, 1, 0, 0, 0, 0, 0, 1])"),
                 "shapes[0].normals[3]", "zero", 5);
    requireError(withMesh(R"("positions": [0, 0, 0, 1, 0, 0, 2, 0, 0], "indices": [0, 1, 2])"),
                 "shapes[0]", "zero area");
    requireError(withMesh(R"("positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1, 2],
                             "transform": {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]})"),
                 "shapes[0].transform.matrix", "16 numbers", 5);
    requireError(withMesh(R"("positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1, 2],
                             "transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1]})"),
                 "shapes[0].transform.matrix", "last row", 5);
    requireError(withMesh(R"("positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1, 2],
                             "transform": {"matrix": [1,0,0,0, 0,0,0,0, 0,0,1,0, 0,0,0,1]})"),
                 "shapes[0].transform.matrix", "singular", 5);
    requireError(withMesh(R"("positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1, 2],
                             "transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1],
                                           "scale": 2})"),
                 "shapes[0].transform.scale", "unknown key", 6);
    requireError(withMesh(R"("file": "x.obj", "positions": [0, 0, 0], "indices": [0, 0, 0])"),
                 "shapes[0].file", "not both");
    requireError(withMesh(R"("indices": [0, 1, 2])"), "shapes[0].positions", "missing");
}

TEST_CASE("an inline mesh without a material is an error", "[io]") {
    try {
        load("{\"format\": \"candela/1\",\n\"shapes\": [\n\n{\"type\": \"mesh\", " +
             std::string(kQuad) + "}]}");
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Contains("inline.json:4") && Contains("shapes[0].material"));
    }
}
