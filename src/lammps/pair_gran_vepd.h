/* asphalt-dem: pair_style gran/vepd -- bonded granular contacts of asphalt concrete.
   A thin adapter: the physics is the LAMMPS-free core in src/vepd (seed Eqs. 7-23);
   this class owns the neighbour list, the per-pair history (fix neigh/history), the
   bond bookkeeping and the outputs.  See docs/commands/pair_gran_vepd.md. */

#ifndef ASPHALT_PAIR_GRAN_VEPD_H
#define ASPHALT_PAIR_GRAN_VEPD_H

#include "lmp_compat.h"
#include "pair.h"

#include "vepd/bond_list.h"
#include "vepd/contact.h"
#include "vepd/param_file.h"

#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairGranVepd : public Pair {
 public:
  PairGranVepd(class LAMMPS *);
  ~PairGranVepd() override;

  void compute(int, int) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void reset_dt() override;
  void transfer_history(ASPHALT_TRANSFER_HISTORY_ARGS) override;
  void *extract(const char *, int &) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // ---- for the computes (compute vepd/bonds, vepd/atom, vepd/local)
  static PairGranVepd *find(class LAMMPS *);    // the active gran/vepd, or nullptr
  // settings other styles must agree with (fix wheel/track)
  double thickness_2d() const { return thickness; }
  const std::string &parameter_file() const { return param_path; }
  const std::vector<std::string> &type_materials() const { return type_material; }
  // one vepd::Contact (PAIR kind) per unordered material pair used by the type map
  int ncategories() const { return (int) categories.size(); }
  const std::string &category_name(int c) const { return category_names[c]; }
  const vepd::Contact &category(int c) const { return categories[c]; }
  // the parsed parameter file (fix wheel/track takes its wall laws from it)
  const vepd::ParameterSet *parameter_set() const { return params.get(); }
  // counts per category, global (summed over ranks on demand)
  enum { INTACT = 0, BROKEN, DAMAGED_VE, DAMAGED_EP, CREATED, NCOUNT };
  std::vector<double> global_counts();    // NCOUNT values per category, then the totals
  // per category, then over all: the mean D_ve and D_ep of the intact bonds, and the
  // touching pairs that are not intact bonds (the seed's aggregate lock-up, section 4.3)
  enum { MEAN_DVE = 0, MEAN_DEP, TOUCHING, NSTATE };
  std::vector<double> global_state();
  // numerics, summed over ranks since the start: bond updates, EP returns, EP
  // iterations, extra substeps, non-converged returns, VE-damage solves
  enum { NSTATS = 6 };
  std::vector<double> global_stats();
  // per atom (local atoms, last force evaluation): intact bonds, bonds broken so far,
  // largest D_ve and D_ep among its intact bonds
  enum { A_INTACT = 0, A_BROKEN, A_DVE, A_DEP, NATOM };
  double atom_value(int i, int which) const;
  // compute vepd/atom: tally intact bonds and largest damages per atom from now on
  void request_peratom()
  {
    peratom_on = 1;
  }
  // one contact, from the stored state (for compute vepd/local)
  struct ContactInfo {
    int category = 0, bonded = 0;
    double n[3] = {0.0, 0.0, 0.0};
    double fn = 0.0;                  // normal force on i along n: > 0 compression, < 0 tension
    double fs[3] = {0.0, 0.0, 0.0};   // shear force on i
    double fs_mag = 0.0;
    double d_ve = 0.0, d_ep = 0.0;    // damages (intact bonds)
    double up_n = 0.0, kappa_s = 0.0; // plastic normal displacement, accumulated plastic shear
  };
  bool contact_info(int i, int j, const double *hist, ContactInfo &c) const;
  class NeighList *neighbor_list() const { return list; }
  class FixNeighHistory *history_fix() const { return fix_history; }
  int history_size() const { return size_history; }
  double packing_timestep() const { return dt_packing; }    // 0 before the first run
  // the last step whose force evaluation counted the bonds (compute vepd/bonds, vepd/atom)
  bigint counted() const { return counted_step; }
  // the packing's unbonded (linear-law) contact forces at the last run's set-up, normal,
  // per unit thickness in 2D (N/m): the largest (and its atoms), their mean and number
  struct LockedForces {
    double largest = 0.0, mean = 0.0, count = 0.0;
    tagint i = 0, j = 0;
  };
  const LockedForces &locked_forces() const { return locked; }

 protected:
  // settings (pair_style keywords)
  double gap_fraction;      // bond if surface gap <= gap_fraction * R_min
  double thickness;         // 2D out-of-plane thickness t (A_c = 2 R_min t, Eq. 21)
  double break_eps;         // broken when D >= 1 - eps
  double break_distance;    // broken when u_n > this (m); <= 0: none
  int dt_check;             // 0 none, 1 warn, 2 error above the hard bound
  int softening_check;      // 0 none, 1 warn, 2 error: u_c below the yield displacement

  int size_history;          // doubles of history per pair

  // coefficients
  std::string param_path;
  std::unique_ptr<vepd::ParameterSet> params;
  std::vector<std::string> type_material;    // 1..ntypes
  std::vector<vepd::Contact> categories;
  std::vector<std::string> category_names;    // "matA-matB"
  std::vector<std::vector<int>> type2cat;    // [itype][jtype]
  std::vector<double> onerad;                // largest radius per type

  // bonds
  int bonds_created;                 // 1 once the first run made the bonds (restart)
  std::vector<double> created;       // bonds made, per category (restart)
  std::vector<double> intact_now, dve_now, dep_now;    // this rank, last counted step
  std::vector<double> dve_sum, dep_sum, touching_now;  // (the same steps)
  enum { NTALLY = 6 };
  std::vector<double> reduced_tallies() const;         // the six above per category, over the ranks
  vepd::Stats stats;
  double dt_last;

  class FixNeighHistory *fix_history;
  class Fix *fix_broken;       // fix property/atom holding d_vepd_nbroken (restart, migration)
  int index_broken;            // its index in atom->dvector
  int index_tag;               // d_vepd_tag (fix VEPD_TAG): each atom's ID when the pair last set up
  int peratom_on;              // tally intact bonds and damages per atom (compute vepd/atom)
  bool eval_counts = true;     // this evaluation counts the bonds (a step that reads them)
  bigint counted_step = -1;
  bigint survivors_last = -1;  // atoms at the last set-up (follow_renumbering), -1: none yet
  int nmax_tally;
  double **tally;              // [nmax][NATOM] with A_BROKEN = breaks in this step
  int dimension;

  void allocate();
  void build_categories();
  void follow_renumbering();
  void check_timestep();
  void check_periodic_images();
  void check_packing_timestep(bool first);
  void report_packing_timestep(double stable, tagint tag_stable, double unstable, tagint tag_unstable,
                               bool first);
  int rcomm_ksum;              // reverse communication of ksum instead of the tallies
  std::vector<double> ksum;    // per atom: vepd::ParticleStiffness accumulators
  double dt_packing;           // the packing's stability bound at the last run's set-up
  LockedForces locked;         // its unbonded contact forces then
  void reduce_locked_forces(double largest, tagint i, tagint j, double sum, double count);
  void check_softening();
  template <int DIM> void eval(bool history_update, bool create);
  template <int DIM> void eval_fast();
  template <int DIM> void pair_step(int i, int j, double *hist, int &touch, const vepd::Contact *c,
                                    bool history_update);
  template <int DIM> void build_bond_list();
  template <class F> void for_each_pair(F &&f);
  void count_bond_list();
  void count_intact(int i, int j, int cat, double d_ve, double d_ep);
  void count_break(int i, int j);
  void count_touching(int i, int j, int cat);
  void begin_eval();
  void end_eval();
  vepd::BondList bondlist;                      // the intact bonds (eval_fast)
  std::vector<vepd::BondList::Note> notes;      // what its last step reported
  bigint bondlist_ncalls = -1;                  // the neighbour build it was made after
  bool bondlist_dirty = true;                   // made again before the next eval_fast
  void reset_tallies();
  int eval_newton = 0, eval_nlocal = 0;    // this evaluation's settings, for account_bond
  double eval_max_gap = 0.0;               // the widest gap an intact bond may open to
  void account_bond(int i, int j, const vepd::Contact &c, const double *hist,
                    const vepd::ContactGeometry &g, const vepd::BondOutput &bo);
  void bond_gap_error(int i, int j, const vepd::Contact &c, const double *hist,
                      const vepd::ContactGeometry &g);
  // the contact of i and j as the core sees it (false: neither touching nor bonded)
  template <int DIM> bool geometry(const double *hist, int i, int j, const vepd::Contact *&c,
                                   vepd::ContactGeometry &g) const;
};

}    // namespace LAMMPS_NS

#endif
