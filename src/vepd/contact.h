// vepd/contact.h -- one contact of a category, the whole of it: the bond law, the
// linear law, the bonded -> broken -> linear switch, the bonding-distance memory, the
// kinematics from both sides' motion, and the force and torque assembly, in 2D and 3D.
//
// One object serves every caller: pair_style gran/vepd's neighbour loop (PAIR kind,
// L = R_i + R_j) and the rig's plate, walls and wheel (WALL kind, L = R_i; the surface
// gives the contact point's normal, overlap and velocity).  A flat bond list can call
// compute() just as well: it needs only a history pointer, the geometry, the two
// sides' motion and the per-contact constants (which it may cache, see Constants).
//
// History layout (doubles, history_size()), owned here:
//   PAIR: [CAT][bond state of BondLaw (its Layout, lin spring included)]
//         CAT = category id + 1 (0: empty slot); a linear-only category keeps its
//         shear spring at BOND + 0 .. ns-1.  Once the bond has broken, its state is dead
//         but for FLAG (2), the lin spring and BOND + Layout::RREF, which then holds r0,
//         the distance from which the broken contact's linear law pushes (set at the
//         break so that the force is continuous: begin_friction()).
//   WALL: [linear shear spring (ns)].
// transfer_history() gives the history seen from j (3D shear vectors flip sign).
//
// Frame: n is the unit normal from j (or from the surface) to i; force on i =
// fn n + fs, force on j = -(that).  2D: z is out of the plane; shear scalars are along
// t = (-n_y, n_x).  See docs/vepd-core.md, docs/architecture.md.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "vepd/bond_law.h"
#include "vepd/linear_law.h"
#include "vepd/params.h"

namespace vepd {

// Where two bodies meet, from positions (pair_geometry) or from a surface (wall_geometry).
struct ContactGeometry {
  double n[3] = {0.0, 0.0, 0.0};  // unit normal from j / the surface to i
  double r = 0.0;                 // PAIR: centre distance; WALL: centre to contact point
  double overlap = 0.0;           // L - r for the geometric contact (PAIR: R_i + R_j - r)
  double Ri = 0.0, Rj = 0.0;      // Rj = 0 for a wall
  bool intact = false;            // PAIR: an intact bond (pair_geometry looked it up)
};

// Per-contact constants of the deformability method (Eqs. 21-23); a bond list may keep them.
struct ContactConstants {
  double L = 0.0, invL = 0.0;  // contact length (Eq. 22)
  double Ac = 0.0;             // contact area (Eq. 21): 2 R_min t (2D), pi R_min^2 (3D)
  double Ac_over_L = 0.0;      // a wall: A_c / L with R cancelled, 2 t (2D) or pi R (3D)
};

// The motion of one side at the contact: velocity and angular velocity (a wall: the
// surface's velocity at the contact point, V + Omega x (p - c), and omega unused).
struct ContactSide {
  const double* v = nullptr;
  const double* omega = nullptr;
};

struct ContactResult {
  double f[3] = {0.0, 0.0, 0.0};   // force on i (on j: -f)
  double ti[3] = {0.0, 0.0, 0.0};  // torque on i (2D: [2] only)
  double tj[3] = {0.0, 0.0, 0.0};  // torque on j (PAIR only)
  double fn = 0.0;                 // normal force on i along n: > 0 compression, < 0 tension
  double fs[3] = {0.0, 0.0, 0.0};  // shear force on i
  LinearStiffness k;               // the linear law's stiffness when it acted [N/m] (else 0)
  bool bonded = false;             // an intact bond carried the force
  BondOutput bond;                 // the bond law's output (valid if it ran: bonded or just broken)
  bool bond_ran = false;
};

class Contact {
 public:
  enum Kind { PAIR = 0, WALL = 1 };
  static constexpr int CAT = 0;   // PAIR: category id + 1
  static constexpr int BOND = 1;  // PAIR: first slot of the bond state

  // bond: nullptr for a linear-only category (aggregate-aggregate, walls).  Throws
  // ParameterError (from the laws).  thickness: the 2D slab (A_c = 2 R t).
  Contact(Kind kind, int dim, int id, const LinearParams& linear, const VepdParams* bond, double dt,
          double thickness = 1.0);

  Kind kind() const { return kind_; }
  int dim() const { return dim_; }
  int ns() const { return dim_ == 2 ? 1 : 3; }
  int id() const { return id_; }
  double thickness() const { return thickness_; }
  bool bondable() const { return (bool) bond_; }
  const BondLaw* bond() const { return bond_.get(); }
  const LinearLaw& linear() const { return linear_; }
  void set_timestep(double dt) { if (bond_) bond_->set_timestep(dt); }

  int history_size() const { return size_; }
  static int wall_history_size(int dim) { return dim == 2 ? 1 : 3; }
  int linear_offset() const { return lin_; }
  // +1 or -1 per history slot: the history of (i,j) seen from j is sign * value
  const std::vector<double>& transfer_signs() const { return signs_; }
  void transfer_history(const double* src, double* dst) const {
    for (int k = 0; k < size_; ++k) dst[k] = signs_[k] * src[k];
  }

  // ---- the history's meaning ----
  const double* bond_state(const double* hist) const { return hist + BOND; }
  bool intact(const double* hist) const { return bond_ && BondLaw::intact(hist + BOND); }
  bool was_bond(const double* hist) const { return bond_ && BondLaw::broken(hist + BOND); }
  void clear(double* hist) const { for (int k = 0; k < size_; ++k) hist[k] = 0.0; }
  // a bond forms at the first run when the surface gap is <= gap * R_min (stress-free)
  bool try_bond(double* hist, double r, double Ri, double Rj, double gap) const {
    if (!bond_ || r - (Ri + Rj) > gap * std::min(Ri, Rj)) return false;
    hist[CAT] = id_ + 1;
    bond_->init_bond(hist + BOND, r);
    return true;
  }

  // ---- geometry: one routine for eval, single(), contact_info and the stability check ----
  ContactConstants constants(double Ri, double Rj) const {
    if (kind_ == WALL) return dim_ == 2 ? constants_of<2, WALL>(Ri, Rj) : constants_of<3, WALL>(Ri, Rj);
    return dim_ == 2 ? constants_of<2, PAIR>(Ri, Rj) : constants_of<3, PAIR>(Ri, Rj);
  }
  template <int DIM, Kind K>
  ContactConstants constants_of(double Ri, double Rj) const {
    ContactConstants c;
    const double rmin = K == WALL ? Ri : std::min(Ri, Rj);
    c.L = K == WALL ? contact_length_wall(Ri) : contact_length(Ri, Rj);
    c.invL = 1.0 / c.L;
    c.Ac = DIM == 2 ? contact_area_2d(rmin, thickness_) : contact_area_3d(rmin);
    if (K == WALL) c.Ac_over_L = DIM == 2 ? 2.0 * thickness_ : kPi * Ri;
    return c;
  }
  // PAIR: false if the two neither touch nor are bonded (then nothing acts and the
  // history should be cleared); the square root only for those that act.
  static double sq(double x) { return x * x; }
  template <int DIM>
  static double distance_sq(const double* xi, const double* xj) {
    const double delx = xi[0] - xj[0], dely = xi[1] - xj[1];
    const double delz = (DIM == 3) ? xi[2] - xj[2] : 0.0;
    return delx * delx + dely * dely + delz * delz;
  }
  template <int DIM>
  bool pair_geometry(const double* hist, const double* xi, const double* xj, double Ri, double Rj,
                     ContactGeometry& g) const {
    const double delx = xi[0] - xj[0], dely = xi[1] - xj[1];
    const double delz = (DIM == 3) ? xi[2] - xj[2] : 0.0;
    const double rsq = delx * delx + dely * dely + delz * delz;
    const double radsum = Ri + Rj;
    g.intact = intact(hist);
    // apart (r >= R_i + R_j) and not bonded: nothing acts.  A broken bond acts until
    // r >= max(R_i + R_j, r0): r0 > R_i + R_j when it broke in compression at a gap
    // (bonds form up to a gap), and its linear law pushes until it has unloaded
    if (!g.intact && rsq >= radsum * radsum && !(was_bond(hist) && rsq < sq(hist[BOND + Layout::RREF])))
      return false;
    g.r = std::sqrt(rsq);
    const double rinv = 1.0 / g.r;
    g.n[0] = delx * rinv;
    g.n[1] = dely * rinv;
    g.n[2] = delz * rinv;
    g.overlap = radsum - g.r;
    g.Ri = Ri;
    g.Rj = Rj;
    return true;
  }
  // WALL: the surface's unit normal (surface -> centre) and the overlap R_i - distance.
  static ContactGeometry wall_geometry(const double n[3], double overlap, double Ri) {
    ContactGeometry g;
    for (int k = 0; k < 3; ++k) g.n[k] = n[k];
    g.overlap = overlap;
    g.r = Ri - overlap;
    g.Ri = Ri;
    return g;
  }
  // The linear law's overlap.  A broken bond's linear law pushes from r0 (stored in the
  // dead bond's RREF slot, see begin_friction()): r0 - r.  In tension r0 is the bonding
  // distance r_ref capped at R_i + R_j (a bond made at a packing overlap is stress-free
  // there, and its faces touch again at r_ref, not at R_i + R_j), or r if nearer; in
  // compression r0 = r + F_n/k_n of the breaking step.  The memory ends when the disks
  // separate, r >= max(R_i + R_j, r0) (pair_geometry).
  double linear_overlap(const double* hist, const ContactGeometry& g) const {
    if (kind_ == WALL || !was_bond(hist)) return g.overlap;
    return hist[BOND + Layout::RREF] - g.r;
  }
  // The start of a broken contact's friction, in the step its bond breaks (bo.just_broken):
  // r0 and the linear law's shear spring such that the linear law's forces equal the
  // bond's forces of that step (Eq. 21, F = sigma A_c), the shear capped by Coulomb,
  // |F_s| <= mu F_n.  Compressive bond force F_n > 0: r0 = r + F_n/k_n; in tension (the
  // linear law cannot pull) r0 = min(r, r_ref, R_i + R_j): zero force, touching again at
  // the bonding distance.  Out of line: the break is rare (docs/vepd-core.md, "Break").
  void begin_friction(double* hist, const ContactGeometry& g, const ContactConstants& c,
                      const BondOutput& bo) const;
  // A broken contact that reaches beyond touching (r0 > R_i + R_j) must stay in the
  // neighbour list (pairs within R_i + R_j + skin): the pair caps r0 at R_i + R_j +
  // max_gap (never needed for a realistic set: F_n/k_n is far below a skin).  True if capped.
  bool cap_reach(double* hist, const ContactGeometry& g, double max_gap) const {
    if (!was_bond(hist)) return false;
    double& r0 = hist[BOND + Layout::RREF];
    if (!(r0 > g.Ri + g.Rj + max_gap)) return false;
    r0 = g.Ri + g.Rj + max_gap;
    return true;
  }

  // ---- one step (update = true) or the forces of the stored state (update = false:
  // the run's set-up, single(), compute vepd/local; the history is not written) ----
  template <int DIM>
  void compute(double* hist, const ContactGeometry& g, const ContactConstants& c, const ContactSide& si,
               const ContactSide& sj, double dt, bool update, ContactResult& res, Stats* stats) const {
    if (kind_ == WALL)
      compute_kind<DIM, WALL>(hist, g, c, si, sj, dt, update, res, stats);
    else
      compute_kind<DIM, PAIR>(hist, g, c, si, sj, dt, update, res, stats);
  }
  // the kind at compile time (the hot loops: one well-predicted branch above)
  // (KERNEL: how the bond law is called, AnyKernel or an inlined FixedKernel, bond_law.h)
  template <int DIM, Kind K, class KERNEL = AnyKernel>
  void compute_kind(double* hist, const ContactGeometry& g, const ContactConstants& c, const ContactSide& si,
                    const ContactSide& sj, double dt, bool update, ContactResult& res, Stats* stats) const;
  // the same with the constants of this geometry
  template <int DIM>
  void compute(double* hist, const ContactGeometry& g, const ContactSide& si, const ContactSide& sj,
               double dt, bool update, ContactResult& res, Stats* stats) const {
    if (kind_ == WALL)
      compute_kind<DIM, WALL>(hist, g, constants_of<DIM, WALL>(g.Ri, g.Rj), si, sj, dt, update, res, stats);
    else
      compute_kind<DIM, PAIR>(hist, g, constants_of<DIM, PAIR>(g.Ri, g.Rj), si, sj, dt, update, res, stats);
  }
  // The forces as they stand (no motion, nothing written); false if nothing acts.
  bool evaluate(const double* hist, const ContactGeometry& g, ContactResult& res) const;
  // Stiffness of the acting law, undamaged and sticking (the stability check); false if
  // nothing acts.  linear_overlap_out: the linear law's overlap when it acts, else 0.
  bool stiffness(const double* hist, const ContactGeometry& g, LinearStiffness& k,
                 double& linear_overlap_out) const;

 private:
  template <int DIM, Kind K>
  static void slip(const ContactGeometry& g, const ContactSide& si, const ContactSide& sj, double dt,
                   double dus[3]);

  Kind kind_;
  int dim_, id_;
  double thickness_;
  LinearLaw linear_;
  std::unique_ptr<BondLaw> bond_;
  int size_ = 0, lin_ = 0;
  std::vector<double> signs_;
};

// ------------------------------------------------------------------------------------
// Relative tangential displacement of i's contact point w.r.t. j's (or the surface's)
// over the step, in the current frame (2D: along t = (-n_y, n_x); spins about z).
template <int DIM, Contact::Kind K>
inline void Contact::slip(const ContactGeometry& g, const ContactSide& si, const ContactSide& sj, double dt,
                          double dus[3]) {
  const double* n = g.n;
  const double *vi = si.v, *vj = sj.v, *wi = si.omega, *wj = sj.omega;
  if constexpr (DIM == 2) {
    const double vt = -n[1] * (vi[0] - vj[0]) + n[0] * (vi[1] - vj[1]);
    const double spin = K == WALL ? g.Ri * wi[2] : g.Ri * wi[2] + g.Rj * wj[2];
    dus[0] = (vt - spin) * dt;
  } else {
    const double vr[3] = {vi[0] - vj[0], vi[1] - vj[1], vi[2] - vj[2]};
    const double vnnr = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
    double wr[3];
    if (K == WALL)
      for (int k = 0; k < 3; ++k) wr[k] = g.Ri * wi[k];
    else
      for (int k = 0; k < 3; ++k) wr[k] = g.Ri * wi[k] + g.Rj * wj[k];
    dus[0] = (vr[0] - n[0] * vnnr - (wr[1] * n[2] - wr[2] * n[1])) * dt;
    dus[1] = (vr[1] - n[1] * vnnr - (wr[2] * n[0] - wr[0] * n[2])) * dt;
    dus[2] = (vr[2] - n[2] * vnnr - (wr[0] * n[1] - wr[1] * n[0])) * dt;
  }
}

template <int DIM, Contact::Kind K, class KERNEL>
VEPD_ALWAYS_INLINE void Contact::compute_kind(double* hist, const ContactGeometry& g, const ContactConstants& c,
                                  const ContactSide& si, const ContactSide& sj, double dt, bool update,
                                  ContactResult& res, Stats* stats) const {
  constexpr int NS = (DIM == 2) ? 1 : 3;
  const double* n = g.n;
  double dus[3] = {0.0, 0.0, 0.0};
  if (update) slip<DIM, K>(g, si, sj, dt, dus);
  double fn = 0.0, fs[3] = {0.0, 0.0, 0.0};
  double ft = 0.0;  // 2D: the shear force on i is ft t
  res.k = LinearStiffness{};
  res.bonded = false;
  res.bond_ran = false;
  bool linear = true;
  if (K == PAIR && !g.intact) hist[CAT] = id_ + 1;  // (an intact bond's was set when it was made)
  if (K == PAIR && g.intact) {
    double* st = hist + BOND;
    BondOutput& bo = res.bond;
    if (DIM == 3 && update) bond_->rotate_shear(st, n);
    if (update) {
      const double dun = (g.r - st[Layout::RREF]) - BondLaw::u_n(st);
      KERNEL::template run<NS>(*bond_, st, c.invL, dun, dus, bo, stats);
    } else {
      bond_->evaluate(st, c.invL, bo);
    }
    res.bond_ran = true;
    if (bo.broken) {
      // from now on the linear law: this step's forces are the bond's (begin_friction),
      // no further slip is added to its spring in this step
      for (int k = 0; k < 3; ++k) dus[k] = 0.0;
      if (bo.just_broken) begin_friction(hist, g, c, bo);
    } else {
      // Eq. 21: F = sigma A_c; tension positive pulls i towards j
      linear = false;
      res.bonded = true;
      fn = -c.Ac * bo.sig_n;
      if constexpr (DIM == 2) {
        fs[0] = c.Ac * bo.sig_s[0] * n[1];
        fs[1] = -c.Ac * bo.sig_s[0] * n[0];
        ft = -c.Ac * bo.sig_s[0];
      } else {
        for (int k = 0; k < 3; ++k) fs[k] = -c.Ac * bo.sig_s[k];
      }
    }
  }
  if (linear) {
    // a wall's k = E A_c / L with R cancelled (exactly 2 E t in 2D, whatever the radius)
    res.k = K == WALL ? linear_.stiffness_per(c.Ac_over_L) : linear_.stiffness(c.L, c.Ac);
    LinearOutput lo;
    const double ov = K == WALL ? g.overlap : linear_overlap(hist, g);
    // update = false (a run's set-up, after a restart): the force of the stored spring,
    // bit for bit the one the step that stored it applied (a sliding spring's capped force
    // recomputed as update() does would differ in the last bits, and a resumed run would
    // depart from the uninterrupted one)
    if (update)
      linear_.update<NS>(hist + lin_, res.k, ov, dus, n, lo);
    else
      linear_.evaluate<NS>(hist + lin_, res.k, ov, lo);
    fn = lo.Fn;
    if constexpr (DIM == 2) {
      fs[0] = -lo.Fs[0] * n[1];
      fs[1] = lo.Fs[0] * n[0];
      ft = lo.Fs[0];
    } else {
      for (int k = 0; k < 3; ++k) fs[k] = lo.Fs[k];
    }
  }
  (void) ft;
  res.fn = fn;
  for (int k = 0; k < 3; ++k) res.fs[k] = fs[k];
  res.f[0] = n[0] * fn + fs[0];
  res.f[1] = n[1] * fn + fs[1];
  res.f[2] = n[2] * fn + fs[2];
  // lever arms: a pair meets at the middle of its overlap; a wall at the particle's
  // radius (as the rig always did)
  const double di = K == WALL ? g.Ri : g.Ri - 0.5 * g.overlap;
  const double dj = K == WALL ? 0.0 : g.Rj - 0.5 * g.overlap;
  if constexpr (DIM == 2) {
    // torque of fs at -d n: -d (n x fs)_z = -d ft (a wall uses ft directly, as it always did)
    const double tz = K == WALL ? ft : n[0] * fs[1] - n[1] * fs[0];
    res.ti[2] = -di * tz;
    res.tj[2] = -dj * tz;
  } else {
    const double tor[3] = {n[1] * fs[2] - n[2] * fs[1], n[2] * fs[0] - n[0] * fs[2],
                           n[0] * fs[1] - n[1] * fs[0]};
    for (int k = 0; k < 3; ++k) {
      res.ti[k] = -di * tor[k];
      res.tj[k] = -dj * tor[k];
    }
  }
}

}  // namespace vepd
