#include "scene_io/scene_meshes.h"

#include <array>
#include <cmath>

#include "spectral/error.h"

namespace candela {
namespace {

using nlohmann::json;

// A flat array of numbers whose length is a multiple of `group` (and exactly `expected` if
// non-zero), every entry finite.
std::vector<double> numbers(const SceneContext& ctx, const json& v, const JsonLoc& at, size_t group,
                            size_t expected, const char* what) {
    if (!v.is_array()) ctx.fail(at, std::string("expected a flat array of numbers (") + what + ")");
    if (v.size() % group != 0)
        ctx.fail(at, std::to_string(v.size()) + " numbers is not a multiple of " +
                         std::to_string(group) + " (" + what + ")");
    if (expected != 0 && v.size() != expected)
        ctx.fail(at, std::to_string(v.size()) + " numbers, expected " + std::to_string(expected) +
                         " (" + what + " for every vertex of \"positions\")");
    std::vector<double> out;
    out.reserve(v.size());
    for (size_t i = 0; i < v.size(); ++i) out.push_back(ctx.number(v[i], at.index(i)));
    return out;
}

TriangleMesh inlineMesh(const SceneContext& ctx, const json& v, const JsonLoc& at) {
    const JsonLoc pat = at.key("positions");
    const std::vector<double> p =
        numbers(ctx, ctx.require(v, at, "positions"), pat, 3, 0, "x, y, z per vertex");
    if (p.empty()) ctx.fail(pat, "no vertices");
    const size_t vertices = p.size() / 3;
    TriangleMesh mesh;
    for (size_t i = 0; i < vertices; ++i)
        mesh.positions.push_back({p[3 * i], p[3 * i + 1], p[3 * i + 2]});

    const JsonLoc iat = at.key("indices");
    const json& idx = ctx.require(v, at, "indices");
    if (!idx.is_array()) ctx.fail(iat, "expected a flat array of vertex indices, 3 per triangle");
    if (idx.empty()) ctx.fail(iat, "no triangles");
    if (idx.size() % 3 != 0)
        ctx.fail(iat,
                 std::to_string(idx.size()) + " indices is not a multiple of 3 (3 per triangle)");
    for (size_t i = 0; i < idx.size(); ++i) {
        const JsonLoc e = iat.index(i);
        if (!idx[i].is_number_integer() && !idx[i].is_number_unsigned())
            ctx.fail(e, "expected a vertex index (an integer), got " + idx[i].dump());
        const long long k = idx[i].get<long long>();
        if (k < 0 || static_cast<size_t>(k) >= vertices)
            ctx.fail(e, "vertex index " + std::to_string(k) + " out of range (" +
                            std::to_string(vertices) + " vertices, indices from 0)");
        mesh.indices.push_back(static_cast<unsigned>(k));
    }
    if (auto* uv = ctx.find(v, "uv")) {
        const std::vector<double> t = numbers(ctx, *uv, at.key("uv"), 2, 2 * vertices, "u, v");
        for (unsigned k : mesh.indices) {
            mesh.corner_uv.push_back(t[2 * k]);
            mesh.corner_uv.push_back(t[2 * k + 1]);
        }
    }
    if (auto* n = ctx.find(v, "normals")) {
        const JsonLoc nat = at.key("normals");
        const std::vector<double> t = numbers(ctx, *n, nat, 3, 3 * vertices, "x, y, z");
        for (size_t i = 0; i < vertices; ++i)
            if (t[3 * i] == 0 && t[3 * i + 1] == 0 && t[3 * i + 2] == 0)
                ctx.fail(nat.index(3 * i),
                         "the normal of vertex " + std::to_string(i) + " is zero");
        for (unsigned k : mesh.indices)
            mesh.corner_normals.push_back({t[3 * k], t[3 * k + 1], t[3 * k + 2]});
    }
    return mesh;
}

}  // namespace

MeshTransform parseMeshTransform(const SceneContext& ctx, const json& v, const JsonLoc& at) {
    ctx.object(v, at);
    if (ctx.find(v, "matrix")) {
        ctx.checkKeys(v, at, {"matrix"});
        const JsonLoc mat = at.key("matrix");
        const json& m = v["matrix"];
        if (!m.is_array() || m.size() != 16)
            ctx.fail(mat,
                     "expected 16 numbers (a 4x4 matrix, row-major, applied to column vectors)");
        std::array<double, 16> a;
        for (size_t i = 0; i < 16; ++i) a[i] = ctx.number(m[i], mat.index(i));
        try {
            return MeshTransform::fromMatrix(a);
        } catch (const InputError& e) {
            ctx.fail(mat, e.what());
        }
    }
    ctx.checkKeys(v, at, {"translate", "rotate_deg", "scale", "matrix"});
    Vec3 translate{0, 0, 0}, rotate{0, 0, 0}, scale{1, 1, 1};
    if (auto* x = ctx.find(v, "translate")) translate = ctx.vec3(*x, at.key("translate"));
    if (auto* x = ctx.find(v, "rotate_deg")) rotate = ctx.vec3(*x, at.key("rotate_deg"));
    if (auto* x = ctx.find(v, "scale")) {
        if (x->is_number()) {
            const double s = ctx.number(*x, at.key("scale"));
            scale = {s, s, s};
        } else {
            scale = ctx.vec3(*x, at.key("scale"));
        }
        if (scale.x == 0 || scale.y == 0 || scale.z == 0)
            ctx.fail(at.key("scale"), "scale must not be zero");
    }
    try {
        return MeshTransform::fromTrs(translate, rotate, scale);
    } catch (const InputError& e) {
        ctx.fail(at, e.what());
    }
}

MeshShapeInput readMeshShape(const SceneContext& ctx, const json& v, const JsonLoc& at,
                             bool merge) {
    ctx.checkKeys(v, at,
                  {"type", "material", "emission", "file", "transform", "positions", "indices",
                   "uv", "normals"});
    MeshTransform t;
    if (auto* x = ctx.find(v, "transform")) t = parseMeshTransform(ctx, *x, at.key("transform"));
    const bool has_file = ctx.find(v, "file") != nullptr;
    const bool has_inline = ctx.find(v, "positions") || ctx.find(v, "indices");
    if (has_file && has_inline)
        ctx.fail(at.key("file"),
                 "give either \"file\" or inline \"positions\" and \"indices\", not both");
    if (!has_file && !has_inline)
        ctx.fail(at, "a mesh needs \"file\" or inline \"positions\" and \"indices\"");
    MeshShapeInput out;
    if (!has_file) {
        out.what = "inline mesh";
        TriangleMesh mesh = inlineMesh(ctx, v, at);
        applyTransform(mesh, t);
        out.file.parts.push_back({std::move(mesh), 0});
        return out;
    }
    for (const char* k : {"uv", "normals"})
        if (ctx.find(v, k))
            ctx.fail(at.key(k),
                     std::string("\"") + k + "\" belongs to an inline mesh, not to \"file\"");
    out.from_file = true;
    out.what = ctx.filePath(v["file"], at.key("file"));
    try {
        out.file = readMeshFile(out.what, t);
    } catch (const InputError& e) {
        ctx.fail(at.key("file"), e.what());
    }
    if (merge && out.file.parts.size() > 1) {
        TriangleMesh all = mergeParts(out.file);
        out.file.parts.clear();
        out.file.parts.push_back({std::move(all), 0});
    }
    return out;
}

}  // namespace candela
