// A triangle mesh in world space. Area sampling picks a triangle with probability proportional to
// its area (a cumulative table), then a uniform point on it, so pdf_area = 1 / total area.
// Zero-area triangles are dropped at construction: they have no normal, no area and Embree never
// hits them, so keeping them would only make normalAt() ill-defined.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "geometry/sampling.h"
#include "geometry/shape.h"
#include "geometry/shape_checks.h"

namespace candela {

namespace {

class Mesh final : public Shape {
  public:
    Mesh(TriangleMesh mesh, std::vector<Vec3> normals, std::vector<Vec3> tangents,
         std::vector<double> cdf, double area)
        : mesh_(std::move(mesh)),
          normals_(std::move(normals)),
          tangents_(std::move(tangents)),
          cdf_(std::move(cdf)),
          area_m2_(area) {
        if (mesh_.corner_uv.empty()) return;
        // Texture coordinates per metre of each triangle, for ray-cone footprints: sqrt of
        // |uv triangle area| / |world triangle area|, both as twice the area.
        uv_per_m_.resize(mesh_.indices.size() / 3);
        for (size_t t = 0; t < uv_per_m_.size(); ++t) {
            const size_t c = 3 * t;
            const double* uv = &mesh_.corner_uv[2 * c];
            const double uv2 =
                std::abs((uv[2] - uv[0]) * (uv[5] - uv[1]) - (uv[4] - uv[0]) * (uv[3] - uv[1]));
            const Vec3& p0 = mesh_.positions[mesh_.indices[c]];
            const double world2 = length(cross(mesh_.positions[mesh_.indices[c + 1]] - p0,
                                               mesh_.positions[mesh_.indices[c + 2]] - p0));
            uv_per_m_[t] = world2 > 0 ? std::sqrt(uv2 / world2) : 0.0;
        }
    }

    double area_m2() const override { return area_m2_; }

    ShapeSample sampleArea(double u1, double u2) const override {
        // Choose triangle i with cdf[i-1] <= u1 * A < cdf[i], then reuse u1's position inside
        // that interval as a fresh uniform number.
        const double target = u1 * area_m2_;
        size_t i = std::upper_bound(cdf_.begin(), cdf_.end(), target) - cdf_.begin();
        i = std::min(i, cdf_.size() - 1);
        const double lo = i == 0 ? 0.0 : cdf_[i - 1];
        const double width = cdf_[i] - lo;
        const double u1r = std::clamp((target - lo) / width, 0.0, 1.0 - 1e-16);
        double b0, b1;
        sampleUniformTriangle(u1r, u2, &b0, &b1);
        const Vec3& p0 = mesh_.positions[mesh_.indices[3 * i]];
        const Vec3& p1 = mesh_.positions[mesh_.indices[3 * i + 1]];
        const Vec3& p2 = mesh_.positions[mesh_.indices[3 * i + 2]];
        return {p0 * b0 + p1 * b1 + p2 * (1.0 - b0 - b1), normals_[i], 1.0 / area_m2_};
    }

    Vec3 normalAt(const Vec3&, unsigned prim_id) const override { return normals_.at(prim_id); }
    Closure closure() const override;
    Vec3 tangentAt(const Vec3& p, unsigned prim_id) const override {
        const Vec3& t = tangents_.at(prim_id);
        return t == Vec3() ? Shape::tangentAt(p, prim_id) : t;
    }
    const TriangleMesh* triangles() const override { return &mesh_; }
    bool hasUv() const override { return !mesh_.corner_uv.empty(); }

    ShadingDetail shadingAt(const Vec3&, unsigned prim_id, double b1, double b2) const override {
        const Vec3& ng = normals_.at(prim_id);
        ShadingDetail d{ng, 0, 0, 0};
        const double b0 = 1.0 - b1 - b2;
        const size_t c = 3 * static_cast<size_t>(prim_id);
        if (!mesh_.corner_uv.empty()) {
            const double* uv = &mesh_.corner_uv[2 * c];
            const double u = b0 * uv[0] + b1 * uv[2] + b2 * uv[4];
            const double v = b0 * uv[1] + b1 * uv[3] + b2 * uv[5];
            if (std::isfinite(u) && std::isfinite(v)) {
                d.u = u, d.v = v;
                d.uv_per_m = uv_per_m_[prim_id];
            }
        }
        if (!mesh_.corner_normals.empty()) {
            const Vec3 n = mesh_.corner_normals[c] * b0 + mesh_.corner_normals[c + 1] * b1 +
                           mesh_.corner_normals[c + 2] * b2;
            const double len = length(n);
            // Corner normals that cancel (or a degenerate file) fall back to the geometric one;
            // a shading normal is always put on the geometric normal's side.
            if (len > 1e-12) d.normal = dot(n, ng) < 0 ? n / -len : n / len;
        }
        return d;
    }

  private:
    TriangleMesh mesh_;
    std::vector<Vec3> normals_;     // per triangle, unit, by counter-clockwise winding
    std::vector<Vec3> tangents_;    // per triangle, unit dp/du in the plane, or zero (no UVs)
    std::vector<double> cdf_;       // running sum of triangle areas, m2
    std::vector<double> uv_per_m_;  // per triangle, texture coordinates per metre (UVs only)
    double area_m2_;
};

Shape::Closure Mesh::closure() const {
    // Weld vertices by position (OBJ files may repeat them per face), then count each directed
    // edge: a closed, consistently wound surface uses every edge once in each direction.
    std::map<std::array<double, 3>, unsigned> weld;
    std::vector<unsigned> id(mesh_.positions.size());
    for (size_t i = 0; i < mesh_.positions.size(); ++i) {
        const Vec3& p = mesh_.positions[i];
        id[i] = weld.emplace(std::array<double, 3>{p.x, p.y, p.z}, weld.size()).first->second;
    }
    std::map<std::pair<unsigned, unsigned>, int> edges;
    double six_volume = 0;  // divergence theorem: V = sum p0 . (p1 x p2) / 6 over the triangles
    for (size_t t = 0; t + 2 < mesh_.indices.size(); t += 3) {
        for (int e = 0; e < 3; ++e)
            ++edges[{id[mesh_.indices[t + e]], id[mesh_.indices[t + (e + 1) % 3]]}];
        const Vec3& p0 = mesh_.positions[mesh_.indices[t]];
        six_volume += dot(p0, cross(mesh_.positions[mesh_.indices[t + 1]] - p0,
                                    mesh_.positions[mesh_.indices[t + 2]] - p0));
    }
    if (edges.empty()) return Closure::Open;
    for (const auto& [edge, count] : edges) {
        if (count != 1) return Closure::Open;
        const auto reverse = edges.find({edge.second, edge.first});
        if (reverse == edges.end() || reverse->second != 1) return Closure::Open;
    }
    return six_volume > 0 ? Closure::Outward : Closure::Inward;
}

// The unit u tangent dp/du of a triangle from its corners' texture coordinates, made orthogonal to
// the normal n; zero if the triangle has no (or degenerate) coordinates. Solves
// e1 = dp/du du1 + dp/dv dv1, e2 = dp/du du2 + dp/dv dv2 for dp/du.
Vec3 uvTangent(const Vec3& p0, const Vec3& p1, const Vec3& p2, const double* uv, const Vec3& n) {
    for (int i = 0; i < 6; ++i)
        if (!std::isfinite(uv[i])) return {};
    const double du1 = uv[2] - uv[0], dv1 = uv[3] - uv[1];
    const double du2 = uv[4] - uv[0], dv2 = uv[5] - uv[1];
    const double det = du1 * dv2 - du2 * dv1;
    if (!(std::abs(det) > 1e-12)) return {};
    const Vec3 dpdu = ((p1 - p0) * dv2 - (p2 - p0) * dv1) / det;
    const Vec3 t = dpdu - n * dot(n, dpdu);
    const double len = length(t);
    return len > 1e-12 ? t / len : Vec3();
}

}  // namespace

std::unique_ptr<Shape> makeMesh(TriangleMesh mesh, const std::string& what) {
    const std::string name = "mesh '" + what + "'";
    if (mesh.indices.empty()) throw InputError(name + ": no triangles (empty mesh)");
    if (mesh.indices.size() % 3 != 0) {
        throw InputError(name + ": " + std::to_string(mesh.indices.size()) +
                         " indices is not a multiple of 3");
    }
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        if (!detail::isFinite(mesh.positions[i])) {
            throw InputError(name + ": vertex " + std::to_string(i) + " is not finite (" +
                             detail::describe(mesh.positions[i]) + ")");
        }
    }
    for (unsigned idx : mesh.indices) {
        if (idx >= mesh.positions.size()) {
            throw InputError(name + ": vertex index " + std::to_string(idx) + " out of range (" +
                             std::to_string(mesh.positions.size()) + " vertices)");
        }
    }
    if (!mesh.corner_uv.empty() && mesh.corner_uv.size() != mesh.indices.size() * 2)
        throw InputError(name + ": " + std::to_string(mesh.corner_uv.size()) +
                         " texture coordinates for " + std::to_string(mesh.indices.size()) +
                         " triangle corners (2 per corner expected)");
    if (!mesh.corner_normals.empty() && mesh.corner_normals.size() != mesh.indices.size())
        throw InputError(name + ": " + std::to_string(mesh.corner_normals.size()) +
                         " normals for " + std::to_string(mesh.indices.size()) +
                         " triangle corners (1 per corner expected)");
    for (double x : mesh.corner_uv)
        if (std::isinf(x)) throw InputError(name + ": a texture coordinate is infinite");
    for (const Vec3& n : mesh.corner_normals)
        if (!detail::isFinite(n)) throw InputError(name + ": a normal is not finite");
    const bool has_uv = !mesh.corner_uv.empty();
    const bool has_normals = !mesh.corner_normals.empty();
    TriangleMesh kept;
    kept.positions = std::move(mesh.positions);
    std::vector<Vec3> normals, tangents;
    std::vector<double> cdf;
    double area = 0;
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        const unsigned i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        const Vec3 c =
            cross(kept.positions[i1] - kept.positions[i0], kept.positions[i2] - kept.positions[i0]);
        const double twice_area = length(c);
        if (!(twice_area > 0)) continue;
        kept.indices.insert(kept.indices.end(), {i0, i1, i2});
        normals.push_back(c / twice_area);
        if (has_uv) {
            const double* uv = &mesh.corner_uv[2 * t];
            kept.corner_uv.insert(kept.corner_uv.end(), uv, uv + 6);
            tangents.push_back(uvTangent(kept.positions[i0], kept.positions[i1], kept.positions[i2],
                                         uv, normals.back()));
        } else {
            tangents.push_back(Vec3());
        }
        if (has_normals) {
            for (size_t k = 0; k < 3; ++k) {
                const Vec3& n = mesh.corner_normals[t + k];
                const double len = length(n);
                kept.corner_normals.push_back(len > 0 ? n / len : Vec3());
            }
        }
        area += 0.5 * twice_area;
        cdf.push_back(area);
    }
    if (normals.empty()) throw InputError(name + ": every triangle has zero area");
    return std::make_unique<Mesh>(std::move(kept), std::move(normals), std::move(tangents),
                                  std::move(cdf), area);
}

}  // namespace candela
