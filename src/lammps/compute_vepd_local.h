/* asphalt-dem: compute vepd/local -- one row per contact of pair_style gran/vepd (bonded
   or touching) for dump local: force chains, tension/compression, damage per bond. */

#ifndef ASPHALT_COMPUTE_VEPD_LOCAL_H
#define ASPHALT_COMPUTE_VEPD_LOCAL_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeVepdLocal : public Compute {
 public:
  ComputeVepdLocal(class LAMMPS *, int, char **);
  ~ComputeVepdLocal() override;
  void init() override;
  void compute_local() override;
  double memory_usage() override;

  enum { NCOL = 10 };

 private:
  class PairGranVepd *pair;
  int bonds_only;
  int nmax;
  double **rows;
  int count(bool fill);
};

}    // namespace LAMMPS_NS

#endif
