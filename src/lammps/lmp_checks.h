/* -*- c++ -*- -------------------------------------------------------------------------
   asphalt-dem: checks that several styles share (issue 15, docs/input-checks.md).
------------------------------------------------------------------------------------- */

#ifndef ASPHALT_LMP_CHECKS_H
#define ASPHALT_LMP_CHECKS_H

#include "atom.h"
#include "fix.h"
#include "lammps.h"
#include "modify.h"
#include "utils.h"

#include <mpi.h>
#include <string>

namespace asphalt_dem {

// Collective: the number of atoms in both groups (bits) over all ranks.
inline double shared_atoms(LAMMPS_NS::LAMMPS *lmp, int groupbit_a, int groupbit_b)
{
  const int *mask = lmp->atom->mask;
  double mine = 0.0, all = 0.0;
  for (int i = 0; i < lmp->atom->nlocal; i++)
    if ((mask[i] & groupbit_a) && (mask[i] & groupbit_b)) mine += 1.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, lmp->world);
  return all;
}

// The first other fix (not `self`) whose style matches the regex `style` and that
// acts on atoms of `self`'s group (any atom if `any_atoms`), or nullptr.  Collective.
inline LAMMPS_NS::Fix *other_fix_on_atoms(LAMMPS_NS::LAMMPS *lmp, const LAMMPS_NS::Fix *self,
                                          const std::string &style, bool any_atoms, double &shared)
{
  LAMMPS_NS::Modify *modify = lmp->modify;
  for (int k = 0; k < modify->nfix; k++) {
    LAMMPS_NS::Fix *other = modify->fix[k];
    if (other == self || !LAMMPS_NS::utils::strmatch(other->style, style)) continue;
    shared = shared_atoms(lmp, self->groupbit, other->groupbit);
    if (any_atoms || shared > 0.0) return other;
  }
  shared = 0.0;
  return nullptr;
}

}    // namespace asphalt_dem

#endif
