/* asphalt-dem: the one place that knows how LAMMPS versions differ for our styles.
   ASPHALT_LAMMPS_VERSION (yyyymmdd) is set by cmake/LammpsHeaders.cmake from the
   headers' version.h.  Tested: 20210929 (Debian 12) and 20250204 (tools/build-lammps.sh,
   docs/lammps-versions.md).  The version numbers at which newer APIs start, between
   those two, are from the LAMMPS change logs and not tested here.  The deck-level
   differences: examples/common/lammps_compat.in. */

#ifndef ASPHALT_LMP_COMPAT_H
#define ASPHALT_LMP_COMPAT_H

#include "comm.h"
#include "error.h"
#include "exceptions.h"
#include "lammps.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"

#include <cstdio>
#include <exception>

#if ASPHALT_LAMMPS_VERSION < 20220324
#include "neigh_request.h"
#endif

// LAMMPS 2022 split fix STORE into STORE/GLOBAL and STORE/ATOM (the header tells which)
#if __has_include("fix_store_atom.h")
#include "fix_store_atom.h"
#define ASPHALT_PERATOM_STORE LAMMPS_NS::FixStoreAtom
#else
#include "fix_store.h"
#define ASPHALT_PERATOM_STORE LAMMPS_NS::FixStore
#endif
#include <string>

namespace asphalt_dem {

// A half neighbour list with per-atom size cut-offs (radius_i + radius_j + skin) and
// per-pair history (fix neigh/history), as the granular pair styles use.
// LAMMPS 2022 replaced request() + requests[]->flags with add_request(style, flags).
inline void request_granular_history_list(LAMMPS_NS::Pair *pair, LAMMPS_NS::Neighbor *neighbor,
                                         int instance_me)
{
#if ASPHALT_LAMMPS_VERSION < 20220324
  const int irequest = neighbor->request(pair, instance_me);
  neighbor->requests[irequest]->size = 1;
  neighbor->requests[irequest]->history = 1;
#else
  (void) instance_me;
  neighbor->add_request(pair, LAMMPS_NS::NeighConst::REQ_SIZE | LAMMPS_NS::NeighConst::REQ_HISTORY);
#endif
}

// Sum (or combine) ghost-atom values of a pair style into their owners
// (pack_reverse_comm / unpack_reverse_comm).  Renamed in LAMMPS 2022.
inline void reverse_comm_pair(LAMMPS_NS::Comm *comm, LAMMPS_NS::Pair *pair)
{
#if ASPHALT_LAMMPS_VERSION < 20220324
  comm->reverse_comm_pair(pair);
#else
  comm->reverse_comm(pair);
#endif
}

// Whether the running LAMMPS already has a fix style of this name (the plugin does not
// override it; LAMMPS 2023+ has its own fix damping/cundall).  Modify::fix_map: a public
// map in 20210929 and 20250204 alike.
inline bool host_has_fix_style(LAMMPS_NS::LAMMPS *lmp, const char *name)
{
  return lmp->modify->fix_map->count(name) > 0;
}

// An internal fix holding n doubles per atom that LAMMPS grows, sorts, migrates and
// writes to restart files (as fix adapt or compute msd keep theirs); add it from a fix's
// post_constructor().  The values start at zero; its array moves when it grows, so read
// peratom_store(fix) each time.
inline LAMMPS_NS::Fix *add_peratom_store(LAMMPS_NS::LAMMPS *lmp, const std::string &id, int n)
{
  // n == 1 would be a per-atom vector (astore null): the callers keep arrays
  if (n < 2) lmp->error->all(FLERR, "asphalt-dem internal: add_peratom_store needs n >= 2 (got {})", n);
#if __has_include("fix_store_atom.h")
  return lmp->modify->add_fix(id + " all STORE/ATOM " + std::to_string(n) + " 0 0 1");
#else
  return lmp->modify->add_fix(id + " all STORE peratom 1 " + std::to_string(n));
#endif
}
inline double **peratom_store(LAMMPS_NS::Fix *store)
{
  return static_cast<ASPHALT_PERATOM_STORE *>(store)->astore;
}

// Run a LAMMPS main program body as LAMMPS's own lmp does.  LAMMPS 2023+ reports errors by
// throwing (error->all: every rank throws; error->one: one rank, LAMMPSAbortException);
// Debian's 2021 build calls MPI_Abort/exit itself and never throws, so this is harmless
// there.  Returns the exit status.
template <typename Body> int run_guarded(Body body)
{
  try {
    body();
  } catch (LAMMPS_NS::LAMMPSAbortException &) {
    // one rank failed: the others may be waiting in a collective (every partition goes)
    MPI_Abort(MPI_COMM_WORLD, 1);
  } catch (LAMMPS_NS::LAMMPSException &) {
    // the message is printed already; error->all is collective
    MPI_Barrier(MPI_COMM_WORLD);
    return 1;
  } catch (std::exception &e) {
    fprintf(stderr, "ERROR: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  return 0;
}

}    // namespace asphalt_dem

// Pair::transfer_history() gained the two atom indices in LAMMPS 2023.
#if ASPHALT_LAMMPS_VERSION < 20230208
#define ASPHALT_TRANSFER_HISTORY_ARGS double *source, double *target
#else
#define ASPHALT_TRANSFER_HISTORY_ARGS double *source, double *target, int, int
#endif

#endif
