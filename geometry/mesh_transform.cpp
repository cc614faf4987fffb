#include "geometry/mesh_transform.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "spectral/constants.h"
#include "spectral/error.h"

namespace candela {

MeshTransform MeshTransform::fromTrs(const Vec3& translate, const Vec3& rotate_deg,
                                     const Vec3& scale) {
    for (double s : {scale.x, scale.y, scale.z}) {
        if (!std::isfinite(s) || s == 0)
            throw InputError("transform scale must be finite and non-zero");
    }
    // M = T Rz Ry Rx S.
    const double ax = rotate_deg.x * kRadiansPerDegree, ay = rotate_deg.y * kRadiansPerDegree,
                 az = rotate_deg.z * kRadiansPerDegree;
    const double cx = std::cos(ax), sx = std::sin(ax), cy = std::cos(ay), sy = std::sin(ay),
                 cz = std::cos(az), sz = std::sin(az);
    const double rx[3][3] = {{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}};
    const double ry[3][3] = {{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}};
    const double rz[3][3] = {{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}};
    double ryx[3][3], r[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            ryx[i][j] = 0;
            for (int k = 0; k < 3; ++k) ryx[i][j] += ry[i][k] * rx[k][j];
        }
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            r[i][j] = 0;
            for (int k = 0; k < 3; ++k) r[i][j] += rz[i][k] * ryx[k][j];
        }
    MeshTransform t;
    const double s[3] = {scale.x, scale.y, scale.z};
    const double tr[3] = {translate.x, translate.y, translate.z};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) t.m_[i][j] = r[i][j] * s[j];
        t.m_[i][3] = tr[i];
    }
    for (double x : tr)
        if (!std::isfinite(x)) throw InputError("transform translate must be finite");
    t.finish();
    return t;
}

MeshTransform MeshTransform::fromMatrix(const std::array<double, 16>& m) {
    for (int i = 0; i < 16; ++i) {
        if (!std::isfinite(m[i])) {
            std::ostringstream s;
            s << "transform matrix entry " << i << " (row " << i / 4 << ", column " << i % 4
              << ") is not finite";
            throw InputError(s.str());
        }
    }
    if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1) {
        std::ostringstream s;
        s << "transform matrix: the last row must be [0, 0, 0, 1] (an affine transform), got ["
          << m[12] << ", " << m[13] << ", " << m[14] << ", " << m[15] << "]";
        throw InputError(s.str());
    }
    MeshTransform t;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) t.m_[i][j] = m[4 * i + j];
    t.finish();
    return t;
}

void MeshTransform::finish() {
    const auto& a = m_;
    // Cofactor matrix C of the 3x3 part A: inverse transpose = C / det(A).
    double c[3][3];
    c[0][0] = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    c[0][1] = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    c[0][2] = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    c[1][0] = a[0][2] * a[2][1] - a[0][1] * a[2][2];
    c[1][1] = a[0][0] * a[2][2] - a[0][2] * a[2][0];
    c[1][2] = a[0][1] * a[2][0] - a[0][0] * a[2][1];
    c[2][0] = a[0][1] * a[1][2] - a[0][2] * a[1][1];
    c[2][1] = a[0][2] * a[1][0] - a[0][0] * a[1][2];
    c[2][2] = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    determinant_ = a[0][0] * c[0][0] + a[0][1] * c[0][1] + a[0][2] * c[0][2];
    double scale = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) scale = std::max(scale, std::abs(a[i][j]));
    if (!(std::abs(determinant_) > 1e-12 * scale * scale * scale))
        throw InputError("transform is singular (its 3x3 part has determinant 0)");
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) normal_[i][j] = c[i][j] / determinant_;
}

Vec3 MeshTransform::point(const Vec3& p) const {
    return {m_[0][0] * p.x + m_[0][1] * p.y + m_[0][2] * p.z + m_[0][3],
            m_[1][0] * p.x + m_[1][1] * p.y + m_[1][2] * p.z + m_[1][3],
            m_[2][0] * p.x + m_[2][1] * p.y + m_[2][2] * p.z + m_[2][3]};
}

Vec3 MeshTransform::normal(const Vec3& n) const {
    const Vec3 r{normal_[0][0] * n.x + normal_[0][1] * n.y + normal_[0][2] * n.z,
                 normal_[1][0] * n.x + normal_[1][1] * n.y + normal_[1][2] * n.z,
                 normal_[2][0] * n.x + normal_[2][1] * n.y + normal_[2][2] * n.z};
    const double len = length(r);
    return len > 0 ? r / len : Vec3();
}

bool MeshTransform::isIdentity() const {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j)
            if (m_[i][j] != (i == j ? 1.0 : 0.0)) return false;
    return true;
}

void applyTransform(TriangleMesh& mesh, const MeshTransform& t) {
    if (t.isIdentity()) return;
    for (Vec3& p : mesh.positions) p = t.point(p);
    for (Vec3& n : mesh.corner_normals) n = t.normal(n);
    if (!t.mirrors()) return;
    // Swap corners 1 and 2 of every triangle, with their per-corner data.
    for (size_t c = 0; c + 2 < mesh.indices.size(); c += 3) {
        std::swap(mesh.indices[c + 1], mesh.indices[c + 2]);
        if (!mesh.corner_uv.empty()) {
            std::swap(mesh.corner_uv[2 * (c + 1)], mesh.corner_uv[2 * (c + 2)]);
            std::swap(mesh.corner_uv[2 * (c + 1) + 1], mesh.corner_uv[2 * (c + 2) + 1]);
        }
        if (!mesh.corner_normals.empty())
            std::swap(mesh.corner_normals[c + 1], mesh.corner_normals[c + 2]);
    }
}

}  // namespace candela
