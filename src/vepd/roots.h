// vepd/roots.h -- bracketed scalar root finding used by every implicit update.
//
// All solves in the core are of the form "find a sign change of a continuous
// function inside a known bracket".  The iteration is Newton (when the caller
// supplies a derivative) or secant/Illinois regula falsi (when it does not), and
// falls back to bisection whenever the proposed point leaves the bracket or the
// bracket did not at least halve over two iterations.  Hence every solve ends
// after a bounded number of evaluations with a bracket of (near) machine width.
#pragma once

#include <cmath>
#include <limits>

namespace vepd {
namespace detail {

// A point of the unit interval stored as the pair (s, 1-s): both components are
// interpolated, so points near either end keep full relative precision.
struct SPoint {
  double s = 0.0, oms = 1.0;
};
inline SPoint lerp(const SPoint& a, const SPoint& b, double th) {
  return {a.s + th * (b.s - a.s), a.oms + th * (b.oms - a.oms)};
}
inline double coord(const SPoint& p) { return p.s; }
inline bool unresolved(const SPoint& a, const SPoint& b) {
  constexpr double e = 8.0 * std::numeric_limits<double>::epsilon();
  if (a.s <= 0.5 && b.s <= 0.5) return std::fabs(b.s - a.s) <= e * std::fmax(a.s, b.s) + 1e-300;
  return std::fabs(b.oms - a.oms) <= e * std::fmax(a.oms, b.oms) + 1e-300;
}
inline double lerp(double a, double b, double th) { return a + th * (b - a); }
inline double coord(double p) { return p; }
inline bool unresolved(double a, double b) {
  constexpr double e = 8.0 * std::numeric_limits<double>::epsilon();
  return std::fabs(b - a) <= e * std::fmax(std::fabs(a), std::fabs(b)) + 1e-300;
}

struct Eval {
  double f;
  double df = std::numeric_limits<double>::quiet_NaN();  // d f / d coord, NaN = not supplied
};

template <class P>
struct Solve {
  P lo, hi;           // final bracket: sign(f(lo)) == sign of the initial f(lo)
  double flo, fhi;
  P x;                // last accepted point (|f| <= ftol) or hi
  double fx;
  int iters = 0;
  bool converged = false;  // |f| <= ftol reached or bracket at machine width
};

// f(lo) and f(hi) must have opposite signs (or one is zero).  Converged when
// |f| <= ftol or the bracket is unresolvable.  fn(P) -> Eval.
template <class P>
double width(const P& a, const P& b);
template <>
inline double width<SPoint>(const SPoint& a, const SPoint& b) {
  return std::fmax(std::fabs(b.s - a.s), std::fabs(b.oms - a.oms));
}
template <>
inline double width<double>(const double& a, const double& b) { return std::fabs(b - a); }

template <class P, class Fn>
Solve<P> bracket_solve(Fn&& fn, P lo, P hi, double flo, double fhi, double ftol, int maxit) {
  Solve<P> r{lo, hi, flo, fhi, hi, fhi, 0, false};
  if (std::fabs(flo) <= ftol) { r.x = lo; r.fx = flo; r.converged = true; return r; }
  if (std::fabs(fhi) <= ftol) { r.x = hi; r.fx = fhi; r.converged = true; return r; }
  const bool lo_pos = flo > 0.0;
  P cur = lo;
  Eval ecur{flo};
  double w1 = std::numeric_limits<double>::infinity(), w2 = w1;  // widths 1 and 2 iterations ago
  int side = 0;                 // Illinois: which end moved last
  double Flo = flo, Fhi = fhi;  // Illinois-weighted end values
  for (int it = 1; it <= maxit; ++it) {
    r.iters = it;
    const double w0 = width(r.lo, r.hi);
    const double clo = coord(r.lo), span = coord(r.hi) - clo;
    double th = std::numeric_limits<double>::quiet_NaN();
    if (std::isfinite(ecur.df) && ecur.df != 0.0 && span != 0.0)
      th = (coord(cur) - clo - ecur.f / ecur.df) / span;  // Newton step
    else if (Flo != Fhi && std::isfinite(Flo) && std::isfinite(Fhi))
      th = Flo / (Flo - Fhi);  // Illinois regula falsi (secant on the bracket)
    if (!(th > 0.0 && th < 1.0) || w0 > 0.5 * w2) th = 0.5;  // safeguard: bisection
    const P x = lerp(r.lo, r.hi, th);
    Eval ex = fn(x);
    if (std::isnan(ex.f)) ex = Eval{lo_pos ? 1.0 : -1.0};  // never happens for the core's residuals
    cur = x;
    ecur = ex;
    if (std::fabs(ex.f) <= ftol) { r.x = x; r.fx = ex.f; r.converged = true; return r; }
    if ((ex.f > 0.0) == lo_pos) {
      r.lo = x; r.flo = ex.f; Flo = ex.f;
      if (side == -1) Fhi *= 0.5;
      side = -1;
    } else {
      r.hi = x; r.fhi = ex.f; Fhi = ex.f;
      if (side == +1) Flo *= 0.5;
      side = +1;
    }
    w2 = w1;
    w1 = w0;
    if (unresolved(r.lo, r.hi)) { r.converged = true; break; }
  }
  r.x = r.hi;
  r.fx = r.fhi;
  return r;
}

}  // namespace detail
}  // namespace vepd
