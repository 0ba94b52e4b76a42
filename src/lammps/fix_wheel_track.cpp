/* asphalt-dem: fix wheel/track.  See fix_wheel_track.h, docs/commands/fix_wheel_track.md
   and docs/architecture.md.  The adapter of src/rig: atoms, MPI sums, messages; each
   particle-surface contact is vepd::Contact (WALL kind: L = R_i, A_c = 2 R_i t, seed
   Eqs. 21-23) with the full tangential history per atom and surface (as fix wall/gran). */

#include "fix_wheel_track.h"

#include "asphalt_cite.h"
#include "lmp_checks.h"
#include "lmp_compat.h"
#include "lmp_parameters.h"
#include "rig/messages.h"
#include "mpi_extreme.h"
#include "pair_gran_vepd.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;

/* fix ID group wheel/track [file material_1 ... material_N] keyword value ... */
FixWheelTrack::FixWheelTrack(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), warned_full(false), wheel_clear(0.0), gauge_step(-1), nhist(0), store(nullptr)
{
  if (lmp->citeme) lmp->citeme->add(asphalt_dem::CITE_SEED);
  for (double &v : gauge_now) v = 0.0;
  rig.settings.dim = domain->dimension;    // 3: the rolling wheel (before the keywords: their units)
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix wheel/track requires atom_style sphere (radius, omega, torque)");
  const int first = parse_file_arguments(narg, arg);
  try {
    const rig::Keywords table = rig::wheel_track_keywords(rig.settings);
    table.parse(std::vector<std::string>(arg, arg + narg), first);
    rig::check(rig.settings, table);
  } catch (rig::KeywordError &e) {
    error->all(FLERR, e.what());
  }
  // section yes: the 2D rig on a slice that repeats along z (its thickness: the box's)
  if (rig.settings.section && !domain->zperiodic)
    error->all(FLERR, "Fix wheel/track section yes needs a box periodic along z (boundary f f p): the slice "
               "repeats along the travel, and the section's rig has no end walls");
  rig.program = rig::LoadProgram(rig.settings.load, update->dt);

  vector_flag = 1;
  size_vector = rig::NOUT;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
  nhist = vepd::Contact::wall_history_size(domain->dimension);
  create_attribute = 1;    // atoms created later start without history (set_arrays)
  define_output_variables();
}

/* The per-atom wall history, one slot block per surface, in an internal store fix
   <ID>_WALLS that LAMMPS grows, sorts, migrates and restarts (as fix wall/gran's). */
void FixWheelTrack::post_constructor()
{
  store = asphalt_dem::add_peratom_store(lmp, std::string(id) + "_WALLS", rig.nsurf() * nhist);
}

FixWheelTrack::~FixWheelTrack()
{
  const std::string sid = std::string(id) + "_WALLS";
  if (modify->nfix && modify->find_fix(sid) >= 0) modify->delete_fix(sid);
}

void FixWheelTrack::set_arrays(int i)
{
  for (int k = 0; k < rig.nsurf() * nhist; k++) asphalt_dem::peratom_store(store)[i][k] = 0.0;
}

rig::LocalParticles FixWheelTrack::particles() const
{
  // (the rig's dimension: a section on a 3D slice measures the spheres as the 2D rig does)
  return {atom->nlocal, rig.dim(), atom->x, atom->radius, atom->mask, groupbit};
}

/* The optional 'file material_1 ... material_N' (else the pair's): read and kept to be
   checked against the pair's at init.  Returns the index of the first keyword. */
int FixWheelTrack::parse_file_arguments(int narg, char **arg)
{
  rig::RigSettings scratch;
  const rig::Keywords table = rig::wheel_track_keywords(scratch);
  if (narg <= 3 || table.has(arg[3])) return 3;
  const int ntypes = atom->ntypes;
  int nmat = 0;
  while (4 + nmat < narg && nmat < ntypes && !table.has(arg[4 + nmat])) nmat++;
  if (nmat != ntypes)
    error->all(FLERR,
               "Illegal fix wheel/track command: got {} material name(s), expected 'fix ID group "
               "wheel/track [<file> <material for each of the {} atom types>] [keyword value ...]' (or "
               "no file: the rig then takes the parameter file and materials of pair gran/vepd)",
               nmat, ntypes);
  type_material.assign(ntypes + 1, "");
  for (int i = 1; i <= ntypes; i++) type_material[i] = arg[3 + i];
  const vepd::ParameterSet params = asphalt_dem::read_parameters(lmp, arg[3], "Fix wheel/track", param_path);
  asphalt_dem::require_materials(lmp, params, type_material, "Fix wheel/track");
  file_walls = asphalt_dem::wall_laws(lmp, params, type_material, "Fix wheel/track");
  return 4 + ntypes;
}

/* Every output by name, <ID>_<name>: an internal-style variable set after every force
   evaluation (read exactly: an equal-style one referenced in a formula passes through 15
   printed digits), except the gauges and outlines, which measure the atoms (collective)
   and are equal-style f_ID[n], measured only when read.  Docs: Output. */
void FixWheelTrack::define_output_variables()
{
  for (int n = 0; n < rig::NOUT; n++) input->variable->set(rig::output_variable(id, n, true));
}

void FixWheelTrack::update_output_variables()
{
  for (int n = 0; n < rig::NOUT; n++)
    if (output_var[n] >= 0) input->variable->internal_set(output_var[n], rig.output(n, gauge_now));
}

int FixWheelTrack::setmask()
{
  return POST_FORCE;
}

void FixWheelTrack::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix wheel/track does not support run_style respa");
  // one rig: a second one would apply its plate, walls and wheel again (issue 15)
  double shared = 0.0;
  const Fix *other = asphalt_dem::other_fix_on_atoms(lmp, this, "^wheel/track$", true, shared);
  if (other)
    error->all(FLERR,
               "Fix wheel/track: fix {} is a second wheel/track rig (this one is fix {}): its plate, walls "
               "and wheel would act on the sample again; use one fix wheel/track (unfix one of them)",
               other->id, id);
  init_walls();
  // the output variables' indices (-1: deleted by the deck)
  output_var.assign(rig::NOUT, -1);
  for (int n = 0; n < rig::NOUT; n++) {
    const int iv = input->variable->find(rig::output_variable(id, n, false).c_str());
    if (iv >= 0 && input->variable->internalstyle(iv)) output_var[n] = iv;
  }
}

/* One source of the wall laws, materials and thickness: pair gran/vepd when active (the
   fix's own file, if given, must agree with it), else the fix's file. */
void FixWheelTrack::init_walls()
{
  rig::RigSettings &s = rig.settings;
  std::vector<vepd::LinearParams> laws = file_walls;
  PairGranVepd *pair = PairGranVepd::find(lmp);
  if (pair) {
    // (3D: no slab; A_c = pi R^2, seed Eq. 21)
    const std::string msg = s.dim == 2 && !s.section ? rig::adopt_thickness(s, pair->thickness_2d()) : std::string();
    if (!msg.empty()) error->all(FLERR, msg);
    const std::vector<std::string> &pm = pair->type_materials();
    laws = asphalt_dem::wall_laws(lmp, *pair->parameter_set(), pm, "Fix wheel/track (pair gran/vepd's file)");
    for (int i = 1; i < (int) type_material.size(); i++) {
      const std::string msg = rig::wall_law_disagreement(i, type_material[i], file_walls[i - 1], param_path, pm[i],
                                                         laws[i - 1], pair->parameter_file());
      if (!msg.empty()) error->all(FLERR, msg);
    }
  } else if (laws.empty())
    error->all(FLERR, "Fix wheel/track needs a parameter file and materials ('fix ID group wheel/track <file> "
               "<material for each atom type> ...') when pair_style gran/vepd is not active");
  if (s.section) s.thickness = domain->zprd;    // the load and forces per unit thickness of the slice
  walls.clear();
  plate_walls.clear();
  for (int t = 0; t < (int) laws.size(); t++) {
    walls.emplace_back(vepd::Contact::WALL, domain->dimension, t, laws[t], nullptr, update->dt, s.thickness);
    if (s.plate_mu >= 0.0) {    // keyword plate/mu: the plate's own friction, the wall law otherwise
      vepd::LinearParams plate = laws[t];
      plate.mu = s.plate_mu;
      plate_walls.emplace_back(vepd::Contact::WALL, domain->dimension, t, plate, nullptr, update->dt, s.thickness);
    }
  }
}

/* The rig's geometry from the keywords and, where not given, from the group's atoms. */
void FixWheelTrack::set_geometry()
{
  double lo[6], glo[6], n, count, cover[2], glob[2];    // see rig::local_extent
  rig::local_extent(particles(), lo, n);
  MPI_Allreduce(lo, glo, 6, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&n, &count, 1, MPI_DOUBLE, MPI_SUM, world);
  if (count == 0.0) error->all(FLERR, "Fix wheel/track: group {} has no atoms", group->names[igroup]);
  rig::RigGeometry g;
  try {
    g = rig::lay_out(rig.settings, {glo[0], -glo[1], -glo[2], glo[3], glo[4], -glo[5]});
  } catch (rig::KeywordError &e) {
    error->all(FLERR, e.what());
  }
  // some centre must be under the wheel; the lowest bottom that clears every particle
  // (3D: the cylinder at the low end of its stroke, where the load is ramped up)
  rig::local_wheel_cover(particles(), g.wheel_x0(), g.wheel_x1(), cover, g.wheel_r, g.wheel_zmid - 0.5 * g.travel);
  MPI_Allreduce(cover, glob, 2, MPI_DOUBLE, MPI_MAX, world);
  wheel_clear = glob[1];
  const double wheel_y = rig.settings.wheel_y.or_else(wheel_clear);
  const std::string msg = rig::wheel_position_error(g, glob[0] != 0.0, wheel_y, group->names[igroup]);
  if (!msg.empty()) error->all(FLERR, msg);
  rig.set_geometry(g, wheel_y);
  if (comm->me == 0) utils::logmesg(lmp, rig::describe(rig.settings, g, wheel_y));
}

/* Plate, walls and wheel (its bottom, sides and corners) must not overlap the particles
   at the start beyond overlap/tol radii. */
void FixWheelTrack::check_overlaps()
{
  double worst[rig::NSURF], gworst[rig::NSURF];
  rig.local_start_overlaps(particles(), worst);
  MPI_Allreduce(worst, gworst, rig::NSURF, MPI_DOUBLE, MPI_MAX, world);
  const std::string msg = rig::start_overlap_error(gworst, rig.settings, rig.geometry, rig.wheel_y, wheel_clear);
  if (!msg.empty()) error->all(FLERR, msg);
}

void FixWheelTrack::setup(int /*vflag*/)
{
  if (!rig.geometry_set) {
    set_geometry();
    check_overlaps();
    // the packing's locked-in forces (pair gran/vepd measured them at this set-up) against the
    // load (2D, N/m; 3D with a force load, N; a 3D pressure has no force to compare before
    // the patch is measured)
    PairGranVepd *pair = PairGranVepd::find(lmp);
    if (pair && comm->me == 0 && (rig.settings.dim == 2 || rig.settings.pressure == 0.0)) {
      const PairGranVepd::LockedForces &L = pair->locked_forces();
      // (section yes: a sphere's force per unit thickness of the slice, as the load's)
      const double per = rig.settings.section ? rig.settings.thickness : 1.0;
      const std::string msg = rig::locked_force_warning(L.largest / per, L.i, L.j, rig.settings.load.load);
      if (!msg.empty()) error->warning(FLERR, msg);
    }
  }
  rig.setup(update->ntimestep, update->dt);
  gauge_step = -1;    // atoms may have moved (displace_atoms, run 0) at the same step
  // forces at the start of the run; no history update (as wall/gran)
  contacts_now(false);
  update_output_variables();
}

/* fix dt/reset (or another dt change during a run): rebase the loading clock */
void FixWheelTrack::reset_dt()
{
  if (rig.clock.started) rig.clock.rebase(update->ntimestep, update->dt);
}

void FixWheelTrack::post_force(int /*vflag*/)
{
  rig.move_wheel(update->dt);
  contacts_now(true);
  const rig::StepEvents ev = rig.after_contacts(update->ntimestep, update->dt);
  if (ev.spin_unstable) error->all(FLERR, rig::spin_unstable_error(rig, update->ntimestep, update->dt));
  if (ev.full) {
    double measured[rig::NMEASURED];
    measure_gauges(measured);
    rig.set_outline_reference(measured);
    if (comm->me == 0) utils::logmesg(lmp, rig::full_load_message(rig, update->ntimestep));
  }
  if (ev.carried || ev.lagging) {
    // carried, or (a warning) lagging: a servo behind a creeping sample never gets there
    const std::string msg = rig::follow_message(rig, ev.carried, update->ntimestep, update->dt);
    if (comm->me == 0 && ev.carried && !msg.empty()) utils::logmesg(lmp, msg);
    if (comm->me == 0 && ev.lagging) error->warning(FLERR, msg);
  }
  update_output_variables();
}

/* A run that applied the full load but whose wheel does not carry it yet says so. */
void FixWheelTrack::post_run()
{
  const rig::LoadSettings &L = rig.settings.load;
  if (!rig.clock.started || !rig.full || rig.followed || warned_full || L.cyclic) return;
  warned_full = true;
  if (comm->me == 0) error->warning(FLERR, rig::unfinished_full_load(rig));
}

/* The contact loop compiled for the particles' dimension and the rig's surfaces: 2D;
   3D with the rolling wheel; 3D with the 2D section's rig (section yes). */
void FixWheelTrack::contacts_now(bool update_history)
{
  if (domain->dimension == 2) contacts<2, rig::NSURF_2D>(update_history);
  else if (rig.nsurf() == rig::NSURF) contacts<3, rig::NSURF>(update_history);
  else contacts<3, rig::NSURF_2D>(update_history);
}

/* Forces of the plate, the walls and the wheel on the group's atoms; the reactions go
   to rig.reactions (identical on every rank).  NS: the rig's surfaces (rig::surface_count). */
template <int DIM, int NS> void FixWheelTrack::contacts(bool update_history)
{
  constexpr bool PATCH = NS == rig::NSURF;                   // the rolling wheel's contact patch
  constexpr int NH = NS * (DIM == 2 ? 1 : 3);                 // vepd::Contact::wall_history_size
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius;
  const int *type = atom->type, *mask = atom->mask;
  const double dt = update->dt;
  double **hist = asphalt_dem::peratom_store(store);
  const auto &surf = rig.surfaces();
  double local[rig::Reactions::COUNT] = {};
  // 3D: the wheel's contact patch, the touching spheres' extents within the wheel's width
  double patch[4] = {INFINITY, INFINITY, INFINITY, INFINITY};
  const double wx0 = rig.geometry.wheel_x0(), wx1 = rig.geometry.wheel_x1();
  asphalt_dem::Extreme inside{0.0, 0, 0};    // the deepest centre inside a surface
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double R = radius[i];
    if (rig.clear(x[i], R)) {    // most of a sample: far from every surface
      if (update_history)
        for (int k = 0; k < NH; k++) hist[i][k] = 0.0;
      continue;
    }
    const vepd::Contact &wall_law = walls[type[i] - 1];
    for (int s = 0; s < NS; s++) {
      const vepd::Contact &wall =
          (s == rig::PLATE && !plate_walls.empty()) ? plate_walls[type[i] - 1] : wall_law;
      double *const h = hist[i] + s * (NH / NS);
      rig::SurfaceContact sc;
      if (!rig.active(s) || !surf[s]->contact(x[i], R, sc)) {
        if (update_history) wall.clear(h);
        continue;
      }
      if (sc.overlap >= R) {
        local[rig::Reactions::INSIDE] += 1.0;
        if (sc.overlap / R > inside.value) inside = {sc.overlap / R, atom->tag[i], s};
      }
      double vs[3];
      surf[s]->velocity_at(sc.point, vs);
      vepd::ContactResult res;
      constexpr auto WALL = vepd::Contact::WALL;
      wall.compute_kind<DIM, WALL>(h, vepd::Contact::wall_geometry(sc.n, sc.overlap, R),
                                   wall.constants_of<DIM, WALL>(R, 0.0), {v[i], omega[i]}, {vs, nullptr}, dt,
                                   update_history, res, nullptr);
      f[i][0] += res.f[0];
      f[i][1] += res.f[1];
      torque[i][2] += res.ti[2];
      if (DIM == 3) {
        f[i][2] += res.f[2];
        torque[i][0] += res.ti[0];
        torque[i][1] += res.ti[1];
        if (PATCH && s == rig::WHEEL) {
          patch[0] = std::min(patch[0], std::max(x[i][0] - R, wx0));
          patch[1] = std::min(patch[1], -std::min(x[i][0] + R, wx1));
          patch[2] = std::min(patch[2], x[i][2] - R);
          patch[3] = std::min(patch[3], -(x[i][2] + R));
        }
      }
      double arm[3] = {0.0, 0.0, 0.0};    // (the rolling wheel: the lever about its axle)
      if (PATCH && s == rig::WHEEL)
        for (int k = 0; k < 3; k++) arm[k] = sc.point[k] - surf[s]->centre()[k];
      rig::tally_reaction(s, res.f, std::max(res.k.kn, res.k.kt), local, PATCH && s == rig::WHEEL ? arm : nullptr);
    }
  }
  MPI_Allreduce(local, rig.reactions.s, rig::Reactions::COUNT, MPI_DOUBLE, MPI_SUM, world);
  if (PATCH) MPI_Allreduce(patch, rig.reactions.patch, 4, MPI_DOUBLE, MPI_MIN, world);
  // a centre inside a surface has passed through it: the nearest face may now be the far
  // one, and the particle would be pushed out of the mould
  if (rig.reactions.s[rig::Reactions::INSIDE] > 0.0) {
    const asphalt_dem::Extreme worst = asphalt_dem::reduce_extreme(world, inside, true);
    error->all(FLERR, rig::inside_error(worst.tag, worst.label, worst.value, update->ntimestep));
  }
}

/* The sample's outline at the gauge height, gauge_y -+ band (measured[0] = left x, [1] =
   right x; +-inf if none), then per bin of the outline over the height (2D): the ends of
   the sample's material there (rig::outline_profile). */
void FixWheelTrack::measure_gauges(double measured[rig::NMEASURED])
{
  // an outline needs the runs of its band's chords over all ranks (rig::outline_profile),
  // on the steps that read the outputs and at the full-load event; the profile in 2D only
  const rig::LocalParticles p = particles();
  std::vector<double> mine;
  rig::local_gauge_chords(p, rig.geometry.gauge_y, rig.settings.gauge_band, mine);
  // (the rig's dimension: a section on a slice of spheres is the 2D rig)
  if (rig.dim() == 2) rig::local_outline_chords(p, rig.profile_y0(), rig.profile_y1(), mine);
  // the widest chord over the ranks, then each rank's runs with it, gathered and merged
  // (exactly what one rank would find from all the chords; a few runs per band and side)
  double gap_local = rig::widest_chord(mine), gap = 0.0;
  MPI_Allreduce(&gap_local, &gap, 1, MPI_DOUBLE, MPI_MAX, world);
  std::vector<double> runs;
  rig::local_outline_runs(mine, 0.5 * (rig.geometry.sample_xlo + rig.geometry.sample_xhi), gap, runs);
  int n = (int) runs.size();
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int r = 1; r < comm->nprocs; r++) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all((size_t) offsets.back() + counts.back());
  MPI_Allgatherv(runs.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, world);
  double out[2 * (rig::OUTLINE_BINS + 1)];
  rig::outline_from_runs(all, gap, out);
  measured[0] = out[2 * rig::GAUGE_BIN];
  measured[1] = out[2 * rig::GAUGE_BIN + 1];
  for (int k = 0; k < 2 * rig::OUTLINE_BINS; k++) measured[2 + k] = out[k];
}

double FixWheelTrack::compute_vector(int n)
{
  if (rig.measurable(n) && gauge_step != update->ntimestep) {    // collective: called on every rank
    measure_gauges(gauge_now);
    gauge_step = update->ntimestep;
  }
  return rig.output(n, gauge_now);
}

/* ---- global restart: the rig geometry and the wheel's state ---- */

void FixWheelTrack::write_restart(FILE *fp)
{
  const std::vector<double> list = rig.pack();
  if (comm->me == 0) {
    const int size = (int) (list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

void FixWheelTrack::restart(char *buf)
{
  const auto *list = reinterpret_cast<const double *>(buf);
  try {
    const bool had_geometry = rig.unpack(list);
    const std::string msg = had_geometry ? rig::restart_geometry_warning(rig.settings, rig.geometry) : "";
    if (!msg.empty() && comm->me == 0) error->warning(FLERR, msg);
    if (!rig.profile_restored && comm->me == 0)
      error->warning(FLERR, "Fix wheel/track: the restart file was written by an earlier build without the "
                            "outline over the height: bulge_left, bulge_right and their means stay 0 in this "
                            "run (the gauges are restored)");
  } catch (rig::KeywordError &e) {
    error->all(FLERR, e.what());
  }
}
