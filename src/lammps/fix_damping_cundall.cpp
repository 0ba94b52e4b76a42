/* asphalt-dem: fix damping/cundall.  See fix_damping_cundall.h and
   docs/commands/fix_damping_cundall.md. */

#include "fix_damping_cundall.h"

#include "asphalt_cite.h"
#include "lmp_checks.h"

#include "atom.h"
#include "citeme.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "respa.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <cmath>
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
    Fix(lmp, narg, arg), scale_ivar(-1), nmax(0), atom_scale(nullptr), ilevel_respa(0), integrate(0),
    inertia(0.4), gravity(false), gmag(0.0), gdir{0.0, 0.0, 0.0}, gacc{0.0, 0.0, 0.0}, dtv(0.0), dtf(0.0)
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
    if (strcmp(arg[iarg], "integrate") == 0) {
      if (iarg + 1 >= narg || (strcmp(arg[iarg + 1], "sphere") != 0 && strcmp(arg[iarg + 1], "disc") != 0))
        error->all(FLERR, "Fix damping/cundall 'integrate' needs 'sphere' or 'disc' (as fix nve/sphere [disc])");
      integrate = strcmp(arg[iarg + 1], "disc") == 0 ? 2 : 1;
      inertia = integrate == 2 ? 0.5 : 0.4;
      if (integrate == 2 && domain->dimension != 2)
        error->all(FLERR, "Fix damping/cundall 'integrate disc' is for 2D (as fix nve/sphere disc): use "
                          "'integrate sphere' in 3D");
      iarg += 2;
      continue;
    }
    if (strcmp(arg[iarg], "gravity") == 0) {
      if (iarg + 4 >= narg)
        error->all(FLERR, "Fix damping/cundall 'gravity' needs 'G X Y Z' (as fix gravity G vector X Y Z)");
      gmag = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      for (int k = 0; k < 3; k++) gdir[k] = utils::numeric(FLERR, arg[iarg + 2 + k], false, lmp);
      const double len2 = gdir[0] * gdir[0] + gdir[1] * gdir[1] + (domain->dimension == 3 ? gdir[2] * gdir[2] : 0.0);
      if (!(len2 > 0.0))
        error->all(FLERR, "Fix damping/cundall 'gravity': the direction {} {} {} has no length{}", gdir[0],
                   gdir[1], gdir[2], domain->dimension == 2 ? " in the plane (2D)" : "");
      gravity = true;
      iarg += 5;
      continue;
    }
    if (strcmp(arg[iarg], "scale") != 0)
      error->all(FLERR,
                 "Illegal fix damping/cundall keyword '{}': the keywords are 'scale', 'integrate' and 'gravity'",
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

  if (gravity && !integrate)
    error->all(FLERR, "Fix damping/cundall 'gravity' is for 'integrate' (the weight added in its walk); "
                      "without it, use fix gravity");
  if (integrate && !atom->radius_flag)
    error->all(FLERR, "Fix damping/cundall 'integrate' needs per-atom radius: use atom_style sphere");
  if (integrate) time_integrate = 1;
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
  if (integrate) return INITIAL_INTEGRATE | FINAL_INTEGRATE;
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
    if (integrate)
      error->all(FLERR, "Fix damping/cundall 'integrate' needs run_style verlet (or use fix nve/sphere and this "
                        "fix without 'integrate')");
    ilevel_respa = (dynamic_cast<Respa *>(update->integrate))->nlevels - 1;
    if (respa_level >= 0) ilevel_respa = MIN(respa_level, ilevel_respa);
  }
  if (integrate) {
    // integrated twice, or weighed twice, the atoms would move wrongly without a word
    for (int k = 0; k < modify->nfix; k++) {
      const Fix *f = modify->fix[k];
      if (f == this) continue;
      const double both = asphalt_dem::shared_atoms(lmp, groupbit, f->groupbit);
      if (f->time_integrate && both > 0.0)
        error->all(FLERR,
                   "Fix damping/cundall with 'integrate': fix {} ({}) integrates {:.0f} of its atoms too: they "
                   "would move twice per step; unfix it (this fix replaces fix nve/sphere)",
                   f->id, f->style, both);
      if (gravity && utils::strmatch(f->style, "^gravity") && both > 0.0)
        error->all(FLERR,
                   "Fix damping/cundall with 'gravity': fix {} ({}) weighs {:.0f} of its atoms too: their "
                   "weight would count twice; unfix one of them",
                   f->id, f->style, both);
    }
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && atom->radius[i] == 0.0)
        error->one(FLERR, "Fix damping/cundall 'integrate' needs extended particles (atom {} has radius 0)",
                   atom->tag[i]);
    reset_dt();
    if (gravity) {
      // as fix gravity's `vector` style: the unit direction (in the plane in 2D) times G
      const bool two = domain->dimension == 2;
      const double len = sqrt(gdir[0] * gdir[0] + gdir[1] * gdir[1] + (two ? 0.0 : gdir[2] * gdir[2]));
      gacc[0] = gmag * (gdir[0] / len);
      gacc[1] = gmag * (gdir[1] / len);
      gacc[2] = two ? gmag * 0.0 : gmag * (gdir[2] / len);
    }
  }
}

void FixDampingCundallAsphalt::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

// When a run starts, LAMMPS re-evaluates the step's forces with the full-step velocity,
// where inside a run this fix sees the half-step one: reuse the signs recorded when the
// step was first computed (kept through restart files), so that `run N` twice, or a run
// continued from a restart file, is the same run as one `run 2N`.
void FixDampingCundallAsphalt::setup(int vflag)
{
  if (integrate) {
    // the set-up forces as the separate fixes leave them: the weight, the damping, the
    // plane (the first half-kick uses them)
    if (gravity) add_weight();
    apply(true);
    if (domain->dimension == 2) zero_plane();
    return;
  }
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
  // (LAMMPS calls every fix's min_setup; with integrate the fix sits out a minimization,
  // and keeps the signs of the last step for the next run)
  if (integrate) return;
  post_force(vflag);
}

void FixDampingCundallAsphalt::post_force(int /*vflag*/)
{
  apply(false);
}

void FixDampingCundallAsphalt::apply_scale_variable()
{
  if (atom->nmax > nmax) {
    memory->destroy(atom_scale);
    nmax = atom->nmax;
    memory->create(atom_scale, nmax, "damping/cundall:atom_scale");
  }
  input->variable->compute_atom(scale_ivar, igroup, atom_scale, 1, 0);
}

void FixDampingCundallAsphalt::apply(bool resume)
{
  if (scale_ivar >= 0) apply_scale_variable();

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
  const int nlocal = atom->nlocal;
  const int *const mask = atom->mask;
  const int *const type = atom->type;
  double **f = atom->f, **v = atom->v, **t = atom->torque, **w = atom->omega;
  const bool angular = gamma_ang > 0.0;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) damp_atom<DIM, RESUME>(i, f[i], v[i], t[i], w[i], type, angular);
}

// one atom's Eq. 1-2, the signs recorded (RESUME: those of the last step, when known)
template <int DIM, bool RESUME>
inline void FixDampingCundallAsphalt::damp_atom(int i, double *f, const double *v, double *t, const double *w,
                                                const int *type, bool angular)
{
  constexpr int FEND = DIM == 2 ? 2 : 3, TBEGIN = DIM == 2 ? 2 : 0;
  const double s = (scale_ivar >= 0) ? atom_scale[i] : type_scale[type[i]];
  const double g = MIN(gamma_lin * s, 1.0);    // a scale may not reverse the force
  const double ga = MIN(gamma_ang * s, 1.0);
  double *const sg = signs[i];
  for (int k = 0; k < FEND; k++) {
    if (!(RESUME && sg[k] != UNKNOWN)) sg[k] = power_sign(f[k], v[k]);
    f[k] *= 1.0 - g * sg[k];
  }
  if (angular)
    for (int k = TBEGIN; k < 3; k++) {
      if (!(RESUME && sg[3 + k] != UNKNOWN)) sg[3 + k] = power_sign(t[k], w[k]);
      t[k] *= 1.0 - ga * sg[3 + k];
    }
}

// fix nve/sphere's half-kick of one atom (its arithmetic, in its order)
inline void FixDampingCundallAsphalt::half_kick(double *v, const double *f, double *w, const double *t, double m,
                                                double r) const
{
  const double dtfm = dtf / m;
  v[0] += dtfm * f[0];
  v[1] += dtfm * f[1];
  v[2] += dtfm * f[2];
  const double dtirotate = (dtf / inertia) / (r * r * m);
  w[0] += dtirotate * t[0];
  w[1] += dtirotate * t[1];
  w[2] += dtirotate * t[2];
}

// ---- integrate: fix nve/sphere's velocity Verlet, with the damping (and the weight)
// applied in the second half-kick's walk (Eqs. 1-2 on the step's full force, as the
// post_force fix does)

void FixDampingCundallAsphalt::initial_integrate(int /*vflag*/)
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **w = atom->omega, **t = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  // (fix nve/sphere's order: the velocity's half-kick, the drift, then the spin's)
  const double dtfrotate = dtf / inertia;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / rmass[i];
    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
    v[i][2] += dtfm * f[i][2];
    x[i][0] += dtv * v[i][0];
    x[i][1] += dtv * v[i][1];
    x[i][2] += dtv * v[i][2];
    const double dtirotate = dtfrotate / (radius[i] * radius[i] * rmass[i]);
    w[i][0] += dtirotate * t[i][0];
    w[i][1] += dtirotate * t[i][1];
    w[i][2] += dtirotate * t[i][2];
  }
}

void FixDampingCundallAsphalt::final_integrate()
{
  if (scale_ivar >= 0) apply_scale_variable();
  if (domain->dimension == 2)
    gravity ? damp_and_kick<2, true>() : damp_and_kick<2, false>();
  else
    gravity ? damp_and_kick<3, true>() : damp_and_kick<3, false>();
}

// per atom, in the order of the separate fixes: the weight (fix gravity), the damping
// (Eq. 1, the signs recorded as in damp<DIM, false>), the plane (fix enforce2d: zero z
// force, velocity and x, y spin and torque), the half-kick (fix nve/sphere)
template <int DIM, bool GRAVITY> void FixDampingCundallAsphalt::damp_and_kick()
{
  double **v = atom->v, **f = atom->f, **w = atom->omega, **t = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask, *type = atom->type;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  const bool angular = gamma_ang > 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if constexpr (GRAVITY) add_weight_atom(f[i], rmass[i]);
    damp_atom<DIM, false>(i, f[i], v[i], t[i], w[i], type, angular);
    if constexpr (DIM == 2) zero_plane_atom(v[i], f[i], w[i], t[i]);
    half_kick(v[i], f[i], w[i], t[i], rmass[i], radius[i]);
  }
}

// fix gravity's force on one atom (m times the acceleration, component by component)
inline void FixDampingCundallAsphalt::add_weight_atom(double *f, double m) const
{
  f[0] += m * gacc[0];
  f[1] += m * gacc[1];
  f[2] += m * gacc[2];
}

// fix enforce2d's zeros on one atom
inline void FixDampingCundallAsphalt::zero_plane_atom(double *v, double *f, double *w, double *t)
{
  v[2] = 0.0;
  f[2] = 0.0;
  w[0] = w[1] = 0.0;
  t[0] = t[1] = 0.0;
}

void FixDampingCundallAsphalt::add_weight()
{
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) add_weight_atom(atom->f[i], atom->rmass[i]);
}

void FixDampingCundallAsphalt::zero_plane()
{
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) zero_plane_atom(atom->v[i], atom->f[i], atom->omega[i], atom->torque[i]);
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
