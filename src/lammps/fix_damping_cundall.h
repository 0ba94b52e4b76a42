/* asphalt-dem: fix damping/cundall -- local non-viscous damping (seed Eqs. 1-2).
   Same name and syntax as the fix of that name in LAMMPS releases after 2023, so a
   deck runs unchanged on either. */

#ifndef ASPHALT_FIX_DAMPING_CUNDALL_H
#define ASPHALT_FIX_DAMPING_CUNDALL_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixDampingCundall : public Fix {
 public:
  FixDampingCundall(class LAMMPS *, int, char **);
  ~FixDampingCundall() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void post_force_respa(int, int, int) override;
  void min_post_force(int) override;
  double memory_usage() override;

 private:
  double gamma_lin, gamma_ang;    // fractions of |F_k| and |T_k| removed, in [0,1]
  std::vector<double> type_scale;  // per atom type (index 1..ntypes); 1 by default
  std::string scale_var;           // atom-style variable giving a per-atom scale
  int scale_ivar;
  int nmax;                        // allocated length of atom_scale
  double *atom_scale;
  int ilevel_respa;
};

}    // namespace LAMMPS_NS

#endif
