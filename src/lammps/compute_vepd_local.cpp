/* asphalt-dem: compute vepd/local.  Columns (docs/commands/compute_vepd_local.md):
   1 id_i, 2 id_j, 3 category (as in compute vepd/bonds, from 1), 4 bonded (1 intact bond,
   0 contact of the linear law), 5 normal force on i (> 0 compression, < 0 tension),
   6 |shear force|, 7 D_ve, 8 D_ep, 9 plastic normal displacement u_p^n,
   10 accumulated plastic shear displacement kappa_s. */

#include "compute_vepd_local.h"

#include "atom.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "pair.h"
#include "pair_gran_vepd.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

ComputeVepdLocal::ComputeVepdLocal(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), bonds_only(0), nmax(0), rows(nullptr)
{
  if (narg > 4) error->all(FLERR, "Illegal compute vepd/local command: 'compute ID group vepd/local [bonds]'");
  if (narg == 4) {
    if (strcmp(arg[3], "bonds") != 0)
      error->all(FLERR, "Illegal compute vepd/local keyword '{}': the only option is 'bonds'", arg[3]);
    bonds_only = 1;
  }
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = NCOL;
}

ComputeVepdLocal::~ComputeVepdLocal()
{
  memory->destroy(rows);
}

void ComputeVepdLocal::init()
{
  pair = PairGranVepd::find(lmp);
  if (!pair) error->all(FLERR, "Compute vepd/local needs pair_style gran/vepd");
}

void ComputeVepdLocal::compute_local()
{
  invoked_local = update->ntimestep;
  const int n = count(false);
  if (n > nmax) {
    memory->destroy(rows);
    nmax = n;
    memory->create(rows, nmax, (int) NCOL, "vepd/local:rows");
  }
  array_local = rows;
  size_local_rows = count(true);
}

// Rows of this rank: each contact once (newton off: the smaller tag keeps a cross-rank pair).
int ComputeVepdLocal::count(bool fill)
{
  NeighList *list = pair->neighbor_list();
  FixNeighHistory *fh = pair->history_fix();
  if (!list || !fh || !fh->firstvalue) return 0;
  const int nhist = pair->history_size();
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  const int newton_pair = force->newton_pair;
  int m = 0;
  PairGranVepd::ContactInfo c;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!(mask[i] & groupbit) && !(mask[j] & groupbit)) continue;
      if (!(newton_pair || j < nlocal || tag[i] < tag[j])) continue;
      const double *hist = &fh->firstvalue[i][nhist * jj];
      if (!pair->contact_info(i, j, hist, c)) continue;
      if (bonds_only && !c.bonded) continue;
      if (fill) {
        double *r = rows[m];
        r[0] = tag[i];
        r[1] = tag[j];
        r[2] = c.category + 1;
        r[3] = c.bonded;
        r[4] = c.fn;
        r[5] = c.fs_mag;
        r[6] = c.d_ve;
        r[7] = c.d_ep;
        r[8] = c.up_n;
        r[9] = c.kappa_s;
      }
      m++;
    }
  }
  return m;
}

double ComputeVepdLocal::memory_usage()
{
  return (double) nmax * NCOL * sizeof(double);
}
