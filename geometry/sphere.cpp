// An exact sphere (never tessellated). Seen from outside, directions are sampled uniformly in the
// cone the sphere subtends, sin(theta_max) = r / d, pdf = 1 / (2 pi (1 - cos theta_max))
// (pbrt-v4 section 6.2.4); from inside, area sampling converted to solid angle. An `inside`
// sphere is a closed room: its normal faces the centre.
#include <cmath>
#include <memory>

#include "geometry/sampling.h"
#include "geometry/shape.h"
#include "geometry/shape_checks.h"

namespace candela {

namespace {

class Sphere final : public Shape {
  public:
    Sphere(const Vec3& center, double radius, bool inside)
        : center_(center), radius_(radius), inside_(inside) {}

    double area_m2() const override { return 4.0 * kPi * radius_ * radius_; }

    ShapeSample sampleArea(double u1, double u2) const override {
        const Vec3 outward = sampleUniformSphere(u1, u2);
        return {center_ + outward * radius_, oriented(outward), 1.0 / area_m2()};
    }

    // The visible cone either way (`how` is for rectangles): one sqrt and a sincos.
    ShapeSample sampleSolidAngle(const Vec3& ref, const Vec3& ref_normal, double u1, double u2,
                                 LightSampling how) const override {
        double one_minus_cos_max = 0;
        if (!subtendedCone(ref, &one_minus_cos_max))
            return Shape::sampleSolidAngle(ref, ref_normal, u1, u2, how);
        const Vec3 to_center = center_ - ref;
        const double dist = length(to_center);
        const Frame frame = Frame::fromNormal(to_center / dist);
        const Vec3 w = frame.toWorld(sampleUniformCone(u1, u2, 1.0 - one_minus_cos_max));
        // Nearest intersection of ref + t w with the sphere: t = b - sqrt(r^2 - h^2), with b the
        // distance to the closest approach and h the line's distance from the centre (clamped:
        // directions on the cone's rim graze the sphere).
        const double b = dot(to_center, w);
        const double h2 = lengthSquared(to_center - w * b);
        const double t = b - std::sqrt(std::max(0.0, radius_ * radius_ - h2));
        const Vec3 outward = normalize(ref + w * t - center_);
        return {center_ + outward * radius_, oriented(outward), conePdf(one_minus_cos_max)};
    }

    double pdfSolidAngle(const Vec3& ref, const Vec3& ref_normal, const Vec3& p, const Vec3& n,
                         LightSampling how) const override {
        double one_minus_cos_max = 0;
        if (!subtendedCone(ref, &one_minus_cos_max))
            return Shape::pdfSolidAngle(ref, ref_normal, p, n, how);
        // The cone sampler only produces the near, visible side; the far side has density 0
        // (a small tolerance keeps points on the silhouette, where the two sides meet).
        const Vec3 outward = normalize(p - center_);
        const Vec3 to_ref = ref - p;
        if (dot(outward, to_ref) < -1e-9 * length(to_ref)) return 0.0;
        return conePdf(one_minus_cos_max);
    }

    Vec3 normalAt(const Vec3& p, unsigned) const override {
        return oriented(normalize(p - center_));
    }
    Vec3 tangentAt(const Vec3& p, unsigned prim_id) const override {
        const Vec3 t = cross(Vec3(0, 1, 0), normalize(p - center_));
        const double len = length(t);
        if (len < 1e-9) return Shape::tangentAt(p, prim_id);  // at a pole
        return t / len;
    }
    Closure closure() const override { return inside_ ? Closure::Inward : Closure::Outward; }

    bool sphere(Vec3* center, double* radius, bool* inside) const override {
        *center = center_;
        *radius = radius_;
        *inside = inside_;
        return true;
    }

  private:
    Vec3 oriented(const Vec3& outward) const { return inside_ ? -outward : outward; }

    // True if `ref` is outside the sphere (by a margin: at the surface the cone degenerates to
    // a hemisphere and area sampling is the better choice); gives 1 - cos(theta_max) computed
    // as sin^2 / (1 + cos) so that small, distant spheres keep their digits.
    bool subtendedCone(const Vec3& ref, double* one_minus_cos_max) const {
        const double d2 = lengthSquared(ref - center_);
        const double r2 = radius_ * radius_;
        if (!(d2 > r2 * (1.0 + 1e-9))) return false;
        const double sin2 = r2 / d2;
        const double cos_max = std::sqrt(std::max(0.0, 1.0 - sin2));
        *one_minus_cos_max = sin2 / (1.0 + cos_max);
        return true;
    }

    static double conePdf(double one_minus_cos_max) {
        return 1.0 / (2.0 * kPi * one_minus_cos_max);
    }

    Vec3 center_;
    double radius_;
    bool inside_;
};

}  // namespace

std::unique_ptr<Shape> makeSphere(const Vec3& center, double radius, bool inside) {
    detail::requireFinite(center, "sphere", "center");
    detail::requirePositive(radius, "sphere", "radius");
    return std::make_unique<Sphere>(center, radius, inside);
}

}  // namespace candela
