// rig/wheel_track.h -- the modified wheel-tracking rig (seed section 2, section 3.3,
// Figs. 1, 6, 7) as LAMMPS-free data and rules: the settings and their keyword table,
// the geometry laid out from the sample, the surfaces (plate, walls, wheel), the load
// program, the wheel's state, the reactions, the outputs by name, the restart record.
// fix wheel/track (src/lammps) is the adapter: atoms, MPI sums, messages.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rig/keywords.h"
#include "rig/load_program.h"
#include "rig/surface.h"

namespace rig {

struct Optional {
  bool set = false;
  double value = 0.0;
  double or_else(double d) const { return set ? value : d; }
};

struct RigSettings {
  int dim = 2;                // 3: the rolling wheel (issue 19); set by the adapter from the domain
  // section yes (3D domain only): the 2D rig extruded along a periodic z, on a slice of
  // spheres (issue 19's check of 3D against 2D); check() then sets dim = 2, the rig's
  // geometry, and the adapter sets the thickness to the box's z length
  bool section = false;
  bool confined = false;
  LoadSettings load;
  bool servo_control = true;  // false: the wheel never moves (control fixed)
  Servo servo;
  double thickness = 1.0;     // 2D slab (A_c = 2 R t); default: pair gran/vepd's
  bool user_thickness = false;
  double overlap_tol = 0.05, gauge_band = 0.002;
  double wheel_w = 0.05, wheel_h = 0.05;
  bool user_wheel_w = false, user_wheel_h = false;
  // 3D: the wheel's radius (EN 12697-22 small device: 203 mm diameter), its travel (the
  // whole stroke along z; default 0.754 of the sample's length, as 230 of 305 mm), and the
  // load as a mean pressure on the measured contact patch (Pa; 0: 'load' is the force, N)
  double wheel_r = 0.1015;
  Optional travel;
  double pressure = 14000.0;  // the 2D model's 700 N/m over its 50 mm wheel (our estimate)
  bool user_load = false, user_pressure = false, user_wheel_r = false;
  // 3D: the wheel's spin; rolling without slip (omega = v_z / R) by default, or free: a
  // wheel of inertia I (kg m^2) about its axle turned by its contacts' torque
  bool free_spin = false, user_spin = false;
  double wheel_inertia = 0.0;
  double plate_mu = -1.0;     // the plate's friction coefficient for every material (< 0: each wall law's mu)
  // geometry keywords (unset: from the atoms at the first set-up)
  Optional sample[3], plate_y, plate_w, walls[2], wheel_x, wheel_y, gauge_y;
  bool any_geometry() const;
};

// The keyword table of fix wheel/track, storing into s; then check() the rules that
// tie keywords together.
Keywords wheel_track_keywords(RigSettings& s);
// (3D: also sets the program's load from the pressure, or the pressure to 0 with a force load)
void check(RigSettings& s, const Keywords& k);

// The group's extent: min(x - R), max(x + R), max(y + R), min(y - R).
struct SampleExtent {
  double xlo = 0.0, xhi = 0.0, ytop = 0.0, ybottom = 0.0;
  double zlo = 0.0, zhi = 0.0;  // 3D
};

struct RigGeometry {
  double sample_xlo = 0.0, sample_xhi = 0.0, sample_ytop = 0.0;
  double plate_y = 0.0, plate_xlo = 0.0, plate_xhi = 0.0;
  double wall_xlo = 0.0, wall_xhi = 0.0;
  double wheel_x = 0.0, wheel_w = 0.05, wheel_h = 0.05;
  double gauge_y = 0.0;
  // 3D: the sample's z range = the end walls, the middle station, the stroke, the radius
  double sample_zlo = 0.0, sample_zhi = 0.0, wheel_zmid = 0.0, travel = 0.0, wheel_r = 0.0;
  double wheel_x0() const { return wheel_x - 0.5 * wheel_w; }
  double wheel_x1() const { return wheel_x + 0.5 * wheel_w; }
};
// Geometry from the keywords and the sample's extent; throws KeywordError.
RigGeometry lay_out(const RigSettings& s, const SampleExtent& e);
// The wheel bottom's lowest height that clears a disk (x, y, R): -inf if it does not
// reach into the wheel's x range [wx0, wx1]; raised past the round-off of Box::contact.
double wheel_clearance(double x, double y, double R, double wx0, double wx1);
// 3D: the lowest bottom of the cylinder (radius rw, x range [wx0, wx1], axis at z = wz)
// that clears the sphere (x, y, z, R); -inf if the sphere cannot reach it.
double wheel_clearance_3d(const double p[3], double R, double wx0, double wx1, double rw, double wz);

// This rank's particles of the rig's group, as LAMMPS stores them (the adapter's view).
struct LocalParticles {
  int n = 0;
  int dim = 2;  // the rig's (RigSettings::dim): 2 for the section on a slice of spheres
  double* const* x = nullptr;
  const double* radius = nullptr;
  const int* mask = nullptr;
  int bit = 0;
  template <class F> void each(F f) const {
    for (int i = 0; i < n; ++i)
      if (mask[i] & bit) f(x[i], radius[i]);
  }
};
// This rank's part of a reduction (the adapter combines the ranks' with MPI):
// the extent {min(x - R), -max(x + R), -max(y + R), min(y - R), min(z - R), -max(z + R)}
// (MIN; z: 3D, else +inf) and the count (SUM);
void local_extent(const LocalParticles& p, double lo[6], double& count);
// {1 if a centre is under the wheel's x range [wx0, wx1], the lowest wheel bottom that
// clears every particle} (MAX); 3D: the cylinder of radius rw with its axis at z = wz
void local_wheel_cover(const LocalParticles& p, double wx0, double wx1, double cover[2], double rw = 0.0,
                       double wz = 0.0);
// The lateral gauges' band gy +- band: this rank's chords there, {GAUGE_BIN, x_lo, x_hi}
// per particle reaching into it (dy = max(0, |y - gy| - band) < R), appended to out.
void local_gauge_chords(const LocalParticles& p, double gy, double band, std::vector<double>& out);
// The outline over the sample's height (issue 20: a side that bulges above or below the
// gauges' band): [y0, y1] in OUTLINE_BINS equal bins.  This rank's part: per particle and
// bin it reaches into, {bin, x_lo, x_hi} of its chord at the bin's nearer edge, appended
// to out (the adapter gathers every rank's).
constexpr int OUTLINE_BINS = 10;
constexpr int GAUGE_BIN = OUTLINE_BINS;  // the gauges' band, after the profile's bins
void local_outline_chords(const LocalParticles& p, double y0, double y1, std::vector<double>& out);
// The outlines from every rank's chords: per bin (the profile's, then the gauges' band)
// {left x, right x} of the sample's material there.  Each side from the chords whose
// middle is on its side of xc (the sample's centre at set-up): the outer end of its runs
// of chords that overlap or lie closer than the widest chord (of all bins), leaving out
// runs of fewer than OUTLINE_MIN_RUN chords when a longer one exists on that side (a
// particle kicked away across the plate, or flying past a gauge, is not the sample's
// side; a crack may split the sample into long runs; a side of a sparse bin keeps its
// chords); +-inf for an empty side.
constexpr int OUTLINE_MIN_RUN = 3;
void outline_profile(const std::vector<double>& chords, double xc, double out[2 * (OUTLINE_BINS + 1)]);
// The same over MPI ranks, exactly, without gathering the chords: the widest chord (MAX
// over the ranks), each rank's runs {bin, side, lo, hi, count} of its chords with that
// gap, then the outlines from every rank's runs (merged by the same rule).
double widest_chord(const std::vector<double>& chords);
void local_outline_runs(const std::vector<double>& chords, double xc, double gap, std::vector<double>& runs);
void outline_from_runs(const std::vector<double>& runs, double gap, double out[2 * (OUTLINE_BINS + 1)]);
// What the adapter measures from the atoms when a measured output is read: the gauges'
// outline {left x, right x}, then the profile's {left x, right x} per bin (+-inf: none).
constexpr int NMEASURED = 2 + 2 * OUTLINE_BINS;

// The reactions of one step, summed over the atoms (identical on every rank after the
// adapter's sum); forces on the slab of thickness t.
struct Reactions {
  // (3D: WTX the contacts' torque on the wheel about its axle, WKR their rotational
  // stiffness about it, sum of kmax |arm|^2, for the free wheel's stability)
  enum { WFY = 0, WFX, WN, KC, LFX, RFX, WALLFY, PFY, PN, WALLN, INSIDE, WFZ, ELO, EHI, ENDN, WTX, WKR, COUNT };
  double s[COUNT] = {};
  // 3D: the wheel's contact patch, {min x, -max x, min z, -max z} of the touching spheres'
  // extents within the wheel's width (MIN over the ranks; +inf without contact)
  double patch[4] = {};
};

// The rig's surfaces in a fixed order (each has its history slots per atom): the 2D rig
// has the first NSURF_2D, the 3D one also the end walls across the travel (z).
enum SurfaceId { PLATE = 0, LEFT = 1, RIGHT = 2, WHEEL = 3, END_LO = 4, END_HI = 5, NSURF_2D = 4, NSURF = 6 };
inline int surface_count(int dim) { return dim == 3 ? NSURF : NSURF_2D; }
const char* surface_name(int s);  // "the bottom plate", ...
// Add one contact's reaction: f = the force on the particle, kmax = max(kn, kt) of the
// contact (the servo's K_c bounds the wheel's vertical stiffness by it); arm (3D wheel):
// the contact point minus the wheel's axis centre, for the torque about the axle.
void tally_reaction(int surface, const double f[3], double kmax, double* sums, const double* arm = nullptr);

// The global outputs, by name (f_ID[n] is output n - 1); see docs/commands/fix_wheel_track.md.
// The order is fixed: append new outputs at the end.
enum Output {
  RUT_FULL = 0, RUT_CONTACT, WHEEL_FY, WHEEL_N, LEFT_FX, RIGHT_FX, GAUGE_LEFT, GAUGE_RIGHT,
  PLATE_FY, PASSES, CYCLES, LOAD_TIME, LOAD_NOW, WHEEL_Y, WHEEL_V, WALLS_FY, WHEEL_FX,
  PLATE_N, WALLS_N, PHASE, TEST_TIME, OUTLINE_LEFT, OUTLINE_RIGHT,
  PLATE_Y, PLATE_XLO, PLATE_XHI, WALL_XLO, WALL_XHI, WHEEL_XLO, WHEEL_XHI, WHEEL_H, CONFINED,
  // 3D (0 in 2D)
  WHEEL_Z, WHEEL_VZ, WHEEL_OMEGA, RUT_MID, MID_PASSES, WHEEL_FZ, END_LO_FZ, END_HI_FZ, PATCH_AREA,
  PATCH_PRESSURE, WHEEL_R, WHEEL_TORQUE, WHEEL_ANGLE,
  // the outline over the height (2D; 0 in 3D): largest and mean outward movement of a bin
  BULGE_LEFT, BULGE_RIGHT, BULGE_MEAN_LEFT, BULGE_MEAN_RIGHT,
  NOUT
};
struct OutputName {
  const char* name;  // a LAMMPS variable-name suffix: fix ID rig -> v_rig_<name>
  const char* what;
};
const std::array<OutputName, NOUT>& output_names();
// Output n as the LAMMPS variable <fix ID>_<name>: its name, or (define) the command
// that defines it (measured outputs: equal-style f_ID[n + 1]; the others internal).
std::string output_variable(const std::string& fix_id, int n, bool define);
// the outputs that measure the atoms (the gauges, the outlines): computed when read
inline bool measured_output(int n) {
  return n == GAUGE_LEFT || n == GAUGE_RIGHT || n == OUTLINE_LEFT || n == OUTLINE_RIGHT ||
         (n >= BULGE_LEFT && n <= BULGE_MEAN_RIGHT);
}

// What happened in a step (for the adapter's messages).
struct StepEvents {
  // started: the first contact; full: the full-load event; carried / lagging: the wheel
  // has come to carry (1 - full/tol) of the full load, or has not by full/wait
  bool started = false, full = false, carried = false, lagging = false;
  // 3D free wheel: dt^2 K / I > 1 (its explicit spin update would not be stable)
  bool spin_unstable = false;
};

class WheelTrack {
 public:
  explicit WheelTrack(const RigSettings& s = RigSettings());
  RigSettings settings;
  RigGeometry geometry;
  bool geometry_set = false;
  LoadProgram program;
  LoadClock clock;
  double wheel_y = 0.0, wheel_v = 0.0;  // the wheel's bottom face and its vertical velocity
  double y_first = 0.0;                  // wheel bottom at the first contact
  bool full = false;                     // the full load has been applied (the event)
  bool followed = false;                 // ... and the wheel has carried it (or lagged past full/wait)
  double y_full = 0.0;                   // wheel bottom at the event
  double gauge_ref[2] = {0.0, 0.0};      // the sample's outline at the gauge height then
  double profile_ref[2 * OUTLINE_BINS];  // ... and over the height (NaN: unknown, a restart of an older build)
  bool profile_restored = true;          // false after such a restart: the bulge outputs stay 0
  double load_now = 0.0;
  Reactions reactions;
  // 3D: the wheel's axis along the travel (z), its velocity and spin (rolling without slip);
  // the loading time of the full-load event (the stroke starts then, from its low end);
  // the middle station's crossings: their count and the wheel's bottom at the first and
  // the latest (the device's rut depth)
  double wheel_z = 0.0, wheel_vz = 0.0, t_full = 0.0, wheel_z_last = 0.0;
  double mid_passes = 0.0, y_mid_first = 0.0, y_mid_last = 0.0;
  double wheel_omega = 0.0;  // 3D free wheel: its spin about the axle (x), rad/s
  double wheel_angle = 0.0;  // ... and the angle it has turned (rad), sum of omega dt

  int dim() const { return settings.dim; }
  int nsurf() const { return surface_count(settings.dim); }
  // the slab factor of the servo's target and the force outputs: 2D the thickness t (a
  // load and forces per unit thickness); 3D with a pressure the contact patch's area
  // (a target p A, forces in N), with a force load 1
  double load_scale() const;
  double force_scale() const { return settings.dim == 3 ? 1.0 : settings.thickness; }
  // 3D: the wheel's axis height and the stroke's position, velocity at loading time t
  double axis_y() const { return wheel_y + geometry.wheel_r; }
  // 3D: the wheel's spin about x: v_z / R rolling without slip, else the free wheel's
  double spin() const { return settings.free_spin ? wheel_omega : wheel_vz / geometry.wheel_r; }
  // the angle turned since the start: (z - z_start) / R rolling without slip, else the
  // free wheel's sum of omega dt (the viewers turn the drawn wheel by it)
  double angle() const;
  void stroke(double t, double& z, double& vz) const;
  double patch_area() const;
  // equivalent passes: 2D the load program's; 3D two per cycle of the stroke since the event
  double passes() const;

  void set_geometry(const RigGeometry& g, double wheel_bottom);
  // the surfaces at the wheel's current position and velocity (2D boxes)
  const std::vector<std::unique_ptr<Surface>>& surfaces() const { return surfaces_; }
  // the side walls (x) only when confined; 3D: the end walls (z) always (the mould's ends)
  bool active(int s) const { return s != LEFT && s != RIGHT ? s < nsurf() : settings.confined; }
  // The early-out for the many particles far from every surface: true if the particle
  // (p, R) is further than R from every active surface's bounding box (set by place_wheel).
  bool clear(const double p[3], double R) const {
    // most particles: inside the free box between the plate, the walls and the wheel's
    // bottom (4 comparisons; 3D: 6), clear of every surface
    if (p[1] - free_lo_[1] >= R && free_hi_[1] - p[1] >= R && p[0] - free_lo_[0] >= R && free_hi_[0] - p[0] >= R &&
        (settings.dim == 2 || (p[2] - free_lo_[2] >= R && free_hi_[2] - p[2] >= R)))
      return true;
    if (settings.dim == 3) return clear_3d(p, R);
    bool c = true;
    for (int s = 0; s < NSURF_2D; ++s)
      c = c && (p[0] - box_hi_[s][0] >= R || box_lo_[s][0] - p[0] >= R || p[1] - box_hi_[s][1] >= R ||
                box_lo_[s][1] - p[1] >= R);
    return c;
  }
  void place_wheel();
  // one step: move the wheel (servo control), before the contacts
  void move_wheel(double dt);
  // after the contacts: the loading clock, the load, the servo, the full-load event
  StepEvents after_contacts(std::int64_t step, double dt);
  // at a run's set-up
  void setup(std::int64_t step, double dt);
  // whether output n is measured from the atoms now (the gauges after the full load, the
  // outlines once the geometry is laid out)
  bool measurable(int n) const {
    return (n == GAUGE_LEFT || n == GAUGE_RIGHT) ? full : measured_output(n) && geometry_set;
  }
  // outputs other than the gauges' (those need the atoms: the adapter measures them)
  // measured: the NMEASURED values of the atoms now (the measured outputs read them)
  double output(int n, const double measured[NMEASURED]) const;
  // the profile's bins: [plate, sample top] of the set-up
  double profile_y0() const { return geometry.plate_y; }
  double profile_y1() const { return geometry.sample_ytop; }
  // the references of the full-load event from the atoms measured then
  void set_outline_reference(const double measured[NMEASURED]);
  // the global restart record (version, size, geometry, the wheel's and the clock's state)
  std::vector<double> pack() const;
  // throws KeywordError on another version or size; returns true if the record had geometry
  bool unpack(const double* list);
  // this rank's worst start overlap / R per surface (the adapter takes the MAX over ranks)
  void local_start_overlaps(const struct LocalParticles& p, double worst[NSURF]) const;

 private:
  std::vector<std::unique_ptr<Surface>> surfaces_;
  double box_lo_[NSURF][3] = {}, box_hi_[NSURF][3] = {};  // an inactive surface's box is empty
  // x: the walls (+-inf unconfined), y: the plate, the wheel's bottom; z (3D): the end walls
  double free_lo_[3] = {}, free_hi_[3] = {};
  bool clear_3d(const double p[3], double R) const;
  void place_surfaces_3d();
};

}  // namespace rig
