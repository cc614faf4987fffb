// Defaults shared by every Shape: solid-angle sampling by converting the area measure,
// pdf_sr = pdf_area * d^2 / |cos theta_light| (pbrt-v4, section 6.5; Veach 1997, eq. 8.10).
#include "geometry/shape.h"

#include <cmath>

namespace candela {

double areaPerSolidAngle_m2_per_sr(const Vec3& ref, const Vec3& p, const Vec3& n) {
    const Vec3 w = p - ref;
    const double d2 = lengthSquared(w);
    if (!(d2 > 0)) return 0.0;
    const double cos_light = std::abs(dot(n, w)) / std::sqrt(d2);
    if (!(cos_light > 0)) return 0.0;
    return d2 / cos_light;
}

ShapeSample Shape::sampleSolidAngle(const Vec3& ref, const Vec3&, double u1, double u2,
                                    LightSampling) const {
    ShapeSample s = sampleArea(u1, u2);
    s.pdf *= areaPerSolidAngle_m2_per_sr(ref, s.point, s.normal);  // 1/m2 * m2/sr = 1/sr
    return s;
}

double Shape::pdfSolidAngle(const Vec3& ref, const Vec3&, const Vec3& p, const Vec3& n,
                            LightSampling) const {
    return areaPerSolidAngle_m2_per_sr(ref, p, n) / area_m2();
}

bool Shape::sphere(Vec3*, double*, bool*) const { return false; }

Vec3 Shape::tangentAt(const Vec3& p, unsigned prim_id) const {
    return Frame::fromNormal(normalAt(p, prim_id)).s;
}
ShadingDetail Shape::shadingAt(const Vec3& p, unsigned prim_id, double, double) const {
    return {normalAt(p, prim_id), 0, 0};
}
bool Shape::disk(Vec3*, Vec3*, double*) const { return false; }
bool Shape::plane(Vec3*, Vec3*) const { return false; }

}  // namespace candela
