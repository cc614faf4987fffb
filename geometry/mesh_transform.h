// The affine transform a mesh is placed with (SPEC.md section 3, `"transform"`): either
// translate / rotate_deg / scale (scale first, then rotate about x, then y, then z, degrees,
// right-handed, counter-clockwise looking down the axis, then translate), or a 4x4 matrix
// (Candela extension, for pbrt-v4 imports), row-major and applied to column vectors,
// p' = M p, whose last row must be [0, 0, 0, 1].
//
// Points transform by M, normals by the inverse transpose of its 3x3 part (then renormalised).
// A transform that mirrors (det < 0) would turn counter-clockwise triangles clockwise and so flip
// every winding normal; applyTransform() swaps two corners of each triangle then, so the
// geometric normal keeps pointing out of the surface (pbrt-v4 flips its normals the same way,
// "transform swaps handedness").
#pragma once

#include <array>
#include <string>

#include "geometry/shape.h"

namespace candela {

class MeshTransform {
  public:
    MeshTransform() = default;  // the identity
    // Throws InputError naming the problem for a zero or non-finite scale.
    static MeshTransform fromTrs(const Vec3& translate, const Vec3& rotate_deg, const Vec3& scale);
    // Throws InputError for non-finite entries, a last row other than [0, 0, 0, 1] or a singular
    // 3x3 part. `m` is row-major: m[4 r + c] is row r, column c.
    static MeshTransform fromMatrix(const std::array<double, 16>& m);

    Vec3 point(const Vec3& p) const;
    Vec3 normal(const Vec3& n) const;  // unit, or zero if n is zero
    bool mirrors() const { return determinant_ < 0; }
    bool isIdentity() const;

  private:
    double m_[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    double normal_[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // inverse transpose of the 3x3
    double determinant_ = 1;
    void finish();
};

// Transforms positions and corner normals in place, and reverses the winding if it mirrors.
void applyTransform(TriangleMesh& mesh, const MeshTransform& transform);

}  // namespace candela
