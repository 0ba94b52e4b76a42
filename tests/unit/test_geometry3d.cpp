// 3D shear-frame rotation, and 2D == 3D for shear along one axis.
#include <gtest/gtest.h>

#include <random>

#include "helpers.h"

using namespace vepd;
using vt::Bond;

namespace {

constexpr double kL = 2.0e-3;

TEST(Rotation, PreservesMagnitudeAndLandsInTheNewPlane) {
  const VepdParams p = vt::table2_mm();
  BondLaw law(p, 3, 1e-4);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> N(0, 1);
  std::vector<double> st(law.state_size());
  for (int trial = 0; trial < 200; ++trial) {
    law.init_bond(st.data(), kL);
    // load a state through the law itself (arms + EP spring carry shear), n0 = z
    const double d[3] = {1e-6 * N(rng), 1e-6 * N(rng), 0.0};
    BondOutput o;
    law.update(st.data(), 1 / kL, 1e-6, d, o);
    std::vector<int> vec = {Layout::ES};
    for (int i = 0; i < law.narms(); ++i) vec.push_back(law.layout().arm(i) + 1);
    std::vector<double> mag;
    for (int off : vec) mag.push_back(std::sqrt(st[off] * st[off] + st[off + 1] * st[off + 1] + st[off + 2] * st[off + 2]));
    double n[3] = {0.2 * N(rng), 0.2 * N(rng), 1.0};
    const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& c : n) c /= nn;
    const std::vector<double> before = st;
    law.rotate_shear(st.data(), n);
    for (std::size_t v = 0; v < vec.size(); ++v) {
      const double* x = st.data() + vec[v];
      EXPECT_NEAR(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), mag[v], 1e-14 * mag[v]);
      EXPECT_NEAR(x[0] * n[0] + x[1] * n[1] + x[2] * n[2], 0.0, 1e-14 * mag[v]);
      // direction: the rotated vector is the normalised projection of the old one
      const double* y = before.data() + vec[v];
      const double d0 = y[0] * n[0] + y[1] * n[1] + y[2] * n[2];
      double pr[3] = {y[0] - d0 * n[0], y[1] - d0 * n[1], y[2] - d0 * n[2]};
      const double pm = std::sqrt(pr[0] * pr[0] + pr[1] * pr[1] + pr[2] * pr[2]);
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(x[j], pr[j] * mag[v] / pm, 1e-13 * mag[v]);
    }
    // scalar slots untouched
    for (int s : {Layout::UN, Layout::EN, Layout::XI, Layout::YEP}) EXPECT_EQ(st[s], before[s]);
  }
}

TEST(Rotation, NoOpIn2DAndForBrokenBonds) {
  const VepdParams p = vt::table2_mm();
  BondLaw law3(p, 3, 1e-4);
  std::vector<double> st(law3.state_size(), 0.0);
  law3.init_bond(st.data(), kL);
  st[Layout::ES] = 1.0;
  st[Layout::FLAG] = 2.0;
  const double n[3] = {1, 0, 0};
  law3.rotate_shear(st.data(), n);
  EXPECT_EQ(st[Layout::ES], 1.0);
}

// 2D (scalar shear along t) and 3D (shear vector along x, n = z) must agree for
// the whole VEPD law, including plasticity, dilatancy, both damages and breakage.
TEST(Dimensions, TwoDAndThreeDAgreeForShearAlongOneAxis) {
  VepdParams p = vt::table2_mm();
  p.T = 50.0;  // make VE damage visible within the path
  Bond b2(p, 2, 1e-3, kL), b3(p, 3, 1e-3, kL);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  int plastic = 0;
  for (int i = 0; i < 3000; ++i) {
    const double dn = 2e-7 * U(rng) + 2e-8, ds = 4e-7 * U(rng) + 5e-8;
    const BondOutput o2 = b2.step(dn, ds), o3 = b3.step(dn, ds, 0.0, 0.0);
    ASSERT_EQ(o2.broken, o3.broken);
    if (o2.broken) break;
    plastic += o2.plastic;
    const double sc = std::fabs(o2.sig_n) + std::fabs(o2.sig_s[0]) + 1e-30;
    EXPECT_NEAR(o2.sig_n, o3.sig_n, 1e-13 * sc);
    EXPECT_NEAR(o2.sig_s[0], o3.sig_s[0], 1e-13 * sc);
    EXPECT_EQ(o3.sig_s[1], 0.0);
    EXPECT_EQ(o3.sig_s[2], 0.0);
    EXPECT_EQ(o2.d_ep, o3.d_ep);
    EXPECT_EQ(o2.d_ve, o3.d_ve);
    EXPECT_EQ(o2.ep_iterations, o3.ep_iterations);
  }
  EXPECT_GT(plastic, 100);
  EXPECT_GT(BondLaw::D_ep(b2.st.data()), 0.1);
  EXPECT_GT(b2.law.D_ve(b2.st.data()), 0.0);
}

// A rigid rotation of a loaded 3D bond about the contact point (n and the stored
// shear rotate together) leaves the stresses' magnitudes unchanged.
TEST(Dimensions, RigidRotationOfTheFrameIsObjective) {
  const VepdParams p = vt::table2_mm();
  Bond b(p, 3, 1e-4, kL);
  b.step(2e-6, 3e-6, 1e-6, 0.0);
  const BondOutput o0 = b.step(0.0, 0.0, 0.0, 0.0);
  const double s0 = std::hypot(o0.sig_s[0], o0.sig_s[1]);
  // rotate the frame by small steps about the y axis to 30 degrees
  double th = 0.0;
  BondOutput o;
  for (int i = 0; i < 300; ++i) {
    th += vt::deg(0.1);
    const double n[3] = {std::sin(th), 0.0, std::cos(th)};
    b.law.rotate_shear(b.st.data(), n);
    o = b.step(0.0, 0.0, 0.0, 0.0);
  }
  // same relaxation as without rotation
  Bond c(p, 3, 1e-4, kL);
  c.step(2e-6, 3e-6, 1e-6, 0.0);
  BondOutput oc = c.step(0.0, 0.0, 0.0, 0.0);
  for (int i = 0; i < 300; ++i) oc = c.step(0.0, 0.0, 0.0, 0.0);
  const double sr = std::sqrt(o.sig_s[0] * o.sig_s[0] + o.sig_s[1] * o.sig_s[1] + o.sig_s[2] * o.sig_s[2]);
  EXPECT_NEAR(sr, std::hypot(oc.sig_s[0], oc.sig_s[1]), 1e-12 * s0);
  EXPECT_NEAR(o.sig_n, oc.sig_n, 1e-12 * std::fabs(oc.sig_n));
  EXPECT_NEAR(o.sig_s[0] * std::sin(th) + o.sig_s[2] * std::cos(th), 0.0, 1e-12 * s0);
}

}  // namespace
