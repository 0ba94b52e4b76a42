// vepd::BondList (issue 18): the flat bond loop must give the forces, torques and states
// of Contact::compute() with the law's own kernel, to the bit, for every arm count and
// damage switch it is compiled for, in 2D and 3D, through damage, plastic returns and a
// break; and it must report a break (BROKE, then skip the bond) and a gap past the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "helpers.h"
#include "vepd/bond_list.h"

using namespace vepd;

namespace {

const LinearParams kLin{160e6, 2.4, 0.5};

// A chain of n disks (spheres) along x with random radii and small gaps, bonded to their
// neighbours and driven by random velocities and spins held for the whole run: the bonds
// stretch, shear, damage and (with break_distance) break.
struct Chain {
  int dim, n;
  std::vector<double> x, v, w, f, t, R;  // rows of 3
  std::vector<double*> fp, tp;
  std::vector<const double*> xp, vp, wp;
  Chain(int dim_, int n_, unsigned seed, double speed) : dim(dim_), n(n_), x(3 * n), v(3 * n), w(3 * n),
        f(3 * n), t(3 * n), R(n) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double pos = 0.0;
    for (int i = 0; i < n; ++i) {
      R[i] = 1e-3 * (1.0 + 0.2 * u(gen));
      if (i > 0) pos += R[i - 1] + R[i] + 1e-5 * u(gen);
      x[3 * i] = pos;
      x[3 * i + 1] = 2e-5 * u(gen);
      for (int k = 0; k < dim; ++k) v[3 * i + k] = speed * u(gen);
      if (dim == 2) w[3 * i + 2] = speed / 1e-3 * u(gen);
      else
        for (int k = 0; k < 3; ++k) w[3 * i + k] = speed / 1e-3 * u(gen);
    }
    for (int i = 0; i < n; ++i) {
      xp.push_back(&x[3 * i]), vp.push_back(&v[3 * i]), wp.push_back(&w[3 * i]);
      fp.push_back(&f[3 * i]), tp.push_back(&t[3 * i]);
    }
  }
  AtomArrays arrays() const { return {xp.data(), vp.data(), wp.data(), fp.data(), tp.data(), n}; }
  void move(double dt) {
    for (int i = 0; i < 3 * n; ++i) x[i] += v[i] * dt;
    std::fill(f.begin(), f.end(), 0.0);
    std::fill(t.begin(), t.end(), 0.0);
  }
};

// The same chain stepped by BondList and by Contact::compute (the reference), compared
// to the bit after every step.
struct Seen {
  int breaks = 0;
  std::uint64_t returns = 0, ve_solves = 0;
};

void compare(int dim, int arms, bool damage, double break_distance, int steps, Seen& seen) {
  VepdParams p = vt::table2_mm();
  p.arms = {{80.0e6, 0.4e6}, {8.0e6, 4.0e6}, {0.16e6, 40.0e6}, {1.0e6, 1.0e6}, {20.0e6, 2.0e6}};
  p.arms.resize(arms);  // Table 2's three, and two more for the 4- and 5-arm loops
  if (!damage) p.T = 0.0;
  if (break_distance > 0.0) p.break_distance = break_distance;
  const double dt = 4e-6;
  const Contact c(Contact::PAIR, dim, 0, kLin, &p, dt);
  // 1 cm/s: in 400 steps of 4 us, 16 um, past the yield displacement (12.5 um) of a 2 mm bond
  Chain a(dim, 12, 7u + arms, 1e-2), b(dim, 12, 7u + arms, 1e-2);
  const int nb = a.n - 1;
  std::vector<std::vector<double>> ha(nb), hb(nb);
  BondList list;
  for (int k = 0; k < nb; ++k) {
    ha[k].assign(c.history_size(), 0.0);
    const double* xi = &a.x[3 * (k + 1)];
    const double* xj = &a.x[3 * k];
    const double r = std::sqrt(Contact::distance_sq<3>(xi, xj));
    ASSERT_TRUE(c.try_bond(ha[k].data(), r, a.R[k + 1], a.R[k], 0.05));
    hb[k] = ha[k];
    list.add(c, k + 1, k, ha[k].data(), a.R[k + 1], a.R[k], k);
  }
  ASSERT_EQ(list.size(), nb);
  std::vector<BondList::Note> notes;
  Stats stats;
  std::vector<bool> skip(nb, false);  // broken before this step: the caller's, not the list's
  for (int s = 0; s < steps; ++s) {
    a.move(dt), b.move(dt);
    if (dim == 2)
      list.compute<2>(a.arrays(), dt, 1e300, true, &stats, notes);
    else
      list.compute<3>(a.arrays(), dt, 1e300, true, &stats, notes);
    for (int k = 0; k < nb; ++k) {
      if (skip[k]) continue;
      const int i = k + 1, j = k;
      ContactGeometry g;
      ASSERT_TRUE(dim == 2 ? c.pair_geometry<2>(hb[k].data(), &b.x[3 * i], &b.x[3 * j], b.R[i], b.R[j], g)
                           : c.pair_geometry<3>(hb[k].data(), &b.x[3 * i], &b.x[3 * j], b.R[i], b.R[j], g));
      ContactResult res;
      if (dim == 2)
        c.compute<2>(hb[k].data(), g, {&b.v[3 * i], &b.w[3 * i]}, {&b.v[3 * j], &b.w[3 * j]}, dt, true, res, nullptr);
      else
        c.compute<3>(hb[k].data(), g, {&b.v[3 * i], &b.w[3 * i]}, {&b.v[3 * j], &b.w[3 * j]}, dt, true, res, nullptr);
      for (int d = 0; d < 3; ++d) {
        b.f[3 * i + d] += res.f[d];
        b.f[3 * j + d] -= res.f[d];
        b.t[3 * i + d] += res.ti[d];
        b.t[3 * j + d] += res.tj[d];
      }
      if (res.bond.just_broken) {
        skip[k] = true;
        ++seen.breaks;
        bool noted = false;
        for (const auto& nt : notes) noted |= nt.what == BondList::BROKE && list.entry(nt).slot == k;
        EXPECT_TRUE(noted) << "step " << s << ": the break of bond " << k << " is reported";
      }
      if (!res.bond.broken) {
        EXPECT_EQ(list.entries(0)[k].d_ve, res.bond.d_ve) << "bond " << k;
        EXPECT_EQ(list.entries(0)[k].d_ep, res.bond.d_ep) << "bond " << k;
      }
      ASSERT_EQ(0, std::memcmp(ha[k].data(), hb[k].data(), sizeof(double) * ha[k].size()))
          << "step " << s << ", bond " << k << ": the histories differ";
    }
    // a bond the list reported broken is skipped from now on (the caller's ordinary contact);
    // the reference stops stepping it too, so the per-atom sums stay comparable
    for (int m = 0; m < 3 * a.n; ++m) {
      ASSERT_EQ(a.f[m], b.f[m]) << "step " << s << ", force component " << m;
      ASSERT_EQ(a.t[m], b.t[m]) << "step " << s << ", torque component " << m;
    }
  }
  seen.returns = stats.plastic_returns;
  seen.ve_solves = stats.ve_damage_solves;
}

}  // namespace

TEST(BondList, SameAsContactToTheBit2D) {
  for (int arms = 0; arms <= 5; ++arms)  // 5: the runtime loop (NA = -1)
    for (bool damage : {false, true}) {
      SCOPED_TRACE(::testing::Message() << "arms " << arms << ", damage " << damage);
      Seen s;
      compare(2, arms, damage, 0.0, 400, s);
      EXPECT_GT(s.returns, 0u) << "plastic returns happened";
      if (damage && arms > 0) EXPECT_GT(s.ve_solves, 0u) << "VE damage grew";
    }
}

TEST(BondList, SameAsContactToTheBit3D) {
  for (int arms : {1, 3})
    for (bool damage : {false, true}) {
      SCOPED_TRACE(::testing::Message() << "arms " << arms << ", damage " << damage);
      Seen s;
      compare(3, arms, damage, 0.0, 400, s);
      EXPECT_GT(s.returns, 0u) << "plastic returns happened";
      if (damage) EXPECT_GT(s.ve_solves, 0u) << "VE damage grew";
    }
}

TEST(BondList, ReportsBreaksAndSkipsBrokenBonds) {
  Seen s;
  compare(2, 3, true, 1e-6, 600, s);  // a break distance of 1 um: the chain breaks up
  EXPECT_GT(s.breaks, 0) << "the driven chain breaks some bonds";
}

TEST(BondList, ReportsAGapPastTheLimit) {
  VepdParams p = vt::table2_mm();  // strong enough to stay intact, elastic, at a wide gap
  p.sigma0t = p.C0 = 1e12;
  p.T = 0.0;
  const Contact c(Contact::PAIR, 2, 0, kLin, &p, 4e-6);
  Chain a(2, 2, 1u, 0.0);
  std::vector<double> h(c.history_size(), 0.0);
  const double r = std::sqrt(Contact::distance_sq<2>(&a.x[3], &a.x[0]));
  ASSERT_TRUE(c.try_bond(h.data(), r, a.R[1], a.R[0], 0.05));
  BondList list;
  list.add(c, 1, 0, h.data(), a.R[1], a.R[0], 0);
  a.x[3] += 5e-4;  // opened to a gap of about 0.5 mm
  std::vector<BondList::Note> notes;
  list.compute<2>(a.arrays(), 4e-6, 1e-4, false, nullptr, notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].what, BondList::GAP);
  notes.clear();
  list.compute<2>(a.arrays(), 4e-6, 1e-3, false, nullptr, notes);  // within a wider limit
  EXPECT_TRUE(notes.empty());
}
