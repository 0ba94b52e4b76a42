// Shared fixtures of the unit tests: the seed's parameter sets (Tables 1-2, SI).
#pragma once
#include <cmath>
#include <vector>

#include "vepd/vepd.h"

namespace vt {

// Table 2, mastic-to-mastic column (SI: MPa -> Pa, kPa -> Pa).
inline vepd::VepdParams table2_mm() {
  vepd::VepdParams p;
  p.arms = {{80.0e6, 0.4e6}, {8.0e6, 4.0e6}, {0.16e6, 40.0e6}};
  p.ve_ratio = 2.4;
  p.sigma_max_n = 4.05e3;
  p.sigma_max_s = 4.05e3;
  p.T = 0.02;
  p.B = 1.5;
  p.E0 = 16.0e3;
  p.k_ratio = 2.4;
  p.sigma0t = 0.1e3;
  p.C0 = 0.1e3;
  p.phi_deg = 30.0;
  p.psi_deg = 10.0;
  p.uc_n = 0.15e-4;
  p.uc_s = 0.15e-4;
  return p;
}

// Elastoplastic part only (no arms, no VE damage).
inline vepd::VepdParams ep_only() {
  vepd::VepdParams p = table2_mm();
  p.arms.clear();
  p.T = 0.0;
  return p;
}

inline double deg(double d) { return d * vepd::kPi / 180.0; }

// Yield function of Eq. 14 written out independently of the core, normalised:
// returns F / ((a - sn t)^2 + (beta ss)^2 + (a - b t)^2); also reports sn - b.
struct YieldCheck {
  double Frel, over_apex;
};
// y = 1 - D
inline YieldCheck yield_check_y(const vepd::VepdParams& p, double sn, double ss, double y) {
  const double t = std::tan(deg(p.phi_deg));
  const double a = p.C0 * y, b = p.sigma0t * y;
  const double beta = std::sqrt(2 * p.C0 * y * p.sigma0t * y * t - std::pow(p.sigma0t * y * t, 2)) /
                      (p.C0 * y);  // Eq. 15 verbatim
  const double F = std::pow(beta * ss, 2) - std::pow(a - sn * t, 2) + std::pow(a - b * t, 2);
  const double sc = std::pow(a - sn * t, 2) + std::pow(beta * ss, 2) + std::pow(a - b * t, 2);
  return {sc > 0 ? F / sc : 0.0, sn - b};
}
inline YieldCheck yield_check(const vepd::VepdParams& p, double sn, double ss, double D) {
  return yield_check_y(p, sn, ss, 1.0 - D);
}

struct Bond {
  vepd::BondLaw law;
  std::vector<double> st;
  vepd::Stats stats;
  double invL;
  Bond(const vepd::VepdParams& p, int dim, double dt, double L) : law(p, dim, dt), st(law.state_size()), invL(1.0 / L) {
    law.init_bond(st.data(), L);
  }
  vepd::BondOutput step(double dun, double dus0 = 0.0, double dus1 = 0.0, double dus2 = 0.0) {
    const double d[3] = {dus0, dus1, dus2};
    vepd::BondOutput o;
    law.update(st.data(), invL, dun, d, o, &stats);
    return o;
  }
};

// Observed convergence order from errors at h, h/2.
inline double order(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }

}  // namespace vt
