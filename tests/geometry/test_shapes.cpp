// Shapes: areas against their closed forms, area and solid-angle sampling (pdfs integrate to 1 over
// the directions that hit the shape; E[1/pdf] is the subtended solid angle), and bad input.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "geometry/embree_scene.h"
#include "geometry/sampling.h"
#include "geometry/shape.h"
#include "test_util.h"

using namespace candela;
using candela::test::Rng;
using candela::test::Stats;

namespace {

// The receiving normal the shapes' sampling takes: only LightSampling::Product reads it.
const Vec3 kAnyNormal(0, 0, 1);

// A unit cube [0,1]^3 with outward counter-clockwise triangles.
TriangleMesh unitCube() {
    TriangleMesh m;
    for (int i = 0; i < 8; ++i) m.positions.push_back(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
    // Quads as (a, b, c, d) counter-clockwise seen from outside.
    const unsigned quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads)
        m.indices.insert(m.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    return m;
}

// Monte Carlo estimate of  int sum_hits pdfSolidAngle(ref, kAnyNormal, hit) dw  over all
// directions; directions that miss contribute 0. Closed form: 1 for every shape (the pdf of
// sampleSolidAngle, normalised over the points it can produce).
Stats integratePdfOverDirections(const Shape& shape, const Vec3& ref, uint64_t seed, int n) {
    EmbreeScene scene;
    scene.add(shape);
    scene.commit();
    // Importance: directions uniform in the cone around the shape's bounding sphere when `ref`
    // is outside it (weight 1 / pdf_cone), else uniform over the sphere (weight 4 pi). Both
    // cover every direction that can hit the shape.
    const Vec3 center = (scene.boundsMin() + scene.boundsMax()) * 0.5;
    const double radius = 0.5 * length(scene.boundsMax() - scene.boundsMin()) * 1.001;
    const double dist = length(center - ref);
    const bool cone = dist > radius * 1.01;
    const double cos_max = cone ? std::sqrt(1 - radius * radius / (dist * dist)) : -1;
    const double weight = cone ? 1 / uniformConePdf(cos_max) : 1 / uniformSpherePdf();
    const Frame frame = Frame::fromNormal((center - ref) / dist);
    Rng rng(seed);
    Stats s;
    for (int i = 0; i < n; ++i) {
        const Vec3 w = frame.toWorld(sampleUniformCone(rng.uniform(), rng.uniform(), cos_max));
        // Sum over every crossing of the ray with the shape: area sampling can produce hidden
        // points too (the back of a cube seen from outside), with their own density.
        double value = 0;
        Ray ray{ref, w};
        SurfaceHit hit;
        for (int k = 0; k < 16 && scene.intersect(ray, &hit); ++k) {
            value += shape.pdfSolidAngle(ref, kAnyNormal, hit.point, hit.normal,
                                         LightSampling::SolidAngle) *
                     weight;
            ray.origin = offsetRayOrigin(hit.point, hit.normal, w);  // continue past the hit
        }
        s.add(value);
    }
    return s;
}

// E[1/pdf] over sampleSolidAngle = the solid angle the shape subtends (sr); also checks each
// sample's pdf equals pdfSolidAngle() at the sampled point and that the point is visible.
Stats solidAngleFromSamples(const Shape& shape, const Vec3& ref, uint64_t seed, int n) {
    Rng rng(seed);
    Stats s;
    for (int i = 0; i < n; ++i) {
        const ShapeSample ss = shape.sampleSolidAngle(ref, kAnyNormal, rng.uniform(), rng.uniform(),
                                                      LightSampling::SolidAngle);
        REQUIRE(ss.pdf > 0);
        REQUIRE(shape.pdfSolidAngle(ref, kAnyNormal, ss.point, ss.normal,
                                    LightSampling::SolidAngle) == Approx(ss.pdf).epsilon(1e-9));
        REQUIRE(length(ss.normal) == Approx(1.0).epsilon(1e-12));
        s.add(1.0 / ss.pdf);
    }
    return s;
}

}  // namespace

TEST_CASE("Shape areas match their closed forms", "[analytic]") {
    CHECK(makeSphere({1, 2, 3}, 0.5, false)->area_m2() == Approx(4 * kPi * 0.25));  // 4 pi r^2
    CHECK(makeSphere({1, 2, 3}, 2.0, true)->area_m2() == Approx(4 * kPi * 4));
    CHECK(makeDisk({0, 0, 0}, {0, 0, 2}, 0.3)->area_m2() == Approx(kPi * 0.09));  // pi r^2
    // |u x v| for a skewed parallelogram: |(2,0,0) x (1,3,0)| = 6.
    CHECK(makeRectangle({0, 0, 0}, {2, 0, 0}, {1, 3, 0})->area_m2() == Approx(6.0));
    CHECK(makeMesh(unitCube(), "cube")->area_m2() == Approx(6.0));  // 6 unit faces
}

TEST_CASE("Normals follow the documented orientation", "[analytic]") {
    auto rect = makeRectangle({0, 0, 0}, {0, 0, 1}, {1, 0, 0});  // u x v = z x x = +y
    CHECK(rect->normalAt({0.5, 0, 0.5}, 0).y == Approx(1.0));
    CHECK(rect->triangles()->indices.size() == 6);
    auto out = makeSphere({0, 0, 0}, 2, false);
    auto room = makeSphere({0, 0, 0}, 2, true);
    CHECK(out->normalAt({0, 2, 0}, 0).y == Approx(1.0));
    CHECK(room->normalAt({0, 2, 0}, 0).y == Approx(-1.0));  // inside: faces the centre
    auto disk = makeDisk({0, 0, 0}, {0, 0, -3}, 1);
    CHECK(disk->normalAt({0, 0, 0}, 0).z == Approx(-1.0));
    auto cube = makeMesh(unitCube(), "cube");
    const TriangleMesh& m = *cube->triangles();
    for (unsigned t = 0; t < m.indices.size() / 3; ++t) {
        const Vec3 c = (m.positions[m.indices[3 * t]] + m.positions[m.indices[3 * t + 1]] +
                        m.positions[m.indices[3 * t + 2]]) /
                       3.0;
        CHECK(dot(cube->normalAt(c, t), c - Vec3(0.5, 0.5, 0.5)) > 0);  // outward
    }
}

TEST_CASE("Area samples lie on the shape with pdf 1/area", "[analytic]") {
    Rng rng(21);
    auto sphere = makeSphere({1, 0, 0}, 2, false);
    auto rect = makeRectangle({0, 0, 1}, {2, 0, 0}, {0, 3, 0});
    auto disk = makeDisk({0, 0, 5}, {1, 1, 0}, 0.5);
    auto cube = makeMesh(unitCube(), "cube");
    for (int i = 0; i < 2000; ++i) {
        const double u1 = rng.uniform(), u2 = rng.uniform();
        ShapeSample s = sphere->sampleArea(u1, u2);
        CHECK(length(s.point - Vec3(1, 0, 0)) == Approx(2.0).epsilon(1e-12));
        CHECK(s.pdf == Approx(1 / (16 * kPi)));
        s = rect->sampleArea(u1, u2);
        CHECK(s.point.z == 1.0);
        CHECK((s.point.x >= 0 && s.point.x <= 2 && s.point.y >= 0 && s.point.y <= 3));
        s = disk->sampleArea(u1, u2);
        CHECK(std::abs(dot(s.point - Vec3(0, 0, 5), s.normal)) < 1e-12);
        CHECK(length(s.point - Vec3(0, 0, 5)) <= 0.5 + 1e-12);
        s = cube->sampleArea(u1, u2);
        const Vec3 d = abs(s.point - Vec3(0.5, 0.5, 0.5));
        CHECK(maxAbsComponent(d) == Approx(0.5).epsilon(1e-12));  // on a face of the cube
        CHECK(s.pdf == Approx(1.0 / 6));
    }
}

TEST_CASE("Cube area samples are spread evenly over its faces", "[statistical]") {
    // Each of the 6 faces has probability 1/6; binomial standard error sqrt(p (1 - p) / n).
    auto cube = makeMesh(unitCube(), "cube");
    Rng rng(22);
    const int n = 60000;
    int counts[6] = {};
    for (int i = 0; i < n; ++i) {
        const ShapeSample s = cube->sampleArea(rng.uniform(), rng.uniform());
        const Vec3& nn = s.normal;
        const int axis = std::abs(nn.x) > 0.5 ? 0 : (std::abs(nn.y) > 0.5 ? 1 : 2);
        counts[2 * axis + (nn[axis] > 0 ? 1 : 0)]++;
    }
    const double sigma = std::sqrt((1.0 / 6) * (5.0 / 6) / n);
    for (int c : counts) CHECK(std::abs(c / double(n) - 1.0 / 6) < 4 * sigma);
}

TEST_CASE("Solid-angle pdfs integrate to 1 over the directions that hit the shape",
          "[statistical]") {
    // int_{S^2} pdf_sr(w) [w hits the shape] dw = 1 for every shape (the pdf is normalised over
    // the directions it can produce), estimated with 200k uniform directions and checked
    // against 4 standard errors (and a 2% bound on the standard error, so the check has teeth).
    const int n = 200000;
    struct Case {
        const char* name;
        std::unique_ptr<Shape> shape;
        Vec3 ref;
    };
    Case cases[] = {
        {"sphere from outside (cone)", makeSphere({0, 0, 0}, 1, false), {0, 0, 1.7}},
        {"sphere from inside (area)", makeSphere({0, 0, 0}, 1, false), {0.3, -0.2, 0.5}},
        {"room sphere from inside", makeSphere({1, 2, 3}, 4, true), {2, 1, 5}},
        {"rectangle", makeRectangle({-1, -1, 0}, {2, 0, 0}, {0, 1.5, 0}), {0.2, 0.1, 0.8}},
        {"disk", makeDisk({0, 0, 0}, {0.3, 0, 1}, 1), {0.1, 0.2, -0.6}},
        {"cube from outside", makeMesh(unitCube(), "cube"), {1.5, 1.2, 1.9}},
        {"cube from inside", makeMesh(unitCube(), "cube"), {0.3, 0.6, 0.5}},
    };
    uint64_t seed = 100;
    for (const Case& c : cases) {
        const Stats s = integratePdfOverDirections(*c.shape, c.ref, seed++, n);
        INFO(c.name << ": integral = " << s.mean() << " +- " << s.stderr_());
        if (std::getenv("CANDELA_TEST_VERBOSE")) {
            std::printf("%s: %.5f +- %.5f\n", c.name, s.mean(), s.stderr_());
        }
        CHECK(std::abs(s.mean() - 1.0) < 4 * s.stderr_() + 1e-12);
        CHECK(s.stderr_() < 0.02);
    }
}

TEST_CASE("E[1/pdf] of solid-angle samples is the subtended solid angle", "[statistical]") {
    const int n = 100000;
    SECTION("sphere: Omega = 2 pi (1 - sqrt(1 - r^2/d^2))") {
        // The cone pdf is constant, so 1/pdf is exactly Omega for every sample.
        auto sphere = makeSphere({0, 0, 0}, 1, false);
        const double d = 3;
        const double omega = 2 * kPi * (1 - std::sqrt(1 - 1 / (d * d)));
        const Stats s = solidAngleFromSamples(*sphere, {0, d, 0}, 31, n);
        CHECK(s.mean() == Approx(omega).epsilon(1e-9));
        // Every sampled point is the visible (near) one: the ray to it hits it first.
        EmbreeScene scene;
        scene.add(*sphere);
        scene.commit();
        Rng rng(32);
        for (int i = 0; i < 1000; ++i) {
            const ShapeSample ss = sphere->sampleSolidAngle(
                {0, d, 0}, kAnyNormal, rng.uniform(), rng.uniform(), LightSampling::SolidAngle);
            const Vec3 w = ss.point - Vec3(0, d, 0);
            SurfaceHit hit;
            // Rays to the cone's rim graze the sphere; they must still hit (or barely miss).
            if (scene.intersect(Ray{{0, d, 0}, normalize(w)}, &hit)) {
                CHECK(hit.t == Approx(length(w)).epsilon(1e-6));
            }
            CHECK(dot(ss.normal, w) <= 1e-9);  // faces the reference point
        }
    }
    SECTION("tiny far sphere keeps its digits: Omega ~ pi r^2 / d^2") {
        auto sphere = makeSphere({1000, 0, 0}, 1e-3, false);
        const double sin2 = 1e-12;  // (r/d)^2
        const double omega = 2 * kPi * sin2 / (1 + std::sqrt(1 - sin2));
        const Stats s = solidAngleFromSamples(*sphere, {0, 0, 0}, 33, 1000);
        CHECK(s.mean() == Approx(omega).epsilon(1e-9));
    }
    SECTION("rectangle on its axis: Omega = 4 asin(a b / sqrt((a^2 + d^2)(b^2 + d^2)))") {
        const double a = 0.5, b = 1.0, d = 0.7;  // half sides and distance
        auto rect = makeRectangle({-a, -b, 0}, {2 * a, 0, 0}, {0, 2 * b, 0});
        const double omega = 4 * std::asin(a * b / std::sqrt((a * a + d * d) * (b * b + d * d)));
        const Stats s = solidAngleFromSamples(*rect, {0, 0, d}, 34, n);
        INFO(s.mean() << " +- " << s.stderr_() << " vs " << omega);
        // Solid-angle sampling (test_rectangle_solid_angle.cpp): 1/pdf is Omega for every
        // sample, so the standard error is 0 and only rounding remains.
        CHECK(std::abs(s.mean() - omega) <= 4 * s.stderr_() + 1e-9 * omega);
    }
    SECTION("disk on its axis: Omega = 2 pi (1 - d / sqrt(d^2 + r^2))") {
        const double r = 0.8, d = 0.5;
        auto disk = makeDisk({0, 0, 0}, {0, 0, 1}, r);
        const double omega = 2 * kPi * (1 - d / std::sqrt(d * d + r * r));
        const Stats s = solidAngleFromSamples(*disk, {0, 0, -d}, 35, n);  // from behind
        INFO(s.mean() << " +- " << s.stderr_() << " vs " << omega);
        CHECK(std::abs(s.mean() - omega) < 4 * s.stderr_());
    }
    SECTION("inside a room sphere: Omega = 4 pi") {
        auto room = makeSphere({0, 0, 0}, 2, true);
        const Stats s = solidAngleFromSamples(*room, {0.5, 0.3, -1}, 36, n);
        INFO(s.mean() << " +- " << s.stderr_());
        CHECK(std::abs(s.mean() - 4 * kPi) < 4 * s.stderr_());
    }
}

TEST_CASE("Edge-on area samples have pdf 0", "[analytic]") {
    auto rect = makeRectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    const ShapeSample s = rect->sampleSolidAngle({5, 0.5, 0}, kAnyNormal, 0.3, 0.4,
                                                 LightSampling::SolidAngle);  // ref in the plane
    CHECK(s.pdf == 0.0);
    CHECK(rect->pdfSolidAngle({5, 0.5, 0}, kAnyNormal, {0.5, 0.5, 0}, {0, 0, 1},
                              LightSampling::SolidAngle) == 0.0);
}

TEST_CASE("Degenerate shapes throw InputError naming the problem", "[analytic]") {
    using candela::test::requireInputError;
    const double nan = std::nan("");
    requireInputError([] { makeSphere({0, 0, 0}, 0, false); }, "radius");
    requireInputError([] { makeSphere({0, 0, 0}, -1, true); }, "radius");
    requireInputError([&] { makeSphere({nan, 0, 0}, 1, false); }, "center");
    requireInputError([&] { makeSphere({0, 0, 0}, nan, false); }, "radius");
    requireInputError([] { makeRectangle({0, 0, 0}, {0, 0, 0}, {0, 1, 0}); }, "edge_u");
    requireInputError([] { makeRectangle({0, 0, 0}, {1, 0, 0}, {0, 0, 0}); }, "edge_v");
    requireInputError([] { makeRectangle({0, 0, 0}, {1, 0, 0}, {-2, 0, 0}); }, "parallel");
    requireInputError([&] { makeRectangle({0, 0, 0}, {1, nan, 0}, {0, 1, 0}); }, "edge_u");
    requireInputError([] { makeDisk({0, 0, 0}, {0, 0, 0}, 1); }, "normal");
    requireInputError([] { makeDisk({0, 0, 0}, {0, 0, 1}, 0); }, "radius");
    requireInputError([&] { makeDisk({0, 0, 0}, {0, 0, 1}, nan); }, "radius");
    requireInputError([] { makeMesh({}, "room.obj"); }, "room.obj");
    requireInputError([] { makeMesh({}, "room.obj"); }, "empty");
    requireInputError(
        [] {
            makeMesh({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 3}, {}, {}}, "m");
        },
        "out of range");
    requireInputError(
        [] {
            makeMesh({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1}, {}, {}}, "m");
        },
        "multiple of 3");
    requireInputError(
        [&] {
            makeMesh({{{0, 0, 0}, {1, nan, 0}, {0, 1, 0}}, {0, 1, 2}, {}, {}}, "m");
        },
        "not finite");
    requireInputError(
        [] {
            makeMesh({{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {0, 1, 2}, {}, {}}, "m");
        },
        "zero area");
}

TEST_CASE("Zero-area triangles are dropped from a mesh", "[analytic]") {
    TriangleMesh m{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}}, {0, 1, 3, 0, 1, 2}, {}, {}};
    auto mesh = makeMesh(m, "m");
    CHECK(mesh->triangles()->indices.size() == 3);
    CHECK(mesh->area_m2() == Approx(0.5));
    CHECK(mesh->normalAt({0.2, 0.2, 0}, 0).z == Approx(1.0));
}

TEST_CASE("Closed shapes: spheres and watertight meshes - rectangles, disks, open meshes not",
          "[analytic]") {
    CHECK(makeSphere({0, 0, 0}, 1, false)->isClosed());
    CHECK(makeMesh(unitCube(), "cube")->isClosed());
    CHECK_FALSE(makeRectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0})->isClosed());
    CHECK_FALSE(makeDisk({0, 0, 0}, {0, 0, 1}, 1)->isClosed());
    // The cube without its last face (two triangles) is open.
    TriangleMesh open = unitCube();
    open.indices.resize(open.indices.size() - 6);
    CHECK_FALSE(makeMesh(open, "open cube")->isClosed());
    // Repeated vertices (one set per face, as OBJ exporters write) still weld into a closed cube.
    TriangleMesh split;
    const TriangleMesh cube = unitCube();
    for (unsigned idx : cube.indices) {
        split.indices.push_back(static_cast<unsigned>(split.positions.size()));
        split.positions.push_back(cube.positions[idx]);
    }
    CHECK(makeMesh(split, "split cube")->isClosed());
}

TEST_CASE("u tangents: rectangle edge_u, sphere longitude, mesh dp/du from UVs", "[analytic]") {
    const auto near = [](const Vec3& a, const Vec3& b) { return length(a - b) < 1e-12; };
    auto rect = makeRectangle({0, 0, 0}, {2, 0, 0}, {0, 0, -3});
    CHECK(near(rect->tangentAt({1, 0, -1}, 0), {1, 0, 0}));
    // Sphere: at (0, 0, 1) (longitude 0 about +y) the longitude increases toward +x.
    auto sphere = makeSphere({0, 0, 0}, 1, false);
    CHECK(near(sphere->tangentAt({0, 0, 1}, 0), {1, 0, 0}));
    CHECK(near(sphere->tangentAt({1, 0, 0}, 0), {0, 0, -1}));
    // At a pole the fixed frame of the normal, still orthogonal to it.
    CHECK(std::abs(dot(sphere->tangentAt({0, 1, 0}, 0), Vec3(0, 1, 0))) < 1e-12);
    // Mesh: a triangle in the xy plane whose u runs along +y (u = y, v = -x) has tangent +y.
    TriangleMesh tri{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2}, {0, 0, 0, -1, 1, 0}, {}};
    CHECK(near(makeMesh(tri, "uv")->tangentAt({0.2, 0.2, 0}, 0), {0, 1, 0}));
    // Without UVs, the fixed rule: orthogonal to the normal, unit.
    TriangleMesh bare{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2}, {}, {}};
    const Vec3 t = makeMesh(bare, "bare")->tangentAt({0.2, 0.2, 0}, 0);
    CHECK(std::abs(t.z) < 1e-12);
    CHECK(length(t) == Approx(1.0));
}

TEST_CASE("Closure tells outward from inward winding", "[analytic]") {
    using C = Shape::Closure;
    CHECK(makeMesh(unitCube(), "cube")->closure() == C::Outward);
    CHECK(makeSphere({0, 0, 0}, 1, false)->closure() == C::Outward);
    CHECK(makeSphere({0, 0, 0}, 1, true)->closure() == C::Inward);
    // Every triangle reversed: the same surface wound clockwise seen from outside.
    TriangleMesh inward = unitCube();
    for (size_t t = 0; t < inward.indices.size(); t += 3)
        std::swap(inward.indices[t + 1], inward.indices[t + 2]);
    CHECK(makeMesh(inward, "inward cube")->closure() == C::Inward);
    // One face reversed: watertight but inconsistently wound, not a closed surface.
    TriangleMesh mixed = unitCube();
    std::swap(mixed.indices[1], mixed.indices[2]);
    std::swap(mixed.indices[4], mixed.indices[5]);
    CHECK(makeMesh(mixed, "mixed cube")->closure() == C::Open);
}

TEST_CASE("Mesh texture coordinates per metre: sqrt of uv area over world area", "[analytic]") {
    // A 2 x 2 m square with u, v from 0 to 1: each triangle has world area 2 m2 and uv area 1/2,
    // so uv_per_m = sqrt(0.5 / 2) = 0.5 /m (one texture repeat spans 2 m). Stretched to 8 x 2 m
    // with the same UVs: sqrt(0.5 / 8) = 0.25 /m. Without UVs: 0.
    TriangleMesh quad{{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}},
                      {0, 1, 2, 0, 2, 3},
                      {0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1},
                      {}};
    auto mesh = makeMesh(quad, "quad");
    for (unsigned prim : {0u, 1u})
        CHECK(mesh->shadingAt({1, 1, 0}, prim, 0.3, 0.3).uv_per_m == Approx(0.5));
    for (Vec3& p : quad.positions) p.x *= 4;
    CHECK(makeMesh(quad, "long quad")->shadingAt({4, 1, 0}, 1, 0.3, 0.3).uv_per_m == Approx(0.25));
    TriangleMesh bare{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2}, {}, {}};
    CHECK(makeMesh(bare, "bare")->shadingAt({0.2, 0.2, 0}, 0, 0.2, 0.2).uv_per_m == 0.0);
}
