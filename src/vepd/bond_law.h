// vepd/bond_law.h -- the cohesive VEPD bond (Eqs. 7-21), LAMMPS-free.
//
// Sign and frame conventions (the adapter must follow them):
//   n   unit normal from particle j to particle i (LAMMPS: del = x_i - x_j)
//   du_n  increase of the centre distance over the step (tension positive)
//   du_s  relative tangential displacement of i w.r.t. j at the contact point over
//         the step (translation + rotation), in the CURRENT contact frame:
//         2D: one scalar along t = (-n_y, n_x);  3D: a 3-vector (global axes) in
//         the contact plane.  In 3D call rotate_shear(state, n) BEFORE update()
//         whenever the normal changed.
//   output  sig_n (tension > 0) and sig_s (same sense as the shear displacement),
//         per unit area [Pa].  Force on i: F_i = -A_c (sig_n n + sig_s) (2D:
//         sig_s times t), force on j = -F_i; torque from the shear force at the
//         contact point.
// State: a flat array of state_size() doubles (fix neigh/history); see Layout.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "vepd/ep_return.h"
#include "vepd/params.h"

// (the kernels' hot parts inlined into the flat bond loop)
#if defined(__GNUC__)
#define VEPD_ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define VEPD_ALWAYS_INLINE inline
#endif

namespace vepd {

// Counters; pass one by pointer to update(), sum them in the adapter.
struct Stats {
  std::uint64_t updates = 0;          // bond updates of intact bonds
  std::uint64_t plastic_returns = 0;  // (sub)increments that needed a return
  std::uint64_t apex_returns = 0;     // ... of which ended at the tensile apex
  std::uint64_t ep_iterations = 0;    // outer residual evaluations, all returns
  std::uint64_t inner_iterations = 0; // damage-consistency iterations inside them
  std::uint64_t substeps = 0;         // extra (sub)increments created by substepping
  std::uint64_t nonconverged = 0;     // returns that used the fallback (see docs)
  std::uint64_t ve_damage_solves = 0; // steps with active VE damage growth
  std::uint64_t ve_damage_iterations = 0;
  std::uint64_t breaks = 0;           // bonds broken
  void add(const Stats& o) {
    updates += o.updates; plastic_returns += o.plastic_returns; apex_returns += o.apex_returns;
    ep_iterations += o.ep_iterations; inner_iterations += o.inner_iterations; substeps += o.substeps;
    nonconverged += o.nonconverged; ve_damage_solves += o.ve_damage_solves;
    ve_damage_iterations += o.ve_damage_iterations; breaks += o.breaks;
  }
};

struct BondOutput {
  double sig_n = 0.0;                 // total normal stress, Eq. 19 [Pa]
  double sig_s[3] = {0.0, 0.0, 0.0};  // total shear stress, Eq. 20 (first NS entries)
  double ve_n = 0.0, ep_n = 0.0;      // parts: sigma_ve^n, sigma_ep^n
  double ve_s[3] = {0.0, 0.0, 0.0}, ep_s[3] = {0.0, 0.0, 0.0};
  double d_ep = 0.0, d_ve = 0.0;      // damage after the step
  double w_plastic = 0.0;  // sigma_ep(end) . du_p summed over (sub)increments [J/m^2]
  double w_damage = 0.0;   // Y dD_ep, Y = 1/2 k0n <e_n>^2 + 1/2 k0s |e_s|^2   [J/m^2]
  int ep_iterations = 0;   // outer iterations of this step's return(s)
  int ep_substeps = 1;     // (sub)increments used
  bool plastic = false;    // a return happened
  bool apex = false;       // ... at the tensile apex
  bool nonconverged = false;  // the fallback was used (counted in Stats::nonconverged)
  bool broken = false;        // the bond is broken after this step (stresses are 0)
  bool just_broken = false;   // it broke in this step
  // Only when just_broken (stale otherwise: the hot path does not write them): the
  // stresses the bond would have carried in the breaking step, sigma_ve + sigma_ep
  // (Eqs. 19-20) before they were zeroed.  vepd::Contact starts the linear law from them
  // (Eq. 21: F = sigma A_c), so that a break is continuous (docs/vepd-core.md, "Break").
  double sig_n_at_break = 0.0;
  double sig_s_at_break[3] = {0.0, 0.0, 0.0};
};

// Offsets into the state array.
// x^B of Eq. 11 without std::pow for the exponents a parameter set is likely to use
// (1, 2, 3, 0.5, 1.5, 2.5): pow was 4 % of a production run's instructions.
struct PowerB {
  double B = 1.0;
  int kind = 0;    // 0 pow, 1 x, 2 x^2, 3 x^3, 4 sqrt, 5 x sqrt, 6 x^2 sqrt
  double c2 = 0.0; // 2 B |B - 1| (the bound of ve_damage_step's first Newton step)
  explicit PowerB(double b = 1.0) : B(b), c2(2.0 * b * std::fabs(b - 1.0)) {
    const double known[] = {1.0, 2.0, 3.0, 0.5, 1.5, 2.5};
    for (int k = 0; k < 6; ++k)
      if (b == known[k]) kind = k + 1;
  }
  // x^B and its slope B x^(B-1), x > 0 (the VE-damage Newton step needs both)
  double with_slope(double x, double& slope) const {
    switch (kind) {
      case 1: slope = 1.0; return x;
      case 2: slope = 2.0 * x; return x * x;
      case 3: slope = 3.0 * x * x; return x * x * x;
      case 4: { const double r = std::sqrt(x); slope = 0.5 / r; return r; }
      case 5: { const double r = std::sqrt(x); slope = 1.5 * r; return x * r; }
      case 6: { const double r = std::sqrt(x); slope = 2.5 * x * r; return x * x * r; }
      default: { const double v = std::pow(x, B); slope = B * v / x; return v; }
    }
  }
  double operator()(double x) const {  // x > 0
    switch (kind) {
      case 1: return x;
      case 2: return x * x;
      case 3: return x * x * x;
      case 4: return std::sqrt(x);
      case 5: return x * std::sqrt(x);
      case 6: return x * x * std::sqrt(x);
      default: return std::pow(x, B);
    }
  }
};

struct Layout {
  int ns = 1, narms = 0;
  bool dve_on = false;
  static constexpr int FLAG = 0;  // 0 = not a bond, 1 = intact bond, 2 = broken bond
  static constexpr int RREF = 1;  // reference centre distance (adapter's; untouched by update).
                                  // After a break (FLAG 2) vepd::Contact reuses it for r0, the
                                  // distance at which the broken contact's linear law starts to push
  static constexpr int UN = 2;    // u_n: normal displacement since bond creation [m]
  static constexpr int EN = 3;    // e_n = u_n - u_p^n: elastic normal displacement of the EP spring [m]
  static constexpr int KAPN = 4;  // kappa_n = sum |du_p^n| [m]
  static constexpr int KAPS = 5;  // kappa_s = sum |du_p^s| [m]
  static constexpr int XI = 6;    // xi = kappa_n/uc_n + kappa_s/uc_s
  static constexpr int YEP = 7;   // 1 - D_ep = exp(-xi)   (Eq. 18; stored as 1-D for precision near D = 1)
  static constexpr int ES = 8;    // e_s[ns]: elastic shear displacement of the EP spring [m]
  int dve = -1;   // D_ve (only when VE damage is on)
  int arms = 0;   // arm i at arms + i*(1+ns): s_n^i [Pa], s_s^i[ns] [Pa] (undamaged arm stresses)
  int lin = 0;    // lin[ns]: linear-law shear spring used once the bond is broken (LinearLaw)
  int size = 0;
  int arm(int i) const { return arms + i * (1 + ns); }
};

class BondLaw;
using BondKernel = void (*)(const BondLaw&, double*, double, double, const double*, BondOutput&, Stats*);

class BondLaw {
 public:
  static constexpr int kMaxStaticArms = 4;  // 0..4 arms compiled, more -> runtime loop

  // dim = 2 or 3; dt > 0.  Throws ParameterError.
  BondLaw(const VepdParams& p, int dim, double dt);

  void set_timestep(double dt);  // recomputes exp(-dt/tau_i) etc.
  double timestep() const { return dt_; }
  int dim() const { return dim_; }
  int ns() const { return lay_.ns; }
  int narms() const { return narms_; }
  bool ve_damage_on() const { return dmg_; }
  const VepdParams& params() const { return p_; }
  const Layout& layout() const { return lay_; }
  int state_size() const { return lay_.size; }
  int linear_offset() const { return lay_.lin; }
  static int state_size(const VepdParams& p, int dim);

  // Zero the state and mark an intact, stress-free bond with reference distance r_ref.
  void init_bond(double* st, double r_ref) const;

  // One step.  inv_L = 1/L (Eq. 22).  du_s has ns() entries.
  void update(double* st, double inv_L, double du_n, const double* du_s, BondOutput& out,
              Stats* stats = nullptr) const {
    kernel_(*this, st, inv_L, du_n, du_s, out, stats);
  }
  BondKernel kernel() const { return kernel_; }  // the selected instantiation

  // The stresses of the current state, without advancing it (no time passes): what
  // the adapter needs when forces are re-evaluated at the start of a run or after a
  // restart.  Same output fields as update() (iterations 0, nothing "just" happened).
  void evaluate(const double* st, double inv_L, BondOutput& out) const;

  // 3D: rotate every stored shear vector of an intact bond onto the plane normal to
  // n (unit): project, then rescale to the old magnitude (as pair granular does).
  void rotate_shear(double* st, const double n[3]) const;

  // Geometry-dependent rule (see params.h); the adapter calls it with the largest L.
  SofteningCheck check_softening(double L) const { return vepd::check_softening(p_, L); }
  void require_softening(double L, bool shear_too = false) const { vepd::require_softening(p_, L, shear_too); }

  // Stiffness per unit area for time-step estimates [Pa/m].
  double k0n(double inv_L) const { return p_.E0 * inv_L; }
  double arm_kn_max(double inv_L) const;   // max_i K_m^{i,n}
  double instantaneous_kn(double inv_L) const { return (sum_Ek_ + p_.E0) * inv_L; }
  double instantaneous_ks(double inv_L) const { return (sum_Ek_ / p_.ve_ratio + p_.E0 / p_.k_ratio) * inv_L; }

  // Accessors for a state.
  static bool intact(const double* st) { return st[Layout::FLAG] == 1.0; }
  static bool broken(const double* st) { return st[Layout::FLAG] == 2.0; }
  static double D_ep(const double* st) { return 1.0 - st[Layout::YEP]; }
  double D_ve(const double* st) const { return lay_.dve >= 0 ? st[lay_.dve] : 0.0; }
  static double u_n(const double* st) { return st[Layout::UN]; }
  static double u_p_n(const double* st) { return st[Layout::UN] - st[Layout::EN]; }  // plastic normal

  // ---- internals used by the kernels (public for the templates) ----
  VepdParams p_;
  int dim_ = 2, narms_ = 0;
  bool dmg_ = false;
  Layout lay_;
  double dt_ = 0.0;
  std::vector<double> tau_, a_, gE_;  // per arm: tau, exp(-dt/tau), E_k (1-a) tau/dt
  double sum_Ek_ = 0.0;
  double ve_inv_ = 1.0;       // 1/ve_ratio
  double kr_inv_ = 1.0;       // 1/k_ratio
  double dtT_ = 0.0, B_ = 1.0, smn_inv_ = 0.0, sms_inv_ = 0.0;
  PowerB powB_;
  double Dbreak_ = 1.0 - 1e-3;
  EpConst ep_;
  BondKernel kernel_ = nullptr;
};

// ---------------------------------------------------------------------------
namespace detail {

struct EpAcc {
  double w_plastic = 0.0;
  int iters = 0, inner = 0, substeps = 1, returns = 0, apex = 0;
  bool nonconv = false;
};

// EP section over one increment (du_n, du_s), with bisection substepping when the
// fully implicit system has no bracket.  en, es, xi, kapn, kaps updated in place.
template <int NS>
void ep_advance(const EpConst& c, double k, double ks, int maxdepth, double& en, double* es, double dun,
                const double* dus, double& xi, double& y, double& kapn, double& kaps, EpAcc& acc, int depth) {
  double es_tr[NS];
  double q2 = 0.0;
  for (int j = 0; j < NS; ++j) { es_tr[j] = es[j] + dus[j]; q2 += es_tr[j] * es_tr[j]; }
  const double en_tr = en + dun, q_tr = std::sqrt(q2);
  if (y == 0.0) {  // fully damaged in an earlier substep: the bond breaks at the end of the step
    en = en_tr;
    for (int j = 0; j < NS; ++j) es[j] = es_tr[j];
    return;
  }
  const double sn_tr = ep_sigma_n(k, en_tr, y), ss_tr = ks * y * q_tr;
  // the cheap test first (most bonds, most steps); only a trial near or outside the
  // surface pays for the normalised residual
  // (at depth 0 the kernel has made the cheap test already)
  if ((depth > 0 && ep_strictly_inside(c, sn_tr, ss_tr, y)) || yield_residual(c, sn_tr, ss_tr, y) <= c.rtol) {
    // elastic: F <= tol and sigma_n <= b
    en = en_tr;
    for (int j = 0; j < NS; ++j) es[j] = es_tr[j];
    return;
  }
  EpResult R = ep_return(c, k, ks, en_tr, q_tr, xi);
  acc.iters += R.iters;
  acc.inner += R.inner;
  if (!R.ok) {
    if (depth < maxdepth) {
      double h[NS];
      for (int j = 0; j < NS; ++j) h[j] = 0.5 * dus[j];
      acc.substeps += 1;
      ep_advance<NS>(c, k, ks, maxdepth, en, es, 0.5 * dun, h, xi, y, kapn, kaps, acc, depth + 1);
      ep_advance<NS>(c, k, ks, maxdepth, en, es, 0.5 * dun, h, xi, y, kapn, kaps, acc, depth + 1);
      return;
    }
    R = ep_fallback(c, k, ks, en_tr, q_tr, xi);
    acc.iters += R.iters;
    acc.nonconv = true;
  }
  if (!R.converged) acc.nonconv = true;  // a bracketed solve that ran out of iterations counts too
  acc.returns += 1;
  if (R.kind == EpKind::Apex) acc.apex += 1;
  const double sc = (q_tr > 0.0) ? R.q / q_tr : 0.0;
  for (int j = 0; j < NS; ++j) es[j] = es_tr[j] * sc;
  en = R.en;
  if (R.xi > xi) xi = R.xi;  // monotone by construction; guards roundoff
  kapn += R.dupn;
  kaps += R.dups;
  y = R.full_damage ? 0.0 : std::exp(-xi);
  acc.w_plastic += ep_sigma_n(k, R.en, y) * R.dupn + ks * y * R.q * R.dups;  // sigma(end) . du_p
}

// Backward Euler for Eq. 11 with the undamaged arm stresses of the end of the step:
//   D1 = D0 + dt T X(D1)^B,  X(D) = <(1-D) Pn - 1> + <(1-D) Ps - 1>,
//   Pn = <S_n>/sigma_max_n, Ps = |S_s|/sigma_max_s.
// X decreases with D, so the equation has exactly one root in [D0, min(D0 + dt T X(D0)^B, 1 - 1/max P)].
// The residual g(D) = D - D0 - dt T X(D)^B and its slope.
inline Eval ve_damage_residual(double D, double D0, double dtT, const PowerB& pw, double Pn, double Ps) {
  const double y = 1.0 - D;
  double x = 0.0, dX = 0.0, slope = 0.0;
  if (y * Pn > 1.0) { x += y * Pn - 1.0; dX -= Pn; }
  if (y * Ps > 1.0) { x += y * Ps - 1.0; dX -= Ps; }
  const double xb = (x > 0.0) ? pw.with_slope(x, slope) : 0.0;
  return Eval{D - D0 - dtT * xb, 1.0 - dtT * slope * dX};
}

// The safeguarded solve on [D0, hi] when Newton from D0 did not settle (out of line: rare).
double ve_damage_bracket(double D0, double hi, double dtT, const PowerB& pw, double Pn, double Ps, double glo,
                         double ftol, int& iters);

VEPD_ALWAYS_INLINE double ve_damage_step(double D0, double dtT, const PowerB& pw, double Pn, double Ps, int& iters) {
  auto X = [&](double D, double& dX) {
    const double y = 1.0 - D;
    double x = 0.0;
    dX = 0.0;
    if (y * Pn > 1.0) { x += y * Pn - 1.0; dX -= Pn; }
    if (y * Ps > 1.0) { x += y * Ps - 1.0; dX -= Ps; }
    return x;
  };
  double dX0;
  const double X0 = X(D0, dX0);
  if (!(X0 > 0.0)) return D0;
  const double Pmax = Pn > Ps ? Pn : Ps;  // (not std::fmax: a libm call at -O2/-O3; both finite here)
  const double Dstar = 1.0 - 1.0 / Pmax;  // X(Dstar) = 0, Dstar > D0
  double slope0;
  const double xb0 = pw.with_slope(X0, slope0);
  const double inc0 = dtT * xb0;
  double hi = D0 + inc0;
  if (!(hi < Dstar)) hi = Dstar;
  auto g = [&](double D) { return ve_damage_residual(D, D0, dtT, pw, Pn, Ps); };
  const double ftol = 4e-16 * (hi > 1e-300 ? hi : 1e-300);
  // dt T is small in practice (1e-7 to 1e-6): Newton from D0 reaches the solver's own
  // tolerance in one or two steps.  A step is kept only inside the bracket, and when its
  // residual or the bound below shows it; otherwise (a kink of X crossed, a large dt T)
  // the safeguarded solve (ve_damage_bracket).
  {
    double D = D0, dg = 1.0 - dtT * slope0 * dX0, gD = -inc0;  // g(D0), g'(D0)
    // A Newton step is kept without evaluating its residual when a bound proves it within
    // the tolerance: on a piece where X is linear (no threshold crossed between D0 and
    // Dn), |g(Dn)| = 1/2 |g''| step^2 <= 1/2 dtT B|B-1| X'^2 step^2 max X^(B-2), and with
    // X >= X0/2 over [D0, Dn], max X^(B-2) <= 4 X0^(B-2) for any B > 0.  Such a step is
    // the one the residual test would keep too, whenever its computed residual passes.
    // (The bound first: early in a load, far past the threshold, the steps are large
    // and it fails; the other conditions then cost nothing.)
    const double bound = pw.c2 * dtT * dX0 * dX0 * xb0, room = 0.25 * ftol * (X0 * X0);
    for (int k = 0; k < 2; ++k) {
      const double Dn = D - gD / dg;
      if (!(Dn > D0 && Dn <= hi)) break;
      const double step = Dn - D;
      iters += 1;
      if (bound * step * step <= room && X0 + dX0 * (Dn - D0) >= 0.5 * X0) {
        // a part of X active at D0 still active at Dn (an inactive one stays so: (1-D) P falls)
        const double y_0 = 1.0 - D0, y_n = 1.0 - Dn;
        if ((!(y_0 * Pn > 1.0) || y_n * Pn > 1.0) && (!(y_0 * Ps > 1.0) || y_n * Ps > 1.0)) return Dn;
      }
      const Eval e = g(Dn);
      if (std::fabs(e.f) <= ftol) return Dn;  // Dn <= hi < 1
      D = Dn, gD = e.f, dg = e.df;
    }
  }
  return ve_damage_bracket(D0, hi, dtT, pw, Pn, Ps, -inc0, ftol, iters);
}

// FULL = false: the production step (vepd::BondList): only what the forces and the
// break need (sig_n, sig_s, d_ve, d_ep, broken, the stresses at a break); the stress
// parts, the work terms and the iteration fields of BondOutput are left unwritten.  The
// state and those outputs are the same to the bit as with FULL = true.
// The elastoplastic section of a step whose trial is not strictly inside the yield
// surface: ep_advance (Eqs. 12-18) from the stored state, the state written back, the
// counters; returns D_ep after the step.  Out of line: most steps of most bonds do not
// come here.
template <int NS>
double ep_section(const BondLaw& L, double k, double ks, double* st, double dun, const double* dus, EpAcc& acc,
                  Stats* stats) {
  double en = st[Layout::EN];
  double* es = st + Layout::ES;
  double xi = st[Layout::XI], kapn = st[Layout::KAPN], kaps = st[Layout::KAPS];
  const double y_old = st[Layout::YEP];
  double yep = y_old;
  ep_advance<NS>(L.ep_, k, ks, L.p_.ep_max_depth, en, es, dun, dus, xi, yep, kapn, kaps, acc, 0);
  st[Layout::EN] = en;
  if (acc.returns > 0) {
    if (yep > y_old) yep = y_old;
    st[Layout::XI] = xi;
    st[Layout::KAPN] = kapn;
    st[Layout::KAPS] = kaps;
    st[Layout::YEP] = yep;
  }
  if (stats && (acc.returns > 0 || acc.iters > 0 || acc.substeps > 1 || acc.nonconv)) {  // only after a return
    stats->plastic_returns += acc.returns;
    stats->apex_returns += acc.apex;
    stats->ep_iterations += acc.iters;
    stats->inner_iterations += acc.inner;
    stats->substeps += acc.substeps - 1;
    if (acc.nonconv) stats->nonconverged++;
  }
  // D_ep = 1 - exp(-xi) (Eq. 18); without a return xi is unchanged and 1 - y is as good
  return (acc.returns > 0) ? -std::expm1(-xi) : 1.0 - yep;
}

template <int NS, int NA, bool DMG, bool FULL = true>
VEPD_ALWAYS_INLINE void bond_kernel(const BondLaw& L, double* st, double inv_L, double dun, const double* dus, BondOutput& out,
                 Stats* stats) {
  if (st[Layout::FLAG] != 1.0) {
    out = BondOutput{};
    out.broken = (st[Layout::FLAG] == 2.0);
    return;
  }
  // every field is written below (the shear arrays' first NS entries; the others are
  // zeroed here): no full-struct reset in the hot path
  if constexpr (NS == 1 && FULL) {
    out.sig_s[1] = out.sig_s[2] = out.ve_s[1] = out.ve_s[2] = out.ep_s[1] = out.ep_s[2] = 0.0;
  }
  out.d_ve = 0.0;
  out.broken = out.just_broken = false;
  const Layout& lay = L.lay_;
  st[Layout::UN] += dun;

  // ---- viscoelastic section: exact exponential integration (constant rate in the step)
  const int na = (NA >= 0) ? NA : L.narms_;
  double Sn = 0.0, Ss[NS];
  for (int j = 0; j < NS; ++j) Ss[j] = 0.0;
  double* arm = st + lay.arms;
#pragma GCC unroll 4
  for (int i = 0; i < na; ++i, arm += 1 + NS) {
    const double a = L.a_[i], g = L.gE_[i] * inv_L, gs = g * L.ve_inv_;
    arm[0] = a * arm[0] + g * dun;  // s(t+dt) = a s + K tau (1-a) du/dt
    Sn += arm[0];
    for (int j = 0; j < NS; ++j) {
      arm[1 + j] = a * arm[1 + j] + gs * dus[j];
      Ss[j] += arm[1 + j];
    }
  }
  double yv = 1.0;
  if constexpr (DMG) {
    double D0 = st[lay.dve];
    double ss2 = 0.0;
    for (int j = 0; j < NS; ++j) ss2 += Ss[j] * Ss[j];
    // (2D: |S_s| without the square root, the same number where S_s^2 does not underflow)
    const double Pn = (Sn > 0.0 ? Sn : 0.0) * L.smn_inv_;
    const double Ps = (NS == 1 ? std::fabs(Ss[0]) : std::sqrt(ss2)) * L.sms_inv_;
    if ((1.0 - D0) * Pn > 1.0 || (1.0 - D0) * Ps > 1.0) {
      int it = 0;
      const double D1 = ve_damage_step(D0, L.dtT_, L.powB_, Pn, Ps, it);
      if (stats) { stats->ve_damage_solves++; stats->ve_damage_iterations += it; }
      st[lay.dve] = D1;
      D0 = D1;
    }
    yv = 1.0 - D0;
    out.d_ve = D0;
  }
  const double ve_n = (Sn > 0.0) ? yv * Sn : Sn;  // Eq. 9 (compression undamaged)
  double ve_s[NS];
  for (int j = 0; j < NS; ++j) ve_s[j] = yv * Ss[j];  // Eq. 10 as superseded by Eq. 20

  // ---- elastoplastic section: implicit return mapping
  const double k = L.p_.E0 * inv_L, ks = k * L.kr_inv_;
  double* es = st + Layout::ES;
  const double y_old = st[Layout::YEP];
  double en, yep, Dep;
  EpAcc acc;
  {
    // most bonds, most steps: the trial strictly inside the surface (ep_advance's first
    // test, inline here without the call); the rest out of line (ep_section)
    double es_tr[NS], q2 = 0.0;
    for (int j = 0; j < NS; ++j) { es_tr[j] = es[j] + dus[j]; q2 += es_tr[j] * es_tr[j]; }
    const double en_tr = st[Layout::EN] + dun;
    const double q_tr = NS == 1 ? std::fabs(es_tr[0]) : std::sqrt(q2);
    if (y_old > 0.0 && ep_strictly_inside(L.ep_, ep_sigma_n(k, en_tr, y_old), ks * y_old * q_tr, y_old)) {
      en = en_tr;
      for (int j = 0; j < NS; ++j) es[j] = es_tr[j];
      st[Layout::EN] = en;
      yep = y_old;
      Dep = 1.0 - yep;  // D_ep = 1 - exp(-xi) (Eq. 18): xi is unchanged, and 1 - y is as good
    } else {
      Dep = ep_section<NS>(L, k, ks, st, dun, dus, acc, stats);
      en = st[Layout::EN];
      yep = st[Layout::YEP];
    }
  }
  const double ep_n = (en > 0.0) ? k * yep * en : k * en;  // Eq. 12
  double ep_s[NS];
  for (int j = 0; j < NS; ++j) ep_s[j] = ks * yep * es[j];  // Eq. 13
  out.d_ep = Dep;
  if constexpr (FULL) {
    double es2 = 0.0;
    for (int j = 0; j < NS; ++j) {
      out.ve_s[j] = ve_s[j];
      out.ep_s[j] = ep_s[j];
      es2 += es[j] * es[j];
    }
    out.ve_n = ve_n;
    out.ep_n = ep_n;
    out.w_plastic = acc.w_plastic;
    out.w_damage = (acc.returns > 0) ? 0.5 * (k * (en > 0.0 ? en * en : 0.0) + ks * es2) * (y_old - yep) : 0.0;
    out.ep_iterations = acc.iters;
    out.ep_substeps = acc.substeps;
    out.plastic = acc.returns > 0;
    out.apex = acc.apex > 0;
    out.nonconverged = acc.nonconv;
    if (stats) stats->updates++;  // (FULL = false: the caller counts its updates)
  }

  // ---- breakage (choice: D >= 1 - eps or u_n > break distance)
  const double dve = DMG ? out.d_ve : 0.0;
  if (yep <= L.p_.break_eps || dve >= L.Dbreak_ || st[Layout::UN] > L.p_.break_distance) {
    st[Layout::FLAG] = 2.0;
    const double dep = out.d_ep;
    // the step's stresses (Eqs. 7, 19, 20), which the linear law takes over
    const double sn_break = ve_n + ep_n;
    double ss_break[NS];
    for (int j = 0; j < NS; ++j) ss_break[j] = ve_s[j] + ep_s[j];
    out = BondOutput{};
    out.sig_n_at_break = sn_break;
    for (int j = 0; j < NS; ++j) out.sig_s_at_break[j] = ss_break[j];
    out.d_ep = dep;
    out.d_ve = dve;
    out.broken = out.just_broken = true;
    out.plastic = acc.returns > 0;
    out.apex = acc.apex > 0;
    out.nonconverged = acc.nonconv;
    out.ep_iterations = acc.iters;
    out.ep_substeps = acc.substeps;
    if (stats) stats->breaks++;
    return;
  }
  out.sig_n = ve_n + ep_n;  // Eq. 7 / 19
  for (int j = 0; j < NS; ++j) out.sig_s[j] = ve_s[j] + ep_s[j];  // Eq. 20
}

}  // namespace detail

// How vepd::Contact calls the bond law in a step: through the instantiation BondLaw
// selected for its parameters (AnyKernel, every caller), or a given one inlined into the
// caller's loop (FixedKernel: vepd::BondList, one loop per arm count and damage switch).
struct AnyKernel {
  template <int NS>
  static void run(const BondLaw& L, double* st, double inv_L, double dun, const double* dus, BondOutput& out,
                  Stats* stats) {
    L.update(st, inv_L, dun, dus, out, stats);
  }
};
template <int NA, bool DMG>
struct FixedKernel {
  template <int NS>
  VEPD_ALWAYS_INLINE static void run(const BondLaw& L, double* st, double inv_L, double dun, const double* dus, BondOutput& out,
                  Stats* stats) {
    detail::bond_kernel<NS, NA, DMG, false>(L, st, inv_L, dun, dus, out, stats);
  }
};

}  // namespace vepd
