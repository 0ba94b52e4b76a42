/* asphalt-dem: compute vepd/bonds.  See docs/commands/compute_vepd_bonds.md. */

#include "compute_vepd_bonds.h"

#include "error.h"
#include "force.h"
#include "pair.h"
#include "pair_gran_vepd.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeVepdBonds::ComputeVepdBonds(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal compute vepd/bonds command: it takes no arguments");
  pair = PairGranVepd::find(lmp);
  if (!pair)
    error->all(FLERR, "Compute vepd/bonds needs pair_style gran/vepd with its pair_coeff defined first");
  vector_flag = 1;
  extvector = 0;
  // an energy compute for the integrator: the pair counts the bonds only on the steps
  // that invoke one (thermo, fix ave/time, fix print, dumps schedule them)
  peflag = 1;
  timeflag = 1;
  size_vector = expected_size();
  vector = new double[size_vector];
  for (int k = 0; k < size_vector; k++) vector[k] = 0.0;
}

ComputeVepdBonds::~ComputeVepdBonds()
{
  delete[] vector;
}

void ComputeVepdBonds::init()
{
  pair = PairGranVepd::find(lmp);
  if (!pair) error->all(FLERR, "Compute vepd/bonds needs pair_style gran/vepd");
  if (expected_size() != size_vector)
    error->all(FLERR, "Compute vepd/bonds: the contact categories changed; define the compute again");
}

// The counts are those of the last force evaluation.
void ComputeVepdBonds::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (pair->counted() != update->ntimestep)
    error->all(FLERR, "Compute vepd/bonds: pair gran/vepd did not count the bonds on step {} (it counts them "
               "only on the steps that thermo output, dumps, fix ave/time or fix print ask for): read the "
               "compute through one of them on that step",
               update->ntimestep);
  const std::vector<double> c = pair->global_counts();
  const std::vector<double> s = pair->global_stats();
  const int nc = (int) c.size();
  for (int k = 0; k < nc; k++) vector[k] = c[k];
  for (int k = 0; k < PairGranVepd::NSTATS; k++) vector[nc + k] = s[k];
  const std::vector<double> st = pair->global_state();
  for (int k = 0; k < (int) st.size(); k++) vector[nc + PairGranVepd::NSTATS + k] = st[k];
}

// the counts, the numerics, then the damage means and touching pairs (appended later:
// the earlier indices keep their meaning)
int ComputeVepdBonds::expected_size() const
{
  return (PairGranVepd::NCOUNT + PairGranVepd::NSTATE) * (pair->ncategories() + 1) + PairGranVepd::NSTATS;
}
