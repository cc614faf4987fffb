// The Embree scene: exact intersection distances and normals, spheres seen from inside, grazing
// and missing rays, no self-intersection after offsetRayOrigin on large and far-away geometry,
// occluded() agreeing with intersect(), bounds, and thread safety.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <thread>

#include "geometry/embree_scene.h"
#include "geometry/sampling.h"
#include "geometry/shape.h"
#include "test_util.h"

using namespace candela;
using candela::test::Rng;

namespace {

Ray ray(const Vec3& o, const Vec3& d, double t_min = 0, double t_max = 1e30) {
    return Ray{o, normalize(d), t_min, t_max};
}

}  // namespace

TEST_CASE("Ray-sphere distances from outside, inside, grazing and missing", "[analytic]") {
    auto ball = makeSphere({0, 0, 0}, 1, false);
    auto room = makeSphere({0, 0, 20}, 10, true);  // inside: a closed room
    EmbreeScene scene;
    CHECK(scene.add(*ball) == 0);
    CHECK(scene.add(*room) == 1);
    scene.commit();
    CHECK(scene.size() == 2);
    CHECK(&scene.shape(1) == room.get());
    SurfaceHit hit;

    // Head on from z = -5: t = 5 - r = 4, outward normal -z.
    REQUIRE(scene.intersect(ray({0, 0, -5}, {0, 0, 1}), &hit));
    CHECK(hit.shape_id == 0);
    CHECK(hit.t == Approx(4.0).epsilon(1e-12));
    CHECK(hit.normal.z == Approx(-1.0).epsilon(1e-12));
    // t_min past the front face: the back face at t = 6.
    REQUIRE(scene.intersect(ray({0, 0, -5}, {0, 0, 1}, 4.5), &hit));
    CHECK(hit.t == Approx(6.0).epsilon(1e-12));
    // t_max short of the sphere: nothing, and nothing occludes.
    CHECK_FALSE(scene.intersect(ray({0, 0, -5}, {0, 0, 1}, 0, 3.9), &hit));
    CHECK_FALSE(scene.occluded(ray({0, 0, -5}, {0, 0, 1}, 0, 3.9)));
    CHECK(scene.occluded(ray({0, 0, -5}, {0, 0, 1}, 0, 4.1)));
    // From inside the ball: the far wall at distance r - |o| along the ray.
    REQUIRE(scene.intersect(ray({0, 0.5, 0}, {0, 1, 0}), &hit));
    CHECK(hit.t == Approx(0.5).epsilon(1e-12));
    CHECK(hit.normal.y == Approx(1.0).epsilon(1e-12));  // not flipped toward the ray

    // Inside the room: from its centre every direction hits the wall at t = 10 with the normal
    // facing the centre.
    Rng rng(41);
    for (int i = 0; i < 1000; ++i) {
        const Vec3 w = sampleUniformSphere(rng.uniform(), rng.uniform());
        REQUIRE(scene.intersect(Ray{{0, 0, 20}, w}, &hit));
        CHECK(hit.shape_id == 1);
        CHECK(hit.t == Approx(10.0).epsilon(1e-12));
        CHECK(dot(hit.normal, w) == Approx(-1.0).epsilon(1e-9));
    }
    // Off-centre in the room, along +x from (3, 0, 20): t = 10 - 3 = 7.
    REQUIRE(scene.intersect(ray({3, 0, 20}, {1, 0, 0}), &hit));
    CHECK(hit.t == Approx(7.0).epsilon(1e-12));
    CHECK(hit.normal.x == Approx(-1.0).epsilon(1e-12));

    // Grazing: a ray at height h passes the ball at distance h; t = 5 - sqrt(1 - h^2).
    const double h = 0.999999;
    REQUIRE(scene.intersect(ray({-5, h, 0}, {1, 0, 0}), &hit));
    CHECK(hit.shape_id == 0);
    CHECK(hit.t == Approx(5 - std::sqrt(1 - h * h)).epsilon(1e-9));
    CHECK_FALSE(scene.intersect(ray({-5, 1.000001, 0}, {1, 0, 0}), &hit));
    // Missing: pointing away.
    CHECK_FALSE(scene.intersect(ray({0, 0, -5}, {0, 0, -1}), &hit));
    CHECK_FALSE(scene.intersect(ray({0, 0, -5}, {0, 1, 0}), &hit));
}

TEST_CASE("Small far-away sphere: distances are exact in double", "[analytic]") {
    // r = 1 cm at 1 km: a float intersector would be off by ~1e-4 m; the refined distance is
    // 1000 - 0.01 to double precision.
    auto s = makeSphere({1000, 0, 0}, 0.01, false);
    EmbreeScene scene;
    scene.add(*s);
    scene.commit();
    SurfaceHit hit;
    REQUIRE(scene.intersect(ray({0, 0, 0}, {1, 0, 0}), &hit));
    CHECK(hit.t == Approx(999.99).epsilon(1e-13));
    CHECK(hit.normal.x == Approx(-1.0).epsilon(1e-12));
}

TEST_CASE("Ray-rectangle and ray-disk distances, edges and misses", "[analytic]") {
    auto rect = makeRectangle({-1, -1, 2}, {2, 0, 0}, {0, 2, 0});  // z = 2, normal +z
    auto disk = makeDisk({0, 0, -3}, {0, 0, -1}, 0.5);             // z = -3, normal -z
    EmbreeScene scene;
    scene.add(*rect);
    scene.add(*disk);
    scene.commit();
    SurfaceHit hit;
    REQUIRE(scene.intersect(ray({0.3, 0.4, 0}, {0, 0, 1}), &hit));
    CHECK(hit.shape_id == 0);
    CHECK(hit.t == Approx(2.0).epsilon(1e-12));
    CHECK(hit.normal.z == Approx(1.0));
    CHECK(hit.point.x == Approx(0.3).epsilon(1e-12));
    // Oblique: from the origin towards (0.9, 0.9, 2): t = |(0.9, 0.9, 2)|.
    REQUIRE(scene.intersect(ray({0, 0, 0}, {0.9, 0.9, 2}), &hit));
    CHECK(hit.t == Approx(length(Vec3(0.9, 0.9, 2))).epsilon(1e-12));
    CHECK(scene.intersect(ray({0.999, -0.999, 0}, {0, 0, 1}), &hit));   // just inside a corner
    CHECK_FALSE(scene.intersect(ray({1.001, 0, 0}, {0, 0, 1}), &hit));  // just outside an edge
    // Nearly grazing: 1e-3 rad from the plane, hits at t = 1 / sin(1e-3) from z = 1 ... inside.
    const double a = 1e-3;
    REQUIRE(scene.intersect(ray({-0.9, 0, 2 - std::sin(a) * 1.5}, {std::cos(a), 0, std::sin(a)}),
                            &hit));
    CHECK(hit.t == Approx(1.5).epsilon(1e-9));

    REQUIRE(scene.intersect(ray({0.49, 0, 0}, {0, 0, -1}), &hit));
    CHECK(hit.shape_id == 1);
    CHECK(hit.t == Approx(3.0).epsilon(1e-12));
    CHECK(hit.normal.z == Approx(-1.0));
    CHECK_FALSE(scene.intersect(ray({0.51, 0, 0}, {0, 0, -1}), &hit));
    CHECK_FALSE(scene.intersect(ray({0, 0.36, 0}, {0, 0.36, -1}), &hit));  // hits z=-3 at r=1.44
    // Rays in the disk's plane never report it.
    CHECK_FALSE(scene.intersect(ray({-2, 0, -3}, {1, 0, 0}), &hit));
}

TEST_CASE("Scene bounds enclose every shape exactly", "[analytic]") {
    auto s = makeSphere({1, 2, 3}, 0.5, false);
    auto d = makeDisk({-4, 0, 0}, {1, 0, 0}, 2);  // extends +-2 in y and z, 0 in x
    auto r = makeRectangle({0, 0, 10}, {1, 0, 0}, {0, 1, 0});
    EmbreeScene scene;
    scene.add(*s);
    scene.add(*d);
    scene.add(*r);
    scene.commit();
    CHECK(scene.boundsMin().x == Approx(-4.0));
    CHECK(scene.boundsMin().y == Approx(-2.0));
    CHECK(scene.boundsMin().z == Approx(-2.0));
    CHECK(scene.boundsMax().x == Approx(1.5));
    CHECK(scene.boundsMax().y == Approx(2.5));
    CHECK(scene.boundsMax().z == Approx(10.0));
    EmbreeScene empty;
    empty.commit();
    SurfaceHit hit;
    CHECK_FALSE(empty.intersect(ray({0, 0, 0}, {1, 0, 0}), &hit));
    CHECK(empty.boundsMin() == Vec3(0, 0, 0));
}

namespace {

// Shoots `n` rays from points on `shape` (half from area samples, half from intersect() hits of
// rays aimed at those samples from `eye`), offset with offsetRayOrigin, in random directions on
// either side of the surface. Counts rays that hit the same shape closer than `min_distance`.
int selfHits(const Shape& shape, const Vec3& eye, uint64_t seed, int n, double min_distance) {
    EmbreeScene scene;
    scene.add(shape);
    scene.commit();
    Rng rng(seed);
    int bad = 0;
    for (int i = 0; i < n; ++i) {
        ShapeSample s = shape.sampleArea(rng.uniform(), rng.uniform());
        Vec3 p = s.point, nn = s.normal;
        if (i % 2 == 1) {
            SurfaceHit hit;
            if (!scene.intersect(Ray{eye, normalize(s.point - eye)}, &hit)) continue;
            p = hit.point;
            nn = hit.normal;
        }
        const Frame frame = Frame::fromNormal(nn);
        Vec3 w = frame.toWorld(sampleCosineHemisphere(rng.uniform(), rng.uniform()));
        if (rng.uniform() < 0.5) w = -w;  // leave from either side
        SurfaceHit hit;
        if (scene.intersect(Ray{offsetRayOrigin(p, nn, w), w}, &hit) && hit.t < min_distance) ++bad;
    }
    return bad;
}

}  // namespace

TEST_CASE("No self-intersection after offsetRayOrigin", "[statistical]") {
    const int n = 20000;
    SECTION("rectangle 100 m wide at x = 1000 m") {
        auto r = makeRectangle({1000, -50, -50}, {0, 100, 0}, {0, 0, 100});
        CHECK(selfHits(*r, {0, 3, 7}, 51, n, 1e30) == 0);
    }
    SECTION("tilted rectangle far from the origin") {
        // Not axis-aligned, so the plane is not exactly representable in float.
        const Vec3 u = Vec3(30, 10, -5), v = cross(Vec3(0.3, 1, 0.2), u) * 0.7;
        auto r = makeRectangle({1234.5, -987.6, 2001.3}, u, v);
        CHECK(selfHits(*r, {1200, -900, 1950}, 52, n, 1e30) == 0);
    }
    SECTION("1 km ground mesh near the origin, points near the origin") {
        TriangleMesh m{{{-500, 0, -500}, {500, 0.01, -500}, {500, 0, 500}, {-500, -0.01, 500}},
                       {0, 2, 1, 0, 3, 2},
                       {},
                       {}};
        auto ground = makeMesh(m, "ground");
        CHECK(selfHits(*ground, {0.3, 1.7, 0.2}, 53, n, 1e30) == 0);
    }
    SECTION("disk far away") {
        auto d = makeDisk({-800, 600, 300}, {1, 2, 3}, 5);
        CHECK(selfHits(*d, {-790, 610, 320}, 54, n, 1e30) == 0);
    }
    SECTION("outside of a sphere (rays leaving outward never come back)") {
        auto s = makeSphere({500, 500, 0}, 2, false);
        EmbreeScene scene;
        scene.add(*s);
        scene.commit();
        Rng rng(55);
        int bad = 0;
        for (int i = 0; i < n; ++i) {
            const ShapeSample ss = s->sampleArea(rng.uniform(), rng.uniform());
            const Vec3 w = Frame::fromNormal(ss.normal).toWorld(
                sampleCosineHemisphere(rng.uniform(), rng.uniform()));
            SurfaceHit hit;
            if (scene.intersect(Ray{offsetRayOrigin(ss.point, ss.normal, w), w}, &hit)) ++bad;
        }
        CHECK(bad == 0);
    }
    SECTION("inside a room sphere: rays cross to the far wall, never the near one") {
        const double radius = 5;
        auto room = makeSphere({100, -200, 50}, radius, true);
        EmbreeScene scene;
        scene.add(*room);
        scene.commit();
        Rng rng(56);
        int bad = 0;
        for (int i = 0; i < n; ++i) {
            const ShapeSample ss = room->sampleArea(rng.uniform(), rng.uniform());
            const Vec3 w = Frame::fromNormal(ss.normal).toWorld(
                sampleCosineHemisphere(rng.uniform(), rng.uniform()));
            SurfaceHit hit;
            const Ray r{offsetRayOrigin(ss.point, ss.normal, w), w};
            // The far root of |o + t w - c| = r from the offset origin (which sits a few mm
            // inside the wall): t = -b + sqrt(b^2 - (|f|^2 - r^2)), f = o - c, b = f . w.
            const Vec3 f = r.origin - Vec3(100, -200, 50);
            const double b = dot(f, w);
            const double far = -b + std::sqrt(b * b - (dot(f, f) - radius * radius));
            if (!scene.intersect(r, &hit) || std::abs(hit.t - far) > 1e-9 * far) ++bad;
        }
        CHECK(bad == 0);
    }
}

TEST_CASE("occluded() agrees with intersect()", "[statistical]") {
    auto ball = makeSphere({0, 0, 0}, 1, false);
    auto room = makeSphere({0, 0, 0}, 6, true);
    auto rect = makeRectangle({-2, -2, 2}, {4, 0, 0}, {0, 4, 0});
    auto disk = makeDisk({2, 0, 0}, {1, 0.5, 0}, 1);
    TriangleMesh tri{{{-3, -1, -1}, {-3, 1, -1}, {-3, 0, 1}}, {0, 1, 2}, {}, {}};
    auto mesh = makeMesh(tri, "tri");
    EmbreeScene scene;
    for (const Shape* s : {ball.get(), room.get(), rect.get(), disk.get(), mesh.get()})
        scene.add(*s);
    scene.commit();
    Rng rng(61);
    int hits = 0, disagreements = 0;
    for (int i = 0; i < 20000; ++i) {
        const Vec3 o{rng.uniform() * 8 - 4, rng.uniform() * 8 - 4, rng.uniform() * 8 - 4};
        const Vec3 w = sampleUniformSphere(rng.uniform(), rng.uniform());
        const Ray r{o, w, 0, rng.uniform() * 8};
        SurfaceHit hit;
        const bool h = scene.intersect(r, &hit);
        hits += h;
        if (h != scene.occluded(r)) ++disagreements;
        if (h) CHECK(hit.t <= r.t_max);
    }
    CHECK(disagreements == 0);
    CHECK(hits > 1000);  // the comparison means something
}

TEST_CASE("intersect() is thread-safe after commit", "[statistical]") {
    auto ball = makeSphere({0, 0, 0}, 1, false);
    auto rect = makeRectangle({-2, -2, 2}, {4, 0, 0}, {0, 4, 0});
    EmbreeScene scene;
    scene.add(*ball);
    scene.add(*rect);
    scene.commit();
    const int n = 20000;
    auto trace = [&](std::vector<double>* out) {
        Rng rng(71);
        for (int i = 0; i < n; ++i) {
            const Vec3 w = sampleUniformSphere(rng.uniform(), rng.uniform());
            SurfaceHit hit;
            out->push_back(scene.intersect(Ray{{0, 0, -3}, w}, &hit) ? hit.t : -1);
        }
    };
    std::vector<double> a, b, c;
    std::thread t1(trace, &a), t2(trace, &b);
    t1.join();
    t2.join();
    trace(&c);
    CHECK(a == c);
    CHECK(b == c);
}

TEST_CASE("Scenes must be committed - shapes added later need another commit", "[analytic]") {
    auto a = makeSphere({0, 0, 5}, 1, false);
    auto b = makeRectangle({-1, -1, 2}, {2, 0, 0}, {0, 2, 0});
    EmbreeScene scene;
    scene.add(*a);
    SurfaceHit hit;
    CHECK_THROWS_AS(scene.intersect(ray({0, 0, 0}, {0, 0, 1}), &hit), std::logic_error);
    scene.commit();
    REQUIRE(scene.intersect(ray({0, 0, 0}, {0, 0, 1}), &hit));
    CHECK(hit.shape_id == 0);
    CHECK(scene.add(*b) == 1);
    CHECK_THROWS_AS(scene.occluded(ray({0, 0, 0}, {0, 0, 1})), std::logic_error);
    scene.commit();
    REQUIRE(scene.intersect(ray({0, 0, 0}, {0, 0, 1}), &hit));
    CHECK(hit.shape_id == 1);
    CHECK(hit.t == Approx(2.0));
    // The raw query: Embree's float distance, the shape and primitive ids.
    double t = 0;
    unsigned id = 99, prim = 99;
    REQUIRE(scene.intersectDistance(ray({0.5, 0.5, 0}, {0, 0, 1}), &t, &id, &prim));
    CHECK(t == Approx(2.0).epsilon(1e-6));
    CHECK(id == 1);
    CHECK(prim < 2);
}
