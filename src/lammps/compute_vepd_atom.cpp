/* asphalt-dem: compute vepd/atom (docs/commands/compute_vepd_atom.md).  Columns:
   1 intact bonds, 2 bonds broken so far, 3 largest D_ve, 4 largest D_ep among the
   atom's intact bonds (last force evaluation). */

#include "compute_vepd_atom.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair.h"
#include "pair_gran_vepd.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeVepdAtom::ComputeVepdAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), nmax(0), values(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal compute vepd/atom command: it takes no arguments");
  pair = PairGranVepd::find(lmp);
  if (!pair) error->all(FLERR, "Compute vepd/atom needs pair_style gran/vepd defined first");
  pair->request_peratom();
  peratom_flag = 1;
  size_peratom_cols = PairGranVepd::NATOM;
  peatomflag = 1;    // see compute vepd/bonds: tallied only on the steps that ask for them
  timeflag = 1;
}

ComputeVepdAtom::~ComputeVepdAtom()
{
  memory->destroy(values);
}

void ComputeVepdAtom::init()
{
  pair = PairGranVepd::find(lmp);
  if (!pair) error->all(FLERR, "Compute vepd/atom needs pair_style gran/vepd");
  pair->request_peratom();
}

void ComputeVepdAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (pair->counted() != update->ntimestep)
    error->all(FLERR, "Compute vepd/atom: pair gran/vepd did not tally the bonds on step {} (it tallies them "
               "only on the steps that dumps, thermo output, fix ave/time or fix print ask for): read the "
               "compute through one of them on that step",
               update->ntimestep);
  if (atom->nmax > nmax) {
    memory->destroy(values);
    nmax = atom->nmax;
    memory->create(values, nmax, size_peratom_cols, "vepd/atom:values");
    array_atom = values;
  }
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < size_peratom_cols; k++)
      values[i][k] = (mask[i] & groupbit) ? pair->atom_value(i, k) : 0.0;
}

double ComputeVepdAtom::memory_usage()
{
  return (double) nmax * size_peratom_cols * sizeof(double);
}
