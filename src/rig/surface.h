// rig/surface.h -- the rig's rigid surfaces (plate, walls, wheel), LAMMPS-free.
//
// A surface answers, for a disk (2D) or sphere (3D) of centre p and radius R: is it in
// contact, where (the surface's point nearest to p), along which outward normal (from
// that point to p) and by how much it overlaps.  Every surface is a rigid body moving
// with velocity V and spin Omega about its reference point c, so the velocity of its
// material at p is velocity_at(p) = V + Omega x (p - c); the contact law
// (vepd::Contact, WALL kind) gets that as the other side's velocity.  A box (the plate,
// the walls, the rectangular wheel) is one class; the cylindrical wheel that rolls
// (Cylinder) is another class of the same interface.
#pragma once

#include <limits>

namespace rig {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct SurfaceContact {
  double n[3] = {0.0, 0.0, 0.0};  // unit outward normal, from the contact point to the centre
  double overlap = 0.0;           // R - distance (> R: the centre is inside the body)
  double point[3] = {0.0, 0.0, 0.0};  // the contact point on the surface
};

class Surface {
 public:
  explicit Surface(int dim) : dim_(dim) {}
  virtual ~Surface() = default;
  int dim() const { return dim_; }

  // false if the disk/sphere does not touch; else c is filled.
  virtual bool contact(const double p[3], double R, SurfaceContact& c) const = 0;
  // The cheap early-out for the many particles far from every surface: true if p is
  // further than R from the surface's bounding box [c + lo, c + hi] (set by the class).
  void bounds(double lo[3], double hi[3]) const {
    for (int k = 0; k < 3; ++k) lo[k] = c_[k] + lo_[k], hi[k] = c_[k] + hi_[k];
  }
  bool clear_of(const double p[3], double R) const {
    for (int k = 0; k < dim_; ++k)
      if (c_[k] + lo_[k] - p[k] >= R || p[k] - (c_[k] + hi_[k]) >= R) return true;
    return false;
  }

  // ---- rigid motion ----
  const double* centre() const { return c_; }
  const double* velocity() const { return V_; }
  const double* spin() const { return W_; }
  void set_velocity(const double V[3]) { for (int k = 0; k < 3; ++k) V_[k] = V[k]; }
  void set_spin(const double W[3]) { for (int k = 0; k < 3; ++k) W_[k] = W[k]; }
  void move_to(const double c[3]) { for (int k = 0; k < 3; ++k) c_[k] = c[k]; }
  // V + Omega x (p - c)
  void velocity_at(const double p[3], double v[3]) const {
    const double d[3] = {p[0] - c_[0], p[1] - c_[1], p[2] - c_[2]};
    v[0] = V_[0] + (W_[1] * d[2] - W_[2] * d[1]);
    v[1] = V_[1] + (W_[2] * d[0] - W_[0] * d[2]);
    v[2] = V_[2] + (W_[0] * d[1] - W_[1] * d[0]);
  }

 protected:
  int dim_;
  double lo_[3] = {-kInf, -kInf, -kInf}, hi_[3] = {kInf, kInf, kInf};  // bounding box about c
  double c_[3] = {0.0, 0.0, 0.0}, V_[3] = {0.0, 0.0, 0.0}, W_[3] = {0.0, 0.0, 0.0};
};

// An axis-aligned box [c + lo, c + hi] (bounds may be infinite: a half-plane, a slab).
// A disk touches it at the box's point nearest to its centre, so faces, edges and
// corners act as one body (a corner pushes along corner -> centre).  A centre inside
// the box leaves through the nearest face.  In 2D, z is ignored.
class Box : public Surface {
 public:
  Box(int dim, const double lo[3], const double hi[3]);
  bool contact(const double p[3], double R, SurfaceContact& c) const override;
  // the box's absolute bounds now
  double lo(int k) const { return c_[k] + lo_[k]; }
  double hi(int k) const { return c_[k] + hi_[k]; }
};

// The rolling wheel (issue 19): a solid cylinder of radius Rw whose axis runs along x
// (across the wheel's path, as the 2D section's x) through its reference point c, from
// c_x - hw to c_x + hw; y is up and the wheel travels along z.  A sphere touches it at
// the cylinder's point nearest to its centre: the tread (the curved face), the rims (the
// circles at the ends) and the flat sides act as one body.  A centre inside the cylinder
// leaves through the nearer of the tread and the sides.  3D only: the 2D section's wheel
// is a Box.  The wheel rolls by its spin about x: with V = (0, 0, v) and
// Omega = (v/Rw, 0, 0), the tread's velocity at the bottom, V + Omega x (p - c), is zero.
class Cylinder : public Surface {
 public:
  Cylinder(double radius, double half_width);
  bool contact(const double p[3], double R, SurfaceContact& c) const override;
  double radius() const { return rw_; }
  double half_width() const { return hw_; }

 private:
  double rw_, hw_;
};

}  // namespace rig
