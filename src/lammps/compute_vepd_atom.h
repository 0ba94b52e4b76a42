/* asphalt-dem: compute vepd/atom -- per-atom bond data of pair_style gran/vepd for
   dump custom (OVITO colours particles by damage). */

#ifndef ASPHALT_COMPUTE_VEPD_ATOM_H
#define ASPHALT_COMPUTE_VEPD_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeVepdAtom : public Compute {
 public:
  ComputeVepdAtom(class LAMMPS *, int, char **);
  ~ComputeVepdAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  class PairGranVepd *pair;
  int nmax;
  double **values;
};

}    // namespace LAMMPS_NS

#endif
