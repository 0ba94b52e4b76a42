// vepd/ep_return.h -- elastoplastic-damage section (Eqs. 12-18): yield function
// and the implicit return mapping.  Scalar core: the shear return is radial
// (sigma_s is parallel to the trial elastic shear displacement, because
// dG/dsigma_s = 2 sigma_s), so only the magnitude q = |e_s| enters here.
//
// Notation (per unit area, tension positive):
//   e_n, q       elastic displacements of the EP spring (normal, |shear|)
//   k, ks        k0n = E0/L, k0s = k0n/k_ratio                     [Pa/m]
//   xi           damage "strain" kappa_n/uc_n + kappa_s/uc_s;  D = 1 - exp(-xi)  (Eq. 18)
//   y = 1 - D
//   sigma_n = k y e_n (e_n > 0), k e_n (e_n <= 0);  sigma_s = ks y q        (Eqs. 12-13)
//   a = C0 y, b = sigma0t y, t = tan(phi), tp = tan(psi)
//   F = (beta sigma_s)^2 - (a - sigma_n t)^2 + (a - b t)^2               (Eq. 14)
//   flow: du_p^n = dgam tp (a - sigma_n tp), du_p^s = dgam sigma_s        (Eqs. 16-17, lambda = dgam/2)
// The normalised residual used everywhere (overflow-free):
//   r = (sA - sB)/(sA + sB),  sA = sqrt(beta^2 sigma_s^2 + (a - b t)^2),  sB = a - sigma_n t,
// so that F = r (sA + sB)^2 and |r| < 1 for sigma_n <= b.  Beyond the apex (sigma_n > b)
// r is continued linearly in sigma_n with the one-sided slope at sigma_n = b,
//   r = (sA - cc)/(sA + cc) + 2 t sA (sigma_n - b)/(sA + cc)^2,   cc = a - b t,
// which is positive, unbounded (linear growth) and C^1 across sigma_n = b (value and
// gradient in (sigma_n, sigma_s) match).  So "r <= 0" is exactly the elastic domain
// "F <= 0 and sigma_n <= b".  The solvers need only continuity: they bracket.
#pragma once

#include <cmath>
#include <limits>

#include "vepd/roots.h"

namespace vepd {

struct EpConst {
  double C0 = 0, s0t = 0, t = 0, tp = 0, beta = 0;
  double c0t = 0;        // C0 - sigma0t t  (> 0 by validation)
  double pstar = 0;      // C0/tan(psi): vertex of the potential (inf if psi = 0)
  double ucn_inv = 0, ucs_inv = 0;
  double rtol = 1e-12;
  int maxit = 200;
};

namespace detail {

// (A - B)/(A + B) for A, B >= 0 without overflow or 0/0.
inline double ratio(double A, double B) {
  if (A == B) return 0.0;
  if (A > B) { const double q = B / A; return (1.0 - q) / (1.0 + q); }
  const double q = A / B;
  return -(1.0 - q) / (1.0 + q);
}

}  // namespace detail

// sqrt(x^2 + y^2) for x, y >= 0: plain formula in the common range, hypot (slow) outside.
inline double norm2(double x, double y) {
  const double m = std::fmax(x, y);
  if (m < 1e150 && m > 1e-150) return std::sqrt(x * x + y * y);
  return std::hypot(x, y);
}

// Normalised yield residual r(sigma_n, |sigma_s|, y); r <= 0 <=> admissible.
inline double yield_residual(const EpConst& c, double sn, double ss, double y) {
  const double b = c.s0t * y, cc = c.c0t * y;
  if (!(cc > 0.0)) {  // y == 0: no cohesion, no tensile strength left (D = 1 exactly)
    if (sn > 0.0) return 1.0 + sn;
    return detail::ratio(c.beta * ss, -sn * c.t);
  }
  const double sA = norm2(c.beta * ss, cc);
  if (sn <= b) return detail::ratio(sA, c.C0 * y - sn * c.t);
  // beyond the apex: C^1 linear continuation (slope d r/d sigma_n of the branch above at sigma_n = b)
  const double den = sA + cc;
  return detail::ratio(sA, cc) + 2.0 * c.t * (sA / den) * ((sn - b) / den);
}

// Strictly inside the yield surface (Eq. 14) and below the apex, by a squared test
// without a square root or a division: (beta sigma_s)^2 + (c0t y)^2 <= (C0 y - t sigma_n)^2
// implies yield_residual <= 0.  False says nothing (near the surface, or beyond the
// range where the squares are exact enough): ask yield_residual.
inline bool ep_strictly_inside(const EpConst& c, double sn, double ss, double y) {
  const double rhs = c.C0 * y - sn * c.t, bss = c.beta * ss, cc = c.c0t * y;
  // cc > 1e-150: norm2() in yield_residual then takes the plain formula, as here
  return sn <= c.s0t * y && cc > 1e-150 && rhs > 1e-150 && rhs < 1e150 && bss < 1e150 &&
         bss * bss + cc * cc <= rhs * rhs;
}

inline double ep_sigma_n(double k, double en, double y) { return en > 0.0 ? k * y * en : k * en; }

enum class EpKind : int { Elastic = 0, Smooth = 1, Apex = 2, Fallback = 3, Collapse = 4 };

struct EpResult {
  bool ok = false;   // false: no bracket for the fully implicit system (caller substeps)
  EpKind kind = EpKind::Elastic;
  double en = 0, q = 0;      // new elastic displacements
  double dupn = 0, dups = 0; // plastic increments (normal, |shear|), both >= 0
  double xi = 0;             // new damage strain
  int iters = 0, inner = 0;
  bool converged = true;
  bool full_damage = false;  // 1 - D = 0 to double precision: the bond breaks (any break_eps)
};

namespace detail {

inline void finish_explicit(const EpConst& c, double xi0, EpResult& R) {
  R.xi = xi0 + std::fabs(R.dupn) * c.ucn_inv + R.dups * c.ucs_inv;  // Eq. 18 with magnitudes
}

// Apex return: sigma = (b, 0).  Because sigma_n = k y e_n and b = sigma0t y in
// tension, the elastic normal displacement at the apex is sigma0t/k for every D.
inline EpResult apex_return(const EpConst& c, double k, double en_tr, double q_tr, double xi0) {
  EpResult R;
  R.ok = true;
  R.kind = EpKind::Apex;
  R.en = c.s0t / k;
  R.q = 0.0;
  R.dupn = std::fmax(en_tr - R.en, 0.0);
  if (en_tr < R.en) R.en = en_tr;  // (only reached through the collapse fallback)
  R.dups = q_tr;
  finish_explicit(c, xi0, R);
  return R;
}

// Case S (psi = 0, any trial below the apex): no normal flow (e_n = e_n^tr), unknown
// = plastic shear increment dups = s q_tr in [0, q_tr].  D is explicit in it
// (xi = xi0 + dups/uc_s), so no inner solve; at s = 1 (all shear plastic) the
// state is admissible because sigma_n < b, so [0, 1] is always a bracket.
// (A dgam-parametrisation fails here: when uc_s << C0/k0s the consistent dgam
// ~ 1/(1-D) overflows.)
struct CaseS {
  const EpConst& c;
  double k, ks, en_tr, q_tr, xi0;
  struct Out { double r, en, q, dupn, dups, xi, y; };
  Out solve_at(const SPoint& P) const {
    const double dups = q_tr * P.s, q = q_tr * P.oms;
    const double xi = xi0 + dups * c.ucs_inv, y = std::exp(-xi);
    return Out{yield_residual(c, ep_sigma_n(k, en_tr, y), ks * y * q, y), en_tr, q, 0.0, dups, xi, y};
  }
  Eval operator()(const SPoint& P) const { return Eval{solve_at(P).r}; }
};

// Case P (psi > 0, any trial with q_tr > 0 or e_n^tr <= sigma0t/k): unknown = normal
// plastic increment u = du_p^n >= 0, so e_n = e_n^tr - u.  Eq. 16 gives
// dgam = u / (tp (a - tp sigma_n)) explicitly, and the curve u -> (sigma_n, sigma_s, D)
// is one continuous branch through the kink of the normal law at e_n = 0 (a
// dgam-parametrisation folds there: dgam(u) rises to e_tr/(tp a) and falls back to
// 1/(k tp^2) as u -> inf).
//
// The search starts at u_min = max(0, e_n^tr - sigma0t/k): every admissible end state
// has sigma_n <= b, i.e. k e_n <= sigma0t in tension, so the root lies beyond u_min.
// There sigma_n <= sigma0t (1-D) < p* (1-D) (sigma0t tan(psi) <= sigma0t tan(phi) < C0),
// so a - tp sigma_n > 0 and dgam is finite and positive along the whole search, also
// for trials beyond the potential's vertex p* = C0/tan(psi) (the flow direction is
// that of the end state, fully implicit).  r(u_min) > 0 if q_tr > 0 (the apex with
// shear violates), and r -> -1 as u -> inf (sigma_n -> -inf, sigma_s bounded), so a
// bracket always exists.
//
// Two phases, so that the kink at e_n = 0 is a grid point and both sides keep full
// relative precision in e_n (near D -> 1 the root on the compression side lies within
// ~ C0 (1-D)/(k tan psi) of e_n = 0, far below the resolution of e_n^tr - u):
//   phase 1 (tension trials): e_n = en0 (1-s), u = u0 + en0 s, s in [0, 1]
//            (en0 = min(e_n^tr, sigma0t/k), u0 = u_min); s = 1 is e_n = 0 exactly;
//   phase 2 (compression side): e_n = en0 - w, u = u0 + w, w = W s/(1-s), s in [0, 1)
//            (en0 = min(e_n^tr, 0)).
// Tension part: D-free (effective x = dgam y); compression part: damage solved
// consistently (monotone equation in xi).
struct CaseP {
  const EpConst& c;
  double k, ks, q_tr, xi0;
  double en0, u0, W;  // phase start (e_n, u) and scale
  bool linear;        // phase 1 map (else phase 2)
  double p0 = 0.0;    // phase 1: k en0, or exactly sigma0t at the apex (so r(0) >= 0 there)
  double y0 = 1.0;    // exp(-xi0)
  mutable int inner = 0;
  // dr: the slope of r along the path (d u, d p) given to at(), NaN if not asked for
  struct Out { double r, en, q, dupn, dups, xi, y, dr = std::numeric_limits<double>::quiet_NaN(); };
  Out solve_at(const SPoint& P) const {
    if (linear) return at(en0 * P.oms, u0 + en0 * P.s, p0 * P.oms);
    const double w = W * (P.s / P.oms), en = en0 - w;
    return at(en, u0 + w, k * en);
  }
  // With the slope d r/d s (the outer Newton steps): phase 1, s of the linear map
  Out at_s(const SPoint& P) const { return at(en0 * P.oms, u0 + en0 * P.s, p0 * P.oms, en0, -p0); }
  // ... phase 2, w (e_n = en0 - w; at w = 0 the compression side's slope, also from e_n = 0)
  Out at_w(double w) const { const double en = en0 - w; return at(en, u0 + w, k * en, 1.0, -k, true); }
  // p = k e_n (passed separately so that the apex is hit exactly); (du, dp): a direction
  // along which to give the slope of r (0, 0: none); comp: the compression side at e_n = 0
  Out at(double en, double u, double p, double du = 0.0, double dp = 0.0, bool comp = false) const {
    if (en > 0.0 || (en == 0.0 && !comp)) {  // (e_n = 0: the limit of both branches; this one stays finite when D = 1)
      // p <= sigma0t < p*
      const double A = c.C0 - c.tp * p;
      const double x = u / (c.tp * A);
      const double Q = ks * q_tr / (1.0 + x * ks);
      const double dups = x * Q;
      const double xi = xi0 + u * c.ucn_inv + dups * c.ucs_inv;
      Out o{yield_residual(c, p, Q, 1.0), en, Q / ks, u, dups, xi, std::exp(-xi)};
      if (du != 0.0 || dp != 0.0) {  // D-free: r(p, Q) at y = 1 (Eq. 14 scaled by 1 - D)
        const double dx = (du * A + u * c.tp * dp) / (c.tp * A * A), dQ = -ks * Q * dx / (1.0 + x * ks);
        const double sA = std::sqrt(c.beta * c.beta * Q * Q + c.c0t * c.c0t), sB = c.C0 - p * c.t;
        const double den = sA + sB;
        o.dr = 2.0 * (sB * c.beta * c.beta * Q * dQ / sA + sA * c.t * dp) / (den * den);
      }
      return o;
    }
    const double sn = p, ae = -c.tp * sn;  // tp k |e_n| >= 0
    // P(y) = dgam g_s = u ks y / (tp (C0 y + tp k |e_n|))
    auto Pf = [&](double y) { return u * ks * y / (c.tp * (c.C0 * y + ae)); };
    double xi_last = xi0, y_last = y0;  // the last point evaluated and its exp(-xi)
    auto hy = [&](double xi, double y) {
      const double Pv = Pf(y);
      const double dups = q_tr * Pv / (1.0 + Pv);
      const double dP = u * ks * ae / (c.tp * (c.C0 * y + ae) * (c.C0 * y + ae));
      const double d = y * q_tr * dP / ((1.0 + Pv) * (1.0 + Pv));
      return Eval{xi - xi0 - u * c.ucn_inv - dups * c.ucs_inv, 1.0 + d * c.ucs_inv};
    };
    auto h = [&](double xi) {
      xi_last = xi;
      y_last = std::exp(-xi);
      return hy(xi, y_last);
    };
    // h rises (h' >= 1) and h(xi0) < 0 <= h(xi0 - h(xi0)) (dups falls with xi), so the
    // root lies in (xi0, xi0 - h0].  Newton from xi0, where y = y0 is known: for the
    // small increments of a step two iterations reach the tolerance.  A step that leaves
    // the bracket, or no convergence in four: the safeguarded solve on the bracket.
    const Eval e0 = hy(xi0, y0);
    double xi = xi0;
    if (e0.f < 0.0) {
      const double hi = xi0 - e0.f;
      const double ftol = 4.0 * std::numeric_limits<double>::epsilon() * std::fmax(1.0, hi);
      double lo = xi0, up = hi, flo = e0.f;
      Eval e = e0;
      bool done = false;
      for (int it = 0; it < 4 && !done; ++it) {
        const double xn = xi - e.f / e.df;
        if (!(xn > lo && xn <= up)) break;
        xi = xn;
        e = h(xi);
        inner += 1;
        if (std::fabs(e.f) <= ftol) done = true;
        else if (e.f < 0.0) lo = xi, flo = e.f;
        else up = xi;
      }
      if (!done) {
        const double fup = h(up).f;
        if (!(fup > 0.0)) xi = up;  // h(hi) = 0 (or below by rounding): the root is hi
        else {
          auto S = bracket_solve(h, lo, up, flo, fup, ftol, c.maxit);
          inner += S.iters;
          xi = S.x;
        }
      }
    }
    const double y = (xi == xi_last) ? y_last : std::exp(-xi), Pv = Pf(y);
    const double q = q_tr / (1.0 + Pv), ss = ks * y * q;
    Out o{yield_residual(c, sn, ss, y), en, q, u, q_tr * Pv / (1.0 + Pv), xi, y};
    if ((du != 0.0 || dp != 0.0) && y > 0.0) {
      // the damage follows the path through h(xi) = 0 (implicit function), then r =
      // (sA - sB)/(sA + sB) of Eq. 14 below the apex
      const double Cy = c.C0 * y + ae, g = q_tr / ((1.0 + Pv) * (1.0 + Pv)), dae = -c.tp * dp;
      const double Pd = ks * y * du / (c.tp * Cy) - Pv * dae / Cy;  // dP at fixed y
      const double hx = 1.0 + c.ucs_inv * g * Pv * ae / Cy;         // dh/dxi
      const double hd = -c.ucn_inv * du - c.ucs_inv * g * Pd;        // dh along the path
      const double dy = y * hd / hx;                                 // dy = -y dxi, dxi = -hd/hx
      const double dP = Pd + Pv * ae / (y * Cy) * dy;
      const double dss = ks * (dy * q - y * g * dP);
      const double cc = c.c0t * y, sA = std::sqrt(c.beta * c.beta * ss * ss + cc * cc), sB = c.C0 * y - sn * c.t;
      const double dsA = (c.beta * c.beta * ss * dss + c.c0t * cc * dy) / sA, dsB = c.C0 * dy - c.t * dp;
      const double den = sA + sB;
      o.dr = 2.0 * (sB * dsA - sA * dsB) / (den * den);
    }
    return o;
  }
  Eval operator()(const SPoint& P) const { return Eval{solve_at(P).r}; }
};

}  // namespace detail

// Full return for one (sub)increment.  Preconditions: the trial state
// (en_tr, q_tr, D = 1 - exp(-xi0)) violates the elastic domain.
namespace detail {
// No bracket: if the damage at the far end of the path underflows (1 - D = exp(-xi)
// == 0, i.e. xi > ~745) the exact answer is the fully damaged state (zero stress;
// the bond breaks for any break_eps): return it.  Otherwise report failure.
// The end state of a converged (or collapsed) return, taken from a path point.
template <class O>
EpResult take_end_state(const O& o, int inner, EpKind kind, EpResult R) {
  R.inner = inner;
  R.ok = true;
  R.kind = kind;
  R.en = o.en;
  R.q = o.q;
  R.dupn = o.dupn;
  R.dups = o.dups;
  R.xi = o.xi;
  return R;
}

template <class O>
EpResult full_damage_or_fail(const O& o, int inner, EpResult R) {
  if (o.y == 0.0) {
    R = take_end_state(o, inner, EpKind::Collapse, R);
    R.full_damage = true;
    return R;
  }
  R.inner = inner;
  R.ok = false;
  return R;
}
}  // namespace detail

inline EpResult ep_return(const EpConst& c, double k, double ks, double en_tr, double q_tr, double xi0) {
  using namespace detail;
  const double kp = k * c.tp * c.tp;
  EpResult R;
  const double ftol = c.rtol;
  static const double kHi[] = {0.5, 1e-2, 1e-4, 1e-8, 1e-16, 1e-32, 1e-64, 1e-128, 1e-256};
  constexpr int nHi = sizeof(kHi) / sizeof(kHi[0]);
  const double y0 = std::exp(-xi0);
  const double r0 = yield_residual(c, ep_sigma_n(k, en_tr, y0), ks * y0 * q_tr, y0);  // > 0
  // bracket search on s in [0,1) from f(0) = f0 > 0: first point with r <= 0
  auto bracket = [&](auto& fn, double f0, SPoint& lo, SPoint& hi, double& flo, double& fhi) {
    lo = SPoint{0.0, 1.0};
    flo = f0;
    for (double o : kHi) {
      hi = SPoint{1.0 - o, o};
      fhi = fn(hi).f;
      R.iters++;
      if (fhi <= 0.0) return true;
      lo = hi;
      flo = fhi;
    }
    return false;
  };
  auto finish = [&](const auto& o, int inner) {
    R = take_end_state(o, inner, EpKind::Smooth, R);
    return R;
  };
  if (en_tr > 0.0) {
    const double p_tr = k * en_tr;
    // Explicit apex return sigma = (b, 0) only where it is the exact implicit answer:
    //  - q_tr = 0: the Case-P path ends exactly at the apex (sigma_n = b, sigma_s = 0,
    //    du_p^s = 0), so it is taken directly;
    //  - psi = 0 and k e_n^tr >= sigma0t: no normal flow, so no end state satisfies both
    //    the flow rule and sigma_n <= b; the apex is the closest admissible state.
    // A tension trial with shear and psi > 0 (also beyond p* = C0/tan(psi)) goes to Case P.
    if (p_tr >= c.s0t && (q_tr == 0.0 || c.tp == 0.0)) return apex_return(c, k, en_tr, q_tr, xi0);
  }
  if (c.tp > 0.0) {  // ---- dilatant: Case P, parametrised by the normal plastic increment
    double en0 = en_tr, u0 = 0.0, f0 = r0, ys = y0;
    if (en_tr > 0.0) {
      // phase 1: e_n from min(e_n^tr, sigma0t/k) down to 0 (linear map, both ends exact)
      double u_min = 0.0, p0 = k * en_tr;
      if (p0 > c.s0t) { en0 = c.s0t / k; u_min = en_tr - en0; p0 = c.s0t; }
      CaseP P1{c, k, ks, q_tr, xi0, en0, u_min, en0, true, p0};
      P1.y0 = y0;
      if (u_min > 0.0) {  // at the apex: r >= 0, and == 0 only when q_tr is negligible
        const auto oa = P1.solve_at(SPoint{0.0, 1.0});
        R.iters++;
        if (!(oa.r > ftol)) return finish(oa, P1.inner);
        f0 = oa.r;
      }
      // Newton from s = 0 (r > 0) with d r/d s: for the increments of a step, two or
      // three points (a bracketed secant on [0, 1] took four or five).  A step that
      // leaves the bracket known so far, or no convergence in six: the bracketed solve on
      // the narrowest bracket found.  (r falls along the path: its root is unique.)
      SPoint slo{0.0, 1.0}, shi{1.0, 0.0};
      double rlo = f0, rhi = 0.0;
      bool hi_known = false;
      {
        SPoint sp = slo;
        auto o = P1.at_s(sp);
        R.iters++;
        for (int it = 0;; ++it) {
          if (std::fabs(o.r) <= ftol) return finish(o, P1.inner);
          if (o.r > 0.0) slo = sp, rlo = o.r;
          else if (o.r <= 0.0) shi = sp, rhi = o.r, hi_known = true;
          else break;  // (a NaN residual: the bracketed solve on what is known)
          const double d = o.r / o.dr;
          const SPoint sn{sp.s - d, sp.oms + d};  // both parts: e_n = en0 (1 - s) keeps its precision near 0
          // inside the bracket in both parts (each rounded on its own: near s = 1 only
          // 1 - s resolves the points, and it must stay > 0, the tension side)
          if (it == 5 || !(sn.s > slo.s && sn.s < shi.s && sn.oms > shi.oms && sn.oms < slo.oms)) break;
          sp = sn;
          o = P1.at_s(sp);
          R.iters++;
        }
      }
      if (hi_known) {
        auto S = bracket_solve(P1, slo, shi, rlo, rhi, ftol, c.maxit);
        R.iters += S.iters;
        R.converged = S.converged;
        const auto o = P1.solve_at((S.fx <= ftol) ? S.x : S.hi);
        return finish(o, P1.inner);
      }
      const auto o1 = P1.solve_at(SPoint{1.0, 0.0});  // at e_n = 0
      const double f1 = o1.r;
      R.iters++;
      if (f1 <= 0.0) {
        auto S = bracket_solve(P1, slo, SPoint{1.0, 0.0}, rlo, f1, ftol, c.maxit);
        R.iters += S.iters;
        R.converged = S.converged;
        const auto o = P1.solve_at((S.fx <= ftol) ? S.x : S.hi);
        return finish(o, P1.inner);
      }
      R.inner = P1.inner;
      en0 = 0.0;  // phase 2 starts at e_n = 0 with all of e_n^tr plastic
      u0 = en_tr;
      f0 = f1;
      ys = o1.y;  // damage reached there
    }
    // phase 2: compression side, e_n = en0 - w, w = W s/(1-s).  Scale W: one
    // linearised (dgam) step from the phase start at the old damage.  Near D -> 1 the
    // root can lie many decades below W: on the compression side the damage is set by
    // tan(psi) k |e_n| ~ C0 (1-D), down to Wlow = the same step at the damage D_s reached
    // at e_n = 0; a downward search covers that, and wide brackets are first narrowed
    // geometrically (bisection alone would need ~3.3 iterations per decade).
    auto wscale = [&](double yy) { return c.tp * (c.C0 * yy - c.tp * k * en0) / (ks * yy + kp); };
    const double W = std::fmax(wscale(y0), std::numeric_limits<double>::min());
    const double Wlow = wscale(ys);
    CaseP P2{c, k, ks, q_tr, xi0, en0, u0, W, false};
    P2.y0 = y0;
    P2.inner = R.inner;
    auto pt = [](double o) { return SPoint{o / (1.0 + o), 1.0 / (1.0 + o)}; };  // w/W = o
    auto wr = [](const SPoint& P) { return P.s / P.oms; };
    SPoint lo, hi;
    double flo, fhi;
    // Newton on w from the phase start (r > 0) with d r/d w, as in phase 1; a bracket
    // found on the way goes to the bracketed solve.  (Not near D -> 1, where the root
    // may lie decades below W: the downward search below is made for that.)
    if (!(Wlow < 1e-2 * W)) {
      double wlo = 0.0, rlo = f0, whi = std::numeric_limits<double>::infinity(), rhi = 0.0, w = 0.0;
      auto o = P2.at_w(w);
      R.iters++;
      for (int it = 0;; ++it) {
        if (std::fabs(o.r) <= ftol) return finish(o, P2.inner);
        if (o.r > 0.0) wlo = w, rlo = o.r;
        else if (o.r <= 0.0) whi = w, rhi = o.r;
        else break;  // (a NaN residual: the bracket search)
        const double wn = w - o.r / o.dr;
        // (and not far beyond W, where k e_n could overflow: the bracket search then)
        if (it == 5 || !(wn > wlo && wn < whi && wn < 1e8 * W)) break;
        w = wn;
        o = P2.at_w(w);
        R.iters++;
      }
      if (whi < std::numeric_limits<double>::infinity() && whi > wlo) {  // w/W = s/(1-s)
        auto S = bracket_solve(P2, pt(wlo / W), pt(whi / W), rlo, rhi, ftol, c.maxit);
        R.iters += S.iters;
        R.converged = S.converged;
        const auto os = P2.solve_at((S.fx <= ftol) ? S.x : S.hi);
        return finish(os, P2.inner);
      }
    }
    if (!bracket(P2, f0, lo, hi, flo, fhi)) return full_damage_or_fail(P2.solve_at(hi), P2.inner, R);
    if (lo.s == 0.0 && Wlow < 1e-2 * W) {  // root in (0, W]: look for it further down
      for (int j = 1; j < nHi; ++j) {
        const SPoint x = pt(kHi[j]);
        const double f = P2(x).f;
        R.iters++;
        if (f > 0.0) { lo = x; flo = f; break; }
        hi = x;
        fhi = f;
      }
      if (lo.s == 0.0) {
        // r <= 0 down to w = 1e-256 W: the root is below that, at 1 - D <= the value
        // there.  If that is below 1e-250 the answer is the fully damaged state.
        const auto oh = P2.solve_at(hi);
        if (oh.y < 1e-250) {
          R = finish(oh, P2.inner);
          R.kind = EpKind::Collapse;
          R.full_damage = true;
          return R;
        }
      }
    }
    while (lo.s > 0.0 && wr(hi) > 1e8 * wr(lo)) {  // narrow to 8 decades in w
      const SPoint x = pt(std::sqrt(wr(lo)) * std::sqrt(wr(hi)));
      const double f = P2(x).f;
      R.iters++;
      if (f > 0.0) { lo = x; flo = f; } else { hi = x; fhi = f; }
    }
    auto S = bracket_solve(P2, lo, hi, flo, fhi, ftol, c.maxit);
    R.iters += S.iters;
    R.converged = S.converged;
    const auto o = P2.solve_at((S.fx <= ftol) ? S.x : S.hi);
    return finish(o, P2.inner);
  }
  // ---- psi = 0: Case S, parametrised by the plastic shear increment
  CaseS Sc{c, k, ks, en_tr, q_tr, xi0};
  const SPoint lo{0.0, 1.0}, hi{1.0, 0.0};
  const double fhi = Sc(hi).f;
  R.iters++;
  if (!(fhi <= 0.0)) {
    // sigma_n >= b up to roundoff (trial at the apex, e_n^tr = sigma0t/k within an ulp)
    if (en_tr > 0.0) return apex_return(c, k, en_tr, q_tr, xi0);
    return full_damage_or_fail(Sc.solve_at(hi), 0, R);  // guard only (cannot happen)
  }
  auto S = bracket_solve(Sc, lo, hi, r0, fhi, ftol, c.maxit);
  R.iters += S.iters;
  R.converged = S.converged;
  const auto o = Sc.solve_at((S.fx <= ftol) ? S.x : S.hi);
  R.ok = true;
  R.kind = EpKind::Smooth;
  R.en = o.en;
  R.q = o.q;
  R.dupn = 0.0;
  R.dups = o.dups;
  R.xi = o.xi;
  return R;
}

// Last resort (never needed in the tests' sweep unless substepping is exhausted):
// non-dilatant return (psi = 0 for this increment), and if even that has no
// bracket, collapse to sigma_s = 0 and sigma_n <= b, which is always admissible.
inline EpResult ep_fallback(const EpConst& c, double k, double ks, double en_tr, double q_tr, double xi0) {
  EpConst c0 = c;
  c0.tp = 0.0;
  c0.pstar = std::numeric_limits<double>::infinity();
  EpResult R = ep_return(c0, k, ks, en_tr, q_tr, xi0);
  if (R.ok) {
    if (R.kind == EpKind::Smooth) R.kind = EpKind::Fallback;
    return R;
  }
  R = detail::apex_return(c, k, en_tr, q_tr, xi0);
  R.kind = EpKind::Collapse;
  return R;
}

}  // namespace vepd
