// Elastoplastic-damage section (Eqs. 12-18): softening closed forms, energy,
// residual friction, path checks.
#include <gtest/gtest.h>

#include <algorithm>

#include "helpers.h"

using namespace vepd;
using vt::Bond;

namespace {

constexpr double kL = 2.0e-3;

// Pure tension: sigma = k u up to e_y = sigma0t/k, then on the surface sigma = b =
// sigma0t (1-D) with e_n = e_y, so du = du_p and D = 1 - exp(-(u - e_y)/uc_n):
//   sigma(u) = sigma0t exp(-(u - e_y)/uc_n),
//   work per area to u: W = sigma0t e_y/2 + sigma0t uc_n (1 - exp(-(u - e_y)/uc_n)),
//   dissipated = W - stored, stored = 1/2 sigma e_y -> sigma0t (uc_n + e_y/2).
struct TensionRun {
  double max_sig_err = 0, max_surface = 0, diss = 0, diss_exact = 0, sum_wp_wd = 0;
  bool monotone = true;
};

TensionRun tension(double du, double psi) {
  VepdParams p = vt::ep_only();
  p.psi_deg = psi;
  p.break_eps = 1e-12;
  const double k = p.E0 / kL, ey = p.sigma0t / k, uc = p.uc_n;
  Bond b(p, 2, 1e-6, kL);
  TensionRun r;
  const double u_end = ey + 12 * uc;
  const int n = static_cast<int>(std::lround(u_end / du));
  double sig_prev = 0, W = 0, Dprev = 0, u = 0;
  for (int i = 1; i <= n; ++i) {
    const BondOutput o = b.step(du);
    u = i * du;
    const double se = (u <= ey) ? k * u : p.sigma0t * std::exp(-(u - ey) / uc);
    r.max_sig_err = std::max(r.max_sig_err, std::fabs(o.sig_n - se) / p.sigma0t);
    if (o.plastic) {
      EXPECT_TRUE(o.apex);
      const vt::YieldCheck y = vt::yield_check_y(p, o.sig_n, std::fabs(o.sig_s[0]), b.st[Layout::YEP]);
      r.max_surface = std::max({r.max_surface, std::fabs(y.Frel), std::fabs(y.over_apex) / p.sigma0t});
    }
    if (o.d_ep < Dprev) r.monotone = false;
    Dprev = o.d_ep;
    W += 0.5 * (sig_prev + o.sig_n) * du;  // trapezoid
    r.sum_wp_wd += o.w_plastic + o.w_damage;
    sig_prev = o.sig_n;
  }
  r.diss = W - 0.5 * sig_prev * ey;  // minus stored elastic energy 1/2 k (1-D) e_y^2
  r.diss_exact = p.sigma0t * uc * (1 - std::exp(-(u - ey) / uc)) + 0.5 * p.sigma0t * ey -
                 0.5 * p.sigma0t * std::exp(-(u - ey) / uc) * ey;
  return r;
}

TEST(TensionSoftening, OnSurfaceEveryStepExactCurveAndDissipation) {
  const VepdParams p = vt::ep_only();
  const double ey = p.sigma0t * kL / p.E0;
  for (double psi : {10.0, 0.0}) {
    const TensionRun a = tension(ey / 50, psi), b = tension(ey / 100, psi), c = tension(ey / 200, psi);
    for (const TensionRun* r : {&a, &b, &c}) {
      EXPECT_LT(r->max_sig_err, 1e-12);  // backward Euler is exact on this path
      EXPECT_LT(r->max_surface, 1e-12);  // on the surface (sigma_n = b, F = 0) after every return
      EXPECT_TRUE(r->monotone);
    }
    // the work of the core's stresses (trapezoid) matches the softening-law integral
    EXPECT_LT(std::fabs(c.diss - c.diss_exact) / c.diss_exact, 1e-4);
    // the core's own per-step plastic + damage dissipation (w_plastic + w_damage, end-of-
    // increment stresses) converges to the exact dissipation at first order
    const double w1 = std::fabs(a.sum_wp_wd - a.diss_exact), w2 = std::fabs(b.sum_wp_wd - b.diss_exact),
                 w3 = std::fabs(c.sum_wp_wd - c.diss_exact);
    EXPECT_NEAR(vt::order(w1, w2), 1.0, 0.05);
    EXPECT_NEAR(vt::order(w2, w3), 1.0, 0.05);
    EXPECT_NEAR(c.sum_wp_wd, c.diss_exact, 0.02 * c.diss_exact);
  }
}

TEST(TensionSoftening, UnloadingIsSecantWithDamagedStiffness) {
  VepdParams p = vt::ep_only();
  const double k = p.E0 / kL, ey = p.sigma0t / k;
  Bond b(p, 2, 1e-6, kL);
  for (int i = 0; i < 100; ++i) b.step((ey + p.uc_n) / 100);
  const double D = BondLaw::D_ep(b.st.data());
  EXPECT_NEAR(D, 1 - std::exp(-1.0), 1e-12);
  const double up = BondLaw::u_p_n(b.st.data());
  for (int i = 1; i <= 10; ++i) {
    const BondOutput o = b.step(-ey / 10);  // back to u = u_p
    EXPECT_FALSE(o.plastic);
    EXPECT_EQ(o.d_ep, D);
    EXPECT_NEAR(o.sig_n, k * (1 - D) * (BondLaw::u_n(b.st.data()) - up), 1e-9 * p.sigma0t);
  }
  const BondOutput o = b.step(-ey);  // compression: undamaged stiffness (Eq. 12)
  EXPECT_NEAR(o.sig_n, -k * ey, 1e-9 * p.sigma0t);
}

// Shear at zero normal stress (psi = 0 so no dilatancy builds a normal stress):
// F = 0 at sigma_n = 0 gives |sigma_s| = a = C0 (1-D), so e_s = C0/k0s constant and
//   sigma_s(u) = C0 exp(-(u - e_ys)/uc_s) beyond e_ys = C0/k0s.
TEST(ShearSoftening, ZeroNormalStressClosedFormAnyIncrement) {
  VepdParams p = vt::ep_only();
  p.psi_deg = 0.0;
  p.break_eps = 1e-12;
  const double ks = p.E0 / kL / p.k_ratio, eys = p.C0 / ks;
  for (int n : {1, 7, 400}) {  // exact for any increment size on a monotone path
    Bond b(p, 2, 1e-6, kL);
    const double u_end = eys + 3 * p.uc_s, du = u_end / n;
    BondOutput o;
    double Dprev = 0;
    for (int i = 1; i <= n; ++i) {
      o = b.step(0.0, -du);  // negative direction: sign carried through
      const double u = i * du;
      const double se = (u <= eys) ? ks * u : p.C0 * std::exp(-(u - eys) / p.uc_s);
      EXPECT_NEAR(o.sig_s[0], -se, 1e-11 * p.C0) << "n=" << n << " i=" << i;
      EXPECT_EQ(o.sig_n, 0.0);
      EXPECT_GE(o.d_ep, Dprev);
      Dprev = o.d_ep;
    }
    EXPECT_NEAR(o.d_ep, 1 - std::exp(-3.0), 1e-12);
    EXPECT_NEAR(b.st[Layout::KAPS], 3 * p.uc_s, 1e-15);
    EXPECT_EQ(b.st[Layout::KAPN], 0.0);
  }
}

// Shear at fixed compressive normal stress -P (psi = 0: e_n and sigma_n stay fixed).
// On the surface beta^2 s^2 = (a + P t)^2 - (a - b t)^2 with a = C0 (1-D), b = sigma0t (1-D);
// s(D) -> P t / beta (residual friction) as D -> 1.  Parametric closed form of the
// monotone path: u(D) = s(D)/(k0s (1-D)) - uc_s ln(1-D).
TEST(ShearSoftening, FixedCompressionApproachesResidualFriction) {
  VepdParams p = vt::ep_only();
  p.psi_deg = 0.0;
  p.break_eps = 1e-14;
  const double k = p.E0 / kL, ks = k / p.k_ratio, t = std::tan(vt::deg(p.phi_deg));
  const double beta = std::sqrt(2 * p.C0 * p.sigma0t * t - std::pow(p.sigma0t * t, 2)) / p.C0;
  const double P = 5 * p.C0;
  auto s_of_D = [&](double D) {
    const double a = p.C0 * (1 - D), b = p.sigma0t * (1 - D);
    return std::sqrt(std::pow(a + P * t, 2) - std::pow(a - b * t, 2)) / beta;
  };
  auto u_of_D = [&](double D) { return s_of_D(D) / (ks * (1 - D)) - p.uc_s * std::log1p(-D); };
  auto D_of_u = [&](double u) {  // invert the increasing map u(D) by bisection
    double lo = 0, hi = 1 - 1e-15;
    for (int i = 0; i < 200; ++i) {
      const double m = 0.5 * (lo + hi);
      (u_of_D(m) < u ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
  };
  for (int n : {3, 300}) {
    Bond b(p, 2, 1e-6, kL);
    BondOutput o = b.step(-P / k);
    ASSERT_NEAR(o.sig_n, -P, 1e-12 * P);
    const double uy = s_of_D(0) / ks, u_end = u_of_D(1 - 1e-6);
    double Dprev = 0;
    for (int i = 1; i <= n; ++i) {
      const double u = uy + (u_end - uy) * i / n;
      const double du = u - (i == 1 ? 0.0 : uy + (u_end - uy) * (i - 1) / n);
      o = b.step(0.0, du);
      const double De = D_of_u(u);
      EXPECT_NEAR(o.d_ep, De, 1e-9);
      EXPECT_NEAR(o.sig_s[0], s_of_D(De), 1e-8 * P);
      EXPECT_NEAR(o.sig_n, -P, 1e-12 * P);
      EXPECT_GE(o.d_ep, Dprev);
      EXPECT_LT(vt::yield_check(p, o.sig_n, o.sig_s[0], o.d_ep).Frel, 1e-10);
      Dprev = o.d_ep;
    }
    EXPECT_NEAR(o.sig_s[0] / (P * t / beta), 1.0, 1e-5);  // residual friction tan(phi)/beta
  }
}

// Compression-shear with dilatancy at fixed normal displacement: the return must
// land on the surface, dilate (u_p^n > 0) and raise the compression, and dissipate.
TEST(CompressionShear, DilatancyRaisesConfinementAndStaysOnSurface) {
  VepdParams p = vt::ep_only();
  const double k = p.E0 / kL, ks = k / p.k_ratio;
  Bond b(p, 3, 1e-6, kL);
  b.step(-2 * p.C0 / k);
  double sn_prev = -2 * p.C0, D_prev = 0;
  for (int i = 0; i < 200; ++i) {
    const BondOutput o = b.step(0.0, 0.05 * p.C0 / ks, 0.02 * p.C0 / ks, 0.0);
    if (i > 60) {  // yield after ~43 increments (|sigma_s| = 233 Pa at sigma_n = -200 Pa)
      ASSERT_TRUE(o.plastic);
      const double ss = std::hypot(o.sig_s[0], o.sig_s[1]);
      EXPECT_LT(std::fabs(vt::yield_check(p, o.sig_n, ss, o.d_ep).Frel), 1e-10);
      EXPECT_LT(o.sig_n, sn_prev);  // more compressive
      EXPECT_GT(o.w_plastic, 0.0);
      EXPECT_GT(BondLaw::u_p_n(b.st.data()), 0.0);
      EXPECT_NEAR(o.sig_s[1] / o.sig_s[0], 0.4, 1e-9);  // radial return keeps the direction
    }
    EXPECT_GE(o.d_ep, D_prev);
    sn_prev = o.sig_n;
    D_prev = o.d_ep;
  }
  EXPECT_EQ(b.stats.nonconverged, 0u);
}

// Breakage: D_ep >= 1 - eps breaks the bond, which then stays broken with zero stress.
TEST(Breakage, DamageAndDistanceRules) {
  VepdParams p = vt::ep_only();
  const double ey = p.sigma0t * kL / p.E0;
  {
    Bond b(p, 2, 1e-6, kL);
    // D = 1 - exp(-(u - e_y)/uc) >= 1 - 1e-3  <=>  u >= e_y + uc ln(1000)
    const double u_break = ey + p.uc_n * std::log(1000.0);
    int i = 0;
    BondOutput o;
    const double du = u_break / 1000.5;
    do { o = b.step(du); ++i; } while (!o.broken && i < 5000);
    EXPECT_TRUE(o.just_broken);
    EXPECT_EQ(i, 1001);
    EXPECT_EQ(o.sig_n, 0.0);
    EXPECT_EQ(b.stats.breaks, 1u);
    o = b.step(-10 * du);
    EXPECT_TRUE(o.broken);
    EXPECT_FALSE(o.just_broken);
    EXPECT_EQ(o.sig_n, 0.0);
    EXPECT_TRUE(BondLaw::broken(b.st.data()));
  }
  {
    p.break_distance = 0.5 * ey;  // breaks elastically once u_n > 0.5 e_y
    Bond b(p, 2, 1e-6, kL);
    EXPECT_FALSE(b.step(0.4 * ey).broken);
    EXPECT_TRUE(b.step(0.2 * ey).just_broken);
  }
}

}  // namespace

// A return whose bracketed solve runs out of iterations is counted as non-converged
// (review finding: only the fallback path used to be counted).
TEST(EpReturnCounters, IterationLimitIsCounted) {
  vepd::VepdParams p;
  p.arms = {};
  p.T = 0.0;
  p.E0 = 16e3;
  p.sigma0t = p.C0 = 100.0;
  p.uc_n = p.uc_s = 1e-3;
  p.ep_max_iter = 10;  // the smallest allowed: too few for large increments
  // 200 large single steps from a fresh bond, the same for both settings
  auto paths = [](const vepd::VepdParams& q) {
    vepd::BondLaw law(q, 2, 1e-4);
    vepd::Stats st;
    std::vector<double> s(law.state_size());
    vepd::BondOutput o;
    for (int k = 0; k < 200; ++k) {
      law.init_bond(s.data(), 2e-3);
      // (large enough that Case P's Newton start leaves its bracket and the bracketed
      // solve needs more than ep_max_iter = 10 iterations on some of them)
      const double dus = 1e-4 * (1 + k % 13), dun = -2e-5 * (k % 7);
      law.update(s.data(), 1.0 / 2e-3, dun, &dus, o, &st);
    }
    return st;
  };
  const vepd::Stats st_few = paths(p);
  EXPECT_GT(st_few.plastic_returns, 0u);
  EXPECT_GT(st_few.nonconverged, 0u);
  p.ep_max_iter = 200;  // the default converges on the same paths
  const vepd::Stats st_many = paths(p);
  EXPECT_GT(st_many.plastic_returns, 0u);
  EXPECT_EQ(st_many.nonconverged, 0u);
}
