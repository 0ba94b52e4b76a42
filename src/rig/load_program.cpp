// rig/load_program.cpp -- see load_program.h.
#include "rig/load_program.h"

#include <algorithm>
#include <cmath>

namespace rig {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

// robust to round-off at the period's boundaries: a margin of 1e-6 dt
void LoadProgram::pass_phase(double t, double& k, double& tm) const {
  k = std::floor((t + 1e-6 * dt_) / period());
  tm = t - k * period();
}

bool LoadProgram::in_pass(double tm) const { return tm < s_.t_pass - 1e-6 * dt_; }

double LoadProgram::schedule(double t) const {
  if (!s_.cyclic) return (s_.ramp > 0.0 && t < s_.ramp) ? s_.load * t / s_.ramp : s_.load;
  double k, tm;
  pass_phase(t, k, tm);
  if (!in_pass(tm)) return 0.0;
  if (!s_.haversine) return s_.load;
  // the load of a wheel rolling over the section: rises and falls smoothly over the pass
  const double s = std::sin(kPi * tm / s_.t_pass);
  return s_.load * s * s;
}

bool LoadProgram::full_load_applied(double t) const {
  if (!s_.cyclic) return schedule(t) >= s_.load;
  double k, tm;
  pass_phase(t, k, tm);
  return in_pass(tm) && (!s_.haversine || tm >= 0.5 * s_.t_pass - 1e-6 * dt_);
}

double LoadProgram::passes(double t) const {
  if (!s_.cyclic) return t / s_.t_pass;
  double k, tm;
  pass_phase(t, k, tm);
  return k + std::min(std::max(0.0, tm), s_.t_pass) / s_.t_pass;
}

LoadProgram::Follow LoadProgram::follow(double t, double f_slab, double t_slab) const {
  // a haversine pulse peaks for one step: the reference is its peak, carried or not
  if (s_.cyclic && s_.haversine) return Follow::CARRIED;
  if (full_load_applied(t) && f_slab >= (1.0 - s_.full_tol) * s_.load * t_slab) return Follow::CARRIED;
  const bool timeout =
      t >= full_load_time() + s_.full_wait - 1e-6 * dt_ || (s_.cyclic && !full_load_applied(t + dt_));
  return timeout ? Follow::LAGGING : Follow::PENDING;
}

double Servo::velocity(double target, double force, double K_c, double dt, bool touching, bool started,
                       double load_now) const {
  if (!touching) return (!started || load_now > 0.0) ? -vmax : 0.0;
  const double v = -alpha * (target - force) / (K_c * dt);
  return std::max(-vmax, std::min(vmax, v));
}

}  // namespace rig
