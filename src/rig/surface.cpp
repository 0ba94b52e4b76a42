// rig/surface.cpp -- see surface.h.
#include "rig/surface.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rig {

Box::Box(int dim, const double lo[3], const double hi[3]) : Surface(dim) {
  if (dim != 2 && dim != 3) throw std::invalid_argument("box: dimension must be 2 or 3");
  for (int k = 0; k < 3; ++k) {
    lo_[k] = (dim == 2 && k == 2) ? -kInf : lo[k];
    hi_[k] = (dim == 2 && k == 2) ? kInf : hi[k];
    if (!(hi_[k] >= lo_[k])) throw std::invalid_argument("box: an upper bound is below its lower bound");
  }
}

bool Box::contact(const double p[3], double R, SurfaceContact& c) const {
  const int nd = dim_;
  double d[3] = {0.0, 0.0, 0.0}, d2 = 0.0;
  for (int k = 0; k < nd; ++k) {
    c.point[k] = std::min(std::max(p[k], lo(k)), hi(k));
    d[k] = p[k] - c.point[k];
    d2 += d[k] * d[k];
  }
  if (nd == 2) c.point[2] = p[2];
  if (d2 > 0.0) {
    if (d2 >= R * R) return false;
    const double dist = std::sqrt(d2);
    for (int k = 0; k < 3; ++k) c.n[k] = d[k] / dist;
    c.overlap = R - dist;
    return true;
  }
  // inside: the nearest face (first the low, then the high face, axis by axis)
  double depth = kInf;
  for (int k = 0; k < 3; ++k) c.n[k] = 0.0;
  int axis = 0;
  double sign = -1.0;
  for (int k = 0; k < nd; ++k) {
    if (p[k] - lo(k) < depth) depth = p[k] - lo(k), axis = k, sign = -1.0;
    if (hi(k) - p[k] < depth) depth = hi(k) - p[k], axis = k, sign = 1.0;
  }
  c.n[axis] = sign;
  c.overlap = R + depth;
  for (int k = 0; k < 3; ++k) c.point[k] = p[k];
  c.point[axis] = sign > 0.0 ? hi(axis) : lo(axis);
  return true;
}

Cylinder::Cylinder(double radius, double half_width) : Surface(3), rw_(radius), hw_(half_width) {
  if (!(radius > 0.0) || !std::isfinite(radius)) throw std::invalid_argument("cylinder: the radius must be > 0");
  if (!(half_width > 0.0) || !std::isfinite(half_width))
    throw std::invalid_argument("cylinder: the half width must be > 0");
  lo_[0] = -half_width, hi_[0] = half_width;
  for (int k = 1; k < 3; ++k) lo_[k] = -radius, hi_[k] = radius;
}

bool Cylinder::contact(const double p[3], double R, SurfaceContact& c) const {
  const double t = p[0] - c_[0];                       // axial offset
  const double dy = p[1] - c_[1], dz = p[2] - c_[2];   // radial
  const double rho = std::sqrt(dy * dy + dz * dz);
  const double ta = std::fabs(t);
  const bool out_radial = rho > rw_, out_axial = ta > hw_;
  if (out_radial || out_axial) {
    // the nearest point: the radial part clamped to the tread, the axial part to the sides
    const double s = out_radial ? rw_ / rho : 1.0;
    c.point[0] = c_[0] + std::min(std::max(t, -hw_), hw_);
    c.point[1] = c_[1] + dy * s;
    c.point[2] = c_[2] + dz * s;
    const double d[3] = {p[0] - c.point[0], p[1] - c.point[1], p[2] - c.point[2]};
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (d2 >= R * R) return false;
    const double dist = std::sqrt(d2);
    for (int k = 0; k < 3; ++k) c.n[k] = d[k] / dist;
    c.overlap = R - dist;
    return true;
  }
  // inside: through the tread or a side, whichever is nearer (the tread first on a tie)
  const double depth_tread = rw_ - rho, depth_side = hw_ - ta;
  for (int k = 0; k < 3; ++k) c.point[k] = p[k], c.n[k] = 0.0;
  if (depth_tread <= depth_side) {
    // on the axis the direction is undefined: down (-y), where the sample lies
    const double ey = rho > 0.0 ? dy / rho : -1.0, ez = rho > 0.0 ? dz / rho : 0.0;
    c.n[1] = ey;
    c.n[2] = ez;
    c.point[1] = c_[1] + rw_ * ey;
    c.point[2] = c_[2] + rw_ * ez;
    c.overlap = R + depth_tread;
  } else {
    const double sign = t >= 0.0 ? 1.0 : -1.0;
    c.n[0] = sign;
    c.point[0] = c_[0] + sign * hw_;
    c.overlap = R + depth_side;
  }
  return true;
}

}  // namespace rig
