// vepd/timestep.h -- time-step estimates (seed section 3.2) and a hard bound.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "vepd/bond_law.h"
#include "vepd/linear_law.h"

namespace vepd {

// Seed section 3.2: dt_crit = 0.2 sqrt(m/k), m the smallest particle mass, k the
// largest spring stiffness [N/m] that particle sees.
inline double critical_timestep(double m_min, double k_max) { return 0.2 * std::sqrt(m_min / k_max); }

// Largest single spring stiffness [N/m] of a contact category as the seed counts
// it: max(K_m^{1..N,n}, k0n) (bond) or kn (linear), times A_c / L.
inline double max_spring_stiffness(const VepdParams& p, double L, double A_c) {
  double k = p.E0;
  for (const auto& a : p.arms) k = std::max(k, a.E_k);
  return k / L * A_c;
}
inline double max_spring_stiffness(const LinearParams& p, double L, double A_c) { return p.E / L * A_c; }

// Hard stability bound of central differences / velocity Verlet for one contact
// treated as an undamped two-body oscillator: dt < 2/omega_max with
//   omega_n^2 = kn / m_n,  1/m_n = 1/m_i + 1/m_j                       (normal)
//   omega_t^2 = kt / m_t,  1/m_t = (1 + 1/c)(1/m_i + 1/m_j)            (tangential,
//              the contact point moves by translation and rotation, I = c m R^2;
//              c = 1/2 disc, 2/5 sphere)
// kn, kt the instantaneous stiffnesses [N/m] (all parallel springs summed).
// m_j <= 0 or infinite means a wall (fixed).  Necessary, not sufficient, in a
// packing (several contacts per particle): that is what the 0.2 of the seed covers.
inline double hard_timestep(double kn, double kt, double m_i, double m_j, double c_inertia) {
  double inv_m = 1.0 / m_i;
  if (m_j > 0.0 && std::isfinite(m_j)) inv_m += 1.0 / m_j;
  const double wn2 = kn * inv_m;
  const double wt2 = kt * (1.0 + 1.0 / c_inertia) * inv_m;
  const double w2 = std::max(wn2, wt2);
  return w2 > 0.0 ? 2.0 / std::sqrt(w2) : std::numeric_limits<double>::infinity();
}

// Stability bound in a packing, per particle i with contacts c (kn_c, kt_c as above):
//   omega_max^2 <= max_i (2 / m_i) sum_c (kn_c + (1 + 1/c_inertia) kt_c),   dt < 2/omega_max.
// From the Rayleigh quotient of the linearised, undamped system: a spring's stretch is
// a_i.u_i + a_j.u_j and (a_i.u_i + a_j.u_j)^2 <= 2 (a_i.u_i)^2 + 2 (a_j.u_j)^2, with
// a_i^T M_i^-1 a_i = 1/m_i (normal) and (1 + 1/c)/m_i (tangential: translation plus
// rotation with lever R_i, I = c m R^2).  In 3D the two tangential springs of a contact
// count once, not twice: their mass-normalised vectors are orthogonal with equal norms.
// Sufficient for every packing (of the undamaged, sticking linearisation); exact for two
// equal particles joined by a normal or a tangential spring alone and for the interior
// of a chain of equal springs and masses.
// contact_stiffness_sum adds one contact; packing_timestep is i's bound.
inline double contact_stiffness_sum(double kn, double kt, double c_inertia) {
  return kn + (1.0 + 1.0 / c_inertia) * kt;
}
inline double packing_timestep(double m_i, double ksum) {
  return ksum > 0.0 ? std::sqrt(2.0 * m_i / ksum) : std::numeric_limits<double>::infinity();
}

// Instantaneous stiffnesses [N/m] of a bond (arms as springs in parallel with k0) and a linear contact.
inline LinearStiffness bond_instantaneous_stiffness(const BondLaw& b, double L, double A_c) {
  return {b.instantaneous_kn(1.0 / L) * A_c, b.instantaneous_ks(1.0 / L) * A_c};
}

}  // namespace vepd
