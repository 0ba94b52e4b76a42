// rig/wheel_track.cpp -- see wheel_track.h.
#include "rig/wheel_track.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rig {

namespace {
constexpr int RESTART_VERSION = 4;  // 4: the outline profile's reference appended (3: read, without it)
// (then the outline profile's reference, 2 OUTLINE_BINS values, in records of this build
// on; the records before it are read with the profile unknown)
constexpr int RESTART_SIZE_2D_V3 = 27;  // 2D
constexpr int RESTART_SIZE_3D_V4 = 41;  // 3D: the 2D record, the stroke's state and rate, the wheel's spin and angle
constexpr int RESTART_SIZE_3D_V3 = 39;  // 3D records of the builds before the free wheel (read: rolling)
constexpr int RESTART_SIZE = RESTART_SIZE_2D_V3 + 2 * OUTLINE_BINS;
constexpr int RESTART_SIZE_3D = RESTART_SIZE_3D_V4 + 2 * OUTLINE_BINS;
constexpr double kTwoPi = 6.283185307179586;

std::string g6(double v) { return Keywords::str(v); }
}  // namespace

bool RigSettings::any_geometry() const {
  bool any = plate_y.set || plate_w.set || wheel_x.set || wheel_y.set || gauge_y.set || user_wheel_w ||
      user_wheel_h || user_wheel_r || travel.set;
  for (const auto& o : sample) any = any || o.set;
  for (const auto& o : walls) any = any || o.set;
  return any;
}

// ---- keywords: one row per keyword (values, checks, where they go) ----

namespace {
void optional_list(const Keywords& k, const std::string& key, const Keywords::Values& v, Optional* out, int n) {
  for (int i = 0; i < n; ++i) {
    out[i].set = !Keywords::is_null(v[i]);
    if (out[i].set) out[i].value = k.number(key, v[i]);
  }
}
double positive(const Keywords& k, const std::string& key, const std::string& v, const std::string& unit = "") {
  const double x = k.number(key, v);
  if (x <= 0.0) k.fail(key + " = " + g6(x) + " must be > 0" + unit);
  return x;
}
}  // namespace

// The actions store into s, which must outlive the table.
Keywords wheel_track_keywords(RigSettings& s) {
  Keywords k("fix wheel/track", "Fix wheel/track");
  k.add("mode", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.confined = k.choice("mode", v[0], {"confined", "unconfined"}) == 0; });
  k.add("sample", 3, [&s](const Keywords& k, const Keywords::Values& v) {
    optional_list(k, "sample", v, s.sample, 3);
    if (s.sample[0].set && s.sample[1].set && s.sample[1].value <= s.sample[0].value)
      k.fail("sample xhi = " + g6(s.sample[1].value) + " must be > xlo = " + g6(s.sample[0].value));
  });
  k.add("plate", 2, [&s](const Keywords& k, const Keywords::Values& v) {
    optional_list(k, "plate", v, &s.plate_y, 1);
    s.plate_w.set = !Keywords::is_null(v[1]);
    if (s.plate_w.set) s.plate_w.value = positive(k, "plate width", v[1]);
  });
  k.add("walls", 2, [&s](const Keywords& k, const Keywords::Values& v) {
    optional_list(k, "walls", v, s.walls, 2);
    if (s.walls[0].set && s.walls[1].set && s.walls[1].value <= s.walls[0].value)
      k.fail("walls xhi = " + g6(s.walls[1].value) + " must be > xlo = " + g6(s.walls[0].value));
  });
  k.add("wheel/width", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.wheel_w = positive(k, "wheel/width", v[0]), s.user_wheel_w = true; });
  k.add("wheel/height", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.wheel_h = positive(k, "wheel/height", v[0]), s.user_wheel_h = true; });
  k.add("wheel/x", 1, [&s](const Keywords& k, const Keywords::Values& v) { optional_list(k, "wheel/x", v, &s.wheel_x, 1); });
  k.add("wheel/y", 1, [&s](const Keywords& k, const Keywords::Values& v) { optional_list(k, "wheel/y", v, &s.wheel_y, 1); });
  k.add("load", 1, [&s](const Keywords& k, const Keywords::Values& v) {
    s.load.load = positive(k, "load", v[0], s.dim == 3 ? " (the wheel's force, N; with section yes per unit thickness, N/m)"
                                            : " (force per unit thickness, N/m)");
    s.user_load = true;
  });
  k.add("pressure", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.pressure = positive(k, "pressure", v[0], " (Pa)"), s.user_pressure = true; });
  k.add("wheel/radius", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.wheel_r = positive(k, "wheel/radius", v[0]), s.user_wheel_r = true; });
  k.add("travel", 1, [&s](const Keywords& k, const Keywords::Values& v) {
    s.travel.set = true;
    s.travel.value = k.number("travel", v[0]);
    if (s.travel.value < 0.0) k.fail("travel = " + g6(s.travel.value) + " must be >= 0");
  });
  k.add("ramp", 1, [&s](const Keywords& k, const Keywords::Values& v) {
    s.load.ramp = k.number("ramp", v[0]);
    if (s.load.ramp < 0.0) k.fail("ramp = " + g6(s.load.ramp) + " must be >= 0");
  });
  k.add("loading", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.load.cyclic = k.choice("loading", v[0], {"static", "cyclic"}) == 1; });
  k.add("pass", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.load.t_pass = positive(k, "pass", v[0]); });
  k.add("passes/min", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.load.passes_per_min = positive(k, "passes/min", v[0]); });
  k.add("servo", 2, [&s](const Keywords& k, const Keywords::Values& v) {
    s.servo.alpha = k.number("servo alpha", v[0]);
    if (s.servo.alpha <= 0.0 || s.servo.alpha > 1.0) k.fail("servo alpha = " + g6(s.servo.alpha) + " must be in (0,1]");
    s.servo.vmax = positive(k, "servo vmax", v[1]);
  });
  k.add("control", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.servo_control = k.choice("control", v[0], {"fixed", "load"}) == 1; });
  k.add("full/tol", 1, [&s](const Keywords& k, const Keywords::Values& v) {
    s.load.full_tol = k.number("full/tol", v[0]);
    if (s.load.full_tol <= 0.0 || s.load.full_tol >= 1.0) k.fail("full/tol = " + g6(s.load.full_tol) + " must be in (0,1)");
  });
  k.add("gauge", 2, [&s](const Keywords& k, const Keywords::Values& v) {
    optional_list(k, "gauge", v, &s.gauge_y, 1);
    s.gauge_band = k.number("gauge band", v[1]);
    if (s.gauge_band < 0.0) k.fail("gauge band = " + g6(s.gauge_band) + " must be >= 0");
  });
  k.add("thickness", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.thickness = positive(k, "thickness", v[0]), s.user_thickness = true; });
  k.add("overlap/tol", 1, [&s](const Keywords& k, const Keywords::Values& v) {
    s.overlap_tol = k.number("overlap/tol", v[0]);
    if (s.overlap_tol < 0.0) k.fail("overlap/tol = " + g6(s.overlap_tol) + " must be >= 0");
  });
  k.add("wheel/spin", 1, [&s](const Keywords& k, const Keywords::Values& v) {
    s.free_spin = k.choice("wheel/spin", v[0], {"roll", "free"}) == 1;
    s.user_spin = true;
  });
  k.add("wheel/inertia", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.wheel_inertia = positive(k, "wheel/inertia", v[0], " (kg m^2)"); });
  k.add("section", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.section = k.choice("section", v[0], {"no", "yes"}) == 1; });
  k.add("full/wait", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.load.full_wait = positive(k, "full/wait", v[0]); });
  k.add("plate/mu", 1, [&s](const Keywords& k, const Keywords::Values& v) {
    s.plate_mu = k.number("plate/mu", v[0]);
    if (!(s.plate_mu >= 0.0)) k.fail("plate/mu = " + g6(s.plate_mu) + " must be >= 0 (the plate's Coulomb friction coefficient)");
  });
  k.add("pulse", 1, [&s](const Keywords& k, const Keywords::Values& v) { s.load.haversine = k.choice("pulse", v[0], {"square", "haversine"}) == 1; });
  return k;
}

void check(RigSettings& s, const Keywords& k) {
  if (s.section) {
    if (s.dim != 3)
      k.fail("section yes puts the 2D rig on a 3D slice of spheres (periodic along z); in a 2D domain the rig "
             "is the section already (omit section)");
    if (s.user_thickness)
      k.fail("thickness: with section yes the slab is the slice itself, the periodic box's z length (omit "
             "thickness)");
    s.dim = 2;  // the 2D section's rig (boxes, load per unit thickness), extruded along z
  }
  if (s.dim == 2) {
    const char* key = s.user_pressure ? "pressure" : s.user_wheel_r ? "wheel/radius" : s.travel.set ? "travel"
        : s.user_spin ? "wheel/spin" : s.wheel_inertia > 0.0 ? "wheel/inertia" : nullptr;
    if (key)
      k.fail(std::string(key) + " is a keyword of the 3D rig (the rolling wheel); the 2D rig's wheel is a "
             "rectangle (wheel/width, wheel/height) with a load per unit thickness (load, N/m)");
  } else {
    if (s.user_thickness)
      k.fail("thickness is the 2D rig's slab; a 3D sample has its own extent (the contacts' A_c = pi R^2)");
    if (s.user_wheel_h)
      k.fail("wheel/height is the 2D rig's rectangle; the 3D wheel is a cylinder: give wheel/radius (and "
             "wheel/width across the path)");
    if (s.load.cyclic)
      k.fail("loading cyclic is the 2D rig's pass pulses; the 3D wheel rolls back and forth under a static "
             "load (passes/min sets its speed)");
    if (s.free_spin && !(s.wheel_inertia > 0.0))
      k.fail("wheel/spin free needs wheel/inertia I (kg m^2, about the axle)");
    if (!s.free_spin && s.wheel_inertia > 0.0)
      k.fail("wheel/inertia is the free wheel's: give wheel/spin free (a wheel rolling without slip has its "
             "spin set by its speed)");
    if (s.user_load && s.user_pressure)
      k.fail("give either load (the wheel's force, N) or pressure (the mean pressure on the measured contact "
             "patch, Pa), not both");
    // the servo's target: with a pressure (the default) the program's load is that pressure,
    // times the patch's area each step; with a load, the force itself
    if (!s.user_load) s.load.load = s.pressure;
    else s.pressure = 0.0;
  }
  if (s.load.haversine && !s.load.cyclic) k.fail("pulse haversine needs loading cyclic (a static load has no pulses)");
  if (s.load.cyclic && s.load.t_pass >= 60.0 / s.load.passes_per_min)
    k.fail("pass = " + g6(s.load.t_pass) + " s must be shorter than the pass period 60/passes/min = " +
           g6(60.0 / s.load.passes_per_min) + " s");
}

const char* surface_name(int s) {
  static const char* names[NSURF] = {"the bottom plate", "the left wall", "the right wall", "the wheel",
                                     "the near end wall", "the far end wall"};
  return s >= 0 && s < NSURF ? names[s] : "?";
}

void tally_reaction(int surface, const double f[3], double kmax, double* r, const double* arm) {
  switch (surface) {
    case PLATE:
      r[Reactions::PFY] += f[1];
      r[Reactions::PN] += 1.0;
      break;
    case LEFT:
    case RIGHT:
      r[surface == LEFT ? Reactions::LFX : Reactions::RFX] -= f[0];
      r[Reactions::WALLFY] += f[1];
      r[Reactions::WALLN] += 1.0;
      break;
    case WHEEL:
      r[Reactions::WFY] -= f[1];
      r[Reactions::WFX] -= f[0];
      r[Reactions::WFZ] -= f[2];
      r[Reactions::WN] += 1.0;
      r[Reactions::KC] += kmax;
      if (arm) {  // the torque on the wheel (-f at the contact point) about its axle, x
        r[Reactions::WTX] -= arm[1] * f[2] - arm[2] * f[1];
        r[Reactions::WKR] += kmax * (arm[1] * arm[1] + arm[2] * arm[2]);
      }
      break;
    case END_LO:
    case END_HI:
      r[surface == END_LO ? Reactions::ELO : Reactions::EHI] -= f[2];
      r[Reactions::WALLFY] += f[1];
      r[Reactions::ENDN] += 1.0;
      break;
  }
}

const std::array<OutputName, NOUT>& output_names() {
  static const std::array<OutputName, NOUT> names = {{
      {"rut", "rut depth since the full-load event (m)"},
      {"rut_contact", "rut depth since the first contact (m)"},
      {"wheel_force", "vertical force the sample exerts on the wheel (N/m)"},
      {"wheel_contacts", "particles touching the wheel"},
      {"wall_left", "x component of the particles' force on the left wall, < 0 when pushed outward (N/m)"},
      {"wall_right", "x component of the particles' force on the right wall, > 0 when pushed outward (N/m)"},
      {"gauge_left", "lateral deformation at the left gauge since the full-load event, outward positive (m)"},
      {"gauge_right", "lateral deformation at the right gauge since the full-load event, outward positive (m)"},
      {"plate_force", "vertical force of the plate on the sample (N/m)"},
      {"passes", "equivalent wheel passes"},
      {"cycles", "equivalent cycles (passes / 2)"},
      {"load_time", "loading time since the first contact (s)"},
      {"load_now", "the load schedule now (N/m)"},
      {"wheel_y", "height of the wheel's bottom face (m)"},
      {"wheel_v", "vertical velocity of the wheel (m/s)"},
      {"walls_fy", "vertical force of both walls on the sample (N/m)"},
      {"wheel_fx", "horizontal force the sample exerts on the wheel (N/m)"},
      {"plate_contacts", "particles touching the plate"},
      {"wall_contacts", "particles touching the walls"},
      {"phase", "0 before the first contact, 1 loading, 2 after the full-load event"},
      {"test_time", "laboratory test time: passes * 60 / passes/min (s)"},
      {"outline_left", "the sample's leftmost edge at the gauge height (absolute x, m)"},
      {"outline_right", "the sample's rightmost edge at the gauge height (absolute x, m)"},
      {"plate_y", "height of the plate's top face (m)"},
      {"plate_xlo", "the plate's left end (m)"},
      {"plate_xhi", "the plate's right end (m)"},
      {"wall_xlo", "x of the left wall (m; 0 if unconfined)"},
      {"wall_xhi", "x of the right wall (m; 0 if unconfined)"},
      {"wheel_xlo", "the wheel's left side (m)"},
      {"wheel_xhi", "the wheel's right side (m)"},
      {"wheel_height", "height of the wheel's rectangle (m)"},
      {"confined", "1 if confined (walls present), else 0"},
      {"wheel_z", "3D: the wheel's axis along the travel (m)"},
      {"wheel_vz", "3D: the wheel's velocity along the travel (m/s)"},
      {"wheel_omega", "3D: the wheel's spin about its axis: v_z / R rolling without slip, or the free wheel's (rad/s)"},
      {"rut_mid", "3D: rut depth at the middle station, since the wheel's first pass over it (m)"},
      {"mid_passes", "3D: passes over the middle station"},
      {"wheel_fz", "3D: force the sample exerts on the wheel along the travel (N)"},
      {"end_lo", "3D: force of the particles on the near end wall (z component, N)"},
      {"end_hi", "3D: force of the particles on the far end wall (z component, N)"},
      {"patch_area", "3D: the wheel's contact patch: its extents across and along the travel (m^2)"},
      {"patch_pressure", "3D: the wheel's force over its contact patch (Pa)"},
      {"wheel_radius", "3D: the wheel's radius (m)"},
      {"wheel_torque", "3D: the contacts' torque on the wheel about its axle, x (N m)"},
      {"wheel_angle", "3D: the angle the wheel has turned since the start (rad)"},
      {"bulge_left", "the largest outward movement of the left side's outline over the height since full load (m)"},
      {"bulge_right", "the largest outward movement of the right side's outline over the height since full load (m)"},
      {"bulge_mean_left", "the mean outward movement of the left side's outline over the height (m)"},
      {"bulge_mean_right", "the mean outward movement of the right side's outline over the height (m)"},
  }};
  return names;
}

// ---- geometry ----

RigGeometry lay_out(const RigSettings& s, const SampleExtent& e) {
  const Keywords k("fix wheel/track", "Fix wheel/track");
  RigGeometry g;
  g.sample_xlo = s.sample[0].or_else(e.xlo);
  g.sample_xhi = s.sample[1].or_else(e.xhi);
  g.sample_ytop = s.sample[2].or_else(e.ytop);
  if (g.sample_xhi <= g.sample_xlo)
    k.fail("the sample's x range [" + g6(g.sample_xlo) + ", " + g6(g.sample_xhi) + "] is empty");
  const double width = g.sample_xhi - g.sample_xlo;
  const double centre = 0.5 * (g.sample_xlo + g.sample_xhi);
  g.plate_y = s.plate_y.or_else(e.ybottom);
  const double pw = s.plate_w.or_else(3.0 * width);
  if (pw < width)
    k.fail("the plate (" + g6(pw) + " m wide) is narrower than the sample (" + g6(width) +
           " m); the plate must be wider than the sample (seed section 3.3)");
  g.plate_xlo = centre - 0.5 * pw;
  g.plate_xhi = centre + 0.5 * pw;
  if (g.sample_ytop <= g.plate_y)
    k.fail("the sample's top y = " + g6(g.sample_ytop) + " is not above the plate y = " + g6(g.plate_y));
  g.wall_xlo = s.walls[0].or_else(g.sample_xlo);
  g.wall_xhi = s.walls[1].or_else(g.sample_xhi);
  if (g.wall_xhi <= g.wall_xlo) k.fail("walls xhi = " + g6(g.wall_xhi) + " must be > xlo = " + g6(g.wall_xlo));
  g.wheel_w = s.wheel_w;
  g.wheel_h = s.wheel_h;
  g.wheel_x = s.wheel_x.or_else(centre);
  const double wx0 = g.wheel_x0(), wx1 = g.wheel_x1(), eps = 1e-12 * width;
  if (g.wheel_w > width + eps)
    k.fail("the wheel (wheel/width = " + g6(g.wheel_w) + " m) is wider than the sample (" + g6(width) +
           " m, x from " + g6(g.sample_xlo) + " to " + g6(g.sample_xhi) + ")");
  if (wx0 < g.sample_xlo - eps || wx1 > g.sample_xhi + eps)
    k.fail("the wheel is not above the sample: its x range [" + g6(wx0) + ", " + g6(wx1) +
           "] is not within the sample's [" + g6(g.sample_xlo) + ", " + g6(g.sample_xhi) + "]");
  if (s.confined && (wx0 < g.wall_xlo || wx1 > g.wall_xhi))
    k.fail("the wheel [" + g6(wx0) + ", " + g6(wx1) + "] does not fit between the walls [" + g6(g.wall_xlo) +
           ", " + g6(g.wall_xhi) + "]");
  g.gauge_y = s.gauge_y.or_else(g.plate_y + 0.5 * (g.sample_ytop - g.plate_y));
  if (s.dim == 3) {
    // the mould's end walls at the sample's ends along the travel; the stroke about the middle
    g.sample_zlo = e.zlo;
    g.sample_zhi = e.zhi;
    const double length = e.zhi - e.zlo;
    if (!(length > 0.0)) k.fail("the sample's z range [" + g6(e.zlo) + ", " + g6(e.zhi) + "] is empty");
    g.wheel_zmid = 0.5 * (e.zlo + e.zhi);
    g.travel = s.travel.or_else(0.754 * length);
    g.wheel_r = s.wheel_r;
    if (g.travel >= length)
      k.fail("travel = " + g6(g.travel) + " m is not shorter than the sample (" + g6(length) +
             " m along z, from " + g6(e.zlo) + " to " + g6(e.zhi) + "): the wheel would run onto the end walls");
  }
  return g;
}

void WheelTrack::stroke(double t, double& z, double& vz) const {
  // x(t) = -A cos(2 pi f t) from the low end (at rest there, as the ramp's station):
  // f = passes/min / 120 (a cycle is two passes), A = travel / 2
  const RigGeometry& g = geometry;
  const double A = 0.5 * g.travel, w = kTwoPi * settings.load.passes_per_min / 120.0;
  if (!full || t < t_full) {
    z = g.wheel_zmid - A;
    vz = 0.0;
    return;
  }
  const double ph = w * (t - t_full);
  z = g.wheel_zmid - A * std::cos(ph);
  vz = A * w * std::sin(ph);
}

double WheelTrack::angle() const {
  if (settings.free_spin) return wheel_angle;
  return (wheel_z - (geometry.wheel_zmid - 0.5 * geometry.travel)) / geometry.wheel_r;
}

double WheelTrack::patch_area() const {
  const double* q = reactions.patch;
  const double wx = -q[1] - q[0], wz = -q[3] - q[2];
  return (std::isfinite(wx) && std::isfinite(wz) && wx > 0.0 && wz > 0.0) ? wx * wz : 0.0;
}

double WheelTrack::passes() const {
  if (settings.dim == 2) return program.passes(clock.t);
  // 3D: two passes per cycle of the stroke, from the full-load event
  return full ? 2.0 * settings.load.passes_per_min / 120.0 * (clock.t - t_full) : 0.0;
}

double WheelTrack::load_scale() const {
  if (settings.dim == 2) return settings.thickness;
  return settings.pressure > 0.0 ? patch_area() : 1.0;
}

// Over the disks that reach into the wheel's x range (dx = |x - clamp(x, wx0, wx1)| < R):
// y + sqrt(R^2 - dx^2), raised to where Box::contact sees no contact with the corner.
double wheel_clearance(double x, double y, double R, double wx0, double wx1) {
  const double dx = x - std::min(std::max(x, wx0), wx1);
  if (std::fabs(dx) >= R) return -kInf;
  double c = y + std::sqrt(R * R - dx * dx);
  while (c > y && dx * dx + (y - c) * (y - c) < R * R) c = std::nextafter(c, kInf);
  return c;
}

// The cylinder's bottom at the lowest height that clears the sphere, raised past the
// round-off of Cylinder::contact (as wheel_clearance for the 2D corner).
double wheel_clearance_3d(const double p[3], double R, double wx0, double wx1, double rw, double wz) {
  const double dx = p[0] - std::min(std::max(p[0], wx0), wx1), dz = p[2] - wz;
  if (std::fabs(dx) >= R) return -kInf;
  // the nearest point of the cylinder to a sphere beside it is on the rim: the distance
  // in the (radial, axial) plane is hypot(rho - rw, dx) >= R  <=>  rho >= rw + sqrt(R^2 - dx^2)
  const double reach = rw + std::sqrt(R * R - dx * dx);
  if (std::fabs(dz) >= reach) return -kInf;
  double axis = p[1] + std::sqrt(reach * reach - dz * dz);
  Cylinder c(rw, 0.5 * (wx1 - wx0));
  SurfaceContact sc;
  for (int it = 0; it < 64; ++it) {
    const double at[3] = {0.5 * (wx0 + wx1), axis, wz};
    c.move_to(at);
    if (!c.contact(p, R, sc)) break;
    axis = std::nextafter(axis, kInf);
  }
  return axis - rw;
}

// ---- the rig's state ----

WheelTrack::WheelTrack(const RigSettings& s) : settings(s), program(s.load) {
  for (double& v : profile_ref) v = std::numeric_limits<double>::quiet_NaN();
}

void WheelTrack::set_geometry(const RigGeometry& g, double wheel_bottom) {
  geometry = g;
  geometry_set = true;
  wheel_y = wheel_bottom;
  wheel_v = 0.0;
  if (settings.dim == 3) {
    stroke(0.0, wheel_z, wheel_vz);  // the low end of the stroke
    wheel_z_last = wheel_z;
  }
  place_wheel();
}

// Static surfaces sit at the origin with absolute bounds (so that c + lo is the bound
// exactly); the wheel's reference point is its bottom centre (2D), its axis (3D).
void WheelTrack::place_wheel() {
  if (settings.dim == 3) return place_surfaces_3d();
  const RigGeometry& g = geometry;
  if (surfaces_.empty()) {
    const double plo[3] = {g.plate_xlo, -kInf, -kInf}, phi[3] = {g.plate_xhi, g.plate_y, kInf};
    const double llo[3] = {-kInf, -kInf, -kInf}, lhi[3] = {g.wall_xlo, kInf, kInf};
    const double rlo[3] = {g.wall_xhi, -kInf, -kInf}, rhi[3] = {kInf, kInf, kInf};
    const double wlo[3] = {-0.5 * g.wheel_w, 0.0, -kInf}, whi[3] = {0.5 * g.wheel_w, g.wheel_h, kInf};
    surfaces_.push_back(std::make_unique<Box>(2, plo, phi));
    surfaces_.push_back(std::make_unique<Box>(2, llo, lhi));
    surfaces_.push_back(std::make_unique<Box>(2, rlo, rhi));
    surfaces_.push_back(std::make_unique<Box>(2, wlo, whi));
  }
  const double c[3] = {g.wheel_x, wheel_y, 0.0};
  const double V[3] = {0.0, settings.servo_control ? wheel_v : 0.0, 0.0};
  surfaces_[WHEEL]->move_to(c);
  surfaces_[WHEEL]->set_velocity(V);
  for (int k = 0; k < NSURF_2D; ++k) {
    surfaces_[k]->bounds(box_lo_[k], box_hi_[k]);
    if (!active(k)) box_lo_[k][0] = box_lo_[k][1] = kInf;
  }
  free_lo_[0] = settings.confined ? g.wall_xlo : -kInf;
  free_hi_[0] = settings.confined ? g.wall_xhi : kInf;
  free_lo_[1] = g.plate_y;
  free_hi_[1] = wheel_y;
}

void WheelTrack::place_surfaces_3d() {
  const RigGeometry& g = geometry;
  if (surfaces_.empty()) {
    const double plo[3] = {g.plate_xlo, -kInf, -kInf}, phi[3] = {g.plate_xhi, g.plate_y, kInf};
    const double llo[3] = {-kInf, -kInf, -kInf}, lhi[3] = {g.wall_xlo, kInf, kInf};
    const double rlo[3] = {g.wall_xhi, -kInf, -kInf}, rhi[3] = {kInf, kInf, kInf};
    const double elo[3] = {-kInf, -kInf, -kInf}, ehi[3] = {kInf, kInf, g.sample_zlo};
    const double flo[3] = {-kInf, -kInf, g.sample_zhi}, fhi[3] = {kInf, kInf, kInf};
    surfaces_.push_back(std::make_unique<Box>(3, plo, phi));
    surfaces_.push_back(std::make_unique<Box>(3, llo, lhi));
    surfaces_.push_back(std::make_unique<Box>(3, rlo, rhi));
    surfaces_.push_back(std::make_unique<Cylinder>(g.wheel_r, 0.5 * g.wheel_w));
    surfaces_.push_back(std::make_unique<Box>(3, elo, ehi));
    surfaces_.push_back(std::make_unique<Box>(3, flo, fhi));
  }
  const double c[3] = {g.wheel_x, axis_y(), wheel_z};
  const double V[3] = {0.0, settings.servo_control ? wheel_v : 0.0, wheel_vz};
  const double W[3] = {spin(), 0.0, 0.0};  // rolling without slip, or the free wheel's
  surfaces_[WHEEL]->move_to(c);
  surfaces_[WHEEL]->set_velocity(V);
  surfaces_[WHEEL]->set_spin(W);
  for (int k = 0; k < NSURF; ++k) {
    surfaces_[k]->bounds(box_lo_[k], box_hi_[k]);
    if (!active(k)) box_lo_[k][0] = box_lo_[k][1] = box_lo_[k][2] = kInf;
  }
  free_lo_[0] = settings.confined ? g.wall_xlo : -kInf;
  free_hi_[0] = settings.confined ? g.wall_xhi : kInf;
  free_lo_[1] = g.plate_y;
  free_hi_[1] = wheel_y;
  free_lo_[2] = g.sample_zlo;
  free_hi_[2] = g.sample_zhi;
}

bool WheelTrack::clear_3d(const double p[3], double R) const {
  for (int s = 0; s < NSURF; ++s) {
    bool apart = false;
    for (int k = 0; k < 3; ++k) apart = apart || p[k] - box_hi_[s][k] >= R || box_lo_[s][k] - p[k] >= R;
    if (!apart) return false;
  }
  return true;
}

void WheelTrack::move_wheel(double dt) {
  if (settings.servo_control) wheel_y += wheel_v * dt;
  if (settings.dim == 3) {
    wheel_z_last = wheel_z;
    stroke(clock.started ? clock.t + dt : 0.0, wheel_z, wheel_vz);
    if (settings.free_spin) wheel_angle += dt * wheel_omega;  // this step's turn
  }
  place_wheel();
}

void WheelTrack::setup(std::int64_t step, double dt) {
  clock.check(step, dt);
  program.set_timestep(dt);
  load_now = clock.started ? program.schedule(clock.t) : 0.0;
  place_wheel();
}

StepEvents WheelTrack::after_contacts(std::int64_t step, double dt) {
  StepEvents ev;
  program.set_timestep(dt);
  const double* r = reactions.s;
  const bool touching = r[Reactions::WN] > 0.0;
  if (clock.started)  // a step count, not a sum of dt: exact over any number of steps
    clock.advance(step);
  else if (touching) {
    clock.start(step, dt);
    y_first = wheel_y;
    ev.started = true;
  }
  load_now = clock.started ? program.schedule(clock.t) : 0.0;
  const double t = load_scale();
  if (settings.servo_control)
    wheel_v = settings.servo.velocity(load_now * t, r[Reactions::WFY], r[Reactions::KC], dt, touching,
                                      clock.started, load_now);
  // the event: when the program applies the full load, whatever the wheel carries then
  // (a servo's lag depends on the masses and the time step; the reference must not)
  if (clock.started && !full && program.full_load_event(clock.t)) {
    full = true;
    y_full = wheel_y;
    t_full = clock.t;
    ev.full = true;
  }
  if (settings.dim == 3 && settings.free_spin) {
    // the free wheel: I dw/dt = the contacts' torque, explicit (stable for dt^2 K / I < 4,
    // K = the contacts' rotational stiffness; refused above 1, a margin for K's growth)
    const double I = settings.wheel_inertia;
    ev.spin_unstable = dt * dt * r[Reactions::WKR] > I;
    wheel_omega += dt * r[Reactions::WTX] / I;
  }
  if (settings.dim == 3 && full) {
    // the middle station: the wheel's axis crossed it in this step (the device's reading)
    const double zm = geometry.wheel_zmid, z_prev = wheel_z_last;
    // (half-open: a step that lands exactly on z_mid counts once, not again at the next)
    if ((z_prev < zm && wheel_z >= zm) || (z_prev > zm && wheel_z <= zm)) {
      if (mid_passes == 0.0) y_mid_first = wheel_y;
      y_mid_last = wheel_y;
      mid_passes += 1.0;
    }
  }
  if (full && !followed) {
    const LoadProgram::Follow f = program.follow(clock.t, r[Reactions::WFY], t);
    followed = f != LoadProgram::Follow::PENDING;
    ev.carried = f == LoadProgram::Follow::CARRIED;
    ev.lagging = f == LoadProgram::Follow::LAGGING;
  }
  return ev;
}

void WheelTrack::set_outline_reference(const double measured[NMEASURED]) {
  gauge_ref[0] = measured[0], gauge_ref[1] = measured[1];
  for (int k = 0; k < 2 * OUTLINE_BINS; ++k) profile_ref[k] = measured[2 + k];
  profile_restored = true;
}

double WheelTrack::output(int n, const double measured[NMEASURED]) const {
  const double* gauge_now = measured;
  const double* r = reactions.s;
  const double t = force_scale();
  const bool started = clock.started;
  const RigGeometry& g = geometry;
  switch (n) {
    case RUT_FULL: return full ? y_full - wheel_y : 0.0;
    case RUT_CONTACT: return started ? y_first - wheel_y : 0.0;
    case WHEEL_FY: return r[Reactions::WFY] / t;
    case WHEEL_N: return r[Reactions::WN];
    case LEFT_FX: return r[Reactions::LFX] / t;
    case RIGHT_FX: return r[Reactions::RFX] / t;
    case GAUGE_LEFT:
    case GAUGE_RIGHT: {
      const int k = n - GAUGE_LEFT;
      if (!full || !std::isfinite(gauge_now[k]) || !std::isfinite(gauge_ref[k])) return 0.0;
      return k == 0 ? gauge_ref[0] - gauge_now[0] : gauge_now[1] - gauge_ref[1];
    }
    case OUTLINE_LEFT:
    case OUTLINE_RIGHT: {
      const double e = gauge_now[n - OUTLINE_LEFT];
      return geometry_set && std::isfinite(e) ? e : 0.0;
    }
    case BULGE_LEFT:
    case BULGE_RIGHT:
    case BULGE_MEAN_LEFT:
    case BULGE_MEAN_RIGHT: {
      // per bin, outward > 0 since the full load; bins empty then or now are left out
      if (!full || settings.dim == 3) return 0.0;
      const int side = (n - BULGE_LEFT) % 2;
      double largest = -kInf, sum = 0.0;
      int count = 0;
      for (int k = 0; k < OUTLINE_BINS; ++k) {
        const double now = measured[2 + 2 * k + side], ref = profile_ref[2 * k + side];
        if (!std::isfinite(now) || !std::isfinite(ref)) continue;
        const double d = side == 0 ? ref - now : now - ref;
        largest = std::max(largest, d), sum += d, ++count;
      }
      if (count == 0) return 0.0;
      return n <= BULGE_RIGHT ? largest : sum / count;
    }
    case TEST_TIME: return started ? passes() * 60.0 / settings.load.passes_per_min : 0.0;
    case PLATE_FY: return r[Reactions::PFY] / t;
    case PASSES: return started ? passes() : 0.0;
    case CYCLES: return started ? 0.5 * passes() : 0.0;
    case LOAD_TIME: return clock.t;
    case LOAD_NOW: return load_now;
    case WHEEL_Y: return wheel_y;
    case WHEEL_V: return wheel_v;
    case WALLS_FY: return r[Reactions::WALLFY] / t;
    case WHEEL_FX: return r[Reactions::WFX] / t;
    case PLATE_N: return r[Reactions::PN];
    case WALLS_N: return r[Reactions::WALLN];
    case PHASE: return full ? 2.0 : (started ? 1.0 : 0.0);
    case CONFINED: return settings.confined ? 1.0 : 0.0;
    case WHEEL_Z: return wheel_z;
    case WHEEL_VZ: return wheel_vz;
    case WHEEL_OMEGA: return settings.dim == 3 && geometry_set ? spin() : 0.0;
    case RUT_MID: return mid_passes > 0.0 ? y_mid_first - y_mid_last : 0.0;
    case MID_PASSES: return mid_passes;
    case WHEEL_FZ: return settings.dim == 3 ? r[Reactions::WFZ] : 0.0;  // (a section's box wheel: 0)
    case END_LO_FZ: return r[Reactions::ELO];
    case END_HI_FZ: return r[Reactions::EHI];
    case PATCH_AREA: return patch_area();
    case PATCH_PRESSURE: return patch_area() > 0.0 ? r[Reactions::WFY] / patch_area() : 0.0;
    case WHEEL_R: return settings.dim == 3 ? g.wheel_r : 0.0;
    case WHEEL_TORQUE: return r[Reactions::WTX];
    case WHEEL_ANGLE: return settings.dim == 3 && geometry_set ? angle() : 0.0;
    default: break;
  }
  if (!geometry_set) return 0.0;  // the fixed geometry: 0 until the first set-up placed it
  switch (n) {
    case PLATE_Y: return g.plate_y;
    case PLATE_XLO: return g.plate_xlo;
    case PLATE_XHI: return g.plate_xhi;
    case WALL_XLO: return settings.confined ? g.wall_xlo : 0.0;
    case WALL_XHI: return settings.confined ? g.wall_xhi : 0.0;
    case WHEEL_XLO: return g.wheel_x0();
    case WHEEL_XHI: return g.wheel_x1();
    case WHEEL_H: return g.wheel_h;
    default: return 0.0;
  }
}

// ---- restart: the layout of version 4 (version, size, ...; the per-atom wall history
// is not here: the adapter keeps it in a per-atom store LAMMPS restarts itself) ----

std::vector<double> WheelTrack::pack() const {
  const RigGeometry& g = geometry;
  const bool three = settings.dim == 3;
  std::vector<double> list = {(double) RESTART_VERSION, (double) (three ? RESTART_SIZE_3D : RESTART_SIZE),
          geometry_set ? 1.0 : 0.0, g.sample_xlo,
          g.sample_xhi, g.sample_ytop, g.plate_y, g.plate_xlo, g.plate_xhi, g.wall_xlo, g.wall_xhi, g.wheel_x,
          g.wheel_w, g.wheel_h, g.gauge_y, wheel_y, wheel_v, clock.started ? 1.0 : 0.0, clock.t, y_first,
          full ? (followed ? 1.0 : 2.0) : 0.0, y_full, gauge_ref[0], gauge_ref[1], clock.t_base, (double) clock.step_base,
          clock.dt_base};
  if (three)  // the 2D record, then the stroke's geometry and state
    list.insert(list.end(), {g.sample_zlo, g.sample_zhi, g.wheel_zmid, g.travel, g.wheel_r, wheel_z, wheel_vz,
                             t_full, mid_passes, y_mid_first, y_mid_last, settings.load.passes_per_min,
                             spin(), angle()});  // (the spin and angle of either mode: a resumed run may change it)
  list.insert(list.end(), profile_ref, profile_ref + 2 * OUTLINE_BINS);
  return list;
}

bool WheelTrack::unpack(const double* list) {
  const int version = (int) list[0];
  if (version != RESTART_VERSION && version != 3)
    throw KeywordError("Fix wheel/track: this restart file was written by " +
                       std::string(version < RESTART_VERSION ? "an earlier" : "a newer") +
                       " build (rig restart data version " + std::to_string(version) + ", this build reads 3 and " +
                       std::to_string(RESTART_VERSION) + ": the wall contacts' history is stored differently); "
                       "continue it with the build that wrote it, or start again from the data file");
  const int size = settings.dim == 3 ? RESTART_SIZE_3D : RESTART_SIZE;
  const int got = (int) list[1];
  const bool before_spin = settings.dim == 3 && got == RESTART_SIZE_3D_V3;
  // version 3 records have no profile, except those of a few development builds,
  // which wrote it at the end under version 3: read by their size
  const bool before_profile = version == 3 && got != size;
  if (before_profile ? got != (settings.dim == 3 ? RESTART_SIZE_3D_V4 : RESTART_SIZE_2D_V3) && !before_spin
                     : got != size)
    throw KeywordError("Fix wheel/track: corrupt restart data (" + std::to_string((int) list[1]) + " values, " +
                       std::to_string(size) + " expected for the " + std::to_string(settings.dim) + "D rig)");
  int m = 2;
  RigGeometry& g = geometry;
  geometry_set = list[m++] != 0.0;
  for (double* v : {&g.sample_xlo, &g.sample_xhi, &g.sample_ytop, &g.plate_y, &g.plate_xlo, &g.plate_xhi,
                    &g.wall_xlo, &g.wall_xhi, &g.wheel_x, &g.wheel_w, &g.wheel_h, &g.gauge_y, &wheel_y, &wheel_v})
    *v = list[m++];
  clock.started = list[m++] != 0.0;
  clock.t = list[m++];
  y_first = list[m++];
  // 0: before the event; 1: after it, the wheel carrying the load (or past full/wait);
  // 2: after it, not yet (1 is also what the builds before the event's redefinition wrote)
  followed = list[m] == 1.0;
  full = list[m++] != 0.0;
  y_full = list[m++];
  gauge_ref[0] = list[m++];
  gauge_ref[1] = list[m++];
  clock.t_base = list[m++];
  clock.step_base = (std::int64_t) list[m++];
  clock.dt_base = list[m++];
  if (settings.dim == 3) {
    for (double* v : {&g.sample_zlo, &g.sample_zhi, &g.wheel_zmid, &g.travel, &g.wheel_r, &wheel_z, &wheel_vz,
                      &t_full, &mid_passes, &y_mid_first, &y_mid_last})
      *v = list[m++];
    wheel_z_last = wheel_z;
    // the stroke's phase comes from the loading time and the rate: another rate would move
    // the wheel at once (up to the whole travel) and make the passes jump
    const double ppm = list[m++];
    if (full && ppm != settings.load.passes_per_min) {
      auto num = [](double v) { char b[32]; std::snprintf(b, sizeof(b), "%.15g", v); return std::string(b); };
      throw KeywordError("Fix wheel/track: passes/min = " + num(settings.load.passes_per_min) +
                         " differs from the restart file's " + num(ppm) +
                         ": the rolling wheel would jump along its stroke; give passes/min " + num(ppm) +
                         " to go on (or start again from the data file)");
    }
    if (before_spin) {  // a rolling wheel's record: its spin v_z / R, its angle from z
      wheel_omega = wheel_vz / g.wheel_r;
      wheel_angle = (wheel_z - (g.wheel_zmid - 0.5 * g.travel)) / g.wheel_r;
    } else {
      wheel_omega = list[m++];
      wheel_angle = list[m++];
    }
  }
  for (int k = 0; k < 2 * OUTLINE_BINS; ++k)
    profile_ref[k] = before_profile ? std::numeric_limits<double>::quiet_NaN() : list[m++];
  // (before the event: measured at it; in 3D there is no profile)
  profile_restored = !before_profile || !full || settings.dim == 3;
  surfaces_.clear();  // rebuilt from the restored geometry
  if (geometry_set) place_wheel();
  return geometry_set;
}

std::string output_variable(const std::string& id, int n, bool define) {
  const std::string name = id + "_" + output_names()[n].name;
  if (!define) return name;
  return measured_output(n) ? name + " equal f_" + id + "[" + std::to_string(n + 1) + "]" : name + " internal 0.0";
}

// ---- this rank's part of the reductions over the group's particles ----

void local_extent(const LocalParticles& p, double lo[6], double& count) {
  for (int k = 0; k < 6; ++k) lo[k] = kInf;
  count = 0.0;
  const bool three = p.dim == 3;
  p.each([&](const double* x, double R) {
    const double e[6] = {x[0] - R, -(x[0] + R), -(x[1] + R), x[1] - R, three ? x[2] - R : kInf,
                         three ? -(x[2] + R) : kInf};
    for (int k = 0; k < 6; ++k) lo[k] = std::min(lo[k], e[k]);
    count += 1.0;
  });
}

void local_wheel_cover(const LocalParticles& p, double wx0, double wx1, double cover[2], double rw, double wz) {
  cover[0] = 0.0;
  cover[1] = -kInf;
  const bool three = p.dim == 3;
  p.each([&](const double* x, double R) {
    // 3D: a centre under the wheel's width within half its contact chord's reach (R of the sphere)
    if (x[0] >= wx0 && x[0] <= wx1 && (!three || std::fabs(x[2] - wz) <= R)) cover[0] = 1.0;
    cover[1] = std::max(cover[1], three ? wheel_clearance_3d(x, R, wx0, wx1, rw, wz)
                                        : wheel_clearance(x[0], x[1], R, wx0, wx1));
  });
}

void local_gauge_chords(const LocalParticles& p, double gy, double band, std::vector<double>& out) {
  p.each([&](const double* x, double R) {
    const double dy = std::max(0.0, std::fabs(x[1] - gy) - band);
    if (dy >= R) return;
    const double half = std::sqrt(R * R - dy * dy);
    out.insert(out.end(), {(double) GAUGE_BIN, x[0] - half, x[0] + half});
  });
}

void local_outline_chords(const LocalParticles& p, double y0, double y1, std::vector<double>& out) {
  const double h = (y1 - y0) / OUTLINE_BINS;
  if (!(h > 0.0)) return;
  p.each([&](const double* x, double R) {
    // the bins that the particle's height [y - R, y + R] reaches into
    const int k0 = std::max(0, (int) std::floor((x[1] - R - y0) / h));
    const int k1 = std::min(OUTLINE_BINS - 1, (int) std::floor((x[1] + R - y0) / h));
    for (int k = k0; k <= k1; ++k) {
      const double b0 = y0 + k * h, b1 = b0 + h;
      const double dy = std::max(0.0, std::max(b0 - x[1], x[1] - b1));  // centre to the bin
      if (dy >= R) continue;
      const double half = std::sqrt(R * R - dy * dy);
      out.insert(out.end(), {(double) k, x[0] - half, x[0] + half});
    }
  });
}

namespace {
// Runs {lo, hi, count} of items {lo, hi, count} sorted by lo: an item joins the run when it
// starts no farther than gap past the run's end.  Merging chords, or runs already merged
// from parts of them, gives the same runs (the pieces of the union of [lo, hi + gap]).
std::vector<std::array<double, 3>> merge(std::vector<std::array<double, 3>>& items, double gap) {
  std::sort(items.begin(), items.end());
  std::vector<std::array<double, 3>> runs;
  for (const auto& it : items) {
    if (!runs.empty() && it[0] <= runs.back()[1] + gap)
      runs.back()[1] = std::max(runs.back()[1], it[1]), runs.back()[2] += it[2];
    else
      runs.push_back(it);
  }
  return runs;
}
}  // namespace

double widest_chord(const std::vector<double>& chords) {
  double w = 0.0;
  for (std::size_t m = 0; m + 2 < chords.size(); m += 3) w = std::max(w, chords[m + 2] - chords[m + 1]);
  return w;
}

void local_outline_runs(const std::vector<double>& chords, double xc, double gap, std::vector<double>& runs) {
  constexpr int NB = OUTLINE_BINS + 1;
  std::vector<std::array<double, 3>> side[NB][2];  // per bin: the chords left and right of xc
  for (std::size_t m = 0; m + 2 < chords.size(); m += 3) {
    const double lo = chords[m + 1], hi = chords[m + 2];
    side[(int) chords[m]][0.5 * (lo + hi) < xc ? 0 : 1].push_back({lo, hi, 1.0});
  }
  for (int k = 0; k < NB; ++k)
    for (int s = 0; s < 2; ++s)
      for (const auto& r : merge(side[k][s], gap)) runs.insert(runs.end(), {(double) k, (double) s, r[0], r[1], r[2]});
}

void outline_from_runs(const std::vector<double>& runs, double gap, double out[2 * (OUTLINE_BINS + 1)]) {
  constexpr int NB = OUTLINE_BINS + 1;
  std::vector<std::array<double, 3>> side[NB][2];
  for (std::size_t m = 0; m + 4 < runs.size(); m += 5)
    side[(int) runs[m]][(int) runs[m + 1]].push_back({runs[m + 2], runs[m + 3], runs[m + 4]});
  for (int k = 0; k < NB; ++k)
    for (int s = 0; s < 2; ++s) {
      // the outer end of the runs of OUTLINE_MIN_RUN chords or more, or of all if none
      const auto merged = merge(side[k][s], gap);
      bool any = false;
      for (const auto& r : merged) any = any || r[2] >= OUTLINE_MIN_RUN;
      double e = s == 0 ? kInf : -kInf;
      for (const auto& r : merged)
        if (!any || r[2] >= OUTLINE_MIN_RUN) e = s == 0 ? std::min(e, r[0]) : std::max(e, r[1]);
      out[2 * k + s] = e;
    }
}

void outline_profile(const std::vector<double>& chords, double xc, double out[2 * (OUTLINE_BINS + 1)]) {
  const double gap = widest_chord(chords);  // inside the sample no gap is wider than a particle
  std::vector<double> runs;
  local_outline_runs(chords, xc, gap, runs);
  outline_from_runs(runs, gap, out);
}

void WheelTrack::local_start_overlaps(const LocalParticles& p, double worst[NSURF]) const {
  for (int s = 0; s < NSURF; ++s) worst[s] = 0.0;
  p.each([&](const double* x, double R) {
    SurfaceContact sc;
    for (int s = 0; s < nsurf(); ++s)
      if (active(s) && surfaces_[s]->contact(x, R, sc)) worst[s] = std::max(worst[s], sc.overlap / R);
  });
}

}  // namespace rig
