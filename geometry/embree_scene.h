// The Embree 3 scene: an RAII owner of the device and the committed scene, the only code in
// Candela that includes <embree3/rtcore.h>. Errors reported by Embree (through an error callback
// that only records) are checked after every commit and thrown as IoError.
//
// Geometry ids equal the index of the shape in the order added, so hits map back to shapes.
#pragma once

#include <memory>
#include <vector>

#include "geometry/shape.h"
#include "geometry/vec3.h"

namespace candela {

struct SurfaceHit {
    double t = 0;           // ray parameter, m
    Vec3 point;             // world position
    Vec3 normal;            // unit geometric normal of the shape (not flipped toward the ray)
    unsigned shape_id = 0;  // index of the shape in EmbreeScene
    unsigned prim_id = 0;
    double b1 = 0, b2 = 0;  // Embree's barycentrics (u, v) of triangles; 0 for analytic shapes
};

class EmbreeScene {
  public:
    EmbreeScene();
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // Adds a shape (kept alive by the caller) and returns its id; call commit() after the last.
    unsigned add(const Shape& shape);
    void commit();

    // Closest hit along the ray within (t_min, t_max); false if none. Thread-safe after commit.
    bool intersect(const Ray& ray, SurfaceHit* hit) const;
    // True if anything blocks the segment (t_min, t_max). Thread-safe after commit.
    bool occluded(const Ray& ray) const;
    // The raw Embree query, for benchmarks and callers that need only the distance: Embree's
    // float t (m, not refined in double), the shape id and (if non-null) the primitive id.
    bool intersectDistance(const Ray& ray, double* t, unsigned* shape_id,
                           unsigned* prim_id = nullptr) const;

    // Number of shapes added, and the shape behind an id (hit.shape_id).
    unsigned size() const;
    const Shape& shape(unsigned id) const;

    // Scene bounds in m (exact, computed in double from the shapes; zero for an empty scene), for
    // distant and dome lights.
    Vec3 boundsMin() const;
    Vec3 boundsMax() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Offsets a ray origin off a surface to avoid self-intersection (pbrt-v4's error-bounds idea in
// a simple form: a relative epsilon of the coordinates' magnitude along the normal, on the side
// of `direction`): p +- n (kRayOffsetRelative max|p_i| + kRayOffsetAbsolute_m). `n` is unit.
// Use it for points from intersect() (refined in double) or from Shape sampling. A shadow ray
// towards another surface point should stop short of that point by the same offset.
inline constexpr double kRayOffsetRelative = 1e-6;    // ~17 float ulps of the coordinates
inline constexpr double kRayOffsetAbsolute_m = 1e-5;  // floor near the world origin, m
// The offset at p, m: kRayOffsetRelative max|p_i| + kRayOffsetAbsolute_m.
inline double rayOffset_m(const Vec3& p) {
    return kRayOffsetRelative * maxAbsComponent(p) + kRayOffsetAbsolute_m;
}
Vec3 offsetRayOrigin(const Vec3& p, const Vec3& n, const Vec3& direction);

}  // namespace candela
