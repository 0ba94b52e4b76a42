/* asphalt-dem: fix damping/cundall.  See fix_damping_cundall.h and
   docs/commands/fix_damping_cundall.md. */

#include "fix_damping_cundall.h"

#include "asphalt_cite.h"
#include "lmp_checks.h"

#include "atom.h"
#include "citeme.h"
#include "domain.h"
#include "error.h"
#include "input.h"
#include "memory.h"
#include "respa.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

// Seed Eq. 1-2 per component: F_k <- F_k - gamma |F_k| sign(v_k).  Written as a factor on
// F_k: the damping opposes the velocity, so it shrinks F_k while F_k accelerates the
// particle (F_k v_k > 0) and grows it while F_k brakes it (F_k v_k < 0); no damping at
// rest or without force (sign(0) = 0, as in PFC).
// sign of F_k v_k (0 if it is 0 or NaN); UNKNOWN: not recorded yet
constexpr double UNKNOWN = 2.0;
inline double power_sign(double f, double v)
{
  // through integers: the compiler sets flags instead of branching on the sign, which is
  // as good as random from atom to atom (a branch here cost a misprediction per atom)
  const double p = f * v;
  const int s = (int) (p > 0.0) - (int) (p < 0.0);
  return (double) s;
}

}    // namespace

FixDampingCundallAsphalt::FixDampingCundallAsphalt(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), scale_ivar(-1), nmax(0), atom_scale(nullptr), ilevel_respa(0)
{
  if (lmp->citeme) lmp->citeme->add(asphalt_dem::CITE_SEED);
  if (narg < 5)
    error->all(FLERR,
               "Illegal fix damping/cundall command: expected "
               "'fix ID group damping/cundall gamma_l gamma_a [scale type ratio | scale v_name]'");

  gamma_lin = utils::numeric(FLERR, arg[3], false, lmp);
  gamma_ang = utils::numeric(FLERR, arg[4], false, lmp);
  if (gamma_lin < 0.0 || gamma_lin > 1.0)
    error->all(FLERR, "Fix damping/cundall gamma_l = {} must be in [0,1] (the seed uses 0.05)",
               gamma_lin);
  if (gamma_ang < 0.0 || gamma_ang > 1.0)
    error->all(FLERR, "Fix damping/cundall gamma_a = {} must be in [0,1] (the seed uses 0.05)",
               gamma_ang);

  type_scale.assign(atom->ntypes + 1, 1.0);

  int iarg = 5;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "scale") != 0)
      error->all(FLERR, "Illegal fix damping/cundall keyword '{}': the only keyword is 'scale'",
                 arg[iarg]);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Fix damping/cundall 'scale' needs 'type ratio' or 'v_name'");
    if (utils::strmatch(arg[iarg + 1], "^v_")) {
      scale_var = arg[iarg + 1] + 2;
      iarg += 2;
    } else {
      if (iarg + 2 >= narg)
        error->all(FLERR, "Fix damping/cundall 'scale' needs 'type ratio' or 'v_name'");
      const int itype = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      const double ratio = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (itype < 1 || itype > atom->ntypes)
        error->all(FLERR, "Fix damping/cundall 'scale': atom type {} is not in 1..{}", itype,
                   atom->ntypes);
      if (ratio < 0.0)
        error->all(FLERR, "Fix damping/cundall 'scale': ratio {} must be >= 0", ratio);
      type_scale[itype] = ratio;
      iarg += 3;
    }
  }

  // gamma_a acts on torque and needs the angular velocity (atom_style sphere)
  if (gamma_ang > 0.0 && (!atom->torque_flag || !atom->omega_flag))
    error->all(FLERR,
               "Fix damping/cundall with gamma_a = {} > 0 needs per-atom torque and omega: use "
               "atom_style sphere (or set gamma_a to 0)",
               gamma_ang);

  respa_level_support = 1;

  // the sign of F_k v_k used at the last step, per atom and component (force, torque)
  signs = nullptr;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange = NSIGN;
  for (int i = 0; i < atom->nmax; i++) set_arrays(i);
}

FixDampingCundallAsphalt::~FixDampingCundallAsphalt()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(signs);
  memory->destroy(atom_scale);
}

int FixDampingCundallAsphalt::setmask()
{
  return POST_FORCE | POST_FORCE_RESPA | MIN_POST_FORCE;
}

void FixDampingCundallAsphalt::init()
{
  // one local damping per atom: a second would remove the fraction again (issue 15);
  // LAMMPS's own fix damping/cundall (2023+) counts too
  double shared = 0.0;
  const Fix *other = asphalt_dem::other_fix_on_atoms(lmp, this, "^damping/cundall", false, shared);
  if (other)
    error->all(FLERR,
               "Fix damping/cundall: fix {} ({}) damps {:.0f} atom(s) that fix {} ({}) damps too: their "
               "damping would apply twice; use one damping fix per atom (unfix one of them, or give them "
               "groups that do not share atoms)",
               other->id, other->style, shared, id, style);
  if (!scale_var.empty()) {
    scale_ivar = input->variable->find(scale_var.c_str());
    if (scale_ivar < 0)
      error->all(FLERR, "Variable {} for fix damping/cundall 'scale' does not exist", scale_var);
    if (!input->variable->atomstyle(scale_ivar))
      error->all(FLERR, "Variable {} for fix damping/cundall 'scale' must be atom-style",
                 scale_var);
  }
  if (utils::strmatch(update->integrate_style, "^respa")) {
    ilevel_respa = (dynamic_cast<Respa *>(update->integrate))->nlevels - 1;
    if (respa_level >= 0) ilevel_respa = MIN(respa_level, ilevel_respa);
  }
}

// When a run starts, LAMMPS re-evaluates the step's forces with the full-step velocity,
// where inside a run this fix sees the half-step one: reuse the signs recorded when the
// step was first computed (kept through restart files), so that `run N` twice, or a run
// continued from a restart file, is the same run as one `run 2N`.
void FixDampingCundallAsphalt::setup(int vflag)
{
  if (utils::strmatch(update->integrate_style, "^verlet"))
    apply(true);
  else {
    auto respa = dynamic_cast<Respa *>(update->integrate);
    respa->copy_flevel_f(ilevel_respa);
    post_force_respa(vflag, ilevel_respa, 0);
    respa->copy_f_flevel(ilevel_respa);
  }
}

void FixDampingCundallAsphalt::min_setup(int vflag)
{
  post_force(vflag);
}

void FixDampingCundallAsphalt::post_force(int /*vflag*/)
{
  apply(false);
}

void FixDampingCundallAsphalt::apply(bool resume)
{
  if (scale_ivar >= 0) {
    if (atom->nmax > nmax) {
      memory->destroy(atom_scale);
      nmax = atom->nmax;
      memory->create(atom_scale, nmax, "damping/cundall:atom_scale");
    }
    input->variable->compute_atom(scale_ivar, igroup, atom_scale, 1, 0);
  }

  // one loop per dimension and set-up flag (their tests out of the atom loop)
  if (domain->dimension == 2)
    resume ? damp<2, true>() : damp<2, false>();
  else
    resume ? damp<3, true>() : damp<3, false>();
}

// f_k (1 - g sign(f_k v_k)) (Eq. 1), branch-free; at a set-up (RESUME) the signs of the
// last step before it are used (see setup).  2D: forces in the plane, the torque about z
// (the others stay 0 under enforce2d).
template <int DIM, bool RESUME> void FixDampingCundallAsphalt::damp()
{
  constexpr int FEND = DIM == 2 ? 2 : 3, TBEGIN = DIM == 2 ? 2 : 0;
  const int nlocal = atom->nlocal;
  const int *const mask = atom->mask;
  const int *const type = atom->type;
  double **f = atom->f, **v = atom->v, **t = atom->torque, **w = atom->omega;
  const bool angular = gamma_ang > 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double s = (scale_ivar >= 0) ? atom_scale[i] : type_scale[type[i]];
    const double g = MIN(gamma_lin * s, 1.0);    // a scale may not reverse the force
    const double ga = MIN(gamma_ang * s, 1.0);
    double *const sg = signs[i];
    for (int k = 0; k < FEND; k++) {
      if (!(RESUME && sg[k] != UNKNOWN)) sg[k] = power_sign(f[i][k], v[i][k]);
      f[i][k] *= 1.0 - g * sg[k];
    }
    if (angular)
      for (int k = TBEGIN; k < 3; k++) {
        if (!(RESUME && sg[3 + k] != UNKNOWN)) sg[3 + k] = power_sign(t[i][k], w[i][k]);
        t[i][k] *= 1.0 - ga * sg[3 + k];
      }
  }
}

// ---- per-atom signs: they move with the atoms and go into restart files

void FixDampingCundallAsphalt::grow_arrays(int nmax_new)
{
  memory->grow(signs, nmax_new, NSIGN, "damping/cundall:signs");
}

void FixDampingCundallAsphalt::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < NSIGN; k++) signs[j][k] = signs[i][k];
}

void FixDampingCundallAsphalt::set_arrays(int i)
{
  for (int k = 0; k < NSIGN; k++) signs[i][k] = UNKNOWN;
}

int FixDampingCundallAsphalt::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NSIGN; k++) buf[k] = signs[i][k];
  return NSIGN;
}

int FixDampingCundallAsphalt::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NSIGN; k++) signs[nlocal][k] = buf[k];
  return NSIGN;
}

int FixDampingCundallAsphalt::pack_restart(int i, double *buf)
{
  buf[0] = NSIGN + 1;    // LAMMPS's per-atom restart layout: the count first
  for (int k = 0; k < NSIGN; k++) buf[1 + k] = signs[i][k];
  return NSIGN + 1;
}

void FixDampingCundallAsphalt::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int n = 0; n < nth; n++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < NSIGN; k++) signs[nlocal][k] = extra[nlocal][m++];
}

int FixDampingCundallAsphalt::maxsize_restart()
{
  return NSIGN + 1;
}

int FixDampingCundallAsphalt::size_restart(int /*nlocal*/)
{
  return NSIGN + 1;
}

void FixDampingCundallAsphalt::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == ilevel_respa) post_force(vflag);
}

void FixDampingCundallAsphalt::min_post_force(int vflag)
{
  post_force(vflag);
}

double FixDampingCundallAsphalt::memory_usage()
{
  return (double) nmax * sizeof(double) + (double) atom->nmax * NSIGN * sizeof(double);
}
