// rig/messages.cpp -- see messages.h.
#include "rig/messages.h"

#include <cmath>
#include <cstdio>

namespace rig {

namespace {
std::string s(double v) { return Keywords::str(v); }  // as fmt's {}
}  // namespace

std::string g(double v, int prec) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.*g", prec, v);
  return buf;
}

// "F N/m of the load P N/m" (2D); 3D: "F N, p_mean Pa on its contact patch, of the
// pressure p Pa" or "F N of the load P N"
std::string carries(const WheelTrack& r) {
  const RigSettings& st = r.settings;
  const double F = r.reactions.s[Reactions::WFY];
  if (st.dim == 2) return g(F / st.thickness, 6) + " N/m of the load " + g(st.load.load, 6) + " N/m";
  if (st.pressure > 0.0)
    return g(F, 6) + " N, " + g(r.patch_area() > 0.0 ? F / r.patch_area() : 0.0, 6) +
           " Pa on its contact patch, of the pressure " + g(st.pressure, 6) + " Pa";
  return g(F, 6) + " N of the load " + g(st.load.load, 6) + " N";
}

// keyword plate/mu: said where the plate is (without it the plate has the wall laws')
static std::string plate_friction(const RigSettings& st) {
  return st.plate_mu >= 0.0 ? " (friction coefficient " + g(st.plate_mu, 6) + ", plate/mu)" : std::string();
}

std::string describe(const RigSettings& st, const RigGeometry& geo, double wheel_y) {
  const LoadSettings& L = st.load;
  if (st.dim == 3)
    return std::string("fix wheel/track: 3D ") + (st.confined ? "confined" : "unconfined") +
           " rig, rolling wheel: sample x [" + g(geo.sample_xlo, 6) + ", " + g(geo.sample_xhi, 6) + "] z [" +
           g(geo.sample_zlo, 6) + ", " + g(geo.sample_zhi, 6) + "] top y " + g(geo.sample_ytop, 6) + "; plate y " +
           g(geo.plate_y, 6) + plate_friction(st) + "; end walls at z " + g(geo.sample_zlo, 6) + " and " + g(geo.sample_zhi, 6) +
           (st.confined ? "; side walls at x " + g(geo.wall_xlo, 6) + " and " + g(geo.wall_xhi, 6) : std::string()) +
           "; wheel radius " + g(geo.wheel_r, 6) + ", x [" + g(geo.wheel_x0(), 6) + ", " + g(geo.wheel_x1(), 6) +
           "], bottom y " + g(wheel_y, 6) + ", stroke " + g(geo.travel, 6) + " m about z " + g(geo.wheel_zmid, 6) +
           " at " + g(L.passes_per_min / 2.0, 6) + " cycles/min from the low end once the load is full; " +
           (st.pressure > 0.0 ? "mean pressure " + g(st.pressure, 6) + " Pa on the measured contact patch"
                              : "load " + g(L.load, 6) + " N") +
           "; gauges at y " + g(geo.gauge_y, 6) + " (band " + g(st.gauge_band, 6) + ")\n";
  return std::string("fix wheel/track: ") + (st.confined ? "confined" : "unconfined") + " rig, " +
         (L.cyclic ? "cyclic" : "static") + (L.cyclic ? (L.haversine ? " (haversine pulses)" : " (square pulses)") : "") +
         " loading: sample x [" + g(geo.sample_xlo, 6) + ", " + g(geo.sample_xhi, 6) + "] top y " +
         g(geo.sample_ytop, 6) + "; plate y " + g(geo.plate_y, 6) + ", x [" + g(geo.plate_xlo, 6) + ", " +
         g(geo.plate_xhi, 6) + "]" + plate_friction(st) +
         (st.confined ? "; walls at x " + g(geo.wall_xlo, 6) + " and " + g(geo.wall_xhi, 6) : std::string()) +
         "; wheel x [" + g(geo.wheel_x0(), 6) + ", " + g(geo.wheel_x1(), 6) + "], bottom y " + g(wheel_y, 6) +
         ", height " + g(geo.wheel_h, 6) + "; load " + g(L.load, 6) + " N/m; gauges at y " + g(geo.gauge_y, 6) +
         " (band " + g(st.gauge_band, 6) + ")" +
         (st.section ? "; the section on a slice of spheres periodic along z, thickness " + g(st.thickness, 6) + " m"
                     : std::string()) +
         "\n";
}

std::string start_overlap_error(const double worst[NSURF], const RigSettings& st, const RigGeometry& geo,
                                double wheel_y, double wheel_clear) {
  const double tol = st.overlap_tol;
  if (worst[WHEEL] > tol)
    return "Fix wheel/track: the wheel is not above the sample: its bottom y = " + s(wheel_y) +
           " is below the top of the particles under it (the lowest bottom that clears every particle, corners "
           "and sides included, is y = " + s(wheel_clear) + "): it overlaps particles by up to " + s(worst[WHEEL]) +
           " radii at the start (more than overlap/tol = " + s(tol) + ")";
  const double where[NSURF] = {geo.plate_y, geo.wall_xlo, geo.wall_xhi, 0.0, geo.sample_zlo, geo.sample_zhi};
  for (int k : {0, 1, 2, 4, 5})
    if (k < surface_count(st.dim) && worst[k] > tol)
      return std::string("Fix wheel/track: ") + surface_name(k) + " (at " + (k == 0 ? "y" : k < 3 ? "x" : "z") +
             " = " + s(where[k]) + ") overlaps particles by up to " + s(worst[k]) +
             " radii at the start (more than overlap/tol = " + s(tol) + "): move it or settle the sample first";
  return "";
}

std::string full_load_message(const WheelTrack& r, std::int64_t step) {
  return "fix wheel/track: full load: the wheel carries " + carries(r) + " at step " + std::to_string(step) + " (loading time " +
         g(r.clock.t, 6) + " s): the full load is applied, the reference of outputs rut, gauge_left, gauge_right, bulge_*\n";
}

std::string follow_message(const WheelTrack& r, bool carried, std::int64_t step, double dt) {
  const RigSettings& st = r.settings;
  const double* R = r.reactions.s;
  if (carried && st.load.cyclic && st.load.haversine) return "";  // the reference is the peak: said above
  const std::string msg = "the wheel carries " + carries(r) + " at step " + std::to_string(step) + " (loading time " +
                          g(r.clock.t, 6) + " s)";
  if (carried) return "fix wheel/track: " + msg + ", (1 - full/tol) = " + s(1.0 - st.load.full_tol) + " of it or more\n";
  return "Fix wheel/track: " + msg + ", below (1 - full/tol) = " + s(1.0 - st.load.full_tol) +
         " of it after full/wait = " + s(st.load.full_wait) + " s" +
         (st.load.cyclic ? " or at the end of the first pass" : "") +
         ": the wheel lags the load (the full-load reference of outputs rut, gauge_left, gauge_right, bulge_* was taken "
         "when the full load was applied, at loading time " + g(r.program.full_load_time(), 6) +
         " s).  A load-controlled wheel on a sample creeping at v lags by K_c v dt / alpha (here " +
         g(R[Reactions::KC] * std::fabs(r.wheel_v) * dt / st.servo.alpha / r.force_scale(), 3) +
         (st.dim == 3 ? " N" : " N/m") + "): settle the sample, or raise servo alpha";
}

std::string unfinished_full_load(const WheelTrack& r) {
  const LoadSettings& L = r.settings.load;
  return "Fix wheel/track: at the end of the run the wheel carries " + carries(r) + ", below (1 - full/tol) = " + s(1.0 - L.full_tol) + " of it, " + g(r.clock.t - L.ramp, 6) +
         " s after the full load was applied (a warning follows if it still does at full/wait = " + s(L.full_wait) +
         " s)";
}

std::string locked_force_warning(double largest, std::int64_t i, std::int64_t j, double load, double limit) {
  if (!(largest > limit * load)) return "";
  return "Fix wheel/track: an unbonded contact of the packing (atoms " + std::to_string(i) + " and " +
         std::to_string(j) + ") pushes with " + g(largest, 4) + " N/m at the start, " + g(largest / load, 3) +
         " times the wheel's whole load " + g(load, 6) + " N/m: the forces locked into the packing are out of "
         "proportion to the load, and the run would measure their release, not the load's effect.  Re-pack "
         "the sample for this parameter file (its contacts' moduli: the overlaps of tools/make_sample.py's "
         "packing times these stiffnesses give these forces), or check the load";
}

std::string spin_unstable_error(const WheelTrack& r, std::int64_t step, double dt) {
  const double K = r.reactions.s[Reactions::WKR], I = r.settings.wheel_inertia;
  return "Fix wheel/track: the free wheel (wheel/inertia " + g(I, 6) + " kg m^2) is too light for the time step " +
         g(dt, 6) + " s at step " + std::to_string(step) + ": its contacts' stiffness about the axle, " + g(K, 6) +
         " N m, needs dt < sqrt(I/K) = " + g(std::sqrt(I / K), 4) + " s; use a smaller time step or a heavier wheel";
}

std::string inside_error(std::int64_t tag, int surface, double overlap_radii, std::int64_t step) {
  return "Fix wheel/track: particle " + std::to_string(tag) + " has passed through " + surface_name(surface) +
         " (its centre is inside it, overlap " + g(overlap_radii, 4) + " radii) at step " + std::to_string(step) +
         ": the contact cannot hold it; lower the load or the time step, or stiffen the rig (E of the parameter "
         "file's wall blocks)";
}

std::string restart_geometry_warning(const RigSettings& cmd, const RigGeometry& file) {
  if (!cmd.any_geometry()) return "";
  const bool size = (cmd.user_wheel_w && cmd.wheel_w != file.wheel_w) ||
                    (cmd.user_wheel_h && cmd.wheel_h != file.wheel_h);
  return "Fix wheel/track: the rig's geometry and the wheel's state come from the restart file; the geometry "
         "keywords of this command are ignored" +
         (size ? " (the wheel is " + s(file.wheel_w) + " m wide and " + s(file.wheel_h) + " m high, not " +
                     s(cmd.wheel_w) + " and " + s(cmd.wheel_h) + ")"
               : std::string());
}

std::string wall_law_disagreement(int type, const std::string& mat, const vepd::LinearParams& law,
                                  const std::string& file, const std::string& pair_mat,
                                  const vepd::LinearParams& pair_law, const std::string& pair_file) {
  if (mat == pair_mat && law.E == pair_law.E && law.k_ratio == pair_law.k_ratio && law.mu == pair_law.mu) return "";
  return "Fix wheel/track: atom type " + std::to_string(type) + " is material '" + mat + "' of " + file +
         " here but '" + pair_mat + "' of " + pair_file +
         " in pair_coeff of gran/vepd, with other wall parameters or another name: omit the fix's file and "
         "materials (the rig takes them from the pair)";
}

std::string wheel_position_error(const RigGeometry& geo, bool centre_under, double wheel_y, const std::string& group) {
  if (!centre_under)
    return "Fix wheel/track: the wheel is not above the sample: no atom of group " + group +
        " has its centre under the wheel (x in [" + g(geo.wheel_x0(), 6) + ", " + g(geo.wheel_x1(), 6) + "])";
  if (wheel_y <= geo.plate_y)
    return "Fix wheel/track: the wheel's bottom y = " + g(wheel_y, 6) + " is not above the plate y = " +
        g(geo.plate_y, 6);
  return "";
}

std::string adopt_thickness(RigSettings& s, double tp) {
  if (!s.user_thickness) {
    s.thickness = tp;
    return "";
  }
  if (std::fabs(s.thickness - tp) <= 1e-12 * tp) return "";
  return "Fix wheel/track: thickness = " + g(s.thickness, 6) + " differs from pair gran/vepd's thickness = " +
      g(tp, 6) + ": the rig's contacts (kn = 2 E t) and the particles' would model different slabs (omit the "
      "fix's thickness keyword to use the pair's)";
}

}  // namespace rig
