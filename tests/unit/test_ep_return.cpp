// The dilatant (psi > 0) return mapping, checked against Eqs. 14-18 by the test itself:
// continuity across the potential's vertex p* = C0/tan(psi), the flow rule (Eqs. 16-17)
// and Eq. 18 in tension-shear and compression-shear, consistency near D -> 1 at the
// kink of the normal law (e_n = 0), and the smoothness of the residual's extension.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "helpers.h"

using namespace vepd;
using vt::Bond;

namespace {

constexpr double kL = 2.0e-3;

// Table 2 EP values with gentler softening (u_c = 1 mm), as in the review's example.
VepdParams dilatant(double uc = 1e-3) {
  VepdParams p = vt::ep_only();
  p.uc_n = p.uc_s = uc;
  p.break_eps = 1e-12;
  return p;
}

// Everything the flow-rule checks need about one increment, from the stored state.
struct FlowCheck {
  double sn = 0, ss = 0, D = 0;  // end state (EP section; no arms in these tests)
  double dupn = 0, dups = 0;     // plastic increments: from u_n - e_n and from |e_s^tr| - |e_s|
  double flow_rel = 0;           // Eq. 16-17: |dupn ss - dups tp (a - sn tp)| / (|..| + |..|)
  double kin_rel = 0;            // kappa increments == plastic increments
  double eq18 = 0;               // |D - (1 - exp(-(kappa_n/uc_n + kappa_s/uc_s)))|
  double Frel = 0;               // Eq. 14 at the end state (normalised)
  double dir = 0;                // |sin| of the angle between sigma_s and e_s^tr
  bool plastic = false, apex = false;
};

FlowCheck flow_step(Bond& b, const VepdParams& p, double dun, double dus0, double dus1 = 0.0) {
  double* st = b.st.data();
  const int ns = b.law.ns();
  const double d[3] = {dus0, dus1, 0.0};
  double es_tr[3] = {0, 0, 0}, q_tr = 0;
  for (int j = 0; j < ns; ++j) { es_tr[j] = st[Layout::ES + j] + d[j]; q_tr += es_tr[j] * es_tr[j]; }
  q_tr = std::sqrt(q_tr);
  const double up0 = BondLaw::u_p_n(st), kapn0 = st[Layout::KAPN], kaps0 = st[Layout::KAPS];
  const BondOutput o = b.step(dun, dus0, dus1);
  FlowCheck r;
  r.plastic = o.plastic;
  r.apex = o.apex;
  r.sn = o.sig_n;
  r.ss = std::hypot(o.sig_s[0], o.sig_s[1]);
  r.D = o.d_ep;
  double q = 0;
  for (int j = 0; j < ns; ++j) q += st[Layout::ES + j] * st[Layout::ES + j];
  q = std::sqrt(q);
  r.dupn = BondLaw::u_p_n(st) - up0;
  r.dups = q_tr - q;
  const double tp = std::tan(vt::deg(p.psi_deg)), a = p.C0 * (1.0 - r.D);
  const double lhs = r.dupn * r.ss, rhs = r.dups * tp * (a - r.sn * tp);
  r.flow_rel = std::fabs(lhs - rhs) / (std::fabs(lhs) + std::fabs(rhs) + 1e-300);
  r.kin_rel = std::fabs(st[Layout::KAPN] - kapn0 - r.dupn) / (r.dupn + 1e-300) +
              std::fabs(st[Layout::KAPS] - kaps0 - r.dups) / (r.dups + 1e-300);
  r.eq18 = std::fabs(r.D - (1.0 - std::exp(-(st[Layout::KAPN] / p.uc_n + st[Layout::KAPS] / p.uc_s))));
  r.Frel = vt::yield_check(p, r.sn, r.ss, r.D).Frel;
  if (ns == 1) r.dir = (o.sig_s[0] * es_tr[0] < 0.0) ? 1.0 : 0.0;
  else r.dir = std::fabs(o.sig_s[0] * es_tr[1] - o.sig_s[1] * es_tr[0]) / (r.ss * q_tr + 1e-300);
  return r;
}

void expect_flow_rule(const FlowCheck& r, const char* what) {
  EXPECT_TRUE(r.plastic) << what;
  EXPECT_FALSE(r.apex) << what;
  EXPECT_GT(r.dupn, 0.0) << what;  // dilatant: normal plastic flow
  EXPECT_GT(r.dups, 0.0) << what;
  EXPECT_GT(r.ss, 0.0) << what;
  EXPECT_LT(r.flow_rel, 1e-10) << what;  // Eq. 16-17 at the end state
  EXPECT_LT(r.kin_rel, 1e-10) << what;
  EXPECT_LT(r.eq18, 1e-13) << what;      // Eq. 18
  EXPECT_LT(std::fabs(r.Frel), 1e-10) << what;  // on the surface
  EXPECT_LT(r.dir, 1e-12) << what;       // radial shear return
}

// Review finding 1: a tension trial with shear beyond p* used to go to the apex
// (sigma_s = 0, du_p^s = q_tr), a jump of sigma_s from ~12 Pa to 0 at p*.
TEST(DilatantReturn, TensionShearIsContinuousAcrossThePotentialVertex) {
  const VepdParams p = dilatant();
  const double k = p.E0 / kL, ks = k / p.k_ratio, pstar = p.C0 / std::tan(vt::deg(p.psi_deg));
  auto run = [&](double f) {
    Bond b(p, 2, 1e-6, kL);
    return b.step(f * pstar / k, 2.0 * p.C0 / ks);
  };
  const BondOutput below = run(1.0 - 1e-6), above = run(1.0 + 1e-6);
  EXPECT_GT(below.sig_s[0], 0.05 * p.C0);  // ~ 12 Pa
  EXPECT_FALSE(above.apex);
  EXPECT_NEAR(above.sig_s[0], below.sig_s[0], 1e-5 * p.C0);
  EXPECT_NEAR(above.sig_n, below.sig_n, 1e-5 * p.C0);
  EXPECT_NEAR(above.d_ep, below.d_ep, 1e-6);  // (the old jump: 3.4e-3)
  // and no jump anywhere on f = p_tr/p* in [0.5, 3]: sigma_s, sigma_n and D vary slowly
  BondOutput prev = run(0.5);
  double max_jump = 0, max_jump_D = 0;
  int no_shear = 0;
  for (int i = 1; i <= 250; ++i) {
    const BondOutput o = run(0.5 + 0.01 * i);
    no_shear += !(o.sig_s[0] > 0.0);
    max_jump = std::max({max_jump, std::fabs(o.sig_s[0] - prev.sig_s[0]), std::fabs(o.sig_n - prev.sig_n)});
    max_jump_D = std::max(max_jump_D, std::fabs(o.d_ep - prev.d_ep));
    prev = o;
  }
  EXPECT_EQ(no_shear, 0);
  EXPECT_LT(max_jump, 0.01 * p.C0);  // the old apex branch jumped by 0.12 C0
  EXPECT_LT(max_jump_D, 1e-3);
}

// Review finding 4: Eq. 16-17 (du_p^n sigma_s = du_p^s tan(psi) (a - sigma_n tan(psi)),
// end-state stresses) and Eq. 18 for psi = 10 deg in tension-shear and compression-shear.
TEST(DilatantReturn, FlowRuleAndDamageInTensionShear) {
  for (double uc : {1e-3, 0.15e-4}) {
    const VepdParams p = dilatant(uc);
    const double k = p.E0 / kL, ks = k / p.k_ratio, ey = p.sigma0t / k, eys = p.C0 / ks;
    const double pstar = p.C0 / std::tan(vt::deg(p.psi_deg));
    struct Case { double dun, dus; const char* name; };
    for (const Case& cs : {Case{0.8 * ey, 1.5 * eys, "below sigma0t"}, Case{3.0 * ey, 2.0 * eys, "below p*"},
                           Case{2.0 * pstar / k, 2.0 * eys, "beyond p*"},
                           Case{(uc > 1e-4 ? 50.0 : 1.3) * pstar / k, 0.5 * eys, "far beyond p*"}}) {
      Bond b(p, 2, 1e-6, kL);
      const FlowCheck r = flow_step(b, p, cs.dun, cs.dus);
      ASSERT_TRUE(BondLaw::intact(b.st.data())) << cs.name;
      expect_flow_rule(r, cs.name);
      EXPECT_GT(r.sn, 0.0) << cs.name << " (ends in tension)";
      EXPECT_LE(r.sn, p.sigma0t * (1 - r.D) * (1 + 1e-12)) << cs.name;
    }
  }
}

TEST(DilatantReturn, FlowRuleAndDamageInCompressionShear) {
  for (double uc : {1e-3, 0.15e-4}) {
    const VepdParams p = dilatant(uc);
    const double k = p.E0 / kL, ks = k / p.k_ratio, ey = p.sigma0t / k, eys = p.C0 / ks;
    {  // 2D: confined, then sheared in one large increment, then further increments
      Bond b(p, 2, 1e-6, kL);
      b.step(-2.0 * p.C0 / k);
      for (int i = 0; i < 5; ++i) {
        const FlowCheck r = flow_step(b, p, 0.0, (i == 0 ? 4.0 : 0.5) * eys);
        expect_flow_rule(r, "2D compression-shear");
        EXPECT_LT(r.sn, 0.0);
      }
    }
    {  // 3D, oblique shear with a compressive increment in the same step
      Bond b(p, 3, 1e-6, kL);
      b.step(-1.0 * p.C0 / k);
      const FlowCheck r = flow_step(b, p, -0.5 * ey, 3.0 * eys, -2.0 * eys);
      expect_flow_rule(r, "3D compression-shear");
      EXPECT_LT(r.sn, 0.0);
    }
    {  // tension trial that ends in compression (the return crosses the kink at e_n = 0)
      Bond b(p, 2, 1e-6, kL);
      const FlowCheck r = flow_step(b, p, 0.05 * ey, 40.0 * eys);
      expect_flow_rule(r, "tension trial ending in compression");
      EXPECT_LT(r.sn, 0.0);
    }
  }
}

// The production regime: a damaged bond in compression-shear yielding a little at every
// step (the creep under the wheel).  The compression side's damage equation (Eq. 18 along
// the return) is solved by Newton from the old damage; each small increment must end on
// the surface (Eq. 14), with the damage consistent with the accumulated plastic
// displacements (Eq. 18) and the flow rule (Eqs. 16-17).  The flow-rule check takes the
// plastic increments as differences of the stored totals, so for an increment of 1e-6 of
// the yield displacement it can resolve only about 1e-16/1e-6 = 1e-10 of it.
TEST(DilatantReturn, SmallIncrementsInCompressionShearStayOnTheSurface) {
  for (double uc : {1e-3, 0.15e-4}) {
    const VepdParams p = dilatant(uc);
    const double k = p.E0 / kL, ks = k / p.k_ratio, eys = p.C0 / ks;
    Bond b(p, 2, 1e-6, kL);
    b.step(-2.0 * p.C0 / k);
    expect_flow_rule(flow_step(b, p, 0.0, 6.0 * eys), "onto the surface");
    double D = 0.0;
    for (int i = 0; i < 200; ++i) {
      const double frac = (i % 2) ? 1e-3 : 1e-6;
      const FlowCheck r = flow_step(b, p, 0.0, frac * eys);
      const std::string what = "small increment " + std::to_string(i) + ", uc " + std::to_string(uc);
      EXPECT_TRUE(r.plastic) << what;
      EXPECT_FALSE(r.apex) << what;
      EXPECT_GT(r.dupn, 0.0) << what;
      EXPECT_GT(r.dups, 0.0) << what;
      EXPECT_LT(r.sn, 0.0) << what;
      EXPECT_LT(std::fabs(r.Frel), 1e-10) << what;  // on the surface
      EXPECT_LT(r.eq18, 1e-13) << what;             // Eq. 18
      EXPECT_LT(r.flow_rel, 1e-13 / frac) << what;  // Eqs. 16-17, to the check's resolution
      EXPECT_LT(r.kin_rel, 1e-13 / frac) << what;
      EXPECT_GT(r.D, D) << what;  // damage grows at every return
      D = r.D;
    }
  }
}

// Review finding 5: near D -> 1, a Case-P return that crosses e_n = 0 used to stop on an
// unresolvable bracket far inside the surface (r = -0.1 ... -0.9) and report success.
// Random dilatant parameter sets, damaged initial states (1 - D0 = e^-10 ... e^-28) and
// tension trials with shear; every smooth end state must be on the surface and obey
// Eqs. 16-18, and a collapse must be fully damaged (no root with 1 - D above 1e-250).
TEST(DilatantReturn, NearFullDamageAtTheNormalKinkEndsOnTheSurface) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> U(0, 1);
  auto LogU = [&](double a, double b) { return std::pow(10.0, a + (b - a) * U(rng)); };
  int smooth = 0, deep = 0, collapse = 0, other = 0, bad_F = 0;
  double worst_F = 0, worst_flow = 0, worst_18 = 0;
  for (int it = 0; it < 20000; ++it) {
    VepdParams p;
    p.arms.clear();
    p.T = 0.0;
    p.E0 = LogU(2, 7);
    p.k_ratio = LogU(-1, 1);
    p.phi_deg = 5 + 80 * U(rng);
    p.psi_deg = (0.05 + 0.95 * U(rng)) * p.phi_deg;
    p.sigma0t = LogU(0, 4);
    p.C0 = p.sigma0t * std::tan(vt::deg(p.phi_deg)) * (1 + LogU(-3, 1));
    const double L = LogU(-4, -2), k = p.E0 / L, ks = k / p.k_ratio, ey = p.sigma0t / k, eys = p.C0 / ks;
    p.uc_n = ey * LogU(-1, 2);
    p.uc_s = eys * LogU(-1, 2);
    const BondLaw law(p, 2, 1e-3);
    const EpConst& c = law.ep_;
    const double en = LogU(-3, 1) * ey, q = LogU(-1, 3) * eys, xi0 = 10 + 18 * U(rng), y0 = std::exp(-xi0);
    if (yield_residual(c, k * y0 * en, ks * y0 * q, y0) <= c.rtol) continue;  // elastic trial
    const EpResult R = ep_return(c, k, ks, en, q, xi0);
    ASSERT_TRUE(R.ok) << it;
    ASSERT_TRUE(R.converged) << it;
    const double y = std::exp(-R.xi);
    if (R.kind == EpKind::Collapse) {
      EXPECT_TRUE(R.full_damage) << it;  // no root with 1 - D above 1e-250: the bond breaks
      EXPECT_LT(y, 1e-250) << it;
      ++collapse;
      continue;
    }
    if (R.kind != EpKind::Smooth) { ++other; continue; }  // (psi > 0, q_tr > 0: never the apex)
    ++smooth;
    const double sn = R.en > 0 ? k * y * R.en : k * R.en, ss = ks * y * R.q;
    if (R.en <= 0 && y < 1e-10) ++deep;
    if (y > 1e-100) {  // (Eq. 15 written verbatim with (1-D) factors underflows below)
      const double F = std::fabs(vt::yield_check_y(p, sn, ss, y).Frel);
      worst_F = std::max(worst_F, F);
      if (!(F < 1e-9) && ++bad_F <= 5) ADD_FAILURE() << it << ": |F_rel| " << F << " 1-D " << y << " e_n/e_y " << R.en / ey;
    }
    const double tp = std::tan(vt::deg(p.psi_deg)), a = p.C0 * y;
    const double lhs = R.dupn * ss, rhs = R.dups * tp * (a - sn * tp);
    const double fr = std::fabs(lhs - rhs) / (std::fabs(lhs) + std::fabs(rhs) + 1e-300);
    const double e18 = std::fabs(R.xi - (xi0 + R.dupn / p.uc_n + R.dups / p.uc_s)) / R.xi;
    worst_flow = std::max(worst_flow, fr);
    worst_18 = std::max(worst_18, e18);
    EXPECT_LT(fr, 1e-9) << it;
    EXPECT_LT(e18, 1e-12) << it;
  }
  std::printf("near D = 1: %d smooth returns (%d ending in compression with 1-D < 1e-10), %d collapses; "
              "worst |F_rel| %.3g (%d above 1e-9), flow rule %.3g, Eq. 18 %.3g\n",
              smooth, deep, collapse, worst_F, bad_F, worst_flow, worst_18);
  EXPECT_EQ(bad_F, 0);
  EXPECT_EQ(other, 0);
  EXPECT_GT(deep, 200);  // the regime of the finding is really exercised
}

// The Newton start of phase 1 (tension trials): a root placed next to the kink of the
// normal law, at e_n = eps e_n^tr with eps from 1e-12 down to 1e-16 (q_tr solved from Eq. 14 at that
// end state, D-free in phase 1), is found there, on the tension side (e_n >= 0: near
// s = 1 only 1 - s resolves the points), and on the surface.
TEST(DilatantReturn, TensionRootNextToTheKinkIsFoundOnTheTensionSide) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> U(0, 1);
  const VepdParams p = dilatant();
  const BondLaw law(p, 2, 1e-3);
  const EpConst& c = law.ep_;
  const double k = p.E0 / kL, ks = k / p.k_ratio, ey = p.sigma0t / k;
  int n = 0, below = 0;
  double worst_pos = 0, worst_r = 0;
  // (eps in 1e-16 ... 1e-12, where the first version of the Newton start ended about 1 in
  // 1000 returns at e_n < 0, measured on the same draws with Table 2 values)
  for (int it = 0; it < 20000; ++it) {
    const double eps = std::pow(10.0, -16.0 + 4.0 * U(rng)), en_tr = (0.05 + 0.9 * U(rng)) * ey;
    const double xi0 = 20.0 * U(rng) * U(rng);
    // the end state of phase 1 at s = 1 - eps (p = k e_n, u = e_n^tr - e_n): Eq. 16 gives
    // x = u / (tp (C0 - tp p)); r(p, Q) = 0 gives the effective shear Q; Q = ks q_tr / (1 + x ks)
    const double en = eps * en_tr, pe = k * en, u = en_tr * (1.0 - eps);
    const double x = u / (c.tp * (c.C0 - c.tp * pe));
    const double sB = c.C0 - pe * c.t, Q = std::sqrt(sB * sB - c.c0t * c.c0t) / c.beta;
    const double q_tr = Q * (1.0 + x * ks) / ks;
    const EpResult R = ep_return(c, k, ks, en_tr, q_tr, xi0);
    ASSERT_TRUE(R.ok) << it;
    ASSERT_EQ(R.kind, EpKind::Smooth) << it;
    ++n;
    if (R.en < 0.0) ++below;
    worst_pos = std::max(worst_pos, std::fabs(R.en - en) / en_tr);
    const double y = std::exp(-R.xi), sn = R.en > 0 ? k * y * R.en : k * R.en;
    worst_r = std::max(worst_r, std::fabs(yield_residual(c, sn, ks * y * R.q, y)));
  }
  std::printf("roots next to the kink: %d returns, %d on the compression side, |e_n - eps e_n^tr| / e_n^tr <= %.3g, "
              "|r| <= %.3g\n", n, below, worst_pos, worst_r);
  EXPECT_EQ(below, 0);
  EXPECT_LT(worst_pos, 1e-10);
  EXPECT_LT(worst_r, 2 * c.rtol);
}

// Review finding 6: beyond the apex the residual is continued linearly with the
// one-sided slope at sigma_n = b, so it is C^1 there (value and both partial derivatives).
TEST(YieldResidual, ContinuationBeyondTheApexIsC1AndPositive) {
  const BondLaw law(vt::ep_only(), 2, 1e-6);
  const EpConst& c = law.ep_;
  for (double y : {1.0, 0.3, 1e-9}) {
    const double b = c.s0t * y;
    for (double ss : {0.0, 0.2 * c.C0 * y, 3.0 * c.C0 * y}) {
      const double h = 1e-7 * b;
      const double r0 = yield_residual(c, b, ss, y);
      const double left = (r0 - yield_residual(c, b - h, ss, y)) / h;
      const double right = (yield_residual(c, b + h, ss, y) - r0) / h;
      EXPECT_GT(left, 0.0);
      EXPECT_NEAR(right / left, 1.0, 1e-5) << "y " << y << " ss " << ss;
      // d r / d sigma_s on both sides of the apex
      const double ds = 1e-6 * c.C0 * y + 1e-7 * ss, e = 1e-9 * b;
      const double gin = (yield_residual(c, b - e, ss + ds, y) - yield_residual(c, b - e, ss, y)) / ds;
      const double gout = (yield_residual(c, b + e, ss + ds, y) - yield_residual(c, b + e, ss, y)) / ds;
      EXPECT_NEAR(gout, gin, 1e-4 * std::fabs(gin) + 1e-6 / (c.C0 * y)) << "y " << y << " ss " << ss;
      // positive and increasing beyond the apex (r <= 0 exactly on the elastic domain)
      EXPECT_GT(yield_residual(c, b + h, ss, y), 0.0);
      EXPECT_GT(yield_residual(c, 10.0 * b, ss, y), yield_residual(c, 2.0 * b, ss, y));
    }
  }
}

}  // namespace

// The elastic fast path: whatever the squared test calls strictly inside has a
// residual <= 0; and it catches most points of the elastic domain (else it buys nothing).
TEST(YieldResidual, StrictlyInsideImpliesAdmissible) {
  const BondLaw law(vt::ep_only(), 2, 1e-6);
  const EpConst& c = law.ep_;
  unsigned seed = 99u;
  auto uni = [&seed](double a, double b) {
    seed = seed * 1664525u + 1013904223u;
    return a + (b - a) * (seed >> 8) / double(1u << 24);
  };
  int inside = 0, admissible = 0;
  for (int k = 0; k < 200000; ++k) {
    const double y = k % 7 == 0 ? 1.0 : std::pow(10.0, uni(-12.0, 0.0));
    const double sn = uni(-5.0, 1.5) * c.C0 * y, ss = uni(0.0, 3.0) * c.C0 * y;
    const double r = yield_residual(c, sn, ss, y);
    admissible += r <= 0.0;
    if (ep_strictly_inside(c, sn, ss, y)) {
      ++inside;
      ASSERT_LE(r, 0.0) << "sn " << sn << " ss " << ss << " y " << y;
    }
  }
  EXPECT_GT(inside, 0.95 * admissible);
  EXPECT_FALSE(ep_strictly_inside(c, 0.0, 0.0, 0.0));  // y = 0: no cohesion, ask the residual
}
