/* asphalt-dem: fix damping/cundall -- local non-viscous damping (seed Eqs. 1-2).
   Same name and syntax as the fix of that name in LAMMPS releases after 2023, so a
   deck runs unchanged on either. */

#ifndef ASPHALT_FIX_DAMPING_CUNDALL_H
#define ASPHALT_FIX_DAMPING_CUNDALL_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixDampingCundallAsphalt : public Fix {
 public:
  FixDampingCundallAsphalt(class LAMMPS *, int, char **);
  ~FixDampingCundallAsphalt() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;
  void min_setup(int) override;
  void post_force(int) override;
  void post_force_respa(int, int, int) override;
  void min_post_force(int) override;
  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

 private:
  double gamma_lin, gamma_ang;    // fractions of |F_k| and |T_k| removed, in [0,1]
  std::vector<double> type_scale;  // per atom type (index 1..ntypes); 1 by default
  std::string scale_var;           // atom-style variable giving a per-atom scale
  int scale_ivar;
  int nmax;                        // allocated length of atom_scale
  double *atom_scale;
  int ilevel_respa;
  static constexpr int NSIGN = 6;  // sign of F_k v_k (k = x, y, z), then of T_k omega_k
  double **signs;                  // per atom, as used at the last step (see setup())
  // `integrate sphere|disc [gravity G X Y Z]`: the fix also integrates the atoms as fix
  // nve/sphere [disc] does and adds the weight as fix gravity does, in the walks of the
  // step's two half-kicks (issue 18: one walk instead of four); 2D: enforce2d's zeros too
  int integrate;                   // 0: damping only (post_force); 1: sphere; 2: disc
  double inertia;                  // 0.4 (sphere) or 0.5 (disc) of m r^2
  bool gravity;
  double gmag, gdir[3], gacc[3];   // fix gravity's magnitude, direction, acceleration
  double dtv, dtf;
  void apply(bool resume);
  void apply_scale_variable();
  template <int DIM, bool RESUME> void damp();
  template <int DIM, bool GRAVITY> void damp_and_kick();
  template <int DIM, bool RESUME>
  void damp_atom(int i, double *f, const double *v, double *t, const double *w, const int *type, bool angular);
  void half_kick(double *v, const double *f, double *w, const double *t, double m, double r) const;
  void add_weight_atom(double *f, double m) const;
  static void zero_plane_atom(double *v, double *f, double *w, double *t);
  void add_weight();
  void zero_plane();
};

}    // namespace LAMMPS_NS

#endif
