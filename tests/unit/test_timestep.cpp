// Time-step estimates: seed formula, stiffness bookkeeping, and the hard bound
// checked by actually integrating the oscillators with velocity Verlet.
#include <gtest/gtest.h>

#include "helpers.h"

using namespace vepd;

namespace {

TEST(Timestep, SeedFormulaAndTable2Stiffness) {
  EXPECT_DOUBLE_EQ(critical_timestep(4.0, 100.0), 0.2 * 0.2);
  const VepdParams p = vt::table2_mm();
  const double R = 1e-3, L = 2 * R, A = contact_area_2d(R);
  // largest single spring of the bond: K_m^1 = 80 MPa / L (E0 = 16 kPa is smaller)
  EXPECT_DOUBLE_EQ(max_spring_stiffness(p, L, A), 80e6 / L * A);
  EXPECT_DOUBLE_EQ(max_spring_stiffness(LinearParams{160e6, 2.4, 0.5}, L, A), 160e6 / L * A);
  BondLaw b(p, 2, 1e-6);
  const LinearStiffness ki = bond_instantaneous_stiffness(b, L, A);
  EXPECT_DOUBLE_EQ(ki.kn, (80e6 + 8e6 + 0.16e6 + 16e3) / L * A);
  EXPECT_DOUBLE_EQ(ki.kt, ((80e6 + 8e6 + 0.16e6) / 2.4 + 16e3 / 2.4) / L * A);
  // Two 2.2 mm aggregate discs (2D, 1 m thick, 2400 kg/m^3), Table 1 linear law:
  // the seed's dt = 4e-6 s is above 0.2 sqrt(m/k) (= 1.5e-6 s) but below the hard bound.
  const double Ra = 1.1e-3, ma = 2400 * kPi * Ra * Ra, La = 2 * Ra, Aa = contact_area_2d(Ra);
  const LinearStiffness kl = LinearLaw(LinearParams{160e6, 2.4, 0.5}).stiffness(La, Aa);
  EXPECT_NEAR(critical_timestep(ma, kl.kn), 0.2 * std::sqrt(ma / 160e6), 1e-18);
  EXPECT_LT(critical_timestep(ma, kl.kn), 4e-6);
  EXPECT_GT(hard_timestep(kl.kn, kl.kt, ma, ma, 0.5), 4e-6);
}

// Velocity Verlet for a chain of DOFs coupled by one spring; returns the energy
// growth factor after n steps.
double verlet_growth(double k, double m1, double m2, double dt, int n) {
  double x1 = 0, x2 = 1e-6, v1 = 0, v2 = 0;  // m2 <= 0: wall
  const bool wall = !(m2 > 0);
  auto f = [&]() { return -k * (x2 - x1); };  // force on 2
  double F = f();
  const double E0 = 0.5 * k * (x2 - x1) * (x2 - x1);
  double a1 = wall ? 0 : -F / m1, a2 = F / (wall ? m1 : m2);
  if (wall) { a1 = 0; }
  double E = E0;
  for (int i = 0; i < n; ++i) {
    v1 += 0.5 * dt * a1; v2 += 0.5 * dt * a2;
    x1 += dt * v1; x2 += dt * v2;
    F = f();
    a1 = wall ? 0 : -F / m1;
    a2 = F / (wall ? m1 : m2);
    v1 += 0.5 * dt * a1; v2 += 0.5 * dt * a2;
    E = std::max(E, 0.5 * k * (x2 - x1) * (x2 - x1));
  }
  return E / E0;
}

TEST(Timestep, HardBoundSeparatesStableFromUnstableNormal) {
  const double k = 3e5, mi = 2e-3, mj = 5e-3;
  const double dtb = hard_timestep(k, 0.0, mi, mj, 0.5);
  EXPECT_NEAR(dtb, 2.0 * std::sqrt(mi * mj / (mi + mj) / k), 1e-15);
  EXPECT_LT(verlet_growth(k, mi, mj, 0.98 * dtb, 4000), 100.0);
  EXPECT_GT(verlet_growth(k, mi, mj, 1.02 * dtb, 4000), 1e6);
  // particle against a wall: m_eff = m
  const double dtw = hard_timestep(k, 0.0, mi, 0.0, 0.5);
  EXPECT_NEAR(dtw, 2.0 * std::sqrt(mi / k), 1e-15);
  EXPECT_LT(verlet_growth(k, mi, 0.0, 0.98 * dtw, 4000), 100.0);
  EXPECT_GT(verlet_growth(k, mi, 0.0, 1.02 * dtw, 4000), 1e6);
}

// Tangential spring on a disc rolling/sliding against a wall: DOFs x (translation)
// and theta (rotation, I = c m R^2); the contact point moves by x + R theta.
double tangential_growth(double kt, double m, double c, double R, double dt, int n) {
  const double I = c * m * R * R;
  double x = 1e-6, th = 0, v = 0, w = 0;
  auto u = [&]() { return x + R * th; };
  double Fx = -kt * u(), M = Fx * R;
  const double E0 = 0.5 * kt * u() * u();
  double E = E0;
  for (int i = 0; i < n; ++i) {
    v += 0.5 * dt * Fx / m; w += 0.5 * dt * M / I;
    x += dt * v; th += dt * w;
    Fx = -kt * u(); M = Fx * R;
    v += 0.5 * dt * Fx / m; w += 0.5 * dt * M / I;
    E = std::max(E, 0.5 * kt * u() * u());
  }
  return E / E0;
}

TEST(Timestep, HardBoundIncludesRotationForTheTangentialMode) {
  const double kn = 3e5, kt = kn / 2.4, m = 2e-3, R = 1e-3;
  for (double c : {0.5, 0.4}) {  // disc, sphere
    const double dtb = hard_timestep(kn, kt, m, 0.0, c);
    EXPECT_LT(dtb, 2.0 * std::sqrt(m / kn));  // the tangential mode is the stiffer one here
    EXPECT_LT(tangential_growth(kt, m, c, R, 0.98 * dtb, 4000), 100.0);
    EXPECT_GT(tangential_growth(kt, m, c, R, 1.02 * dtb, 4000), 1e6);
  }
}

}  // namespace
