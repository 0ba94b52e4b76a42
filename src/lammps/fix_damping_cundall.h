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
  void apply(bool resume);
  template <int DIM, bool RESUME> void damp();
};

}    // namespace LAMMPS_NS

#endif
