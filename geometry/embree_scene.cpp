// The Embree 3 wrapper (see embree_scene.h). Meshes and rectangles are float triangle geometry;
// spheres and disks are user geometry with double-precision intersectors, so closed "inside"
// rooms, tiny and far-away spheres all intersect exactly, and no shape is tessellated.
//
// Embree works in float. Every hit is refined in double against the shape's exact surface
// (plane of the hit triangle, the sphere, the disk's plane) from the caller's double ray, so
// SurfaceHit::point lies on the surface to double precision and offsetRayOrigin() only has to
// absorb the float error of the next traversal.
#include "geometry/embree_scene.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

#include "spectral/error.h"

namespace candela {

namespace {

// An analytic primitive handed to Embree as user geometry (one primitive per geometry).
struct AnalyticPrim {
    enum Kind { kSphere, kDisk } kind;
    Vec3 center;
    Vec3 normal;  // disks only
    double radius;
};

// Roots of |o + t d - c|^2 = r^2 (d need not be unit), a t^2 + 2 b t + c = 0 with the
// discriminant written as r^2 - |f - (b/a) d|^2 to avoid cancellation (Haines et al., "Precision
// improvements for ray/sphere intersection", Ray Tracing Gems, 2019). Returns the count (0 or 2).
int sphereRoots(const AnalyticPrim& s, const Vec3& o, const Vec3& d, double* t0, double* t1) {
    const Vec3 f = o - s.center;
    const double a = dot(d, d);
    const double b = dot(f, d);
    const double c = dot(f, f) - s.radius * s.radius;
    const double delta = s.radius * s.radius - lengthSquared(f - d * (b / a));
    if (delta < 0) return 0;
    const double q = -b - std::copysign(std::sqrt(a * delta), b);
    double r0 = q / a, r1 = q != 0 ? c / q : r0;
    if (r0 > r1) std::swap(r0, r1);
    *t0 = r0;
    *t1 = r1;
    return 2;
}

bool diskRoot(const AnalyticPrim& s, const Vec3& o, const Vec3& d, double* t) {
    const double denom = dot(s.normal, d);
    if (denom == 0) return false;
    const double tt = dot(s.normal, s.center - o) / denom;
    const Vec3 p = o + d * tt;
    if (lengthSquared(p - s.center) > s.radius * s.radius) return false;
    *t = tt;
    return std::isfinite(tt);
}

// The nearest parameter in [t_near, t_far] where the ray meets the primitive.
bool nearestHit(const AnalyticPrim& s, const Vec3& o, const Vec3& d, double t_near, double t_far,
                double* t) {
    if (s.kind == AnalyticPrim::kDisk) {
        double tt;
        if (!diskRoot(s, o, d, &tt) || tt < t_near || tt > t_far) return false;
        *t = tt;
        return true;
    }
    double t0, t1;
    if (sphereRoots(s, o, d, &t0, &t1) == 0) return false;
    if (t0 >= t_near && t0 <= t_far) {
        *t = t0;
        return true;
    }
    if (t1 >= t_near && t1 <= t_far) {
        *t = t1;
        return true;
    }
    return false;
}

Vec3 rayOrigin(RTCRayN* ray, unsigned n, unsigned i) {
    return {RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i)};
}
Vec3 rayDirection(RTCRayN* ray, unsigned n, unsigned i) {
    return {RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i)};
}

void analyticBounds(const RTCBoundsFunctionArguments* args) {
    const auto& s = *static_cast<const AnalyticPrim*>(args->geometryUserPtr);
    Vec3 half{s.radius, s.radius, s.radius};
    if (s.kind == AnalyticPrim::kDisk) {
        // A disk's extent along axis i is r sqrt(1 - n_i^2).
        const Vec3& n = s.normal;
        half =
            Vec3(std::sqrt(std::max(0.0, 1 - n.x * n.x)), std::sqrt(std::max(0.0, 1 - n.y * n.y)),
                 std::sqrt(std::max(0.0, 1 - n.z * n.z))) *
            s.radius;
    }
    // Pad by a relative 1e-6 and round outward so the float box surely contains the shape.
    const double pad = 1e-6 * (maxAbsComponent(s.center) + s.radius);
    const Vec3 lo = s.center - half - Vec3(pad, pad, pad),
               hi = s.center + half + Vec3(pad, pad, pad);
    const float inf = std::numeric_limits<float>::infinity();
    RTCBounds* b = args->bounds_o;
    b->lower_x = std::nextafter(static_cast<float>(lo.x), -inf);
    b->lower_y = std::nextafter(static_cast<float>(lo.y), -inf);
    b->lower_z = std::nextafter(static_cast<float>(lo.z), -inf);
    b->upper_x = std::nextafter(static_cast<float>(hi.x), inf);
    b->upper_y = std::nextafter(static_cast<float>(hi.y), inf);
    b->upper_z = std::nextafter(static_cast<float>(hi.z), inf);
}

void analyticIntersect(const RTCIntersectFunctionNArguments* args) {
    const auto& s = *static_cast<const AnalyticPrim*>(args->geometryUserPtr);
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const Vec3 o = rayOrigin(ray, args->N, i), d = rayDirection(ray, args->N, i);
        double t;
        if (!nearestHit(s, o, d, RTCRayN_tnear(ray, args->N, i), RTCRayN_tfar(ray, args->N, i),
                        &t)) {
            continue;
        }
        const Vec3 ng = s.kind == AnalyticPrim::kDisk ? s.normal : (o + d * t - s.center);
        RTCRayN_tfar(ray, args->N, i) = static_cast<float>(t);
        RTCHitN_Ng_x(hit, args->N, i) = static_cast<float>(ng.x);
        RTCHitN_Ng_y(hit, args->N, i) = static_cast<float>(ng.y);
        RTCHitN_Ng_z(hit, args->N, i) = static_cast<float>(ng.z);
        RTCHitN_u(hit, args->N, i) = 0;
        RTCHitN_v(hit, args->N, i) = 0;
        RTCHitN_primID(hit, args->N, i) = args->primID;
        RTCHitN_geomID(hit, args->N, i) = args->geomID;
        RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
    }
}

void analyticOccluded(const RTCOccludedFunctionNArguments* args) {
    const auto& s = *static_cast<const AnalyticPrim*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const Vec3 o = rayOrigin(args->ray, args->N, i), d = rayDirection(args->ray, args->N, i);
        double t;
        if (nearestHit(s, o, d, RTCRayN_tnear(args->ray, args->N, i),
                       RTCRayN_tfar(args->ray, args->N, i), &t)) {
            RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
        }
    }
}

// Float ray limits that stay inside the double interval (t_min, t_max).
float floatNear(double t) {
    float f = static_cast<float>(t);
    if (f < t) f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return std::max(f, 0.0f);
}
float floatFar(double t) {
    if (!(t < std::numeric_limits<float>::max())) return std::numeric_limits<float>::infinity();
    float f = static_cast<float>(t);
    if (f > t) f = std::nextafter(f, 0.0f);
    return f;
}

RTCRay toEmbree(const Ray& r) {
    RTCRay e;
    e.org_x = static_cast<float>(r.origin.x);
    e.org_y = static_cast<float>(r.origin.y);
    e.org_z = static_cast<float>(r.origin.z);
    e.tnear = floatNear(r.t_min);
    e.dir_x = static_cast<float>(r.direction.x);
    e.dir_y = static_cast<float>(r.direction.y);
    e.dir_z = static_cast<float>(r.direction.z);
    e.time = 0;
    e.tfar = floatFar(r.t_max);
    e.mask = ~0u;
    e.id = 0;
    e.flags = 0;
    return e;
}

const char* errorName(RTCError e) {
    switch (e) {
        case RTC_ERROR_NONE:
            return "no error";
        case RTC_ERROR_UNKNOWN:
            return "unknown error";
        case RTC_ERROR_INVALID_ARGUMENT:
            return "invalid argument";
        case RTC_ERROR_INVALID_OPERATION:
            return "invalid operation";
        case RTC_ERROR_OUT_OF_MEMORY:
            return "out of memory";
        case RTC_ERROR_UNSUPPORTED_CPU:
            return "unsupported CPU";
        case RTC_ERROR_CANCELLED:
            return "cancelled";
    }
    return "unrecognised error";
}

}  // namespace

struct EmbreeScene::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<const Shape*> shapes;
    std::vector<std::unique_ptr<AnalyticPrim>> analytic;  // by shape id; null for triangles
    bool committed = false;
    Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
    Vec3 hi = -lo;

    // The error callback only records (it may run on Embree's worker threads); check() throws.
    std::mutex error_mutex;
    std::string error_message;

    static void onError(void* user, RTCError code, const char* str) {
        auto* self = static_cast<Impl*>(user);
        std::lock_guard<std::mutex> lock(self->error_mutex);
        if (self->error_message.empty()) {
            self->error_message =
                std::string(errorName(code)) + (str ? std::string(": ") + str : "");
        }
    }

    void check(const char* during) {
        const RTCError code = rtcGetDeviceError(device);
        std::lock_guard<std::mutex> lock(error_mutex);
        if (code == RTC_ERROR_NONE && error_message.empty()) return;
        std::string msg = error_message.empty() ? errorName(code) : error_message;
        error_message.clear();
        throw IoError(std::string("Embree error ") + during + ": " + msg);
    }

    void grow(const Vec3& a, const Vec3& b) {
        lo = min(lo, a);
        hi = max(hi, b);
    }
};

EmbreeScene::EmbreeScene() : impl_(std::make_unique<Impl>()) {
    impl_->device = rtcNewDevice(nullptr);
    if (!impl_->device) {
        throw IoError(std::string("Embree error creating the device: ") +
                      errorName(rtcGetDeviceError(nullptr)));
    }
    rtcSetDeviceErrorFunction(impl_->device, &Impl::onError, impl_.get());
    impl_->scene = rtcNewScene(impl_->device);
    rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
    impl_->check("creating the scene");
}

EmbreeScene::~EmbreeScene() {
    if (impl_->scene) rtcReleaseScene(impl_->scene);
    if (impl_->device) rtcReleaseDevice(impl_->device);
}

unsigned EmbreeScene::add(const Shape& shape) {
    Impl& m = *impl_;
    const unsigned id = static_cast<unsigned>(m.shapes.size());
    RTCGeometry geom = nullptr;
    auto prim = std::make_unique<AnalyticPrim>();
    bool inside = false;
    if (const TriangleMesh* mesh = shape.triangles()) {
        geom = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        if (!geom) m.check("creating a triangle geometry");
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                              RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                              mesh->positions.size()));
        auto* idx = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(unsigned), mesh->indices.size() / 3));
        if (!v || !idx) {
            rtcReleaseGeometry(geom);
            m.check("allocating mesh buffers");
        }
        for (size_t i = 0; i < mesh->positions.size(); ++i) {
            const Vec3& p = mesh->positions[i];
            v[3 * i] = static_cast<float>(p.x);
            v[3 * i + 1] = static_cast<float>(p.y);
            v[3 * i + 2] = static_cast<float>(p.z);
            m.grow(p, p);
        }
        std::copy(mesh->indices.begin(), mesh->indices.end(), idx);
        prim.reset();
    } else if (shape.sphere(&prim->center, &prim->radius, &inside)) {
        prim->kind = AnalyticPrim::kSphere;
        const Vec3 r{prim->radius, prim->radius, prim->radius};
        m.grow(prim->center - r, prim->center + r);
    } else if (shape.disk(&prim->center, &prim->normal, &prim->radius)) {
        prim->kind = AnalyticPrim::kDisk;
        const Vec3& n = prim->normal;
        const Vec3 half =
            Vec3(std::sqrt(std::max(0.0, 1 - n.x * n.x)), std::sqrt(std::max(0.0, 1 - n.y * n.y)),
                 std::sqrt(std::max(0.0, 1 - n.z * n.z))) *
            prim->radius;
        m.grow(prim->center - half, prim->center + half);
    } else {
        throw std::logic_error("EmbreeScene::add: shape is neither triangles, sphere nor disk");
    }
    if (prim) {
        geom = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_USER);
        if (!geom) m.check("creating a user geometry");
        rtcSetGeometryUserPrimitiveCount(geom, 1);
        rtcSetGeometryUserData(geom, prim.get());
        rtcSetGeometryBoundsFunction(geom, &analyticBounds, nullptr);
        rtcSetGeometryIntersectFunction(geom, &analyticIntersect);
        rtcSetGeometryOccludedFunction(geom, &analyticOccluded);
    }
    rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_HIGH);
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(m.scene, geom, id);  // geometry id == shape id
    rtcReleaseGeometry(geom);                  // the scene holds its own reference
    m.check("adding a shape");
    m.shapes.push_back(&shape);
    m.analytic.push_back(std::move(prim));
    m.committed = false;
    return id;
}

void EmbreeScene::commit() {
    rtcCommitScene(impl_->scene);
    impl_->check("committing the scene");
    impl_->committed = true;
}

unsigned EmbreeScene::size() const { return static_cast<unsigned>(impl_->shapes.size()); }
const Shape& EmbreeScene::shape(unsigned id) const { return *impl_->shapes.at(id); }

namespace {

// The closest hit of `ray` in `scene` (false: none).
bool closestHit(RTCScene scene, const Ray& ray, RTCRayHit* rh) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rh->ray = toEmbree(ray);
    rh->hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh->hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context, rh);
    return rh->hit.geomID != RTC_INVALID_GEOMETRY_ID;
}

}  // namespace

bool EmbreeScene::intersectDistance(const Ray& ray, double* t, unsigned* shape_id,
                                    unsigned* prim_id) const {
    if (!impl_->committed) throw std::logic_error("EmbreeScene: intersect before commit()");
    RTCRayHit rh;
    if (!closestHit(impl_->scene, ray, &rh)) return false;
    *t = rh.ray.tfar;
    *shape_id = rh.hit.geomID;
    if (prim_id) *prim_id = rh.hit.primID;
    return true;
}

bool EmbreeScene::intersect(const Ray& ray, SurfaceHit* hit) const {
    if (!impl_->committed) throw std::logic_error("EmbreeScene: intersect before commit()");
    RTCRayHit rh;
    if (!closestHit(impl_->scene, ray, &rh)) return false;
    const double t_float = rh.ray.tfar;
    const unsigned id = rh.hit.geomID, prim = rh.hit.primID;
    const Shape& shape = *impl_->shapes[id];
    const AnalyticPrim* a = impl_->analytic[id].get();
    const Vec3& o = ray.origin;
    const Vec3& d = ray.direction;
    // Refine Embree's float distance in double against the exact surface; keep the float value
    // if the refinement is ill-conditioned (a ray almost in the plane) or disagrees.
    double t = t_float;
    const double tolerance = 1e-4 * (1.0 + t_float + maxAbsComponent(o));
    Vec3 triangle_normal;  // triangles' normals are the same at every point of the triangle
    if (a && a->kind == AnalyticPrim::kSphere) {
        double t0, t1;
        if (sphereRoots(*a, o, d, &t0, &t1)) {
            const double best = std::abs(t0 - t_float) < std::abs(t1 - t_float) ? t0 : t1;
            if (std::abs(best - t_float) < tolerance) t = best;
        }
    } else {
        Vec3 p0, n;
        if (a) {
            p0 = a->center;
            n = a->normal;
        } else {
            const TriangleMesh& mesh = *shape.triangles();
            p0 = mesh.positions[mesh.indices[3 * prim]];
            n = triangle_normal = shape.normalAt(p0, prim);
        }
        const double denom = dot(n, d);
        if (std::abs(denom) > 1e-9) {
            const double tt = dot(n, p0 - o) / denom;
            if (std::isfinite(tt) && std::abs(tt - t_float) < tolerance) t = tt;
        }
    }
    hit->t = t;
    hit->point = o + d * t;
    if (a && a->kind == AnalyticPrim::kSphere) {
        // Put the point exactly on the sphere: the normal is then exact too.
        hit->point = a->center + normalize(hit->point - a->center) * a->radius;
    }
    hit->normal = a ? shape.normalAt(hit->point, prim) : triangle_normal;
    hit->shape_id = id;
    hit->prim_id = prim;
    hit->b1 = rh.hit.u;
    hit->b2 = rh.hit.v;
    return true;
}

bool EmbreeScene::occluded(const Ray& ray) const {
    if (!impl_->committed) throw std::logic_error("EmbreeScene: occluded before commit()");
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r = toEmbree(ray);
    rtcOccluded1(impl_->scene, &context, &r);
    return r.tfar == -std::numeric_limits<float>::infinity();
}

Vec3 EmbreeScene::boundsMin() const { return impl_->shapes.empty() ? Vec3{} : impl_->lo; }
Vec3 EmbreeScene::boundsMax() const { return impl_->shapes.empty() ? Vec3{} : impl_->hi; }

Vec3 offsetRayOrigin(const Vec3& p, const Vec3& n, const Vec3& direction) {
    // Float Embree reconverts the origin (error ~ 2^-24 |p| per coordinate) and intersects the
    // surface just left with float arithmetic of the same order; the offset covers that with a
    // wide margin, plus an absolute floor for points near the world origin on large triangles.
    const double offset = rayOffset_m(p);
    return dot(n, direction) < 0 ? p - n * offset : p + n * offset;
}

}  // namespace candela
