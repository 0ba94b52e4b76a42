/* asphalt-dem: pair_style gran/vepd.  See pair_gran_vepd.h. */

#include "pair_gran_vepd.h"
#include "asphalt_cite.h"
#include "mpi_extreme.h"

#include "lmp_parameters.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include "vepd/stability.h"
#include "vepd/timestep.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

using namespace LAMMPS_NS;

static const char HISTORY_ID[] = "NEIGH_HISTORY_VEPD";
static const char BROKEN_ID[] = "VEPD_BROKEN";
static const char TAG_ID[] = "VEPD_TAG";

PairGranVepd::PairGranVepd(LAMMPS *lmp) :
    Pair(lmp), gap_fraction(0.05), thickness(1.0), break_eps(1.0e-3), break_distance(0.0),
    dt_check(2), softening_check(1), size_history(0), bonds_created(0), dt_last(0.0), fix_history(nullptr),
    fix_broken(nullptr), index_broken(-1), index_tag(-1), peratom_on(0), nmax_tally(0), tally(nullptr),
    dimension(3), rcomm_ksum(0), dt_packing(0.0)
{
  if (lmp->citeme) lmp->citeme->add(asphalt_dem::CITE_SEED);
  single_enable = 1;
  static_assert(vepd::ParticleStiffness::SIZE >= NATOM, "reverse communication buffer");
  // compute pair gran/vepd: [1] the packing's guaranteed-stable time step, [2] its
  // stability limit, both from the last run's set-up, [3] the contact law's version
  // (summed over ranks: rank 0 holds them)
  nextra = 3;
  pvector = new double[nextra];
  pvector[0] = pvector[1] = 0.0;
  pvector[2] = comm->me == 0 ? vepd::kLawVersion : 0;
  comm_reverse = vepd::ParticleStiffness::SIZE;
  single_extra = 10;
  svector = new double[single_extra];
  no_virial_fdotr_compute = 1;
  finitecutflag = 1;
  restartinfo = 1;
  nondefault_history_transfer = 1;    // the state holds scalars that must not flip sign
  // a bond acts across a gap: fix neigh/history must keep the history of pairs that are
  // not touching when the list is rebuilt (by default it keeps only touching ones)
  beyond_contact = 1;
  // a placeholder fix now keeps the history fix's place in the fix list (as the
  // granular styles do); init_style() replaces it with fix neigh/history
  modify->add_fix(std::string(HISTORY_ID) + "_DUMMY all DUMMY");
}

PairGranVepd::~PairGranVepd()
{
  if (!fix_history)
    modify->delete_fix(std::string(HISTORY_ID) + "_DUMMY");
  else
    modify->delete_fix(HISTORY_ID);
  memory->destroy(tally);
  delete[] svector;
  delete[] pvector;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

void PairGranVepd::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
}

/* pair_style gran/vepd keyword value ... */
void PairGranVepd::settings(int narg, char **arg)
{
  for (int iarg = 0; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg)
      error->all(FLERR, "Pair style gran/vepd: keyword '{}' needs a value", arg[iarg]);
    const std::string key = arg[iarg];
    if (key == "gap") {
      gap_fraction = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (gap_fraction < 0.0)
        error->all(FLERR, "Pair style gran/vepd: gap = {} must be >= 0 (a fraction of R_min)",
                   gap_fraction);
    } else if (key == "thickness") {
      thickness = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (thickness <= 0.0)
        error->all(FLERR, "Pair style gran/vepd: thickness = {} must be > 0", thickness);
    } else if (key == "break/eps") {
      break_eps = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (break_eps <= 0.0 || break_eps >= 1.0)
        error->all(FLERR, "Pair style gran/vepd: break/eps = {} must be in (0,1)", break_eps);
    } else if (key == "break/distance") {
      if (strcmp(arg[iarg + 1], "none") == 0)
        break_distance = 0.0;
      else {
        break_distance = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (break_distance <= 0.0)
          error->all(FLERR, "Pair style gran/vepd: break/distance = {} must be > 0 (or none)",
                     break_distance);
      }
    } else if (key == "softening/check") {
      const std::string v = arg[iarg + 1];
      if (v == "none") softening_check = 0;
      else if (v == "warn") softening_check = 1;
      else if (v == "error") softening_check = 2;
      else
        error->all(FLERR, "Pair style gran/vepd: softening/check must be none, warn or error, not '{}'", v);
    } else if (key == "dt/check") {
      const std::string v = arg[iarg + 1];
      if (v == "none") dt_check = 0;
      else if (v == "warn") dt_check = 1;
      else if (v == "error") dt_check = 2;
      else
        error->all(FLERR, "Pair style gran/vepd: dt/check must be none, warn or error, not '{}'", v);
    } else {
      error->all(FLERR,
                 "Pair style gran/vepd: unknown keyword '{}' (keywords: gap, thickness, "
                 "break/eps, break/distance, dt/check, softening/check)",
                 key);
    }
  }
}

/* pair_coeff * * file material_1 ... material_ntypes */
void PairGranVepd::coeff(int narg, char **arg)
{
  const int ntypes = atom->ntypes;
  if (narg != 3 + ntypes)
    error->all(FLERR,
               "Pair coeff for gran/vepd: expected 'pair_coeff * * <file> <material for each "
               "of the {} atom types>', got {} arguments",
               ntypes, narg);
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "Pair coeff for gran/vepd must start with '* *' (one call maps every type)");
  if (!allocated) allocate();

  std::string path;
  params = std::make_unique<vepd::ParameterSet>(
      asphalt_dem::read_parameters(lmp, arg[2], "Pair coeff for gran/vepd", path));
  param_path = path;
  type_material.assign(ntypes + 1, "");
  for (int i = 1; i <= ntypes; i++) type_material[i] = arg[2 + i];
  asphalt_dem::require_materials(lmp, *params, type_material, "Pair coeff for gran/vepd");
  build_categories();
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) setflag[i][j] = 1;
}

// One category per unordered material pair used by the type map.
void PairGranVepd::build_categories()
{
  const int ntypes = atom->ntypes;
  dimension = domain->dimension;
  bondlist.reset();    // it points into the categories
  bondlist_dirty = true;
  categories.clear();
  category_names.clear();
  type2cat.assign(ntypes + 1, std::vector<int>(ntypes + 1, -1));
  std::vector<std::pair<std::string, std::string>> names;
  for (int i = 1; i <= ntypes; i++) {
    for (int j = 1; j <= ntypes; j++) {
      const auto key = vepd::ParameterSet::key(type_material[i], type_material[j]);
      int c = -1;
      for (int k = 0; k < (int) names.size(); k++)
        if (names[k] == key) c = k;
      if (c < 0) {
        const vepd::LinearParams *lin = params->linear(key.first, key.second);
        if (!lin)
          error->all(FLERR, "Pair coeff for gran/vepd: {} has no 'linear {} {}' block; every "
                     "material pair needs one (the law of unbonded and broken contacts)",
                     param_path, key.first, key.second);
        const vepd::VepdParams *vp = params->vepd(key.first, key.second);
        vepd::VepdParams p;
        if (vp) {
          p = *vp;
          p.break_eps = break_eps;
          if (break_distance > 0.0) p.break_distance = break_distance;
        }
        try {
          categories.emplace_back(vepd::Contact::PAIR, dimension, (int) categories.size(), *lin,
                                  vp ? &p : nullptr, update->dt, thickness);
        } catch (std::exception &e) {
          error->all(FLERR, "Pair coeff for gran/vepd: {}: {}",
                     vp ? params->where_vepd(key.first, key.second)
                        : params->where_linear(key.first, key.second),
                     e.what());
        }
        category_names.push_back(key.first + "-" + key.second);
        names.push_back(key);
        c = (int) categories.size() - 1;
      }
      type2cat[i][j] = c;
    }
  }
  const int nc = (int) categories.size();
  if ((int) created.size() != nc) created.assign(nc, 0.0);
  for (auto *v : {&intact_now, &dve_now, &dep_now, &dve_sum, &dep_sum, &touching_now}) v->assign(nc, 0.0);
}

void PairGranVepd::init_style()
{
  bondlist_dirty = true;    // made again at the first production step
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Pair gran/vepd requires atom_style sphere (radius, rmass, omega, torque)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair gran/vepd requires ghost atoms to store velocity: add 'comm_modify vel yes'");
  if (domain->dimension != dimension) build_categories();

  asphalt_dem::request_granular_history_list(this, neighbor, instance_me);

  // history of a pair: vepd::Contact's layout, the largest over the categories
  int nhist = 0;
  for (const auto &c : categories) nhist = MAX(nhist, c.history_size());
  if (!fix_history) {
    fix_history = dynamic_cast<FixNeighHistory *>(modify->replace_fix(
        std::string(HISTORY_ID) + "_DUMMY",
        fmt::format("{} all NEIGH_HISTORY {}", HISTORY_ID, nhist), 1));
    fix_history->pair = this;
  } else if (nhist != size_history) {
    error->all(FLERR, "Pair gran/vepd: the parameter file changed the bond state size ({} -> {}) "
               "after the history was created; this is not supported",
               size_history, nhist);
  }
  size_history = nhist;

  // bonds broken per atom: a per-atom vector of fix property/atom, so that it moves
  // with the atoms and goes into restart files
  const int ibroken = modify->find_fix(BROKEN_ID);
  if (ibroken < 0)
    fix_broken = modify->add_fix(fmt::format("{} all property/atom d_vepd_nbroken", BROKEN_ID));
  else
    fix_broken = modify->fix[ibroken];
  int flag = 0, cols = 0;
  index_broken = atom->find_custom("vepd_nbroken", flag, cols);
  if (index_broken < 0 || flag != 1)
    error->all(FLERR, "Pair gran/vepd: per-atom vector vepd_nbroken is missing or not a double");
  // each atom's ID at the last set-up, moving with the atom (issue 15): the bonds follow
  // a renumbering (delete_atoms ... compress yes, reset_atom_ids)
  if (modify->find_fix(TAG_ID) < 0) modify->add_fix(fmt::format("{} all property/atom d_vepd_tag", TAG_ID));
  index_tag = atom->find_custom("vepd_tag", flag, cols);
  if (index_tag < 0 || flag != 1)
    error->all(FLERR, "Pair gran/vepd: per-atom vector vepd_tag is missing or not a double");
  follow_renumbering();
  // ghosts' tallies go to their owners: the broken-bond counts always, the rest only
  // when compute vepd/atom asks for them
  comm_reverse = vepd::ParticleStiffness::SIZE;    // >= NATOM: the set-up's stability check

  // largest radius per type (for the ghost cut-off in init_one)
  const int ntypes = atom->ntypes;
  onerad.assign(ntypes + 1, 0.0);
  std::vector<double> local(ntypes + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++)
    local[atom->type[i]] = MAX(local[atom->type[i]], atom->radius[i]);
  MPI_Allreduce(local.data(), onerad.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  check_periodic_images();

  if (update->dt != dt_last) reset_dt();
  if (comm->me == 0) {
    std::string msg = "pair gran/vepd: contact categories (compute vepd/bonds order):";
    for (int c = 0; c < (int) categories.size(); c++)
      msg += fmt::format(" {} {} ({})", c + 1, category_names[c],
                         categories[c].bondable() ? "bonded" : "linear");
    utils::logmesg(lmp, msg + "\n");
  }
  check_timestep();
  check_softening();
}

/* A periodic box must be longer than twice the largest reach of a contact (the ghost
   cut-off: two largest radii and the skin): else a particle could touch two images of
   another at once, and the one history that fix neigh/history keeps per partner ID would
   serve both contacts (a thin periodic slice, fix wheel/track section yes). */
void PairGranVepd::check_periodic_images()
{
  const double rmax = *std::max_element(onerad.begin(), onerad.end());
  const double reach = 2.0 * rmax + neighbor->skin;
  const double prd[3] = {domain->xprd, domain->yprd, domain->zprd};
  const int *periodic = domain->periodicity;
  for (int k = 0; k < domain->dimension; k++)
    if (periodic[k] && rmax > 0.0 && prd[k] <= 2.0 * reach)
      error->all(FLERR,
                 "Pair gran/vepd: the box is periodic along {} and {:.6g} m long, not longer than twice "
                 "the reach of a contact (2 x ({:.6g} m, the largest diameter, + {:.6g} m skin) = {:.6g} m): a "
                 "particle could touch two images of another, and their bond histories would mix; make the box "
                 "longer than {:.6g} m along {} (or the particles smaller)",
                 "xyz"[k], prd[k], 2.0 * rmax, neighbor->skin, 2.0 * reach, 2.0 * reach, "xyz"[k]);
}

namespace {
// fix neigh/history keeps each atom's partners by their IDs (protected members of
// LAMMPS 2021 and 2025 alike): reached through pointers to members of a derived class
struct HistoryAccess : FixNeighHistory {
  static int *&npartner_of(FixNeighHistory *f) { return f->*(&HistoryAccess::npartner); }
  static tagint **&partner_of(FixNeighHistory *f) { return f->*(&HistoryAccess::partner); }
  static double **&values_of(FixNeighHistory *f) { return f->*(&HistoryAccess::valuepartner); }
  static int dnum_of(FixNeighHistory *f) { return f->*(&HistoryAccess::dnum); }
};
}    // namespace

/* The bonds follow the atoms when their IDs change between runs (delete_atoms ...
   compress yes, reset_atom_ids; issue 15): fix neigh/history keeps each atom's bonded
   partners by ID, and LAMMPS renumbers the atoms without telling it.  Every atom carries
   the ID it had at the last set-up (d_vepd_tag); the old -> new map of all atoms renames
   the partners, and a partner that is no longer there (deleted) is dropped. */
void PairGranVepd::follow_renumbering()
{
  double *const seen = atom->dvector[index_tag];
  const tagint *const tag = atom->tag;
  const int nlocal = atom->nlocal;
  std::vector<tagint> mine;    // old, new of every local atom that was there at the last set-up
  mine.reserve(2 * nlocal);
  bigint counts_local[3] = {0, 0, 0}, tally3[3];    // changed IDs, survivors, new atoms
  for (int i = 0; i < nlocal; i++) {
    if (!(seen[i] > 0.0)) {    // created since (create_atoms) or a restart file without d_vepd_tag
      counts_local[2]++;
      seen[i] = (double) tag[i];
      continue;
    }
    const tagint old = (tagint) seen[i];
    counts_local[0] += old != tag[i];
    counts_local[1]++;
    mine.push_back(old);
    mine.push_back(tag[i]);
    seen[i] = (double) tag[i];
  }
  MPI_Allreduce(counts_local, tally3, 3, MPI_LMP_BIGINT, MPI_SUM, world);
  const bigint last = survivors_last;
  survivors_last = tally3[1] + tally3[2];
  // nothing to follow: the first set-up (or a file without the IDs), no ID changed and
  // no atom gone (a deleted atom's ID may be given to a new one: its partners must go)
  if (last < 0 || tally3[1] == 0 || !fix_history || !bonds_created) return;
  if (tally3[0] == 0 && tally3[1] >= last) return;
  // every rank gets the whole map
  const int n = (int) mine.size();
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++) offsets[p] = offsets[p - 1] + counts[p - 1];
  std::vector<tagint> all(offsets.back() + counts.back());
  MPI_Allgatherv(mine.data(), n, MPI_LMP_TAGINT, all.data(), counts.data(), offsets.data(), MPI_LMP_TAGINT, world);
  // An atom made by create_atoms after delete_atoms may carry a stale d_vepd_tag (LAMMPS
  // does not clear custom per-atom values of new atoms): a copy of a moved survivor's.
  // Of two atoms with one old ID, the one that kept it is the survivor; if neither did,
  // the two cannot be told apart.
  std::unordered_map<tagint, tagint> renamed;
  for (std::size_t k = 0; k + 1 < all.size(); k += 2) {
    const auto ins = renamed.emplace(all[k], all[k + 1]);
    if (ins.second) continue;
    if (all[k + 1] == all[k]) ins.first->second = all[k + 1];    // this one kept its ID
    else if (ins.first->second != all[k])
      error->all(FLERR, "Pair gran/vepd: two atoms claim ID {} of the last run's set-up (create_atoms after "
                 "delete_atoms ... compress yes or reset_atom_ids): the bonds cannot follow the renumbering; create "
                 "the atoms before deleting, or delete with compress no", all[k]);
  }
  int *const npartner = HistoryAccess::npartner_of(fix_history);
  tagint **const partner = HistoryAccess::partner_of(fix_history);
  double **const values = HistoryAccess::values_of(fix_history);
  const int dnum = HistoryAccess::dnum_of(fix_history);
  double dropped = 0.0, dropped_all = 0.0;
  for (int i = 0; npartner && i < nlocal; i++) {
    int kept = 0;
    for (int k = 0; k < npartner[i]; k++) {
      const auto it = renamed.find(partner[i][k]);
      if (it == renamed.end()) {
        dropped += 1.0;
        continue;
      }
      partner[i][kept] = it->second;
      if (kept != k) std::memmove(&values[i][dnum * kept], &values[i][dnum * k], dnum * sizeof(double));
      kept++;
    }
    npartner[i] = kept;
  }
  MPI_Allreduce(&dropped, &dropped_all, 1, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0)
    utils::logmesg(lmp, "pair gran/vepd: the IDs of {} atom(s) changed since the last run (delete_atoms ... compress "
                   "yes, reset_atom_ids): their bonds and contacts follow them; {} contact(s) of deleted atoms "
                   "dropped\n", tally3[0], (bigint) dropped_all);
}

// A softening displacement below the yield displacement makes the EP branch snap back
// (vepd::check_softening).  The rule depends on L = R_i + R_j: test the largest L of
// each bonded category.  The seed's own AC10 set fails it, hence a warning by default.
void PairGranVepd::check_softening()
{
  if (softening_check == 0 || comm->me != 0) return;
  const int ntypes = atom->ntypes;
  std::vector<double> Lmax(categories.size(), 0.0);
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      const int c = type2cat[i][j];
      if (categories[c].bondable()) Lmax[c] = MAX(Lmax[c], onerad[i] + onerad[j]);
    }
  for (int c = 0; c < (int) categories.size(); c++) {
    if (!categories[c].bondable() || Lmax[c] <= 0.0) continue;
    const vepd::SofteningCheck chk = categories[c].bond()->check_softening(Lmax[c]);
    if (chk.message.empty()) continue;
    const std::string msg = fmt::format("Pair gran/vepd: bonds {} ({}): {}", category_names[c],
                                        param_path, chk.message);
    if (softening_check == 2) error->one(FLERR, msg + "(set 'softening/check warn' to run anyway)");
    error->warning(FLERR, msg);
  }
}

double PairGranVepd::init_one(int i, int j)
{
  if (setflag[i][j] == 0) error->all(FLERR, "Pair gran/vepd: coefficients not set for types {} {}", i, j);
  // the size list includes a pair while r < R_i + R_j + skin; ghosts are needed out to
  // the largest such distance
  const double cut = onerad[i] + onerad[j];
  return cut > 0.0 ? cut : 0.0;
}

void PairGranVepd::reset_dt()
{
  for (auto &c : categories) c.set_timestep(update->dt);
  dt_last = update->dt;
}

// Seed section 3.2: dt_crit = 0.2 sqrt(m/k) with the smallest particle and the stiffest
// spring it can see; above the hard bound of velocity Verlet the run is refused.
void PairGranVepd::check_timestep()
{
  const double BIG = std::numeric_limits<double>::max();
  double mmin = BIG, rmin = BIG;
  for (int i = 0; i < atom->nlocal; i++) {
    mmin = MIN(mmin, atom->rmass[i]);
    rmin = MIN(rmin, atom->radius[i]);
  }
  double in[2] = {mmin, rmin}, out[2];
  MPI_Allreduce(in, out, 2, MPI_DOUBLE, MPI_MIN, world);
  mmin = out[0];
  rmin = out[1];
  if (mmin >= BIG || rmin <= 0.0) return;

  // two smallest particles in contact: L = 2 r, A_c from r (the largest k per area)
  const double L = 2.0 * rmin;
  double kmax = 0.0, kn = 0.0, kt = 0.0;
  for (const auto &c : categories) {
    const double Ac = c.constants(rmin, rmin).Ac;
    kmax = MAX(kmax, vepd::max_spring_stiffness(c.linear().params(), L, Ac));
    const auto ls = c.linear().stiffness(L, Ac);
    kn = MAX(kn, ls.kn);
    kt = MAX(kt, ls.kt);
    if (c.bondable()) {
      kmax = MAX(kmax, vepd::max_spring_stiffness(c.bond()->params(), L, Ac));
      const auto bs = vepd::bond_instantaneous_stiffness(*c.bond(), L, Ac);
      kn = MAX(kn, bs.kn);
      kt = MAX(kt, bs.kt);
    }
  }
  const double dtc = vepd::critical_timestep(mmin, kmax);
  const double dth = vepd::hard_timestep(kn, kt, mmin, mmin, dimension == 2 ? 0.5 : 0.4);
  const double dt = update->dt;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "pair gran/vepd: time step {:.6g}; seed estimate 0.2 sqrt(m/k) = {:.6g} "
                   "(m = {:.6g}, k = {:.6g}); stability bound {:.6g}\n",
                   dt, dtc, mmin, kmax, dth);
  if (dt_check == 0) return;
  if (dt > dth && dt_check == 2)
    error->all(FLERR,
               "Pair gran/vepd: time step {:.6g} is above the stability bound {:.6g} of the "
               "stiffest contact (smallest particle m = {:.6g}): set timestep {:.6g} or less "
               "(the seed's rule gives {:.6g}), or 'dt/check warn' to run anyway",
               dt, dth, mmin, 0.5 * dth, dtc);
  if (dt > dtc && comm->me == 0)
    error->warning(FLERR, "Pair gran/vepd: time step {:.6g} is above the seed's critical estimate "
                   "0.2 sqrt(m/k) = {:.6g}", dt, dtc);
}

void PairGranVepd::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (update->dt != dt_last) reset_dt();
  const bool history_update = !update->setupflag;
  const bool create = !bonds_created;
  // the counts and per-atom tallies only on the steps that read them: compute vepd/bonds
  // and vepd/atom are energy computes (peflag, peatomflag), so the integrator passes
  // eflag on the steps thermo, dumps, fix ave/time or fix print invoke them
  eval_counts = eflag_either || create;
  // atoms created during a run (fix deposit, pour) get their ID recorded at the next
  // reneighbouring, so that a renumbering after the run finds their contacts too
  if (neighbor->ago == 0 && index_tag >= 0) {
    double *const seen = atom->dvector[index_tag];
    for (int i = 0; i < atom->nlocal; i++)
      if (!(seen[i] > 0.0)) seen[i] = (double) atom->tag[i];
  }
  if (eval_counts) counted_step = update->ntimestep;
  // the production step walks the flat bond list (eval_fast); the set-up, the step that
  // makes the bonds and a step that needs the virial walk the neighbour list for every
  // pair (eval), after which the bond list is made anew
  const bool fast = history_update && !create && !vflag_either;
  if (fast) {
    if (dimension == 2)
      eval_fast<2>();
    else
      eval_fast<3>();
  } else {
    if (dimension == 2)
      eval<2>(history_update, create);
    else
      eval<3>(history_update, create);
    bondlist_dirty = true;
  }
  if (update->setupflag) check_packing_timestep(create);
  if (create) {
    bonds_created = 1;
    std::vector<double> sum(created.size());
    MPI_Allreduce(intact_now.data(), sum.data(), (int) sum.size(), MPI_DOUBLE, MPI_SUM, world);
    created = sum;
  }
}

// The per-atom tallies of this evaluation start at zero (ghosts too: newton on sends
// them to their owners).
void PairGranVepd::reset_tallies()
{
  const int nall = atom->nlocal + atom->nghost;
  if (atom->nmax > nmax_tally) {
    memory->destroy(tally);
    nmax_tally = atom->nmax;
    memory->create(tally, nmax_tally, (int) NATOM, "pair:tally");
  }
  if (!eval_counts) {    // only the breaks (every step: they add up in d_vepd_nbroken)
    for (int i = 0; i < nall; i++) tally[i][A_BROKEN] = 0.0;
    return;
  }
  for (auto *v : {&intact_now, &dve_now, &dep_now, &dve_sum, &dep_sum, &touching_now})
    for (auto &c : *v) c = 0.0;
  if (nall > 0) memset(&tally[0][0], 0, sizeof(double) * (size_t) nall * NATOM);
}

// The bookkeeping of a bond the core has just advanced: breaks, intact bonds and the
// largest damages per atom, counts per category (a pair counts once: on its rank when
// local, by the smaller tag across ranks).
inline void PairGranVepd::account_bond(int i, int j, const vepd::Contact &c, const double *hist,
                                const vepd::ContactGeometry &g, const vepd::BondOutput &bo)
{
  // the neighbour list keeps a pair while its gap is below the skin: a bond that opens
  // further would be lost at the next rebuild, so stop instead
  if (!bo.broken && -g.overlap > eval_max_gap) bond_gap_error(i, j, c, hist, g);
  if (bo.just_broken) count_break(i, j);
  if (bo.broken || !eval_counts) return;
  count_intact(i, j, c.id(), bo.d_ve, bo.d_ep);
}

// A break in the per-atom tallies (newton off: each rank tallies its own atoms).
inline void PairGranVepd::count_break(int i, int j)
{
  tally[i][A_BROKEN] += 1.0;
  if (eval_newton || j < eval_nlocal) tally[j][A_BROKEN] += 1.0;
}

// An intact bond in the counts per category and the per-atom tallies (a pair counts once:
// on its rank when local, by the smaller tag across ranks; newton off: each rank tallies
// its own atoms).
inline void PairGranVepd::count_intact(int i, int j, int cat, double d_ve, double d_ep)
{
  const bool jtally = eval_newton || j < eval_nlocal;
  if (peratom_on) {
    tally[i][A_INTACT] += 1.0;
    tally[i][A_DVE] = MAX(tally[i][A_DVE], d_ve);
    tally[i][A_DEP] = MAX(tally[i][A_DEP], d_ep);
    if (jtally) {
      tally[j][A_INTACT] += 1.0;
      tally[j][A_DVE] = MAX(tally[j][A_DVE], d_ve);
      tally[j][A_DEP] = MAX(tally[j][A_DEP], d_ep);
    }
  }
  if (jtally || atom->tag[i] < atom->tag[j]) {
    intact_now[cat] += 1.0;
    if (d_ve > 0.0) dve_now[cat] += 1.0;
    if (d_ep > 0.0) dep_now[cat] += 1.0;
    dve_sum[cat] += d_ve;
    dep_sum[cat] += d_ep;
  }
}

// A pair that touches and is not an intact bond (never bonded, or broken), once per pair
// as count_intact.
inline void PairGranVepd::count_touching(int i, int j, int cat)
{
  if (eval_newton || j < eval_nlocal || atom->tag[i] < atom->tag[j]) touching_now[cat] += 1.0;
}

void PairGranVepd::bond_gap_error(int i, int j, const vepd::Contact &c, const double *hist,
                                  const vepd::ContactGeometry &g)
{
  const tagint *tag = atom->tag;
  error->one(FLERR,
             "Pair gran/vepd: the intact bond of atoms {} and {} has opened to a gap of {:.6g} "
             "(neighbor skin {:.6g}); it would drop out of the neighbour list: increase the skin "
             "(neighbor command) to {:.6g} or more, or set 'break/distance' (the stretch r - r_ref "
             "at which a bond breaks) below 0.9 skin minus the bonds' initial gaps (this one: {:.6g})",
             tag[i], tag[j], -g.overlap, neighbor->skin, -2.0 * g.overlap,
             c.bond_state(hist)[vepd::Layout::RREF] - (g.Ri + g.Rj));
}

// The contact of i and j (hist: its history) as the core sees it: the category and the
// geometry; false if they neither touch nor are bonded.  eval, single(), contact_info
// and the packing's stability check all see a contact through this routine.
template <int DIM>
bool PairGranVepd::geometry(const double *hist, int i, int j, const vepd::Contact *&c,
                            vepd::ContactGeometry &g) const
{
  c = &categories[type2cat[atom->type[i]][atom->type[j]]];
  return c->pair_geometry<DIM>(hist, atom->x[i], atom->x[j], atom->radius[i], atom->radius[j], g);
}

// One pair of the neighbour list, as the core sees it: its contact advanced (update) and
// its forces added, its history cleared once when the two neither touch nor are bonded.
template <int DIM>
inline void PairGranVepd::pair_step(int i, int j, double *hist, int &touch, const vepd::Contact *c,
                                    bool history_update)
{
  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  const double *radius = atom->radius;
  vepd::ContactGeometry g;
  if (!c->pair_geometry<DIM>(hist, x[i], x[j], radius[i], radius[j], g)) {
    // apart and not bonded: nothing acts, the history (a broken bond's too: its memory of
    // the bonding distance ends when the disks separate) is dropped -- once: most pairs of
    // the list are such (the skin), and stay so
    if (touch) {
      touch = 0;
      for (int k = 0; k < size_history; k++) hist[k] = 0.0;
    }
    return;
  }
  touch = 1;
  constexpr auto PAIR = vepd::Contact::PAIR;
  vepd::ContactResult res;
  c->compute_kind<DIM, PAIR>(hist, g, c->constants_of<DIM, PAIR>(g.Ri, g.Rj), {atom->v[i], atom->omega[i]},
                             {atom->v[j], atom->omega[j]}, update->dt, history_update, res, &stats);
  // (touching: the linear law acts, its overlap > 0; a broken bond's is measured from its reach)
  if (eval_counts && !(res.bond_ran && !res.bond.broken) && c->linear_overlap(hist, g) > 0.0)
    count_touching(i, j, c->id());
  if (res.bond_ran) {
    // a bond broken in compression at a gap pushes until r >= r0 (vepd::Contact::
    // begin_friction): keep r0 within the neighbour list's reach (never binds for a
    // realistic set; the cap would cut that force)
    if (res.bond.just_broken) c->cap_reach(hist, g, eval_max_gap);
    account_bond(i, j, *c, hist, g, res.bond);
  }
  const bool jforce = eval_newton || j < eval_nlocal;
  for (int k = 0; k < DIM; k++) f[i][k] += res.f[k];
  if (jforce)
    for (int k = 0; k < DIM; k++) f[j][k] -= res.f[k];
  for (int k = (DIM == 2 ? 2 : 0); k < 3; k++) {
    torque[i][k] += res.ti[k];
    if (jforce) torque[j][k] += res.tj[k];
  }
  if (evflag)
    ev_tally_xyz(i, j, eval_nlocal, eval_newton, 0.0, 0.0, res.f[0], res.f[1], res.f[2], x[i][0] - x[j][0],
                 x[i][1] - x[j][1], DIM == 3 ? x[i][2] - x[j][2] : 0.0);
}

void PairGranVepd::begin_eval()
{
  reset_tallies();
  eval_newton = force->newton_pair;
  eval_nlocal = atom->nlocal;
  eval_max_gap = 0.9 * neighbor->skin;
}

void PairGranVepd::end_eval()
{
  if (eval_newton) asphalt_dem::reverse_comm_pair(comm, this);
  double *nbroken = atom->dvector[index_broken];
  for (int i = 0; i < atom->nlocal; i++) nbroken[i] += tally[i][A_BROKEN];
}

// f(i, j, jj, touch flag, history, category) for every pair of the neighbour list.
template <class F> inline void PairGranVepd::for_each_pair(F &&f)
{
  const int *type = atom->type;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *const touch = fix_history->firstflag[i];
    double *const allhistory = fix_history->firstvalue[i];
    const int *const jlist = list->firstneigh[i];
    const int *const cat_row = type2cat[type[i]].data();
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      f(i, j, jj, touch[jj], &allhistory[size_history * jj], categories[cat_row[type[j]]]);
    }
  }
}

// Every pair of the neighbour list (the set-up, the step that makes the bonds, a step
// with the virial).
template <int DIM> void PairGranVepd::eval(bool history_update, bool create)
{
  double **x = atom->x;
  const double *radius = atom->radius;
  begin_eval();
  for_each_pair([&](int i, int j, int, int &touch, double *hist, const vepd::Contact &c) {
    // bonds are made at the first run, stress-free, within the gap tolerance
    if (create)
      c.try_bond(hist, sqrt(vepd::Contact::distance_sq<DIM>(x[i], x[j])), radius[i], radius[j], gap_fraction);
    pair_step<DIM>(i, j, hist, touch, &c, history_update);
  });
  end_eval();
}

// The intact bonds of the neighbour list into the flat list, each marked in its touch
// flag (2: fix neigh/history keeps any non-zero flag's history, and sets 0 or 1 at the
// next reneighbouring, when the list is made again).
template <int DIM> void PairGranVepd::build_bond_list()
{
  const double *radius = atom->radius;
  bondlist.clear();
  for_each_pair([&](int i, int j, int jj, int &touch, double *hist, const vepd::Contact &c) {
    if (!c.intact(hist)) return;
    bondlist.add(c, i, j, hist, radius[i], radius[j], jj);
    touch = 2;
  });
  bondlist_ncalls = neighbor->ncalls;
  bondlist_dirty = false;
}

// The production step: the intact bonds from the flat list (vepd::BondList), then the
// other pairs of the neighbour list.  The same physics and the same per-pair arithmetic as
// eval(); only the order in which the pairs' forces are summed differs.
template <int DIM> void PairGranVepd::eval_fast()
{
  double **x = atom->x;
  const double *radius = atom->radius;
  begin_eval();
  if (bondlist_dirty || neighbor->ncalls != bondlist_ncalls) build_bond_list<DIM>();

  const vepd::AtomArrays arrays{atom->x, atom->v, atom->omega, atom->f, atom->torque,
                                eval_newton ? atom->nlocal + atom->nghost : eval_nlocal};
  bondlist.compute<DIM>(arrays, update->dt, eval_max_gap, eval_counts, &stats, notes);
  for (const auto &nt : notes) {
    const vepd::BondEntry &b = bondlist.entry(nt);
    if (nt.what == vepd::BondList::BROKE) {
      count_break(b.i, b.j);
      // (touching from now on, as pair_step counts a bond that breaks there)
      if (eval_counts) {
        vepd::ContactGeometry g;
        const vepd::Contact *c = nullptr;
        if (geometry<DIM>(b.hist, b.i, b.j, c, g) && c->linear_overlap(b.hist, g) > 0.0)
          count_touching(b.i, b.j, c->id());
      }
    } else {
      vepd::ContactGeometry g;
      const vepd::Contact *c = nullptr;
      geometry<DIM>(b.hist, b.i, b.j, c, g);
      bond_gap_error(b.i, b.j, *c, b.hist, g);
    }
  }
  if (eval_counts) count_bond_list();

  for_each_pair([&](int i, int j, int, int &touch, double *hist, const vepd::Contact &c) {
    if (touch == 2) return;    // a bond of the flat list
    // an untouched pair has an empty history (its memory was dropped when the two last
    // separated): it acts only when the two overlap
    if (!touch) {
      const double radsum = radius[i] + radius[j];
      if (vepd::Contact::distance_sq<DIM>(x[i], x[j]) >= radsum * radsum) return;
    }
    pair_step<DIM>(i, j, hist, touch, &c, true);
  });
  // a bond that broke in this step: from the next step on an ordinary contact of the walk
  // above (the flat list skips it until it is made again)
  for (const auto &nt : notes)
    if (nt.what == vepd::BondList::BROKE) {
      const vepd::BondEntry &b = bondlist.entry(nt);
      fix_history->firstflag[b.i][b.slot] = 1;
    }
  end_eval();
}

// The counts and per-atom tallies of the flat list's intact bonds, on the steps that read
// them (as account_bond for the others).
void PairGranVepd::count_bond_list()
{
  for (int g = 0; g < bondlist.groups(); g++) {
    const vepd::Contact &c = bondlist.contact(g);
    for (const auto &b : bondlist.entries(g))
      if (c.intact(b.hist)) count_intact(b.i, b.j, c.id(), b.d_ve, b.d_ep);
  }
}

// At the set-up of every run: the two-sided stability bounds of the packing as it
// stands (every intact bond and every touching pair, undamaged and sticking;
// vepd/stability.h).  At the first run (bonds just made, nothing damaged or sliding)
// velocity Verlet certainly diverges above the "unstable" bound: refused.  Later runs
// may have damaged bonds and sliding contacts, which soften the packing below that
// linearisation: a warning.  Between the two bounds it may diverge: a warning.
void PairGranVepd::check_packing_timestep(bool first)
{
  constexpr int NA = vepd::ParticleStiffness::SIZE;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const double cin = dimension == 2 ? 0.5 : 0.4;
  ksum.assign((size_t) nall * NA, 0.0);
  double lin_overlap[2] = {0.0, 0.0};    // largest overlap / R_min of a linear-law contact
  // the linear-law (unbonded) contacts' normal forces, per unit thickness in 2D
  const double per_t = dimension == 2 ? 1.0 / thickness : 1.0;
  double f_max = 0.0, f_sum = 0.0, f_count = 0.0, ov_max[1] = {0.0}, yield_min[2] = {0.0, 0.0};
  tagint f_i = 0, f_j = 0;
  double ov_rmin = 0.0;
  yield_min[0] = std::numeric_limits<double>::max();
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *const jlist = list->firstneigh[i];
    const int *const touch = fix_history->firstflag[i];
    const double *const allhistory = fix_history->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      if (!touch[jj]) continue;
      const int j = jlist[jj] & NEIGHMASK;
      const double *hist = &allhistory[size_history * jj];
      const vepd::Contact *c;
      vepd::ContactGeometry g;
      vepd::LinearStiffness k;
      double ov;
      if (!(dimension == 2 ? geometry<2>(hist, i, j, c, g) : geometry<3>(hist, i, j, c, g)) ||
          !c->stiffness(hist, g, k, ov))
        continue;
      lin_overlap[0] = MAX(lin_overlap[0], ov / MIN(g.Ri, g.Rj));
      if (c->intact(hist)) {    // its normal yield displacement sigma0t L / E0
        const vepd::VepdParams &bp = c->bond()->params();
        yield_min[0] = MIN(yield_min[0], bp.sigma0t * c->constants(g.Ri, g.Rj).L / bp.E0);
      }
      if (ov > ov_max[0]) ov_max[0] = ov, ov_rmin = MIN(g.Ri, g.Rj);
      if (ov > 0.0) {
        const double f = k.kn * ov * per_t;
        f_sum += f, f_count += 1.0;
        if (f > f_max) f_max = f, f_i = atom->tag[i], f_j = atom->tag[j];
      }
      const double *n = g.n, nj[3] = {-n[0], -n[1], -n[2]};
      vepd::ParticleStiffness::add_contact(&ksum[(size_t) i * NA], dimension, k.kn, k.kt, n, radius[i], cin);
      vepd::ParticleStiffness::add_contact(&ksum[(size_t) j * NA], dimension, k.kn, k.kt, nj, radius[j], cin);
    }
  }
  if (force->newton_pair) {
    rcomm_ksum = 1;
    asphalt_dem::reverse_comm_pair(comm, this);
    rcomm_ksum = 0;
  }
  // the smallest of each bound over the packing, and the atom that sets it
  asphalt_dem::Extreme lo[2] = {{std::numeric_limits<double>::max(), 0, 0},
                                {std::numeric_limits<double>::max(), 0, 0}};
  for (int i = 0; i < nlocal; i++) {
    double ds, du;
    vepd::ParticleStiffness::bounds(&ksum[(size_t) i * NA], rmass[i], radius[i], cin, ds, du);
    if (ds < lo[0].value) lo[0] = {ds, atom->tag[i], 0};
    if (du < lo[1].value) lo[1] = {du, atom->tag[i], 0};
  }
  asphalt_dem::Extreme out[2];
  for (int b = 0; b < 2; b++) out[b] = asphalt_dem::reduce_extreme(world, lo[b], false);
  reduce_locked_forces(f_max, f_i, f_j, f_sum, f_count);
  // at the first run, the bonds stress-free: the overlaps they will feel against their strength
  if (first) {
    struct {
      double value;
      int rank;
    } in{ov_max[0], comm->me}, out{};
    MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
    MPI_Bcast(&ov_rmin, 1, MPI_DOUBLE, out.rank, world);    // that contact's smaller radius
    MPI_Allreduce(&yield_min[0], &yield_min[1], 1, MPI_DOUBLE, MPI_MIN, world);
    const std::string msg = vepd::locked_in_warning(out.value, ov_rmin, yield_min[1], param_path);
    if (!msg.empty() && comm->me == 0) error->warning(FLERR, "Pair gran/vepd: " + msg);
  }
  // an overlap of the linear law is a force locked in from the start (a packing that was
  // not settled, radii changed after the packing): above 5 % of the radius, say so
  MPI_Allreduce(&lin_overlap[0], &lin_overlap[1], 1, MPI_DOUBLE, MPI_MAX, world);
  if (lin_overlap[1] > 0.05 && comm->me == 0)
    error->warning(FLERR,
                   "Pair gran/vepd: unbonded contacts overlap by up to {:.4g} of the smaller radius: their "
                   "linear-law forces start at k_n times that overlap; settle or regenerate the sample "
                   "(tools/make_sample.py keeps them below 0.02)",
                   lin_overlap[1]);
  if (out[0].value >= std::numeric_limits<double>::max()) {    // no contact at all
    dt_packing = pvector[0] = pvector[1] = 0.0;
    return;
  }
  dt_packing = out[0].value;
  pvector[0] = comm->me == 0 ? out[0].value : 0.0;
  pvector[1] = comm->me == 0 ? out[1].value : 0.0;
  report_packing_timestep(out[0].value, out[0].tag, out[1].value, out[1].tag, first);
}

// The unbonded contacts' forces over all ranks (fix wheel/track compares them with its
// load at the first set-up: rig::locked_force_warning), and the log line.
void PairGranVepd::reduce_locked_forces(double largest, tagint i, tagint j, double sum, double count)
{
  const asphalt_dem::Extreme top = asphalt_dem::reduce_extreme(world, {largest, i, 0}, true);
  double loc[2] = {sum, count}, glob[2];
  MPI_Allreduce(loc, glob, 2, MPI_DOUBLE, MPI_SUM, world);
  locked.largest = top.value, locked.count = glob[1], locked.mean = glob[1] > 0.0 ? glob[0] / glob[1] : 0.0;
  locked.i = top.tag;
  locked.j = asphalt_dem::reduce_extreme(world, {largest, j, 0}, true).tag;    // the same owner: its partner
  if (comm->me == 0 && locked.count > 0.0)
    utils::logmesg(lmp,
                   "pair gran/vepd: {:.0f} unbonded contacts: normal forces {:.4g} N{} on average, {:.4g} at "
                   "the most (atoms {} and {})\n",
                   locked.count, locked.mean, dimension == 2 ? "/m" : "", locked.largest, locked.i, locked.j);
}

// The packing's bounds against the time step: the log line, and the error (first run)
// or the warnings.
void PairGranVepd::report_packing_timestep(double stable, tagint tag_stable, double unstable,
                                           tagint tag_unstable, bool first)
{
  const double dt = update->dt;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "pair gran/vepd: time step {:.6g}; the packing is stable below {:.6g} (atom {}) and "
                   "unstable above {:.6g} (atom {})\n",
                   dt, stable, tag_stable, unstable, tag_unstable);
  if (dt_check == 0) return;
  const std::string why = fmt::format(
      "(atom {}: its mass and its contacts' stiffnesses); set timestep {:.6g} or less, below which "
      "the packing is stable",
      tag_unstable, stable);
  if (dt > unstable) {
    if (dt_check == 2 && first)
      error->all(FLERR, "Pair gran/vepd: time step {:.6g} is above the stability limit {:.6g} of the packing {} "
                 "(or 'dt/check warn' to run anyway)", dt, unstable, why);
    else if (comm->me == 0)
      error->warning(FLERR, "Pair gran/vepd: time step {:.6g} is above the stability limit {:.6g} of the "
                     "undamaged, sticking packing {} (a continued run is not refused: damage and sliding "
                     "soften it)", dt, unstable, why);
  } else if (dt > stable && comm->me == 0)
    error->warning(FLERR,
                   "Pair gran/vepd: time step {:.6g} is above the packing's guaranteed-stable bound {:.6g} "
                   "(atom {}) and below its stability limit {:.6g}: the run may become unstable",
                   dt, stable, tag_stable, unstable);
}

int PairGranVepd::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  if (rcomm_ksum) {
    for (int i = first; i < first + n; i++)
      for (int k = 0; k < vepd::ParticleStiffness::SIZE; k++)
        buf[m++] = ksum[(size_t) i * vepd::ParticleStiffness::SIZE + k];
    return m;
  }
  if (!peratom_on) {
    for (int i = first; i < first + n; i++) buf[m++] = tally[i][A_BROKEN];
    return m;
  }
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < NATOM; k++) buf[m++] = tally[i][k];
  return m;
}

void PairGranVepd::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  if (rcomm_ksum) {
    for (int ii = 0; ii < n; ii++)
      for (int k = 0; k < vepd::ParticleStiffness::SIZE; k++)
        ksum[(size_t) list[ii] * vepd::ParticleStiffness::SIZE + k] += buf[m++];
    return;
  }
  if (!peratom_on) {
    for (int ii = 0; ii < n; ii++) tally[list[ii]][A_BROKEN] += buf[m++];
    return;
  }
  for (int ii = 0; ii < n; ii++) {
    double *t = tally[list[ii]];
    // (MAX is a macro: no side effects in its arguments)
    const double intact = buf[m], broken = buf[m + 1], dve = buf[m + 2], dep = buf[m + 3];
    m += NATOM;
    t[A_INTACT] += intact;
    t[A_BROKEN] += broken;
    t[A_DVE] = MAX(t[A_DVE], dve);
    t[A_DEP] = MAX(t[A_DEP], dep);
  }
}

double PairGranVepd::atom_value(int i, int which) const
{
  if (which == A_BROKEN) return atom->dvector[index_broken][i];
  if (!tally || i >= nmax_tally) return 0.0;
  return tally[i][which];
}

// The history of pair (i,j) seen from j: the category's sign per slot (vepd::Contact).
void PairGranVepd::transfer_history(ASPHALT_TRANSFER_HISTORY_ARGS)
{
  const int icat = (int) source[vepd::Contact::CAT] - 1;
  for (int k = 0; k < size_history; k++) target[k] = source[k];
  if (icat < 0 || icat >= (int) categories.size()) return;
  categories[icat].transfer_history(source, target);
}

void PairGranVepd::write_restart(FILE *fp)
{
  write_restart_settings(fp);
}

void PairGranVepd::read_restart(FILE *fp)
{
  read_restart_settings(fp);
}

// The restart record starts with a tag, the per-contact history layout's version and the
// contact law's version, so a file of another layout or law is refused instead of misread
// or continued with other physics (files before the tag began with gap_fraction >= 0;
// layout 2: the layout of vepd::Contact, the linear spring in the bond's Layout::lin slot;
// layout 3: the same slots, a broken bond's Layout::RREF holding r0, the distance its
// linear law pushes from (vepd::Contact::begin_friction), and the law's version stored).
static constexpr double RESTART_TAG = -4.0e7 - 14.0;
static constexpr int HISTORY_LAYOUT = 3;

void PairGranVepd::write_restart_settings(FILE *fp)
{
  const int nc = (int) created.size();
  fwrite(&RESTART_TAG, sizeof(double), 1, fp);
  fwrite(&HISTORY_LAYOUT, sizeof(int), 1, fp);
  const int law = vepd::kLawVersion;
  fwrite(&law, sizeof(int), 1, fp);
  fwrite(&gap_fraction, sizeof(double), 1, fp);
  fwrite(&thickness, sizeof(double), 1, fp);
  fwrite(&break_eps, sizeof(double), 1, fp);
  fwrite(&break_distance, sizeof(double), 1, fp);
  fwrite(&dt_check, sizeof(int), 1, fp);
  fwrite(&softening_check, sizeof(int), 1, fp);
  fwrite(&bonds_created, sizeof(int), 1, fp);
  fwrite(&nc, sizeof(int), 1, fp);
  if (nc) fwrite(created.data(), sizeof(double), nc, fp);
}

void PairGranVepd::read_restart_settings(FILE *fp)
{
  int nc = 0;
  double tag = 0.0;
  int layout = 0, law = 0;
  if (comm->me == 0) {
    utils::sfread(FLERR, &tag, sizeof(double), 1, fp, nullptr, error);
    if (tag == RESTART_TAG) utils::sfread(FLERR, &layout, sizeof(int), 1, fp, nullptr, error);
    if (layout == HISTORY_LAYOUT) utils::sfread(FLERR, &law, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&tag, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&layout, 1, MPI_INT, 0, world);
  MPI_Bcast(&law, 1, MPI_INT, 0, world);
  if (tag != RESTART_TAG || layout != HISTORY_LAYOUT)
    error->all(FLERR,
               "Pair gran/vepd: the restart file was written by another version of asphalt-dem, whose "
               "per-contact history has another layout ({}; this build reads layout {}): continuing it "
               "would misread every bond.  Continue it with the build that wrote it, or start again from "
               "the data file",
               tag == RESTART_TAG ? fmt::format("layout {}", layout) : std::string("before layout 2"),
               HISTORY_LAYOUT);
  if (law != vepd::kLawVersion)
    error->all(FLERR,
               "Pair gran/vepd: the restart file was written with contact law version {}, this build's is {}: "
               "continuing it would mix two laws in one run.  Continue it with the build that wrote it, or "
               "start again from the data file",
               law, vepd::kLawVersion);
  if (comm->me == 0) {
    utils::sfread(FLERR, &gap_fraction, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &thickness, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &break_eps, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &break_distance, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &dt_check, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &softening_check, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &bonds_created, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &nc, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&gap_fraction, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&thickness, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&break_eps, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&break_distance, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&dt_check, 1, MPI_INT, 0, world);
  MPI_Bcast(&softening_check, 1, MPI_INT, 0, world);
  MPI_Bcast(&bonds_created, 1, MPI_INT, 0, world);
  MPI_Bcast(&nc, 1, MPI_INT, 0, world);
  created.assign(nc, 0.0);
  if (nc) {
    if (comm->me == 0) utils::sfread(FLERR, created.data(), sizeof(double), nc, fp, nullptr, error);
    MPI_Bcast(created.data(), nc, MPI_DOUBLE, 0, world);
  }
}

// The per-category tallies of the last counted step, summed over the ranks: per category
// {intact, D_ve > 0, D_ep > 0, sum of D_ve, sum of D_ep, touching} (NTALLY values).
std::vector<double> PairGranVepd::reduced_tallies() const
{
  const int nc = (int) categories.size();
  std::vector<double> local(NTALLY * nc), sum(NTALLY * nc);
  for (int c = 0; c < nc; c++) {
    const double v[NTALLY] = {intact_now[c], dve_now[c], dep_now[c], dve_sum[c], dep_sum[c], touching_now[c]};
    for (int k = 0; k < NTALLY; k++) local[NTALLY * c + k] = v[k];
  }
  MPI_Allreduce(local.data(), sum.data(), NTALLY * nc, MPI_DOUBLE, MPI_SUM, world);
  return sum;
}

// Per category: intact, broken, damaged (D_ve > 0), damaged (D_ep > 0), created; then
// the same five summed over the categories.
std::vector<double> PairGranVepd::global_counts()
{
  const int nc = (int) categories.size();
  const std::vector<double> sum = reduced_tallies();
  std::vector<double> out(NCOUNT * (nc + 1), 0.0);
  for (int c = 0; c < nc; c++) {
    // bonds never form again, so every bond made and no longer intact has broken
    const double *t = &sum[NTALLY * c];
    const double vals[NCOUNT] = {t[0], created[c] - t[0], t[1], t[2], created[c]};
    for (int k = 0; k < NCOUNT; k++) {
      out[NCOUNT * c + k] = vals[k];
      out[NCOUNT * nc + k] += vals[k];
    }
  }
  return out;
}

// Per category: the mean D_ve and D_ep of its intact bonds (0 without bonds) and its
// touching pairs that are not intact bonds; then the same over every category.
std::vector<double> PairGranVepd::global_state()
{
  const int nc = (int) categories.size();
  const std::vector<double> tallies = reduced_tallies();
  std::vector<double> sum(4 * nc);    // {intact, sum D_ve, sum D_ep, touching}
  for (int c = 0; c < nc; c++) {
    const double *t = &tallies[NTALLY * c];
    sum[4 * c] = t[0], sum[4 * c + 1] = t[3], sum[4 * c + 2] = t[4], sum[4 * c + 3] = t[5];
  }
  std::vector<double> out(NSTATE * (nc + 1), 0.0);
  double all[4] = {0.0, 0.0, 0.0, 0.0};
  const auto put = [&](int at, const double *v) {
    out[NSTATE * at + MEAN_DVE] = v[0] > 0.0 ? v[1] / v[0] : 0.0;
    out[NSTATE * at + MEAN_DEP] = v[0] > 0.0 ? v[2] / v[0] : 0.0;
    out[NSTATE * at + TOUCHING] = v[3];
  };
  for (int c = 0; c < nc; c++) {
    put(c, &sum[4 * c]);
    for (int k = 0; k < 4; k++) all[k] += sum[4 * c + k];
  }
  put(nc, all);
  return out;
}

// The contact of local atom i and neighbour j (jj-th in i's list) as it stands, computed
// from the stored state without advancing it.  False if they neither touch nor are bonded.
bool PairGranVepd::contact_info(int i, int j, const double *hist, ContactInfo &c) const
{
  const vepd::Contact *cat;
  vepd::ContactGeometry g;
  vepd::ContactResult res;
  c = ContactInfo();
  if (!(dimension == 2 ? geometry<2>(hist, i, j, cat, g) : geometry<3>(hist, i, j, cat, g)) ||
      !cat->evaluate(hist, g, res))
    return false;
  c.category = cat->id();
  for (int k = 0; k < 3; k++) c.n[k] = g.n[k], c.fs[k] = res.fs[k];
  c.fn = res.fn;
  if (res.bonded) {
    const double *st = cat->bond_state(hist);
    c.bonded = 1;
    c.d_ve = res.bond.d_ve;
    c.d_ep = res.bond.d_ep;
    c.up_n = vepd::BondLaw::u_p_n(st);
    c.kappa_s = st[vepd::Layout::KAPS];
  }
  c.fs_mag = sqrt(c.fs[0] * c.fs[0] + c.fs[1] * c.fs[1] + c.fs[2] * c.fs[2]);
  return true;
}

// For compute pair/local: fforce = normal force / r (force on i = del fforce + shear);
// svector (p1..p10): bonded, normal force (> 0 compression), |shear force|, shear force
// x, y, z on i, D_ve, D_ep, plastic normal displacement, accumulated plastic shear.
double PairGranVepd::single(int i, int j, int /*itype*/, int /*jtype*/, double rsq,
                            double /*factor_coul*/, double /*factor_lj*/, double &fforce)
{
  fforce = 0.0;
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  if (!list || !fix_history || !fix_history->firstvalue) return 0.0;
  // the pair is stored in i's list, or (j local) in j's
  int a = i, b = j;
  const double *hist = nullptr;
  for (int pass = 0; pass < 2 && !hist; pass++) {
    if (pass == 1) {
      if (j >= atom->nlocal) break;
      a = j;
      b = i;
    }
    const int *jlist = list->firstneigh[a];
    for (int jj = 0; jj < list->numneigh[a]; jj++)
      if ((jlist[jj] & NEIGHMASK) == b) {
        hist = &fix_history->firstvalue[a][size_history * jj];
        break;
      }
  }
  ContactInfo c;
  if (!hist || !contact_info(a, b, hist, c)) return 0.0;
  const double sign = (a == i) ? 1.0 : -1.0;    // shear force on i
  fforce = c.fn / sqrt(rsq);
  svector[0] = c.bonded;
  svector[1] = c.fn;
  svector[2] = c.fs_mag;
  for (int k = 0; k < 3; k++) svector[3 + k] = sign * c.fs[k];
  svector[6] = c.d_ve;
  svector[7] = c.d_ep;
  svector[8] = c.up_n;
  svector[9] = c.kappa_s;
  return 0.0;
}

std::vector<double> PairGranVepd::global_stats()
{
  const double local[NSTATS] = {(double) stats.updates, (double) stats.plastic_returns,
                                (double) stats.ep_iterations, (double) stats.substeps,
                                (double) stats.nonconverged, (double) stats.ve_damage_solves};
  std::vector<double> sum(NSTATS);
  MPI_Allreduce(local, sum.data(), NSTATS, MPI_DOUBLE, MPI_SUM, world);
  return sum;
}

PairGranVepd *PairGranVepd::find(LAMMPS *lmp)
{
  int dim = 0;
  Pair *p = lmp->force->pair;
  return p ? static_cast<PairGranVepd *>(p->extract("gran/vepd", dim)) : nullptr;
}

void *PairGranVepd::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "gran/vepd") == 0) return (void *) this;
  return nullptr;
}

double PairGranVepd::memory_usage()
{
  // the per-atom tallies; the bond states are counted by fix neigh/history
  return Pair::memory_usage() + (double) nmax_tally * NATOM * sizeof(double);
}
