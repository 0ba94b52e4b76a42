/* asphalt-dem: compute vepd/bonds -- bond counts of pair_style gran/vepd per contact
   category, as a global vector for thermo, fix ave/time and fix print. */

#ifndef ASPHALT_COMPUTE_VEPD_BONDS_H
#define ASPHALT_COMPUTE_VEPD_BONDS_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeVepdBonds : public Compute {
 public:
  ComputeVepdBonds(class LAMMPS *, int, char **);
  ~ComputeVepdBonds() override;
  void init() override;
  void compute_vector() override;

 private:
  int expected_size() const;
  class PairGranVepd *pair;
};

}    // namespace LAMMPS_NS

#endif
