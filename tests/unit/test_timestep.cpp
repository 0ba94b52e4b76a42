// Time-step estimates: seed formula, stiffness bookkeeping, and the hard bound
// checked by actually integrating the oscillators with velocity Verlet; the packing
// bound against the exact largest eigenfrequency of small packings (Eigen).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cstdio>
#include <random>
#include <vector>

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

// ---- the packing bound ---------------------------------------------------------
namespace packing {

struct Spring {
  int i, j;           // j < 0: a wall
  double kn, kt;
  double n[2];        // unit normal, from j to i
};

// Largest omega^2 of the linearised, undamped 2D packing: DOFs (x, y, theta) per disc,
// mass diag(m, m, c m R^2), stretches dn = (u_i - u_j).n and dt = (u_i - u_j).t -
// (R_i th_i + R_j th_j) with t = (-n_y, n_x) (the pair style's tangential kinematics).
double exact_omega2(const std::vector<double>& m, const std::vector<double>& R, double c,
                    const std::vector<Spring>& springs) {
  const int N = (int) m.size();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * N, 3 * N);
  for (const auto& s : springs) {
    Eigen::VectorXd bn = Eigen::VectorXd::Zero(3 * N), bt = Eigen::VectorXd::Zero(3 * N);
    const double t[2] = {-s.n[1], s.n[0]};
    for (int d = 0; d < 2; ++d) {
      bn(3 * s.i + d) += s.n[d];
      bt(3 * s.i + d) += t[d];
      if (s.j >= 0) {
        bn(3 * s.j + d) -= s.n[d];
        bt(3 * s.j + d) -= t[d];
      }
    }
    bt(3 * s.i + 2) -= R[s.i];
    if (s.j >= 0) bt(3 * s.j + 2) -= R[s.j];
    K += s.kn * bn * bn.transpose() + s.kt * bt * bt.transpose();
  }
  Eigen::VectorXd w(3 * N);
  for (int i = 0; i < N; ++i) {
    w(3 * i) = w(3 * i + 1) = 1.0 / std::sqrt(m[i]);
    w(3 * i + 2) = 1.0 / std::sqrt(c * m[i] * R[i] * R[i]);
  }
  const Eigen::MatrixXd A = w.asDiagonal() * K * w.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A, Eigen::EigenvaluesOnly);
  return es.eigenvalues().maxCoeff();
}

// The packing bound as the pair style computes it: per particle, then the smallest.
double bound_dt(const std::vector<double>& m, double c, const std::vector<Spring>& springs) {
  std::vector<double> ksum(m.size(), 0.0);
  for (const auto& s : springs) {
    ksum[s.i] += contact_stiffness_sum(s.kn, s.kt, c);
    if (s.j >= 0) ksum[s.j] += contact_stiffness_sum(s.kn, s.kt, c);
  }
  double dt = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < m.size(); ++i) dt = std::min(dt, packing_timestep(m[i], ksum[i]));
  return dt;
}

}  // namespace packing

TEST(Timestep, PackingBoundIsExactForAPairAndAChain) {
  using namespace packing;
  const double k = 3e5, m = 2e-3;
  // two equal discs, normal spring only: omega^2 = 2k/m, dt = 2/omega
  std::vector<Spring> one{{0, 1, k, 0.0, {1.0, 0.0}}};
  EXPECT_NEAR(bound_dt({m, m}, 0.5, one), 2.0 / std::sqrt(exact_omega2({m, m}, {1e-3, 1e-3}, 0.5, one)), 1e-15);
  EXPECT_NEAR(bound_dt({m, m}, 0.5, one), hard_timestep(k, 0.0, m, m, 0.5), 1e-15);
  // a long chain of normal springs: omega_max^2 -> 4k/m, the bound's value
  const int N = 200;
  std::vector<Spring> chain;
  for (int i = 0; i + 1 < N; ++i) chain.push_back({i + 1, i, k, 0.0, {1.0, 0.0}});
  const std::vector<double> ms(N, m), Rs(N, 1e-3);
  const double w2 = exact_omega2(ms, Rs, 0.5, chain);
  EXPECT_LT(w2, 4.0 * k / m);
  EXPECT_GT(w2, 0.999 * 4.0 * k / m);
  EXPECT_NEAR(bound_dt(ms, 0.5, chain), 2.0 / std::sqrt(4.0 * k / m), 1e-15);
}

TEST(Timestep, PackingBoundHoldsOnRandomPackingsAndIsNotFarOff) {
  using namespace packing;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst_ratio = 0.0, best_ratio = 1.0, unstable_ratio = 1.0;
  for (int trial = 0; trial < 40; ++trial) {
    // discs on a jittered 6 x 6 lattice, radii 1.0-1.1 mm, 2D masses rho pi R^2
    const int nx = 6, N = nx * nx;
    std::vector<double> x(N), y(N), R(N), m(N);
    for (int i = 0; i < N; ++i) {
      R[i] = 1e-3 * (1.0 + 0.1 * U(rng));
      m[i] = 2650.0 * kPi * R[i] * R[i] * (trial % 2 ? 1.0 : 1.0 + 20.0 * U(rng));    // some heavy
      x[i] = 2.1e-3 * (i % nx) + 0.2e-3 * U(rng);
      y[i] = 2.1e-3 * (i / nx) + 0.2e-3 * U(rng);
    }
    std::vector<Spring> springs;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < i; ++j) {
        const double dx = x[i] - x[j], dy = y[i] - y[j], r = std::hypot(dx, dy);
        if (r > 1.3 * (R[i] + R[j])) continue;
        const double kn = (0.5 + U(rng)) * 3e5;
        springs.push_back({i, j, kn, kn / (1.0 + 2.0 * U(rng)), {dx / r, dy / r}});
      }
    for (int i = 0; i < nx; ++i) springs.push_back({i, -1, 3e5, 3e5 / 2.4, {0.0, 1.0}});    // a floor
    const double dt_exact = 2.0 / std::sqrt(exact_omega2(m, R, 0.5, springs));
    const double dt_bound = bound_dt(m, 0.5, springs);
    ASSERT_LE(dt_bound, dt_exact * (1.0 + 1e-12)) << "trial " << trial;
    // the two-sided bounds as the pair style accumulates them, particle by particle
    std::vector<std::array<double, ParticleStiffness::SIZE>> acc(N);
    for (auto& a : acc) a.fill(0.0);
    for (const auto& sp : springs) {
      const double n[3] = {sp.n[0], sp.n[1], 0.0}, nj[3] = {-sp.n[0], -sp.n[1], 0.0};
      ParticleStiffness::add_contact(acc[sp.i].data(), 2, sp.kn, sp.kt, n, R[sp.i], 0.5);
      if (sp.j >= 0) ParticleStiffness::add_contact(acc[sp.j].data(), 2, sp.kn, sp.kt, nj, R[sp.j], 0.5);
    }
    double lo = std::numeric_limits<double>::infinity(), hi = lo;
    for (int i = 0; i < N; ++i) {
      double s, u;
      ParticleStiffness::bounds(acc[i].data(), m[i], R[i], 0.5, s, u);
      lo = std::min(lo, s);
      hi = std::min(hi, u);
    }
    ASSERT_DOUBLE_EQ(lo, dt_bound);
    ASSERT_GE(hi, dt_exact * (1.0 - 1e-12)) << "trial " << trial;
    unstable_ratio = std::max(unstable_ratio, hi / dt_exact);
    worst_ratio = std::max(worst_ratio, dt_bound / dt_exact);
    best_ratio = std::min(best_ratio, dt_bound / dt_exact);
  }
  // sufficient, and within a factor 3 of the true limit on these packings
  EXPECT_GT(best_ratio, 1.0 / 3.0);
  EXPECT_LT(unstable_ratio, 2.0);
  std::printf("packing bound / exact stability limit: %.3f .. %.3f; unstable bound / exact <= %.3f\n",
              best_ratio, worst_ratio, unstable_ratio);
}

TEST(Timestep, UnstableBoundOfOneContactIsTheWallOscillator3D) {
  // one particle's block with one contact: the other held, i.e. the particle against a
  // wall: omega^2 = max(kn, kt (1 + 1/c)) / m, along any normal (both tangents in 3D)
  const double kn = 3e5, kt = kn / 2.4, m = 2e-3, R = 1e-3;
  for (int dim : {2, 3})
    for (const auto& nv : {std::array<double, 3>{1, 0, 0}, std::array<double, 3>{0.6, 0.0, 0.8},
                           std::array<double, 3>{0.48, 0.6, 0.64}}) {
      if (dim == 2 && nv[2] != 0.0) continue;
      const double c = dim == 2 ? 0.5 : 0.4;
      std::array<double, ParticleStiffness::SIZE> acc{};
      ParticleStiffness::add_contact(acc.data(), dim, kn, kt, nv.data(), R, c);
      double s, u;
      ParticleStiffness::bounds(acc.data(), m, R, c, s, u);
      EXPECT_NEAR(u, hard_timestep(kn, kt, m, 0.0, c), 1e-12 * u) << dim;
      EXPECT_LE(s, hard_timestep(kn, kt, m, m, c));    // two free particles: the stable bound holds
      EXPECT_GE(u, hard_timestep(kn, kt, m, m, c));
    }
}

// ---- the accumulated blocks against the exact stiffness matrix, 2D and 3D ------------
namespace packing3 {

struct Spring {
  int i, j;
  double kn, kt;
  double n[3];    // unit normal from j to i
};

// The exact K (6 DOFs per particle: u, theta) with the pair style's kinematics:
// normal stretch n.(u_i - u_j), tangential t.(u_i - u_j) - (R_i th_i + R_j th_j).(n x t)
// for an orthonormal pair of tangents (one, t = (-n_y, n_x), in 2D) chosen at random.
Eigen::MatrixXd exact_K(int dim, int N, const std::vector<double>& R, const std::vector<Spring>& springs,
                        std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(6 * N, 6 * N);
  for (const auto& s : springs) {
    const Eigen::Vector3d n(s.n[0], s.n[1], s.n[2]);
    std::vector<Eigen::Vector3d> ts;
    if (dim == 2) {
      ts.emplace_back(-n[1], n[0], 0.0);
    } else {
      const Eigen::Vector3d a(U(rng), U(rng), U(rng));
      const Eigen::Vector3d t1 = (a - n * n.dot(a)).normalized();
      ts.push_back(t1);
      ts.push_back(n.cross(t1));
    }
    Eigen::VectorXd b = Eigen::VectorXd::Zero(6 * N);
    for (int d = 0; d < 3; ++d) b(6 * s.i + d) = n[d], b(6 * s.j + d) = -n[d];
    K += s.kn * b * b.transpose();
    for (const auto& t : ts) {
      b.setZero();
      const Eigen::Vector3d nxt = n.cross(t);
      for (int d = 0; d < 3; ++d) {
        b(6 * s.i + d) = t[d];
        b(6 * s.j + d) = -t[d];
        b(6 * s.i + 3 + d) = -R[s.i] * nxt[d];
        b(6 * s.j + 3 + d) = -R[s.j] * nxt[d];
      }
      K += s.kt * b * b.transpose();
    }
  }
  return K;
}

int upper(int a, int b) {
  if (a > b) std::swap(a, b);
  return a * 6 - a * (a - 1) / 2 + (b - a);
}

}  // namespace packing3

TEST(Timestep, PackingBlocksAndBoundsMatchTheExactMatrix2D3D) {
  using namespace packing3;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int dim : {2, 3}) {
    const double c = dim == 2 ? 0.5 : 0.4;
    double lo_ratio = 1.0, hi_ratio = 1.0;
    for (int trial = 0; trial < 12; ++trial) {
      const int nx = dim == 2 ? 6 : 4, N = dim == 2 ? nx * nx : nx * nx * nx;
      std::vector<double> R(N), m(N);
      std::vector<std::array<double, 3>> x(N);
      for (int i = 0; i < N; ++i) {
        R[i] = 1e-3 * (1.0 + 0.3 * U(rng));
        m[i] = 2650.0 * R[i] * R[i] * (dim == 3 ? 4.19 * R[i] : kPi) * (1.0 + (trial % 2) * 20.0 * U(rng));
        const int ix = i % nx, iy = (i / nx) % nx, iz = i / (nx * nx);
        x[i] = {2.1e-3 * ix + 0.3e-3 * U(rng), 2.1e-3 * iy + 0.3e-3 * U(rng),
                dim == 3 ? 2.1e-3 * iz + 0.3e-3 * U(rng) : 0.0};
      }
      std::vector<Spring> sp;
      for (int i = 0; i < N; ++i)
        for (int j = 0; j < i; ++j) {
          const double d[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
          const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
          if (r > 1.3 * (R[i] + R[j])) continue;
          const double kn = (0.5 + U(rng)) * 3e5;
          sp.push_back({i, j, kn, kn / (0.5 + 2.0 * U(rng)), {d[0] / r, d[1] / r, d[2] / r}});
        }
      const Eigen::MatrixXd K = exact_K(dim, N, R, sp, rng);
      std::vector<std::array<double, ParticleStiffness::SIZE>> acc(N);
      for (auto& a : acc) a.fill(0.0);
      for (const auto& s : sp) {
        const double nj[3] = {-s.n[0], -s.n[1], -s.n[2]};
        ParticleStiffness::add_contact(acc[s.i].data(), dim, s.kn, s.kt, s.n, R[s.i], c);
        ParticleStiffness::add_contact(acc[s.j].data(), dim, s.kn, s.kt, nj, R[s.j], c);
      }
      Eigen::VectorXd w(6 * N);
      for (int i = 0; i < N; ++i)
        for (int d = 0; d < 3; ++d) {
          w(6 * i + d) = 1.0 / std::sqrt(m[i]);
          w(6 * i + 3 + d) = 1.0 / std::sqrt(c * m[i] * R[i] * R[i]);
        }
      const Eigen::MatrixXd A = w.asDiagonal() * K * w.asDiagonal();
      const double dt_exact =
          2.0 / std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff());
      double lo = std::numeric_limits<double>::infinity(), hi = lo;
      for (int i = 0; i < N; ++i) {
        for (int a = 0; a < 6; ++a)    // the accumulated block is the exact matrix's block
          for (int b = 0; b < 6; ++b)
            ASSERT_NEAR(acc[i][upper(a, b)], K(6 * i + a, 6 * i + b), 1e-12 * K(6 * i, 6 * i))
                << "dim " << dim << " particle " << i << " entry " << a << "," << b;
        double s, u;
        ParticleStiffness::bounds(acc[i].data(), m[i], R[i], c, s, u);
        lo = std::min(lo, s);
        hi = std::min(hi, u);
      }
      ASSERT_LE(lo, dt_exact * (1.0 + 1e-12)) << "dim " << dim << " trial " << trial;
      ASSERT_GE(hi, dt_exact * (1.0 - 1e-12)) << "dim " << dim << " trial " << trial;
      lo_ratio = std::min(lo_ratio, lo / dt_exact);
      hi_ratio = std::max(hi_ratio, hi / dt_exact);
    }
    EXPECT_GT(lo_ratio, 0.3) << dim;
    EXPECT_LT(hi_ratio, 2.0) << dim;
  }
}

TEST(Timestep, PackingBoundOfATangentialPairIsExact) {
  // two equal discs (spheres) joined by a tangential spring only: omega^2 = 2 kt (1 + 1/c)/m,
  // which is what the stiffness sum gives -- a wrong rotational factor fails here
  const double kt = 1.25e5, m = 2e-3, R = 1e-3;
  for (int dim : {2, 3}) {
    const double c = dim == 2 ? 0.5 : 0.4;
    std::mt19937 rng(1);
    const std::vector<packing3::Spring> one{{0, 1, 0.0, kt, {0.6, 0.8, 0.0}}};
    const Eigen::MatrixXd K = packing3::exact_K(dim, 2, {R, R}, one, rng);
    Eigen::VectorXd w(12);
    for (int i = 0; i < 2; ++i)
      for (int d = 0; d < 3; ++d) w(6 * i + d) = 1.0 / std::sqrt(m), w(6 * i + 3 + d) = 1.0 / std::sqrt(c * m * R * R);
    const Eigen::MatrixXd A = w.asDiagonal() * K * w.asDiagonal();
    const double w2 = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
    EXPECT_NEAR(w2, 2.0 * kt * (1.0 + 1.0 / c) / m, 1e-9 * w2) << dim;
    EXPECT_NEAR(packing_timestep(m, contact_stiffness_sum(0.0, kt, c)), 2.0 / std::sqrt(w2), 1e-12) << dim;
  }
}
