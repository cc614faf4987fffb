// 4x4 transforms as pbrt-v4 builds them (src/pbrt/util/transform.cpp): row-major m[row][col]
// acting on column vectors, statements post-multiplying the current transform (CTM = CTM * M).
// `Transform`/`ConcatTransform` take their 16 numbers column by column (pbrt transposes them).
#pragma once

#include <array>
#include <cmath>

#include "geometry/vec3.h"

namespace candela {

struct PbrtMatrix {
    std::array<std::array<double, 4>, 4> m{
        {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};

    PbrtMatrix operator*(const PbrtMatrix& b) const {
        PbrtMatrix r;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                double s = 0;
                for (int k = 0; k < 4; ++k) s += m[i][k] * b.m[k][j];
                r.m[i][j] = s;
            }
        return r;
    }
    Vec3 point(const Vec3& p) const {
        const double x = m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3];
        const double y = m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3];
        const double z = m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3];
        const double w = m[3][0] * p.x + m[3][1] * p.y + m[3][2] * p.z + m[3][3];
        return w == 1 ? Vec3(x, y, z) : Vec3(x / w, y / w, z / w);
    }
    Vec3 vector(const Vec3& v) const {
        return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
                m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
    }
    // Normals transform by the inverse transpose of the 3x3 part (here: its cofactor matrix, the
    // same up to the positive factor |det| and the sign of det).
    Vec3 normal(const Vec3& n) const {
        const auto& a = m;
        const double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
        const double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
        const double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
        const double c10 = a[0][2] * a[2][1] - a[0][1] * a[2][2];
        const double c11 = a[0][0] * a[2][2] - a[0][2] * a[2][0];
        const double c12 = a[0][1] * a[2][0] - a[0][0] * a[2][1];
        const double c20 = a[0][1] * a[1][2] - a[0][2] * a[1][1];
        const double c21 = a[0][2] * a[1][0] - a[0][0] * a[1][2];
        const double c22 = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        const double s = det3() < 0 ? -1.0 : 1.0;
        return Vec3(c00 * n.x + c01 * n.y + c02 * n.z, c10 * n.x + c11 * n.y + c12 * n.z,
                    c20 * n.x + c21 * n.y + c22 * n.z) *
               s;
    }
    double det3() const {
        const auto& a = m;
        return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
               a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
               a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    }
    bool swapsHandedness() const { return det3() < 0; }
    // Gauss-Jordan with partial pivoting; false if singular.
    bool inverse(PbrtMatrix* out) const {
        double a[4][8];
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 8; ++j) a[i][j] = j < 4 ? m[i][j] : (j - 4 == i ? 1.0 : 0.0);
        for (int c = 0; c < 4; ++c) {
            int p = c;
            for (int r = c + 1; r < 4; ++r)
                if (std::abs(a[r][c]) > std::abs(a[p][c])) p = r;
            if (!(std::abs(a[p][c]) > 1e-300)) return false;
            if (p != c)
                for (int j = 0; j < 8; ++j) std::swap(a[p][j], a[c][j]);
            const double inv = 1.0 / a[c][c];
            for (int j = 0; j < 8; ++j) a[c][j] *= inv;
            for (int r = 0; r < 4; ++r)
                if (r != c) {
                    const double f = a[r][c];
                    for (int j = 0; j < 8; ++j) a[r][j] -= f * a[c][j];
                }
        }
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) out->m[i][j] = a[i][j + 4];
        return true;
    }

    static PbrtMatrix translate(const Vec3& d) {
        PbrtMatrix r;
        r.m[0][3] = d.x;
        r.m[1][3] = d.y;
        r.m[2][3] = d.z;
        return r;
    }
    static PbrtMatrix scale(const Vec3& s) {
        PbrtMatrix r;
        r.m[0][0] = s.x;
        r.m[1][1] = s.y;
        r.m[2][2] = s.z;
        return r;
    }
    // pbrt-v4 Rotate(theta, axis): right-handed rotation by theta degrees about the normalised
    // axis.
    static PbrtMatrix rotate(double theta_deg, const Vec3& axis_in) {
        const Vec3 a = normalize(axis_in);
        const double t = theta_deg * M_PI / 180.0;
        const double s = std::sin(t), c = std::cos(t);
        PbrtMatrix r;
        r.m[0][0] = a.x * a.x + (1 - a.x * a.x) * c;
        r.m[0][1] = a.x * a.y * (1 - c) - a.z * s;
        r.m[0][2] = a.x * a.z * (1 - c) + a.y * s;
        r.m[1][0] = a.x * a.y * (1 - c) + a.z * s;
        r.m[1][1] = a.y * a.y + (1 - a.y * a.y) * c;
        r.m[1][2] = a.y * a.z * (1 - c) - a.x * s;
        r.m[2][0] = a.x * a.z * (1 - c) - a.y * s;
        r.m[2][1] = a.y * a.z * (1 - c) + a.x * s;
        r.m[2][2] = a.z * a.z + (1 - a.z * a.z) * c;
        return r;
    }
    // pbrt-v4 LookAt: the camera-from-world matrix (camera at `pos` looking at `look`, +y up,
    // +x = up x dir: pbrt's left-handed camera space). False if up and dir are parallel.
    static bool lookAt(const Vec3& pos, const Vec3& look, const Vec3& up, PbrtMatrix* out) {
        const Vec3 d = look - pos;
        if (length(d) == 0) return false;
        const Vec3 dir = normalize(d);
        const Vec3 upn = length(up) > 0 ? normalize(up) : up;
        const Vec3 rc = cross(upn, dir);
        if (!(length(rc) > 1e-12)) return false;
        const Vec3 right = normalize(rc);
        const Vec3 new_up = cross(dir, right);
        PbrtMatrix world_from_camera;
        const Vec3 cols[4] = {right, new_up, dir, pos};
        for (int c = 0; c < 4; ++c) {
            world_from_camera.m[0][c] = cols[c].x;
            world_from_camera.m[1][c] = cols[c].y;
            world_from_camera.m[2][c] = cols[c].z;
            world_from_camera.m[3][c] = c == 3 ? 1 : 0;
        }
        return world_from_camera.inverse(out);
    }
    // The 16 numbers of `Transform`/`ConcatTransform`, column by column.
    static PbrtMatrix fromColumnMajor(const double* v) {
        PbrtMatrix r;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) r.m[j][i] = v[4 * i + j];
        return r;
    }
};

}  // namespace candela
