// vepd/contact.cpp -- see contact.h.
#include "vepd/contact.h"

#include <algorithm>
#include <cmath>

#include "vepd/timestep.h"

namespace vepd {

Contact::Contact(Kind kind, int dim, int id, const LinearParams& linear, const VepdParams* bond, double dt,
                 double thickness)
    : kind_(kind), dim_(dim), id_(id), thickness_(thickness), linear_(linear) {
  if (dim != 2 && dim != 3) throw ParameterError("contact: dimension must be 2 or 3");
  if (!(thickness > 0.0)) throw ParameterError("contact: the 2D thickness must be > 0");
  if (bond && kind == WALL) throw ParameterError("contact: a wall contact has no bond law");
  const int ns = dim == 2 ? 1 : 3;
  if (bond) bond_ = std::make_unique<BondLaw>(*bond, dim, dt);
  if (kind == WALL) {
    size_ = ns;
    lin_ = 0;
  } else if (bond_) {
    size_ = BOND + bond_->state_size();
    lin_ = BOND + bond_->linear_offset();
  } else {
    size_ = BOND + ns;
    lin_ = BOND;
  }
  // Seen from j: scalars are unchanged; in 3D the shear vectors (global axes) flip.  In
  // 2D a shear scalar is along t = (-n_y, n_x): the displacement and t both flip.
  signs_.assign(size_, 1.0);
  if (dim == 2) return;
  for (int k = 0; k < 3; ++k) signs_[lin_ + k] = -1.0;
  if (!bond_) return;
  const Layout& lay = bond_->layout();
  for (int k = 0; k < 3; ++k) signs_[BOND + Layout::ES + k] = -1.0;
  for (int a = 0; a < lay.narms; ++a)
    for (int k = 1; k <= 3; ++k) signs_[BOND + lay.arm(a) + k] = -1.0;
}

// The break (docs/vepd-core.md, "Break: continuous transition to friction").  The bond's
// state is dead once it has broken (FLAG 2; BondLaw never reads it again), so its RREF
// slot -- read from now on only by linear_overlap(), pair_geometry() and cap_reach() --
// is reused for r0: no slot is added and the history keeps its size (the pair's restart
// HISTORY_LAYOUT 3 says that RREF holds r0 after a break).
void Contact::begin_friction(double* hist, const ContactGeometry& g, const ContactConstants& c,
                             const BondOutput& bo) const {
  const LinearStiffness k = linear_.stiffness(c.L, c.Ac);  // Eqs. 22-23 times A_c
  double* st = hist + BOND;
  const double fn = -c.Ac * bo.sig_n_at_break;  // Eq. 21; > 0 compression (tension positive in sigma)
  // tension: the bonding distance capped at R_i + R_j (where a broken bond touches again), or r
  const double reach = std::min(g.Ri + g.Rj, st[Layout::RREF]);
  const double r0 = fn > 0.0 ? g.r + fn / k.kn : std::min(g.r, reach);
  st[Layout::RREF] = r0;
  // the linear law's F_s = -kt h (LinearLaw): h = A_c sigma_s / kt gives the bond's shear
  // force -A_c sigma_s (2D: along t, as the bond's; 3D: the bond's sigma_s is in the
  // current contact plane), capped at mu F_n of the linear law
  const int ns = this->ns();
  double* h = hist + lin_;
  double f2 = 0.0;
  for (int j = 0; j < ns; ++j) {
    const double fs = c.Ac * bo.sig_s_at_break[j];
    f2 += fs * fs;
    h[j] = fs / k.kt;
  }
  const double fscrit = linear_.params().mu * std::max(0.0, k.kn * (r0 - g.r));
  const double f = std::sqrt(f2);
  if (f > fscrit) {
    const double s = f > 0.0 ? fscrit / f : 0.0;
    for (int j = 0; j < ns; ++j) h[j] *= s;
  }
}

bool Contact::evaluate(const double* hist, const ContactGeometry& g, ContactResult& res) const {
  if (!intact(hist) && !(linear_overlap(hist, g) > 0.0)) return false;
  // compute() with update = false writes only the category slot: on a copy
  constexpr int NBUF = 128;
  double buf[NBUF];
  std::vector<double> big;
  double* copy = buf;
  if (size_ > NBUF) {
    big.assign(hist, hist + size_);
    copy = big.data();
  } else {
    for (int k = 0; k < size_; ++k) buf[k] = hist[k];
  }
  static const double zero[3] = {0.0, 0.0, 0.0};
  const ContactSide still{zero, zero};
  if (dim_ == 2)
    compute<2>(copy, g, still, still, 0.0, false, res, nullptr);
  else
    compute<3>(copy, g, still, still, 0.0, false, res, nullptr);
  return true;
}

bool Contact::stiffness(const double* hist, const ContactGeometry& g, LinearStiffness& k,
                        double& linear_overlap_out) const {
  const ContactConstants c = constants(g.Ri, g.Rj);
  linear_overlap_out = 0.0;
  if (intact(hist)) {
    k = bond_instantaneous_stiffness(*bond_, c.L, c.Ac);
    return true;
  }
  const double ov = linear_overlap(hist, g);
  if (!(ov > 0.0)) return false;
  k = kind_ == WALL ? linear_.stiffness_per(c.Ac_over_L) : linear_.stiffness(c.L, c.Ac);
  linear_overlap_out = ov;
  return true;
}

}  // namespace vepd
