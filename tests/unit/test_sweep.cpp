// Randomised stiff/extreme sweep (issue 3): fixed seed, >= 1e5 paths.
// Ranges: dt/tau 1e-9..1e9, stiffness ratios (E_k/E0, k_ratio, ve_ratio) 1e-6..1e6,
// phi near 0 and near 90 deg, psi = 0 (and psi = phi), initial D near 1,
// increments up to 1e6 yield displacements in tension, compression and shear.
// After every step: no NaN/Inf; D_ep, D_ve in [0,1] and non-decreasing; the EP
// state admissible, F <= tol * ((a - s_n t)^2 + (beta s_s)^2 + (a - b t)^2) with
// tol = 1e-9 and s_n <= b (1 + 1e-9) (yield function of Eq. 14 evaluated by the
// test itself from the stored elastic displacements); after a smooth (non-apex)
// return also |F| <= tol * (...) (consistency: on the surface, not inside it; the
// bonds live down to 1 - D = 1e-12); plastic work sigma . du_p >= 0 and damage
// dissipation Y dD >= 0.
#include <gtest/gtest.h>

#include <random>

#include "helpers.h"

using namespace vepd;

namespace {

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(std::uint64_t s) : rng(s) {}
  double U(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  double LogU(double a, double b) { return std::pow(10.0, U(a, b)); }
  int I(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }
  bool P(double p) { return U(0, 1) < p; }
};

VepdParams random_params(Gen& g, double dt) {
  VepdParams p;
  p.E0 = g.LogU(2, 7);
  const int na = g.I(0, 5);  // 5 -> runtime-N kernel
  for (int i = 0; i < na; ++i) {
    const double Ek = p.E0 * g.LogU(-6, 6), tau = dt / g.LogU(-9, 9);
    p.arms.push_back({Ek, Ek * tau});
  }
  p.ve_ratio = g.LogU(-6, 6);
  p.k_ratio = g.P(0.5) ? 2.4 : g.LogU(-6, 6);
  const int ph = g.I(0, 2);
  p.phi_deg = ph == 0 ? g.LogU(-6, -1) : (ph == 1 ? 90.0 - g.LogU(-6, -1) : g.U(5, 85));
  const int ps = g.I(0, 3);
  p.psi_deg = ps <= 1 ? 0.0 : (ps == 2 ? p.phi_deg : g.U(0, 1) * p.phi_deg);
  p.sigma0t = g.LogU(0, 4);
  const double t = std::tan(vt::deg(p.phi_deg));
  p.C0 = p.sigma0t * t * (1.0 + g.LogU(-6, 3));
  if (!(p.C0 > p.sigma0t * t)) p.C0 = std::nextafter(p.sigma0t * t, 1e300) * (1 + 1e-12);
  p.uc_n = g.LogU(-9, -2);
  p.uc_s = g.LogU(-9, -2);
  p.T = g.P(0.5) ? 0.0 : g.LogU(-3, 6);
  p.B = g.U(0.3, 3.0);
  p.sigma_max_n = g.LogU(-1, 5);
  p.sigma_max_s = g.LogU(-1, 5);
  p.break_eps = 1e-12;  // keep bonds alive deep into D -> 1
  return p;
}

TEST(Sweep, RandomStiffAndExtremePaths) {
  Gen g(0x5eedULL);
  const int kPaths = 100000, kSteps = 6;
  Stats total;
  std::uint64_t steps = 0, plastic = 0, checked = 0, broke = 0;
  double worst_F = -1e300, worst_apex = -1e300, worst_smooth = 0;
  std::uint64_t smooth = 0;
  for (int path = 0; path < kPaths; ++path) {
    const double dt = 1e-3;
    const VepdParams p = random_params(g, dt);
    const int dim = g.P(0.5) ? 2 : 3, ns = dim == 2 ? 1 : 3;
    BondLaw law(p, dim, dt);
    const double L = g.LogU(-4, -2), k = p.E0 / L, ks = k / p.k_ratio;
    std::vector<double> st(law.state_size());
    law.init_bond(st.data(), L);
    if (g.P(0.3)) {  // start near D_ep -> 1 (as if from earlier plastic shear)
      const double xi = g.U(1, 25);
      st[Layout::XI] = xi;
      st[Layout::YEP] = std::exp(-xi);
      st[Layout::KAPS] = xi * p.uc_s;
    }
    if (law.ve_damage_on() && g.P(0.3)) st[law.layout().dve] = 1.0 - g.LogU(-11, -1);
    const double ey = p.sigma0t / k, eys = p.C0 / ks;
    double Dep_prev = BondLaw::D_ep(st.data()), Dve_prev = law.D_ve(st.data());
    for (int s = 0; s < kSteps; ++s) {
      const int mode = g.I(0, 3);  // tension, compression, shear, mixed
      double dun = 0, dus[3] = {0, 0, 0};
      const double mag = g.LogU(-6, 6);
      if (mode == 0) dun = mag * ey;
      if (mode == 1) dun = -mag * ey;
      if (mode >= 2) {
        for (int j = 0; j < ns; ++j) dus[j] = g.U(-1, 1) * mag * eys;
        if (dim == 3) dus[2] = 0;
        if (mode == 3) dun = g.U(-1, 1) * g.LogU(-6, 6) * ey;
      }
      const double kapn0 = st[Layout::KAPN], kaps0 = st[Layout::KAPS];
      BondOutput o;
      law.update(st.data(), 1.0 / L, dun, dus, o, &total);
      ++steps;
      ASSERT_TRUE(std::isfinite(o.sig_n) && std::isfinite(o.sig_s[0]) && std::isfinite(o.sig_s[1]) &&
                  std::isfinite(o.sig_s[2]) && std::isfinite(o.w_plastic) && std::isfinite(o.w_damage))
          << "path " << path << " step " << s;
      for (double v : st) ASSERT_TRUE(std::isfinite(v)) << "path " << path;
      ASSERT_GE(o.d_ep, 0.0);
      ASSERT_LE(o.d_ep, 1.0);
      ASSERT_GE(o.d_ve, 0.0);
      ASSERT_LE(o.d_ve, 1.0);
      ASSERT_GE(BondLaw::D_ep(st.data()), Dep_prev) << "path " << path;
      ASSERT_GE(law.D_ve(st.data()), Dve_prev) << "path " << path;
      Dep_prev = BondLaw::D_ep(st.data());
      Dve_prev = law.D_ve(st.data());
      if (o.broken) { ++broke; break; }
      plastic += o.plastic;
      // admissibility from the stored elastic displacements, Eq. 12-14 by the test
      // 1 - D from the stored exp(-xi): 1 - D itself would lose all digits as D -> 1
      const double y1 = st[Layout::YEP], D = 1.0 - y1, en = st[Layout::EN];
      double q = 0;
      for (int j = 0; j < ns; ++j) q += st[Layout::ES + j] * st[Layout::ES + j];
      q = std::sqrt(q);
      const double sn = en > 0 ? k * y1 * en : k * en, ss = ks * y1 * q;
      const vt::YieldCheck y = vt::yield_check_y(p, sn, ss, y1);
      const double b = p.sigma0t * y1;
      worst_F = std::max(worst_F, y.Frel);
      worst_apex = std::max(worst_apex, y.over_apex / (b + std::fabs(sn)));
      ASSERT_LE(y.Frel, 1e-9) << "path " << path << " step " << s << " sn " << sn << " ss " << ss << " D " << D;
      if (o.plastic && !o.apex) {  // a smooth return ends ON the surface: consistency, two-sided
        ++smooth;
        worst_smooth = std::max(worst_smooth, std::fabs(y.Frel));
        ASSERT_LE(std::fabs(y.Frel), 1e-9) << "path " << path << " step " << s << " sn " << sn << " ss " << ss
                                           << " 1-D " << y1;
      }
      ASSERT_LE(y.over_apex, 1e-9 * (b + std::fabs(sn))) << "path " << path;
      ASSERT_NEAR(o.ep_n, sn, 1e-12 * (std::fabs(sn) + 1e-300));
      // dissipation
      const double dk = (st[Layout::KAPN] - kapn0) + (st[Layout::KAPS] - kaps0);
      ASSERT_GE(st[Layout::KAPN], kapn0);
      ASSERT_GE(st[Layout::KAPS], kaps0);
      ASSERT_GE(o.w_plastic, -1e-9 * (p.C0 + std::fabs(sn) + ss) * dk) << "path " << path;
      ASSERT_GE(o.w_damage, 0.0);
      ++checked;
    }
  }
  RecordProperty("steps", std::to_string(steps));
  std::printf("sweep: %llu steps, %llu checked, %llu plastic, %llu broken; returns %llu (apex %llu), "
              "iterations %llu (inner %llu), substeps %llu, nonconverged %llu, worst F_rel %.3g, worst apex %.3g; "
              "%llu smooth-return end states, worst |F_rel| %.3g\n",
              (unsigned long long)steps, (unsigned long long)checked, (unsigned long long)plastic,
              (unsigned long long)broke, (unsigned long long)total.plastic_returns,
              (unsigned long long)total.apex_returns, (unsigned long long)total.ep_iterations,
              (unsigned long long)total.inner_iterations, (unsigned long long)total.substeps,
              (unsigned long long)total.nonconverged, worst_F, worst_apex, (unsigned long long)smooth, worst_smooth);
  EXPECT_GT(plastic, steps / 10);  // the sweep really exercises the return mapping
  EXPECT_GT(total.apex_returns, 1000u);
  // bounded work: average outer iterations per return
  EXPECT_LT(double(total.ep_iterations) / double(total.plastic_returns), 60.0);
  // with this seed the implicit return always has a bracket: no substepping, no fallback
  EXPECT_EQ(total.nonconverged, 0u);
  EXPECT_EQ(total.substeps, 0u);
}

// The last-resort path (never reached above, so tested directly): ep_fallback must
// return an admissible state with non-negative increments for arbitrary trials.
TEST(Sweep, FallbackIsAlwaysAdmissible) {
  Gen g(99);
  for (int i = 0; i < 20000; ++i) {
    const VepdParams p = random_params(g, 1e-3);
    BondLaw law(p, 2, 1e-3);
    const EpConst& c = law.ep_;
    const double L = g.LogU(-4, -2), k = p.E0 / L, ks = k / p.k_ratio;
    const double en = (g.P(0.5) ? 1 : -1) * g.LogU(-6, 6) * p.sigma0t / k, q = g.LogU(-6, 6) * p.C0 / ks;
    const double xi0 = g.P(0.3) ? g.U(0, 25) : 0.0;
    const double y0 = std::exp(-xi0);
    if (yield_residual(c, en > 0 ? k * y0 * en : k * en, ks * y0 * q, y0) <= c.rtol) continue;  // elastic trial
    const EpResult R = ep_fallback(c, k, ks, en, q, xi0);
    ASSERT_TRUE(R.ok);
    ASSERT_GE(R.dupn, 0.0);
    ASSERT_GE(R.dups, 0.0);
    ASSERT_GE(R.xi, xi0);
    const double y = std::exp(-R.xi);
    const double sn = R.en > 0 ? k * y * R.en : k * R.en;
    const vt::YieldCheck yc = vt::yield_check_y(p, sn, ks * y * R.q, y);
    if (y > 1e-100) {  // (Eq. 15 written verbatim with (1-D) factors underflows below)
      ASSERT_LE(yc.Frel, 1e-9) << i;
      ASSERT_LE(yc.over_apex, 1e-9 * (std::fabs(sn) + p.sigma0t * y)) << i;
    }
  }
}

}  // namespace
