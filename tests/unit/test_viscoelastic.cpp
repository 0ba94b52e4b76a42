// Viscoelastic section (Eqs. 9-11): closed forms, convergence orders, stiff limits.
#include <gtest/gtest.h>

#include <algorithm>

#include "helpers.h"

using namespace vepd;
using vt::Bond;

namespace {

constexpr double kL = 2.0e-3;  // two 1 mm mastic particles

VepdParams undamaged_ve() {
  VepdParams p = vt::table2_mm();
  p.T = 0.0;  // closed forms below are undamaged
  return p;
}

// Step relaxation of the three arms plus the EP spring (vepd-model.md section 8):
// sigma(t) = u0 sum K_i exp(-t/tau_i) + k0n u0, below yield, normal and shear.
TEST(Relaxation, ThreeArmsPlusEpSpringNormalAndShear) {
  const VepdParams p = undamaged_ve();
  const double dt0 = 1e-12, dt = 2e-3;  // loading step of 1e-12 s ~ a step function
  Bond b(p, 2, dt0, kL);
  const double u0 = 5e-6, us0 = 1e-5;  // < sigma0t/k0n = 1.25e-5 and < C0/k0s = 3e-5 m
  b.step(u0, us0);
  b.law.set_timestep(dt);
  double worst = 0.0, worst_ideal = 0.0;
  for (int n = 1; n <= 2000; ++n) {
    const BondOutput o = b.step(0.0, 0.0);
    const double t = n * dt;  // time since the (1e-12 s) loading step
    double sn = p.E0 / kL * u0, ss = p.E0 / kL / p.k_ratio * us0, sn_i = sn, ss_i = ss;
    for (const auto& a : p.arms) {
      const double K = a.E_k / kL, tau = a.E_c / a.E_k, h0 = dt0 / tau;
      const double ramp = -std::expm1(-h0) / h0;  // arm stress after a linear ramp of dt0 (expm1: h0 ~ 1e-15)
      sn += K * u0 * ramp * std::exp(-t / tau);
      ss += K / p.ve_ratio * us0 * ramp * std::exp(-t / tau);
      sn_i += K * u0 * std::exp(-(t + dt0) / tau);
      ss_i += K / p.ve_ratio * us0 * std::exp(-(t + dt0) / tau);
    }
    ASSERT_FALSE(o.plastic);
    worst = std::max({worst, std::fabs(o.sig_n - sn) / sn, std::fabs(o.sig_s[0] - ss) / ss});
    worst_ideal = std::max({worst_ideal, std::fabs(o.sig_n - sn_i) / sn_i, std::fabs(o.sig_s[0] - ss_i) / ss_i});
  }
  EXPECT_LT(worst, 1e-12);        // exact integration: only roundoff, for any dt
  EXPECT_LT(worst_ideal, 1e-10);  // and the ideal step response of section 8
}

// Constant rate: arm stress K tau udot (1 - exp(-t/tau)), exact for every dt.
TEST(ConstantRate, ExactForEveryTimestep) {
  const VepdParams p = undamaged_ve();
  const double rate = 1e-5, t_end = 0.5;  // u(t_end) = 5e-6 m < yield
  for (double dt : {1e-5, 1e-3, 2e-2, 0.1, 0.5}) {
    Bond b(p, 2, dt, kL);
    const int n = static_cast<int>(std::lround(t_end / dt));
    double worst = 0.0;
    for (int k = 1; k <= n; ++k) {
      const BondOutput o = b.step(rate * dt, 0.5 * rate * dt);
      const double t = k * dt;
      double sn = p.E0 / kL * rate * t, ss = p.E0 / kL / p.k_ratio * 0.5 * rate * t;
      for (const auto& a : p.arms) {
        const double K = a.E_k / kL, tau = a.E_c / a.E_k;
        sn += K * tau * rate * (1 - std::exp(-t / tau));
        ss += K / p.ve_ratio * tau * 0.5 * rate * (1 - std::exp(-t / tau));
      }
      worst = std::max({worst, std::fabs(o.sig_n - sn) / sn, std::fabs(o.sig_s[0] - ss) / ss});
    }
    EXPECT_LT(worst, 1e-11) << "dt = " << dt;  // roundoff accumulated over up to 5e4 steps
  }
}

// Creep of one arm with the EP spring (Zener solid) under constant stress s0:
// u(t) = s0/k0 - s0 (1/k0 - 1/(k0 + K)) exp(-t/tau_r), tau_r = tau (k0 + K)/k0.
// Stress control is done by the test: the response is affine in du for a given
// state, so two probe updates on copies give the du that lands on s0.
double zener_max_error(double dt, int* steps_out = nullptr) {
  VepdParams p = undamaged_ve();
  p.arms = {{48e3, 48e3 * 0.05}};  // K = 3 k0 (E0 = 16 kPa), tau = 0.05 s
  const double K = p.arms[0].E_k / kL, k0 = p.E0 / kL, tau = 0.05, tr = tau * (k0 + K) / k0;
  const double s0 = 20.0;  // Pa: u_inf = s0/k0 = 2.5e-6 m < yield 1.25e-5 m
  Bond b(p, 2, 1e-12 * tau, kL);
  auto hit = [&](Bond& bb) {
    std::vector<double> c1 = bb.st, c2 = bb.st;
    BondOutput o1, o2;
    const double z = 0.0, d = 1e-6;
    bb.law.update(c1.data(), bb.invL, 0.0, &z, o1);
    bb.law.update(c2.data(), bb.invL, d, &z, o2);
    const double du = (s0 - o1.sig_n) / ((o2.sig_n - o1.sig_n) / d);
    return bb.step(du);
  };
  double u = 0.0;
  BondOutput o = hit(b);  // instantaneous loading: u(0+) = s0/(k0 + K)
  u = BondLaw::u_n(b.st.data());
  EXPECT_NEAR(u, s0 / (k0 + K), 1e-9 * u);
  EXPECT_NEAR(o.sig_n, s0, 1e-9 * s0);
  b.law.set_timestep(dt);
  const int n = static_cast<int>(std::lround(3 * tr / dt));
  double err = 0.0;
  for (int k = 1; k <= n; ++k) {
    o = hit(b);
    EXPECT_NEAR(o.sig_n, s0, 1e-8 * s0);
    u = BondLaw::u_n(b.st.data());
    const double t = k * dt + 1e-12 * tau;
    const double ue = s0 / k0 - s0 * (1 / k0 - 1 / (k0 + K)) * std::exp(-t / tr);
    err = std::max(err, std::fabs(u - ue) / (s0 / k0));
  }
  if (steps_out) *steps_out = n;
  return err;
}

TEST(ZenerCreep, ClosedFormAndSecondOrder) {
  const double e1 = zener_max_error(0.01), e2 = zener_max_error(0.005), e3 = zener_max_error(0.0025);
  EXPECT_LT(e3, 2e-3);
  EXPECT_NEAR(vt::order(e1, e2), 2.0, 0.2);
  EXPECT_NEAR(vt::order(e2, e3), 2.0, 0.2);
}

// Sinusoidal displacement (a history that is not piecewise linear): one Maxwell
// arm, s(t) = K U wt/(1+w^2t^2) (w tau sin wt + cos wt - exp(-t/tau)) ; 2nd order.
double sine_error(double dt) {
  VepdParams p = undamaged_ve();
  p.arms = {{8e6, 8e6 * 0.1}};  // tau = 0.1 s
  p.E0 = 1e-6;                  // EP spring negligible but valid
  const double K = 8e6 / kL, tau = 0.1, w = 2 * vepd::kPi, U = 1e-7;
  Bond b(p, 2, dt, kL);
  const int n = static_cast<int>(std::lround(1.0 / dt));
  double err = 0.0, uprev = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double t = k * dt, u = U * std::sin(w * t);
    const BondOutput o = b.step(u - uprev);
    uprev = u;
    const double A = K * U * w * tau / (1 + w * w * tau * tau);
    const double se = A * (w * tau * std::sin(w * t) + std::cos(w * t) - std::exp(-t / tau));
    err = std::max(err, std::fabs(o.ve_n - se) / (K * U));
  }
  return err;
}

TEST(SineLoading, SecondOrder) {
  const double e1 = sine_error(1e-2), e2 = sine_error(5e-3), e3 = sine_error(2.5e-3);
  EXPECT_LT(e3, 1e-3);
  EXPECT_NEAR(vt::order(e1, e2), 2.0, 0.15);
  EXPECT_NEAR(vt::order(e2, e3), 2.0, 0.15);
}

// dt/tau from 1e-9 to 1e9: the exact integrator stays bounded, monotone and
// matches the limits (spring for dt << tau, dashpot K tau du/dt for dt >> tau).
TEST(StiffLimits, ArmIsStableAndCorrectForAnyDtOverTau) {
  for (double h = 1e-9; h <= 1.01e9; h *= 10) {
    VepdParams p = undamaged_ve();
    p.arms = {{1e6, 1e6}};  // tau = 1 s
    const double dt = h, K = 1e6 / kL, du = 1e-9;
    Bond b(p, 2, dt, kL);
    BondOutput o = b.step(du);
    const double expect = K * du * (-std::expm1(-h) / h);
    EXPECT_NEAR(o.ve_n, expect, 1e-13 * expect) << "h = " << h;
    if (h < 1e-6) EXPECT_NEAR(o.ve_n, K * du, 1e-5 * K * du);
    if (h > 1e6) EXPECT_NEAR(o.ve_n, K * 1.0 * du / dt, 1e-5 * K * du / dt);
    const double s1 = o.ve_n;
    o = b.step(0.0);  // relaxation factor exp(-h) in [0, 1]
    EXPECT_NEAR(o.ve_n, s1 * std::exp(-h), 1e-15 * s1);
    EXPECT_TRUE(std::isfinite(o.sig_n));
  }
}

// ---- viscoelastic damage (Eq. 11), backward Euler ---------------------------------
// One arm with tau = 1e30 s is an exact spring (S = K u).  Holding u fixed keeps
// the undamaged stress S constant; Eq. 11 then has the closed form (B != 1)
//   z(t) = (z0^(1-B) + (B-1) P T t)^(1/(1-B)),  z = (1-D) P - 1,  P = S/sigma_max,
// which saturates at D* = 1 - 1/P (Eq. 11 as written: damaged stress in the bracket).
VepdParams spring_arm_damage() {
  VepdParams p = vt::table2_mm();
  p.arms = {{8e6, 8e36}};  // tau = 1e30 s
  p.sigma0t = 1e12;        // EP section far from yield
  p.C0 = 2e12;
  p.uc_n = p.uc_s = 1.0;
  p.T = 2.0;
  p.B = 1.5;
  return p;
}

double saturation_error(double dt, double* Dend = nullptr) {
  const VepdParams p = spring_arm_damage();
  const double K = p.arms[0].E_k / kL, P = 3.0, S = P * p.sigma_max_n, u0 = S / K;
  Bond b(p, 2, dt, kL);
  const double t_end = 2.0;
  const int n = static_cast<int>(std::lround(t_end / dt));
  double err = 0.0, Dprev = 0.0;
  BondOutput o = b.step(u0);
  for (int k = 1; k <= n; ++k) {
    if (k > 1) o = b.step(0.0);
    const double t = k * dt, z0 = P - 1.0, B = p.B;
    const double z = std::pow(std::pow(z0, 1 - B) + (B - 1) * P * p.T * t, 1 / (1 - B));
    const double De = 1.0 - (1.0 + z) / P;
    EXPECT_GE(o.d_ve, Dprev);
    EXPECT_LE(o.d_ve, 1.0 - 1.0 / P + 1e-15);  // never beyond the saturation level
    EXPECT_NEAR(o.ve_n, (1 - o.d_ve) * S, 1e-9 * S);
    Dprev = o.d_ve;
    err = std::max(err, std::fabs(o.d_ve - De));
  }
  if (Dend) *Dend = Dprev;
  return err;
}

TEST(VeDamage, ConstantStressSaturationClosedFormFirstOrder) {
  double D;
  const double e1 = saturation_error(4e-3), e2 = saturation_error(2e-3), e3 = saturation_error(1e-3, &D);
  EXPECT_LT(e3, 2e-3);
  EXPECT_NEAR(vt::order(e1, e2), 1.0, 0.15);
  EXPECT_NEAR(vt::order(e2, e3), 1.0, 0.15);
  EXPECT_GT(D, 0.6);  // well into the damage range (D* = 2/3)
}

TEST(VeDamage, HugeDtTJumpsToSaturationWithoutOvershoot) {
  VepdParams p = spring_arm_damage();
  p.T = 1e9;  // dt T = 1e9
  const double K = p.arms[0].E_k / kL, P = 3.0, u0 = P * p.sigma_max_n / K;
  Bond b(p, 2, 1.0, kL);
  const BondOutput o = b.step(u0);
  EXPECT_FALSE(o.broken);
  EXPECT_LE(o.d_ve, 1.0 - 1.0 / P);
  EXPECT_GT(o.d_ve, 1.0 - 1.0 / P - 1e-6);
  const double D2 = b.step(0.0).d_ve;  // converges to, never passes, the saturation level
  EXPECT_GE(D2, o.d_ve);
  EXPECT_LE(D2, 1.0 - 1.0 / P);
  EXPECT_LT(1.0 - 1.0 / P - D2, 1e-9);
}

// Time to VE failure under constant (damaged) stress sigma: x = sigma/sigma_max - 1.
// Backward Euler with the stress held at the end of every step gives exactly
// D_k = k dt T x^B, so the bond breaks (D >= 1 - eps) at step ceil((1-eps)/(dt T x^B)),
// i.e. t_f -> (1-eps)/(T x^B) ~ 1/(T x^B).  The test drives u so that the damaged
// VE stress stays at sigma (it predicts D_{k+1} from the scheme above; if the
// core integrated Eq. 11 differently the stress would drift and the test fails).
TEST(VeDamage, TimeToFailureUnderConstantStress) {
  VepdParams p = spring_arm_damage();
  p.T = 0.02;
  const double K = p.arms[0].E_k / kL, sig = 2.7 * p.sigma_max_n, x = sig / p.sigma_max_n - 1.0;
  const double rate = p.T * std::pow(x, p.B), t_f = (1.0 - p.break_eps) / rate;
  for (double dt : {0.37, 0.05}) {
    Bond b(p, 2, dt, kL);
    double D = 0.0, u = 0.0;
    int k = 0;
    BondOutput o;
    do {
      ++k;
      const double Dn = std::min(1.0 - 1e-9, D + dt * rate);
      const double un = sig / ((1.0 - Dn) * K);
      o = b.step(un - u);
      u = un;
      if (!o.broken) {
        EXPECT_NEAR(o.d_ve, k * dt * rate, 1e-12);
        EXPECT_NEAR(o.ve_n, sig, 1e-9 * sig);
      }
      D = Dn;
    } while (!o.broken && k < 100000);
    const int expect = static_cast<int>(std::ceil((1.0 - p.break_eps) / (dt * rate)));
    EXPECT_EQ(k, expect) << "dt = " << dt;
    EXPECT_NEAR(k * dt, t_f, dt);
    EXPECT_NEAR(t_f, 1.0 / rate, 1.1e-3 / rate);
  }
}

TEST(VeDamage, NoDamageInPureCompression) {
  VepdParams p = spring_arm_damage();
  Bond b(p, 2, 1e-3, kL);
  const double K = p.arms[0].E_k / kL;
  const BondOutput o = b.step(-100.0 * p.sigma_max_n / K);  // |S| = 100 sigma_max, compressive
  EXPECT_EQ(o.d_ve, 0.0);
  EXPECT_NEAR(o.ve_n, -100.0 * p.sigma_max_n, 1e-9 * 100 * p.sigma_max_n);
  const BondOutput o2 = b.step(0.0, 100.0 * p.sigma_max_s * p.ve_ratio / K);  // add shear: damages
  EXPECT_GT(o2.d_ve, 0.0);
  EXPECT_NEAR(o2.ve_n, -100.0 * p.sigma_max_n, 1e-9 * 100 * p.sigma_max_n);  // compression still undamaged
}

}  // namespace

// evaluate() gives the stresses update() returned, and leaves the state alone.
TEST(BondEvaluate, MatchesUpdateWithoutAdvancing) {
  vepd::VepdParams p;
  p.arms = {{80e6, 0.4e6}, {8e6, 4e6}, {0.16e6, 40e6}};
  p.sigma_max_n = p.sigma_max_s = 4.05e3;
  p.T = 0.02;
  p.B = 1.5;
  p.E0 = 16e3;
  p.sigma0t = p.C0 = 100.0;
  p.uc_n = p.uc_s = 1.5e-5;
  for (int dim : {2, 3}) {
    vepd::BondLaw law(p, dim, 1e-4);
    std::vector<double> st(law.state_size());
    law.init_bond(st.data(), 2e-3);
    const double invL = 1.0 / 2e-3;
    double dus[3] = {2e-7, 0.0, 0.0};
    vepd::BondOutput up, ev;
    for (int k = 0; k < 50; ++k) law.update(st.data(), invL, 1e-7 * (k % 7 - 2), dus, up);
    const std::vector<double> before = st;
    law.evaluate(st.data(), invL, ev);
    EXPECT_EQ(st, before) << "evaluate changed the state, dim " << dim;
    EXPECT_DOUBLE_EQ(ev.sig_n, up.sig_n) << "dim " << dim;
    EXPECT_DOUBLE_EQ(ev.sig_s[0], up.sig_s[0]) << "dim " << dim;
    EXPECT_DOUBLE_EQ(ev.d_ep, up.d_ep);
    EXPECT_DOUBLE_EQ(ev.d_ve, up.d_ve);
    EXPECT_NE(up.sig_n, 0.0);
  }
}

TEST(VeDamage, PowerOfTheDamageLawMatchesPow) {
  for (double B : {1.0, 2.0, 3.0, 0.5, 1.5, 2.5, 1.7, 0.3}) {
    const vepd::PowerB p(B);
    EXPECT_EQ(p.kind == 0, B == 1.7 || B == 0.3) << B;
    for (double x : {1e-12, 0.3, 1.0, 2.7, 1e6}) EXPECT_NEAR(p(x), std::pow(x, B), 4e-16 * std::pow(x, B)) << B << " " << x;
  }
}

// The backward-Euler step of Eq. 11 (D1 = D0 + dt T X(D1)^B) against a long-double
// bisection, over the range of dt T where the Newton shortcut is taken (1e-8..1e-5)
// and beyond it (1e-3..10: the safeguarded solve), with both arms above or one below
// the threshold: the same root to the solver's tolerance.
TEST(VeDamage, StepIsTheBackwardEulerRoot) {
  unsigned seed = 7u;
  auto uni = [&seed](double a, double b) {
    seed = seed * 1664525u + 1013904223u;
    return a + (b - a) * (seed >> 8) / double(1u << 24);
  };
  int cheap = 0, n = 0;  // steps solved with at most two residual evaluations; steps checked
  for (double B : {1.5, 1.0, 2.0, 1.7, 0.5, 0.3}) {
    const PowerB pw(B);
    for (double dtT : {1e-8, 1e-7, 1e-6, 1e-5, 1e-3, 0.1, 10.0}) {
      for (int k = 0; k < 300; ++k) {
        const double D0 = k % 5 == 0 ? 0.0 : uni(0.0, 0.9);
        const double Pn = uni(0.0, 30.0), Ps = k % 3 == 0 ? 0.0 : uni(0.0, 30.0);
        if (!((1.0 - D0) * std::max(Pn, Ps) > 1.0)) continue;
        auto g = [&](long double D) {
          const long double y = 1.0L - D;
          long double x = 0.0L;
          if (y * Pn > 1.0L) x += y * Pn - 1.0L;
          if (y * Ps > 1.0L) x += y * Ps - 1.0L;
          return D - D0 - dtT * (x > 0.0L ? std::pow(x, (long double) B) : 0.0L);
        };
        // g(D0) = -dt T X(D0)^B < 0 and g(D*) = D* - D0 > 0 at D* = 1 - 1/max(Pn, Ps)
        long double lo = D0, hi = 1.0L - 1.0L / std::max(Pn, Ps);
        for (int it = 0; it < 200; ++it) {
          const long double m = 0.5L * (lo + hi);
          (g(m) > 0.0L ? hi : lo) = m;
        }
        int iters = 0;
        const double D1 = detail::ve_damage_step(D0, dtT, pw, Pn, Ps, iters);
        cheap += iters <= 2;
        ++n;
        // X = (1 - D) P - 1 carries a rounding error of about 4e-16 P: the root is known
        // to dt T B X^(B-1) times that (the problem's conditioning), besides 4e-15 D
        const double P = std::max(Pn, Ps), X0 = (1.0 - D0) * P - 1.0;
        const double noise = dtT * B * std::pow(std::max(X0, 1e-3), B - 1.0) * 4e-16 * P;
        EXPECT_NEAR(D1, (double) lo, 4e-15 * (double) lo + 4.0 * noise)
            << "B " << B << " dtT " << dtT << " D0 " << D0 << " Pn " << Pn << " Ps " << Ps;
      }
    }
  }
  EXPECT_GT(n, 3000);
  EXPECT_GT(cheap, n / 4);
}

TEST(VeDamage, PowerSlopeIsTheDerivative) {
  for (double B : {1.0, 2.0, 3.0, 0.5, 1.5, 2.5, 1.7, 0.3}) {
    const vepd::PowerB p(B);
    for (double x : {1e-12, 0.3, 1.0, 2.7, 1e6}) {
      double slope;
      EXPECT_DOUBLE_EQ(p.with_slope(x, slope), p(x)) << B << " " << x;
      EXPECT_NEAR(slope, B * std::pow(x, B - 1.0), 4e-15 * B * std::pow(x, B - 1.0)) << B << " " << x;
    }
  }
}
