/* -*- c++ -*- -------------------------------------------------------------------------
   asphalt-dem: the extreme of a value over all ranks, and the atom that holds it.
   MPI's MINLOC/MAXLOC pair a double with an int, which cannot hold a 64-bit atom tag:
   reduce the value with the owning rank, then let that rank broadcast the tag.
------------------------------------------------------------------------------------- */

#ifndef ASPHALT_DEM_MPI_EXTREME_H
#define ASPHALT_DEM_MPI_EXTREME_H

#include "lmptype.h"

#include <mpi.h>

namespace asphalt_dem {

struct Extreme {
  double value;
  LAMMPS_NS::tagint tag;
  int label;    // what else the caller needs from the owner (e.g. a surface index)
};

// Collective: every rank passes its own extreme and gets the global one (ties: lowest rank).
inline Extreme reduce_extreme(MPI_Comm world, const Extreme &mine, bool maximum)
{
  int rank = 0;
  MPI_Comm_rank(world, &rank);
  struct {
    double value;
    int rank;
  } in{mine.value, rank}, out{};
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, maximum ? MPI_MAXLOC : MPI_MINLOC, world);
  long long who[2] = {static_cast<long long>(mine.tag), mine.label};
  MPI_Bcast(who, 2, MPI_LONG_LONG, out.rank, world);
  return {out.value, static_cast<LAMMPS_NS::tagint>(who[0]), static_cast<int>(who[1])};
}

}    // namespace asphalt_dem

#endif
