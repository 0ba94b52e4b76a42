// Force-style regression tests of pair gran/vepd and fix wheel/track, shaped like
// LAMMPS's unittest/force-styles: small bonded packings of aggregate and mastic disks
// (2D) and spheres (3D) whose bonds the initial motion carries past the VE-damage
// threshold, into plastic flow and to breakage; the forces and torques per atom at the
// set-up (run 0) and after N steps are compared with references stored in
// tests/lammps/force-styles/<case>.yaml, with newton on and off, after write_restart /
// read_restart in a new LAMMPS instance, and against pair->single().
//
//   test_force_styles [gtest options] [--regenerate]   (--regenerate: write the references)

#include "asphalt_styles.h"

#include "atom.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"
#include "update.h"
#include "variable.h"

#include "pair_gran_vepd.h"

#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

bool regenerate = false;
const int NSTEPS = 100;

// ---- the reference files: a small YAML subset (scalars and literal blocks) ----

struct Reference {
  std::map<std::string, std::string> scalars;
  std::map<std::string, std::vector<std::vector<double>>> tables;
};

Reference read_yaml(const std::string &path)
{
  Reference r;
  std::ifstream in(path);
  std::string line, block;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line == "---" || line == "...") continue;
    if (line[0] == ' ' && !block.empty()) {
      std::istringstream ss(line);
      std::vector<double> row;
      for (double v; ss >> v;) row.push_back(v);
      r.tables[block].push_back(row);
      continue;
    }
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, colon), value = line.substr(colon + 1);
    block = value.find('|') != std::string::npos ? key : "";
    if (block.empty()) r.scalars[key] = value.substr(value.find_first_not_of(' '));
  }
  return r;
}

void write_yaml(const std::string &path, const std::string &name, double epsilon,
                const std::map<std::string, std::vector<std::vector<double>>> &tables)
{
  FILE *fp = fopen(path.c_str(), "w");
  ASSERT_NE(fp, nullptr) << path;
  fprintf(fp, "---\n# force-style reference of %s: per atom tag fx fy fz tx ty tz (SI)\n", name.c_str());
  fprintf(fp, "# written by test_force_styles --regenerate; check with ctest -L force-style\n");
  fprintf(fp, "case: %s\nsteps: %d\nepsilon: %g\n", name.c_str(), NSTEPS, epsilon);
  for (const auto &t : tables) {
    fprintf(fp, "%s: |\n", t.first.c_str());
    for (const auto &row : t.second) {
      fprintf(fp, " ");
      for (double v : row) fprintf(fp, " %.17g", v);
      fprintf(fp, "\n");
    }
  }
  fprintf(fp, "...\n");
  fclose(fp);
}

// ---- the packings ----

struct Case {
  std::string name;
  int dim;
  bool rig = false;    // + fix wheel/track (confined: plate, walls, wheel; the pair's wall laws)
};

class ForceStyle : public ::testing::TestWithParam<Case> {
 protected:
  void TearDown() override { delete lmp; }
  void cmd(const std::string &s) { lmp->input->one(s); }
  void create()
  {
    delete lmp;
    std::vector<const char *> args = {"test", "-log", "none", "-screen", "none", "-nocite"};
    lmp = new LAMMPS(args.size(), const_cast<char **>(args.data()), MPI_COMM_WORLD);
    asphalt_dem::register_styles(lmp);
  }
  // The packing: a hexagonal patch (2D, 9 disks) or a cubic block (3D, 12 spheres) at
  // 2.15 mm spacing, aggregates (d = 2.2 mm) and mastic (d = 2.1 mm); every
  // aggregate-mastic and mastic-mastic neighbour is bonded, aggregate-aggregate
  // neighbours overlap (the linear law: forces at the set-up already).
  void setup_packing(int dim, bool newton)
  {
    create();
    cmd("units si");
    cmd(fmt::format("dimension {}", dim));
    cmd(dim == 2 ? "boundary f f p" : "boundary f f f");
    cmd("atom_style sphere");
    cmd("atom_modify map array sort 0 0.0");
    cmd(newton ? "newton on" : "newton off");
    cmd("comm_modify vel yes");
    cmd("region box block -0.004 0.01 -0.004 0.01 " + std::string(dim == 2 ? "-0.001 0.001" : "-0.004 0.01"));
    cmd("create_box 2 box");
    const double s = 0.00215, h = s * std::sqrt(3.0) / 2;
    int n = 0;
    if (dim == 2) {
      for (int row = 0; row < 3; row++)
        for (int col = 0; col < 3; col++)
          cmd(fmt::format("create_atoms {} single {:.17g} {:.17g} 0.0", (n++ % 4 == 0) ? 1 : 2,
                          (col + 0.5 * (row % 2)) * s, row * h));
    } else {
      for (int k = 0; k < 2; k++)
        for (int j = 0; j < 2; j++)
          for (int i = 0; i < 3; i++)
            cmd(fmt::format("create_atoms {} single {:.17g} {:.17g} {:.17g}", (n++ % 5 < 2) ? 1 : 2, i * s,
                            j * s, k * s));
    }
    cmd("set type 1 diameter 0.0022");
    cmd("set type 2 diameter 0.0021");
    cmd(dim == 2 ? "set group all density/disc 2650" : "set group all density 2650");
    pair_commands();
    cmd("neighbor 0.0005 bin");
    cmd("neigh_modify every 1 delay 0");
    // the initial motion: translations and spins that stretch, shear and roll the bonds
    const double v = dim == 2 ? 0.2 : 0.6;
    cmd(fmt::format("variable vx atom {}*sin(1.7*id)", v));
    cmd(fmt::format("variable vy atom {}*cos(2.3*id)", v));
    cmd(fmt::format("variable vz atom {}*sin(3.1*id)", v));
    cmd(dim == 2 ? "velocity all set v_vx v_vy NULL" : "velocity all set v_vx v_vy v_vz");
    for (int i = 0; i < lmp->atom->nlocal; i++) {
      const double t = (double) lmp->atom->tag[i];
      lmp->atom->omega[i][2] = 100.0 * std::sin(0.9 * t);
      if (dim == 3) lmp->atom->omega[i][0] = 80.0 * std::cos(1.1 * t);
    }
    integrator(dim);
    rig();
  }
  // the rig takes the parameter file, the materials and the thickness from the pair; in 3D
  // the rolling wheel, a free one, on a fast stroke (it moves along z within the run)
  void rig()
  {
    if (!GetParam().rig) return;
    if (GetParam().dim == 2)
      cmd("fix rig all wheel/track mode confined wheel/width 0.002 load 50 ramp 0 servo 0.2 1.0");
    else
      cmd("fix rig all wheel/track mode confined wheel/width 0.002 wheel/radius 0.01 travel 0.002 "
          "passes/min 120000 load 0.5 ramp 0 servo 0.2 1.0 wheel/spin free wheel/inertia 1e-7");
    cmd("fix_modify rig energy no");
  }
  std::vector<double> rig_outputs()
  {
    if (!GetParam().rig) return {0.0};
    std::vector<std::string> names = {"wheel_force", "plate_force", "wall_left", "wall_right", "wheel_y",
                                      "wheel_contacts"};
    if (GetParam().dim == 3)
      for (const char *n : {"wheel_z", "wheel_omega", "wheel_torque", "patch_area", "end_lo", "end_hi"})
        names.push_back(n);
    std::vector<double> out;
    for (const std::string &name : names)
      out.push_back(lmp->input->variable->compute_equal(lmp->input->variable->find(
          const_cast<char *>(("rig_" + name).c_str()))));
    return out;
  }
  // after read_restart the pair style and its settings come from the file (and its
  // bonds' state: a new pair_style would bond the packing again): pair_coeff only
  void pair_commands(bool style = true)
  {
    if (style) cmd("pair_style gran/vepd break/distance 1e-5 dt/check warn softening/check none");
    cmd("pair_coeff * * " POTENTIALS_DIR "/AC10.vepd aggregate mastic");
  }
  void integrator(int dim)
  {
    cmd(dim == 2 ? "fix integ all nve/sphere disc" : "fix integ all nve/sphere");
    if (dim == 2) cmd("fix e2d all enforce2d");
    cmd("compute b all vepd/bonds");
    cmd("thermo_style custom step c_b[16] c_b[17] c_b[18] c_b[19]");
    cmd("timestep 1e-6");
  }
  // per atom, sorted by tag: tag fx fy fz tx ty tz
  std::vector<std::vector<double>> forces() const
  {
    const Atom *a = lmp->atom;
    std::vector<std::vector<double>> out(a->natoms);
    for (int i = 0; i < a->nlocal; i++)
      out[a->tag[i] - 1] = {(double) a->tag[i], a->f[i][0], a->f[i][1], a->f[i][2],
                            a->torque[i][0], a->torque[i][1], a->torque[i][2]};
    return out;
  }
  std::vector<double> bond_counts()
  {
    auto *p = PairGranVepd::find(lmp);
    const std::vector<double> c = p->global_counts();
    const int t = PairGranVepd::NCOUNT * p->ncategories();
    return {c[t + PairGranVepd::INTACT], c[t + PairGranVepd::BROKEN], c[t + PairGranVepd::DAMAGED_VE],
            c[t + PairGranVepd::DAMAGED_EP]};
  }
  std::string ref_path() const { return std::string(FORCE_STYLE_DIR) + "/" + GetParam().name + ".yaml"; }
  void compare(const std::vector<std::vector<double>> &got, const std::vector<std::vector<double>> &want,
               double eps, const std::string &what)
  {
    ASSERT_EQ(got.size(), want.size()) << what;
    double scale = 0.0;
    for (const auto &row : want)
      for (int k = 1; k < 7; k++) scale = std::max(scale, std::fabs(row[k]));
    ASSERT_GT(scale, 0.0) << what << ": the reference has no force at all";
    for (size_t i = 0; i < got.size(); i++)
      for (int k = 1; k < 7; k++)
        EXPECT_NEAR(got[i][k], want[i][k], eps * scale) << what << ": atom " << i + 1 << " column " << k;
  }
  void compare_row(const std::vector<double> &got, const std::vector<double> &want, double eps,
                   const std::string &what)
  {
    ASSERT_EQ(got.size(), want.size()) << what;
    for (size_t k = 0; k < got.size(); k++)
      EXPECT_NEAR(got[k], want[k], eps * std::max(1.0, std::fabs(want[k]))) << what << ": value " << k;
  }
  LAMMPS *lmp = nullptr;
};

// newton on and off give the reference's forces and torques, at the set-up and after N
// steps; the run covers every state of the law (damaged, plastic, broken).
TEST_P(ForceStyle, NewtonOnAndOff)
{
  const Case &c = GetParam();
  std::map<std::string, std::vector<std::vector<double>>> got[2];
  for (int newton = 1; newton >= 0; newton--) {
    setup_packing(c.dim, newton);
    cmd("run 0 post no");
    got[newton]["init_forces"] = forces();
    cmd(fmt::format("run {} post no", NSTEPS));
    got[newton]["run_forces"] = forces();
    const std::vector<double> b = bond_counts();
    got[newton]["run_bonds"] = {b};
    got[newton]["run_rig"] = {rig_outputs()};
    EXPECT_GE(b[1], 1.0) << "newton " << newton << ": a bond breaks";
    EXPECT_GE(b[2], 1.0) << "newton " << newton << ": a bond is past the VE-damage threshold";
    EXPECT_GE(b[3], 1.0) << "newton " << newton << ": a bond is plastic (EP damage)";
    EXPECT_GE(b[0], 1.0) << "newton " << newton << ": bonds stay intact";
  }
  const double eps = 1e-11;
  if (regenerate) write_yaml(ref_path(), c.name, eps, got[1]);
  const Reference ref = read_yaml(ref_path());
  ASSERT_FALSE(ref.tables.empty()) << "no reference " << ref_path() << " (run with --regenerate)";
  const double e = std::stod(ref.scalars.at("epsilon"));
  for (int newton = 1; newton >= 0; newton--) {
    const std::string tag = newton ? "newton on" : "newton off";
    compare(got[newton]["init_forces"], ref.tables.at("init_forces"), e, tag + ", init");
    compare(got[newton]["run_forces"], ref.tables.at("run_forces"), e, tag + ", run");
    EXPECT_EQ(got[newton]["run_bonds"][0], ref.tables.at("run_bonds")[0]) << tag << ": bond counts";
    compare_row(got[newton]["run_rig"][0], ref.tables.at("run_rig")[0], e, tag + ", rig outputs");
  }
}

// run N/2, write_restart, a new LAMMPS reads it, run N/2: the reference after N steps.
TEST_P(ForceStyle, Restart)
{
  const Case &c = GetParam();
  const std::string file = "/tmp/asphalt-force-style-" + c.name + "-" + std::to_string(getpid()) + ".restart";
  setup_packing(c.dim, true);
  cmd(fmt::format("run {} post no", NSTEPS / 2));
  cmd("write_restart " + file);
  create();
  cmd("read_restart " + file);
  std::remove(file.c_str());
  pair_commands(false);
  cmd("neighbor 0.0005 bin");
  cmd("neigh_modify every 1 delay 0");
  integrator(c.dim);
  rig();
  cmd(fmt::format("run {} post no", NSTEPS - NSTEPS / 2));
  const Reference ref = read_yaml(ref_path());
  ASSERT_FALSE(ref.tables.empty()) << "no reference " << ref_path();
  compare(forces(), ref.tables.at("run_forces"), 1e-9, "after read_restart");
  EXPECT_EQ(bond_counts(), ref.tables.at("run_bonds")[0]) << "bond counts after read_restart";
  compare_row(rig_outputs(), ref.tables.at("run_rig")[0], 1e-9, "rig outputs after read_restart");
}

// pair->single() of every neighbour pair adds up to the forces of the last evaluation
// (no other force acts: the packings without the rig): fforce del + shear on i, and
// the opposite on j.
class PairSingle : public ForceStyle {};
TEST_P(PairSingle, AddsUpToTheForces)
{
  const Case &c = GetParam();
  setup_packing(c.dim, true);
  cmd(fmt::format("run {} post no", NSTEPS));
  Pair *pair = lmp->force->pair;
  const Atom *a = lmp->atom;
  const NeighList *list = PairGranVepd::find(lmp)->neighbor_list();
  std::vector<std::vector<double>> sum(a->nlocal, std::vector<double>(3, 0.0));
  int acting = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      double del[3];
      for (int k = 0; k < 3; k++) del[k] = a->x[i][k] - a->x[j][k];
      if (c.dim == 2) del[2] = 0.0;
      double fforce = 0.0;
      pair->single(i, j, a->type[i], a->type[j], del[0] * del[0] + del[1] * del[1] + del[2] * del[2], 1.0, 1.0,
                   fforce);
      if (fforce != 0.0 || pair->svector[2] != 0.0) acting++;
      for (int k = 0; k < 3; k++) {
        const double fk = del[k] * fforce + pair->svector[3 + k];
        sum[i][k] += fk;
        if (j < a->nlocal) sum[j][k] -= fk;
      }
    }
  }
  EXPECT_GE(acting, 5) << "contacts act";
  double scale = 0.0;
  for (int i = 0; i < a->nlocal; i++)
    for (int k = 0; k < 3; k++) scale = std::max(scale, std::fabs(a->f[i][k]));
  ASSERT_GT(scale, 0.0);
  for (int i = 0; i < a->nlocal; i++)
    for (int k = 0; k < c.dim; k++)
      EXPECT_NEAR(sum[i][k], a->f[i][k], 1e-9 * scale) << "atom " << a->tag[i] << " component " << k;
}

const auto case_name = [](const ::testing::TestParamInfo<Case> &p) { return p.param.name; };
INSTANTIATE_TEST_SUITE_P(Packings, ForceStyle,
                         ::testing::Values(Case{"bonded_2d", 2}, Case{"bonded_3d", 3}, Case{"rig_2d", 2, true},
                                           Case{"rig_3d", 3, true}),
                         case_name);
INSTANTIATE_TEST_SUITE_P(Packings, PairSingle, ::testing::Values(Case{"bonded_2d", 2}, Case{"bonded_3d", 3}),
                         case_name);

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; i++)
    if (std::string(argv[i]) == "--regenerate") regenerate = true;
  const int rc = RUN_ALL_TESTS();
  MPI_Finalize();
  return rc;
}
