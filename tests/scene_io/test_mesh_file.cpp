// Mesh files through Assimp (scene_io/mesh_file.h). OBJ: quads triangulated, the unit cube's area
// 6 and outward winding, the transform order (scale, rotate x then y then z, translate), and bad
// files as InputError "<path>: <what>" (these were tinyobjloader's tests, kept unchanged).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "../geometry/test_util.h"
#include "geometry/embree_scene.h"
#include "geometry/mesh_transform.h"
#include "geometry/shape.h"
#include "scene_io/mesh_file.h"

using namespace candela;

namespace {

std::string data(const std::string& name) {
    return std::string(CANDELA_TEST_DATA_DIR) + "/geometry/" + name;
}

// The OBJ tests' old entry point: every part of the file as one mesh.
TriangleMesh loadObj(const std::string& path, const MeshTransform& t = {}) {
    return mergeParts(readMeshFile(path, t));
}

MeshTransform trs(const Vec3& translate, const Vec3& rotate_deg, const Vec3& scale) {
    return MeshTransform::fromTrs(translate, rotate_deg, scale);
}

void checkOutwardCube(const Shape& cube, const Vec3& center) {
    const TriangleMesh& m = *cube.triangles();
    for (unsigned t = 0; t < m.indices.size() / 3; ++t) {
        const Vec3 c = (m.positions[m.indices[3 * t]] + m.positions[m.indices[3 * t + 1]] +
                        m.positions[m.indices[3 * t + 2]]) /
                       3.0;
        CHECK(dot(cube.normalAt(c, t), c - center) > 0);
    }
}

}  // namespace

TEST_CASE("OBJ cube of quads: 12 triangles, area 6, outward", "[analytic][io]") {
    const TriangleMesh m = loadObj(data("cube_quads.obj"));
    CHECK(m.positions.size() == 8);
    CHECK(m.indices.size() == 36);  // 6 quads -> 12 triangles
    auto cube = makeMesh(m, "cube_quads.obj");
    CHECK(cube->area_m2() == Approx(6.0));
    checkOutwardCube(*cube, {0.5, 0.5, 0.5});
    EmbreeScene scene;
    scene.add(*cube);
    scene.commit();
    SurfaceHit hit;
    REQUIRE(scene.intersect(Ray{{0.3, 0.6, -2}, {0, 0, 1}}, &hit));
    CHECK(hit.t == Approx(2.0).epsilon(1e-12));
    CHECK(hit.normal.z == Approx(-1.0));
    REQUIRE(scene.intersect(Ray{{0.3, 0.6, 0.5}, {0, 0, 1}}, &hit));  // from inside
    CHECK(hit.t == Approx(0.5).epsilon(1e-12));
    CHECK(hit.normal.z == Approx(1.0));
}

TEST_CASE("OBJ with mixed triangles, quads, v/vt/vn and negative indices", "[analytic][io]") {
    const TriangleMesh m = loadObj(data("cube_mixed.obj"));
    CHECK(m.indices.size() == 36);
    auto cube = makeMesh(m, "cube_mixed.obj");
    CHECK(cube->area_m2() == Approx(6.0));
    checkOutwardCube(*cube, {0.5, 0.5, 0.5});
}

TEST_CASE("OBJ transform: scale, then rotate x, y, z (degrees), then translate", "[analytic][io]") {
    // Scale 2 multiplies the cube's area by 4: 24 m2.
    CHECK(makeMesh(loadObj(data("cube_quads.obj"), trs({0, 0, 0}, {0, 0, 0}, {2, 2, 2})), "c")
              ->area_m2() == Approx(24.0));

    // triangle.obj vertex 1 is (0,1,0). Rx(90): (0,1,0) -> (0,0,1); then Ry(90): (0,0,1) ->
    // (1,0,0). The opposite order (y first) would give (0,0,1). Then translate by (10,20,30).
    TriangleMesh m = loadObj(data("triangle.obj"), trs({10, 20, 30}, {90, 90, 0}, {1, 1, 1}));
    CHECK(m.positions[0].x == Approx(11.0));
    CHECK(m.positions[0].y == Approx(20.0));
    CHECK(m.positions[0].z == Approx(30.0));
    // Rz(90) maps (1,0,0) to (0,1,0) (counter-clockwise about +z).
    m = loadObj(data("triangle.obj"), trs({0, 0, 0}, {0, 0, 90}, {1, 1, 1}));
    CHECK(m.positions[1].x == Approx(0.0).margin(1e-12));
    CHECK(m.positions[1].y == Approx(1.0));
    // Non-uniform scale applies before rotation: scale x by 3, then Rz(90): (1,0,0) -> (0,3,0).
    m = loadObj(data("triangle.obj"), trs({0, 0, 0}, {0, 0, 90}, {3, 1, 1}));
    CHECK(m.positions[1].y == Approx(3.0));
}

TEST_CASE("Bad OBJ files throw InputError naming the file and the problem", "[io]") {
    using candela::test::requireInputError;
    requireInputError([] { loadObj(data("does_not_exist.obj")); }, "does_not_exist.obj");
    requireInputError([] { loadObj(data("does_not_exist.obj")); }, "no such mesh file");
    requireInputError([] { loadObj(data("bad_index.obj")); }, "bad_index.obj: ");
    requireInputError([] { loadObj(data("bad_index.obj")); }, "bad_index.obj: ");
    requireInputError([] { loadObj(data("bad_index.obj")); }, "out of range");
    requireInputError([] { loadObj(data("no_faces.obj")); }, "no_faces.obj: ");
    requireInputError([] { loadObj(data("no_faces.obj")); }, "no faces");
    requireInputError([&] { trs({0, 0, 0}, {0, 0, 0}, {1, 0, 1}); }, "scale");
}

TEST_CASE("OBJ texture coordinates give the mesh's u tangent", "[analytic][io]") {
    // uv_quad.obj: the quad's u grows from (0,0,0) to (0,0,-1), so dp/du = (0, 0, -1) on both
    // triangles; the cube (with no vt) has no coordinates.
    const TriangleMesh m = loadObj(data("uv_quad.obj"));
    REQUIRE(m.corner_uv.size() == m.indices.size() * 2);
    const auto quad = makeMesh(m, "uv_quad");
    for (unsigned prim = 0; prim < 2; ++prim) {
        const Vec3 t = quad->tangentAt({0.5, 0, -0.5}, prim);
        CHECK(t.x == Approx(0).margin(1e-12));
        CHECK(t.y == Approx(0).margin(1e-12));
        CHECK(t.z == Approx(-1).margin(1e-12));
    }
    CHECK(loadObj(data("cube_quads.obj")).corner_uv.empty());
}
