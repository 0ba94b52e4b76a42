// fix damping/cundall through the LAMMPS library: the per-component rule of seed
// Eqs. 1-2 for force and torque, every sign case, and an angular trajectory under a
// constant torque (no stock fix of this LAMMPS adds a per-atom torque, so the test
// registers a small one).

#include "asphalt_styles.h"

#include "atom.h"
#include "fix.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

// test/torque Tz: adds a constant torque (0, 0, Tz) to every atom of the group
class FixTestTorque : public Fix {
 public:
  FixTestTorque(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg), tz(std::stod(arg[3])) {}
  int setmask() override { return FixConst::POST_FORCE; }
  void setup(int v) override { post_force(v); }
  void post_force(int) override
  {
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & groupbit) atom->torque[i][2] += tz;
  }
  double tz;
};

Fix *test_torque_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new FixTestTorque(lmp, narg, arg);
}

class DampingTest : public ::testing::Test {
 protected:
  void SetUp() override
  {
    std::vector<const char *> args = {"test", "-log", "none", "-screen", "none", "-nocite"};
    lmp = new LAMMPS(args.size(), const_cast<char **>(args.data()), MPI_COMM_WORLD);
    asphalt_dem::register_styles(lmp);
    (*lmp->modify->fix_map)["test/torque"] = &test_torque_creator;
    cmd("units si");
    cmd("atom_style sphere");
    cmd("atom_modify map array sort 0 0.0");
    cmd("region box block -0.05 0.05 -0.05 0.05 -0.05 0.05");
    cmd("create_box 1 box");
    cmd("create_atoms 1 single 0 0 0");
    cmd("set group all diameter 0.002");
    cmd("set group all density 2650");
    cmd("comm_modify vel yes");
    cmd("neighbor 0.001 nsq");
    cmd("pair_style zero 0.003");
    cmd("pair_coeff * *");
  }
  void TearDown() override { delete lmp; }
  void cmd(const std::string &s) { lmp->input->one(s); }
  Fix *fix(const char *id) { return lmp->modify->fix[lmp->modify->find_fix(id)]; }
  LAMMPS *lmp = nullptr;
};

}    // namespace

// For each sign of F_k v_k (and T_k w_k): damped by (1 - g), by (1 + g), or untouched.
TEST_F(DampingTest, PerComponentRule)
{
  const double gl = 0.05, ga = 0.2;
  cmd("fix d all damping/cundall 0.05 0.2");
  cmd("run 0 post no");
  Fix *d = fix("d");
  const double f0[3] = {1.0, -2.0, 3.0};
  const double v0[3] = {0.5, 0.7, 0.0};    // accelerating, braking, at rest
  for (int k = 0; k < 3; k++) {
    lmp->atom->f[0][k] = f0[k];
    lmp->atom->v[0][k] = v0[k];
    lmp->atom->torque[0][k] = -f0[k];
    lmp->atom->omega[0][k] = -v0[k];
  }
  d->post_force(0);
  const double want[3] = {f0[0] * (1 - gl), f0[1] * (1 + gl), f0[2]};
  const double wantt[3] = {-f0[0] * (1 - ga), -f0[1] * (1 + ga), -f0[2]};
  for (int k = 0; k < 3; k++) {
    EXPECT_DOUBLE_EQ(lmp->atom->f[0][k], want[k]) << "force component " << k;
    EXPECT_DOUBLE_EQ(lmp->atom->torque[0][k], wantt[k]) << "torque component " << k;
  }
  // the damping force always opposes the velocity: |F_d| = g |F|, sign(-v)
  for (int k = 0; k < 2; k++) {
    const double fd = lmp->atom->f[0][k] - f0[k];
    EXPECT_NEAR(std::fabs(fd), gl * std::fabs(f0[k]), 1e-15);
    EXPECT_LT(fd * v0[k], 0.0);
  }
}

// gamma_a = 0 leaves the torque alone
TEST_F(DampingTest, AngularOff)
{
  cmd("fix d all damping/cundall 0.05 0.0");
  cmd("run 0 post no");
  lmp->atom->torque[0][2] = 1.0;
  lmp->atom->omega[0][2] = 1.0;
  fix("d")->post_force(0);
  EXPECT_DOUBLE_EQ(lmp->atom->torque[0][2], 1.0);
}

// Spin-up under a constant torque: w(t) = (1 - g) T t / I + g T dt / (2 I), I = 2/5 m r^2
TEST_F(DampingTest, ConstantTorqueSpinUp)
{
  const double g = 0.05, tz = 1.0e-6, dt = 1.0e-4;
  cmd("fix t all test/torque 1.0e-6");
  cmd("fix nve all nve/sphere");
  cmd("fix d all damping/cundall 0.0 0.05");
  cmd("timestep 1.0e-4");
  cmd("run 500 post no");
  const double m = lmp->atom->rmass[0], r = lmp->atom->radius[0];
  const double inertia = 0.4 * m * r * r;
  const double t = 500 * dt;
  EXPECT_NEAR(lmp->atom->omega[0][2], (1 - g) * tz * t / inertia + g * tz * dt / (2 * inertia),
              1e-12 * tz * t / inertia);
  EXPECT_DOUBLE_EQ(lmp->atom->v[0][0], 0.0);    // gamma_l does not create motion
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  MPI_Finalize();
  return rc;
}
