// Pinhole perspective camera (SPEC.md section 3): `fov_deg` is the full horizontal field of view;
// pixel (0, 0) is the top-left corner of the image. Rays are in world space, unit direction.
#pragma once

#include <cmath>

#include "geometry/vec3.h"

namespace candela {

class PerspectiveCamera {
  public:
    // Throws InputError for from == to, up parallel to the view direction, fov outside (0, 180),
    // or a non-positive resolution.
    PerspectiveCamera(const Vec3& from, const Vec3& to, const Vec3& up, double fov_deg, int width,
                      int height);

    // Ray through image position (x, y) in pixels (continuous; x in [0, width), y in [0, height)).
    Ray generateRay(double x, double y) const;
    // The angle one pixel subtends at the image centre, atan(2 tan(fov_x / 2) / width), rad: the
    // spread angle camera rays' cones start with (transport/ray_cone.h).
    double pixelSpreadAngle_rad() const { return std::atan(2.0 * tan_half_x_ / width_); }
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    Vec3 origin_, forward_, right_, up_;
    double tan_half_x_, tan_half_y_;
    int width_, height_;
};

}  // namespace candela
