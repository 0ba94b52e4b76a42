// rig/load_program.h -- the wheel's load program, LAMMPS-free: the load schedule
// (static ramp, cyclic square or haversine pulses), the pass phase, the full-load
// event, the loading clock and the servo step (seed section 3.3, Fig. 7).
#pragma once

#include <cstdint>

namespace rig {

struct LoadSettings {
  double load = 700.0;          // P [N/m]
  double ramp = 0.01;           // static: linear rise over ramp [s]
  bool cyclic = false;          // load on for t_pass at the start of every pass period
  bool haversine = false;       // cyclic pulse shape: P sin^2(pi tm / t_pass), else a step
  double t_pass = 0.0837;       // [s] load duration of one pass
  double passes_per_min = 53.0; // pass period = 60 / passes_per_min [s]
  double full_tol = 0.01;       // the wheel carries the full load at (1 - full_tol) P
  double full_wait = 0.01;      // ... or at the latest this long after it was applied [s]
};

class LoadProgram {
 public:
  // dt: the time step, for the round-off margins at pass boundaries (set_timestep)
  explicit LoadProgram(const LoadSettings& s = LoadSettings(), double dt = 0.0) : s_(s), dt_(dt) {}
  const LoadSettings& settings() const { return s_; }
  void set_timestep(double dt) { dt_ = dt; }

  double period() const { return 60.0 / s_.passes_per_min; }
  // P(t), t = loading time since the first contact [N/m]
  double schedule(double t) const;
  // the full load is applied: static, from the end of the ramp; cyclic, in a pass
  // (square) or from the peak of a pass on (haversine), to the end of that pass
  bool full_load_applied(double t) const;
  // cyclic: the pass k = floor(t / T) and the time tm = t - k T into it
  void pass_phase(double t, double& k, double& tm) const;
  bool in_pass(double tm) const;
  // equivalent passes: t / t_pass (static), or passes done plus the fraction of the
  // current one (cyclic); the laboratory test time = passes * 60 / passes_per_min
  double passes(double t) const;
  double test_time(double t) const { return passes(t) * 60.0 / s_.passes_per_min; }
  // The full-load event (the reference of outputs rut, gauge_left, gauge_right) at
  // loading time t: the first step at which the program applies the full load (static:
  // the end of the ramp; cyclic: the first pass's first loaded step, or its peak with
  // haversine pulses).  It depends on the schedule and the loading clock only, not on
  // the wheel's force: the same loading time at any mass scaling or servo gain.
  bool full_load_event(double t) const { return full_load_applied(t); }
  // Whether the wheel follows the applied load, with f_slab [N] on the model's slab of
  // thickness t_slab (f_slab / t_slab per unit thickness): CARRIED once it carries
  // (1 - full/tol) P with the full load applied (a haversine pulse: at its peak, carried
  // or not); LAGGING if it has not full/wait after the full load was applied (cyclic: or
  // at the first pass's last loaded step, if sooner); else PENDING.
  enum class Follow { PENDING, CARRIED, LAGGING };
  Follow follow(double t, double f_slab, double t_slab) const;
  // the loading time at which the full load is first applied
  double full_load_time() const { return s_.cyclic ? (s_.haversine ? 0.5 * s_.t_pass : 0.0) : s_.ramp; }

 private:
  LoadSettings s_;
  double dt_;
};

// The loading clock: t = t_base + (step - step_base) dt_base, exact over any number of
// steps, rebased when dt changes or the step counter does not continue.
struct LoadClock {
  bool started = false;
  double t = 0.0, t_base = 0.0, dt_base = 0.0;
  std::int64_t step_base = 0;
  void start(std::int64_t step, double dt) { started = true, t = t_base = 0.0, step_base = step, dt_base = dt; }
  double time_at(std::int64_t step) const { return t_base + (double) (step - step_base) * dt_base; }
  void advance(std::int64_t step) { t = time_at(step); }
  void rebase(std::int64_t step, double dt) { t_base = t, step_base = step, dt_base = dt; }
  // at a run's set-up: rebase if dt changed or the step counter does not continue the clock
  void check(std::int64_t step, double dt) {
    if (started && (dt != dt_base || time_at(step) != t)) rebase(step, dt);
  }
};

// The PFC servo-controlled wall: v = -alpha (P t - F) / (K_c dt), |v| <= vmax, with
// K_c = sum of max(kn, kt) over the wheel's contacts (it bounds the vertical stiffness
// the wheel sees, whatever k_ratio: a step removes a fraction <= alpha of the force
// error, monotone, no overshoot for alpha <= 1).  With no contact the wheel descends
// at vmax (or stays while the load is off after the first contact).
struct Servo {
  double alpha = 0.05, vmax = 0.05;
  double velocity(double target, double force, double K_c, double dt, bool touching, bool started,
                  double load_now) const;
};

}  // namespace rig
