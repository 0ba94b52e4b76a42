// vepd::Contact through a break (issue 17): two disks (2D) or spheres (3D) of radius
// 1 mm, a PAIR contact with a VEPD bond, driven until the bond breaks.  The linear law
// that takes over must start at the bond's force of the breaking step (Eq. 21,
// F = sigma A_c): the normal force continuous to 1 % from the last bonded step to the
// first broken one, the shear force continuous to 1 % or at the Coulomb limit mu F_n.
// Cases: tension (a pull; and a bond pulled back into tension while still closer than its
// bonding distance), compression-shear (pushed in, then one side spun), shear (spun at
// the bonding distance).  docs/vepd-core.md, "Break: continuous transition to friction".
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "helpers.h"

using namespace vepd;

namespace {

const LinearParams kLin{160e6, 2.4, 0.5};  // Table 1, aggregate-aggregate (AC10's broken mastic)

struct Body {
  double x[3] = {0.0, 0.0, 0.0}, v[3] = {0.0, 0.0, 0.0}, w[3] = {0.0, 0.0, 0.0};
  double R = 1e-3;
  ContactSide side() const { return {v, w}; }
};

struct Sample {
  double fn = 0.0, fs = 0.0;  // normal force (> 0 compression) and |shear force| on i
  double fsv[3] = {0.0, 0.0, 0.0}, ti[3] = {0.0, 0.0, 0.0}, tj[3] = {0.0, 0.0, 0.0};  // vectors
  bool bonded = false, just_broken = false;
};

double norm3(const double* a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// Runs the contact of a (i) and b (j) with the kinematics set by drive(step, a, b) (the
// velocities; positions advance by v dt before each step, as an integrator would) until
// the bond breaks; returns the samples of every step and the first broken one's index.
template <int DIM>
struct Rig {
  Contact c;
  Body a, b;
  std::vector<double> h;
  double dt;
  std::vector<Sample> s;
  double peak_fn = 0.0;  // largest |F_n| of the bond
  Rig(const VepdParams& p, double dt_, const double dir[3], double x0)
      : c(Contact::PAIR, DIM, 0, kLin, &p, dt_), h(c.history_size(), 0.0), dt(dt_) {
    for (int k = 0; k < 3; ++k) a.x[k] = x0 * dir[k];
    EXPECT_TRUE(c.try_bond(h.data(), x0, a.R, b.R, 0.05));
  }
  Sample step() {
    for (int k = 0; k < DIM; ++k) {
      a.x[k] += a.v[k] * dt;
      b.x[k] += b.v[k] * dt;
    }
    ContactGeometry g;
    ContactResult res;
    Sample out;
    if (!c.pair_geometry<DIM>(h.data(), a.x, b.x, a.R, b.R, g)) {
      c.clear(h.data());
      s.push_back(out);
      return out;
    }
    c.compute<DIM>(h.data(), g, a.side(), b.side(), dt, true, res, nullptr);
    out.fn = res.fn;
    out.fs = norm3(res.fs);
    for (int k = 0; k < 3; ++k) out.fsv[k] = res.fs[k], out.ti[k] = res.ti[k], out.tj[k] = res.tj[k];
    out.bonded = res.bonded;
    out.just_broken = res.bond_ran && res.bond.just_broken;
    if (out.bonded) peak_fn = std::fmax(peak_fn, std::fabs(out.fn));
    s.push_back(out);
    return out;
  }
  // steps until the bond breaks (or max steps); the index of the breaking step, or -1
  long run_to_break(long max_steps) {
    for (long k = 0; k < max_steps; ++k) {
      const Sample q = step();
      if (q.just_broken) return (long) s.size() - 1;
      if (!q.bonded) return -1;
    }
    return -1;
  }
};

// The checks of the issue: normal force continuous to 1 % (in tension, both below 1 % of
// the bond's peak force), shear force continuous to 1 % or at mu |F_n| (to 1e-12).
void expect_continuous(const Sample& before, const Sample& after, double peak_fn, bool tension,
                       const char* what) {
  SCOPED_TRACE(what);
  EXPECT_TRUE(before.bonded);
  EXPECT_FALSE(after.bonded);
  if (tension) {
    EXPECT_LE(std::fabs(before.fn), 0.01 * peak_fn) << "before " << before.fn << " peak " << peak_fn;
    EXPECT_LE(std::fabs(after.fn), 0.01 * peak_fn) << "after " << after.fn << " peak " << peak_fn;
  } else {
    EXPECT_GT(before.fn, 0.0);
    EXPECT_LE(std::fabs(after.fn - before.fn), 0.01 * std::fabs(before.fn))
        << "before " << before.fn << " after " << after.fn;
  }
  const double coulomb = kLin.mu * std::fabs(after.fn);
  const bool continuous = std::fabs(after.fs - before.fs) <= 0.01 * before.fs;
  const bool at_limit = std::fabs(after.fs - coulomb) <= 1e-12 * coulomb;
  EXPECT_TRUE(continuous || at_limit) << "shear before " << before.fs << " after " << after.fs
                                      << " Coulomb limit " << coulomb;
  EXPECT_LE(after.fs, coulomb * (1.0 + 1e-12));
  // the shear force keeps its direction (a sign error in the spring would flip it), and
  // the torques on both sides follow it
  if (before.fs > 0.0 && after.fs > 1e-6 * before.fs) {
    const double dot = before.fsv[0] * after.fsv[0] + before.fsv[1] * after.fsv[1] + before.fsv[2] * after.fsv[2];
    EXPECT_GT(dot, 0.99 * before.fs * after.fs) << "the shear force turned at the break";
    if (continuous) {
      const double dti[3] = {after.ti[0] - before.ti[0], after.ti[1] - before.ti[1], after.ti[2] - before.ti[2]};
      const double dtj[3] = {after.tj[0] - before.tj[0], after.tj[1] - before.tj[1], after.tj[2] - before.tj[2]};
      EXPECT_LE(norm3(dti), 0.01 * norm3(before.ti) + 1e-15) << "torque on i";
      EXPECT_LE(norm3(dtj), 0.01 * norm3(before.tj) + 1e-15) << "torque on j";
    }
  }
}

// directions of the centre line (j -> i) and of a spin axis normal to it
void frame(int dim, double n[3], double axis[3]) {
  if (dim == 2) {
    n[0] = 1.0, n[1] = 0.0, n[2] = 0.0;
    axis[0] = 0.0, axis[1] = 0.0, axis[2] = 1.0;
  } else {  // a general direction in 3D
    n[0] = 2.0 / 3.0, n[1] = 1.0 / 3.0, n[2] = 2.0 / 3.0;
    const double z[3] = {0.0, 0.0, 1.0};
    axis[0] = n[1] * z[2] - n[2] * z[1];
    axis[1] = n[2] * z[0] - n[0] * z[2];
    axis[2] = n[0] * z[1] - n[1] * z[0];
    const double m = norm3(axis);
    for (int k = 0; k < 3; ++k) axis[k] /= m;
  }
}

template <int DIM>
void tension_pull() {
  // the elastoplastic section alone: at a D_ep break its tensile force is ~ eps of its
  // peak (Eq. 18); the arms, undamaged by D_ep, would carry tension through the break
  const VepdParams p = vt::ep_only();
  const double dt = 1e-6, v = 1e-3;
  double n[3], axis[3];
  frame(DIM, n, axis);
  Rig<DIM> r(p, dt, n, 2e-3);
  for (int k = 0; k < DIM; ++k) r.a.v[k] = v * n[k];
  const long kb = r.run_to_break(400000);
  ASSERT_GT(kb, 0);
  expect_continuous(r.s[kb - 1], r.s[kb], r.peak_fn, true, "pull");
  EXPECT_EQ(r.s[kb].fn, 0.0);
}

template <int DIM>
void tension_at_overlap() {
  // pushed in by 60 um, held while the first arm relaxes, then pulled back by 45 um: the
  // arms pull (tension) while the disks are still 15 um closer than the bonding distance,
  // until D_ve breaks the bond (sigma_max_n lowered and T raised so that it does within the
  // pull).  The linear law from r_ref would push with k_n * 15 um the step it breaks; it
  // must start at zero (it cannot pull).  The bond's own remaining tension is not ~eps of
  // its peak here: Eq. 11 holds the damaged VE stress near sigma_max while D_ve -> 1, so a
  // tensile break drops that (docs/vepd-core.md, "Break").
  VepdParams p = vt::table2_mm();
  p.sigma_max_n = 400.0;
  p.T = 2e3;
  const double dt = 1e-6, v = 0.05;
  double n[3], axis[3];
  frame(DIM, n, axis);
  Rig<DIM> r(p, dt, n, 2e-3);
  auto set_v = [&](double s) { for (int k = 0; k < DIM; ++k) r.a.v[k] = s * n[k]; };
  set_v(-v);
  for (int k = 0; k < 1200; ++k) r.step();  // 60 um in
  set_v(0.0);
  for (int k = 0; k < 40000; ++k) r.step();  // held 40 ms
  set_v(v);
  long kb = -1;
  for (int k = 0; k < 900 && kb < 0; ++k)
    if (r.step().just_broken) kb = (long) r.s.size() - 1;
  ASSERT_GT(kb, 0) << "no break during the pull-back";
  const double gap_to_ref = 2e-3 - norm3(r.a.x);  // r_ref - r
  EXPECT_GT(gap_to_ref, 1e-6) << "the break should happen closer than the bonding distance";
  const Sample &before = r.s[kb - 1], &after = r.s[kb];
  EXPECT_TRUE(before.bonded);
  EXPECT_LT(before.fn, 0.0) << "the bond should pull at the break";
  EXPECT_EQ(after.fn, 0.0);  // not k_n (r_ref - r)
  EXPECT_EQ(after.fs, 0.0);
  // and it touches again (pushes) only once the disks come closer than where it broke
  set_v(-v);
  r.step();
  EXPECT_GT(r.s.back().fn, 0.0);
  EXPECT_LT(r.s.back().fn, 1.01 * Contact(Contact::PAIR, DIM, 0, kLin, &p, dt).linear().stiffness(2e-3, DIM == 2 ? 2e-3 : kPi * 1e-6).kn * v * dt);
}

template <int DIM>
void compression_shear() {
  // the -118 N -> -3200 N case of issue 17: AC10 mastic pushed in by 20 um at 1 cm/s,
  // then j spun at 20 rad/s until the bond breaks (its force relaxed to about 118 N)
  const VepdParams p = vt::table2_mm();
  const double dt = 1e-6, v = 1e-2, spin = 20.0;
  double n[3], axis[3];
  frame(DIM, n, axis);
  Rig<DIM> r(p, dt, n, 2e-3);
  for (int k = 0; k < DIM; ++k) r.a.v[k] = -v * n[k];
  for (int k = 0; k < 2000; ++k) r.step();
  for (int k = 0; k < 3; ++k) r.a.v[k] = 0.0, r.b.w[k] = spin * axis[k];
  const long kb = r.run_to_break(400000);
  ASSERT_GT(kb, 0);
  expect_continuous(r.s[kb - 1], r.s[kb], r.peak_fn, false, "compression-shear");
  // the spring then loads on from the bond's shear force towards mu F_n
  r.step();
  EXPECT_GT(r.s[kb + 1].fs, r.s[kb].fs);
}

template <int DIM>
void shear_spin() {
  // spun at the bonding distance: the dilatancy (psi = 10 deg) makes the bond compressive
  const VepdParams p = vt::table2_mm();
  const double dt = 1e-6, spin = 20.0;
  double n[3], axis[3];
  frame(DIM, n, axis);
  Rig<DIM> r(p, dt, n, 2e-3);
  for (int k = 0; k < 3; ++k) r.a.w[k] = -spin * axis[k];
  const long kb = r.run_to_break(400000);
  ASSERT_GT(kb, 0);
  const Sample& before = r.s[kb - 1];
  ASSERT_GT(before.fn, 0.0) << "the dilatant bond should be compressive at the break";
  expect_continuous(before, r.s[kb], r.peak_fn, false, "shear");
}

TEST(ContactBreak, TensionPull2D) { tension_pull<2>(); }
TEST(ContactBreak, TensionPull3D) { tension_pull<3>(); }
TEST(ContactBreak, TensionAtAnOverlap2D) { tension_at_overlap<2>(); }
TEST(ContactBreak, TensionAtAnOverlap3D) { tension_at_overlap<3>(); }
TEST(ContactBreak, CompressionShear2D) { compression_shear<2>(); }
TEST(ContactBreak, CompressionShear3D) { compression_shear<3>(); }
TEST(ContactBreak, ShearSpin2D) { shear_spin<2>(); }
TEST(ContactBreak, ShearSpin3D) { shear_spin<3>(); }

}  // namespace
