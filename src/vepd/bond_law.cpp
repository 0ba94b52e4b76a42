// vepd/bond_law.cpp -- construction, time-step constants, dispatch, 3D rotation.
#include "vepd/bond_law.h"

#include <algorithm>

namespace vepd {
namespace {

template <int NS, bool DMG>
BondKernel pick_arms(int na) {
  switch (na) {
    case 0: return &detail::bond_kernel<NS, 0, DMG>;
    case 1: return &detail::bond_kernel<NS, 1, DMG>;
    case 2: return &detail::bond_kernel<NS, 2, DMG>;
    case 3: return &detail::bond_kernel<NS, 3, DMG>;
    case 4: return &detail::bond_kernel<NS, 4, DMG>;
    default: return &detail::bond_kernel<NS, -1, DMG>;
  }
}

BondKernel pick(int ns, int na, bool dmg) {
  if (ns == 1) return dmg ? pick_arms<1, true>(na) : pick_arms<1, false>(na);
  return dmg ? pick_arms<3, true>(na) : pick_arms<3, false>(na);
}

Layout make_layout(const VepdParams& p, int dim) {
  Layout l;
  l.ns = (dim == 2) ? 1 : 3;
  l.narms = static_cast<int>(p.arms.size());
  l.dve_on = p.ve_damage_on();
  int next = Layout::ES + l.ns;
  if (l.dve_on) l.dve = next++;
  l.arms = next;
  next += l.narms * (1 + l.ns);
  l.lin = next;
  next += l.ns;
  l.size = next;
  return l;
}

}  // namespace

int BondLaw::state_size(const VepdParams& p, int dim) { return make_layout(p, dim).size; }

BondLaw::BondLaw(const VepdParams& p, int dim, double dt) : p_(p), dim_(dim) {
  if (dim != 2 && dim != 3) throw ParameterError("dim = " + std::to_string(dim) + " must be 2 or 3");
  validate(p_);
  narms_ = static_cast<int>(p_.arms.size());
  dmg_ = p_.ve_damage_on();
  lay_ = make_layout(p_, dim);
  tau_.resize(narms_);
  a_.resize(narms_);
  gE_.resize(narms_);
  sum_Ek_ = 0.0;
  for (int i = 0; i < narms_; ++i) {
    tau_[i] = p_.arms[i].E_c / p_.arms[i].E_k;  // independent of L (Eq. 22 applies to both)
    sum_Ek_ += p_.arms[i].E_k;
  }
  ve_inv_ = narms_ > 0 ? 1.0 / p_.ve_ratio : 1.0;
  kr_inv_ = 1.0 / p_.k_ratio;
  B_ = p_.B;
  powB_ = PowerB(p_.B);
  smn_inv_ = dmg_ ? 1.0 / p_.sigma_max_n : 0.0;
  sms_inv_ = dmg_ ? 1.0 / p_.sigma_max_s : 0.0;
  Dbreak_ = 1.0 - p_.break_eps;
  const double t = std::tan(p_.phi_deg * kPi / 180.0);
  const double tp = std::tan(p_.psi_deg * kPi / 180.0);
  ep_.C0 = p_.C0;
  ep_.s0t = p_.sigma0t;
  ep_.t = t;
  ep_.tp = tp;
  const double st = p_.sigma0t * t;
  ep_.beta = std::sqrt(st * (2.0 * p_.C0 - st)) / p_.C0;  // Eq. 15 (D cancels)
  ep_.c0t = p_.C0 - st;
  ep_.pstar = tp > 0.0 ? p_.C0 / tp : std::numeric_limits<double>::infinity();
  ep_.ucn_inv = 1.0 / p_.uc_n;
  ep_.ucs_inv = 1.0 / p_.uc_s;
  ep_.rtol = p_.ep_rtol;
  ep_.maxit = p_.ep_max_iter;
  kernel_ = pick(lay_.ns, narms_, dmg_);
  set_timestep(dt);
}

void BondLaw::set_timestep(double dt) {
  if (!(std::isfinite(dt) && dt > 0.0))
    throw ParameterError("dt = " + std::to_string(dt) + " s must be finite and > 0");
  dt_ = dt;
  for (int i = 0; i < narms_; ++i) {
    const double h = dt / tau_[i];
    a_[i] = std::exp(-h);
    // K tau (1 - a)/dt = K (1 - e^-h)/h; expm1 avoids the cancellation for small h.
    gE_[i] = p_.arms[i].E_k * (-std::expm1(-h) / h);
  }
  dtT_ = dt * p_.T;
}

double BondLaw::arm_kn_max(double inv_L) const {
  double m = 0.0;
  for (const auto& a : p_.arms) m = std::max(m, a.E_k);
  return m * inv_L;
}

void BondLaw::init_bond(double* st, double r_ref) const {
  for (int i = 0; i < lay_.size; ++i) st[i] = 0.0;
  st[Layout::FLAG] = 1.0;
  st[Layout::RREF] = r_ref;
  st[Layout::YEP] = 1.0;
}

namespace {
inline void project_keep_norm(double* v, const double* n) {
  const double m2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (m2 == 0.0) return;
  const double d = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
  v[0] -= d * n[0];
  v[1] -= d * n[1];
  v[2] -= d * n[2];
  const double p2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const double f = p2 > 0.0 ? std::sqrt(m2 / p2) : 0.0;  // parallel to n: drop (as LAMMPS)
  v[0] *= f;
  v[1] *= f;
  v[2] *= f;
}
}  // namespace

void BondLaw::rotate_shear(double* st, const double n[3]) const {
  if (lay_.ns != 3 || st[Layout::FLAG] != 1.0) return;
  project_keep_norm(st + Layout::ES, n);
  for (int i = 0; i < narms_; ++i) project_keep_norm(st + lay_.arm(i) + 1, n);
}

}  // namespace vepd

namespace vepd {

void BondLaw::evaluate(const double* st, double inv_L, BondOutput& out) const {
  out = BondOutput{};
  if (st[Layout::FLAG] != 1.0) {
    out.broken = (st[Layout::FLAG] == 2.0);
    return;
  }
  const int ns = lay_.ns;
  // viscoelastic part, Eqs. 9-10 (as superseded by Eq. 20): stored undamaged arm stresses
  double Sn = 0.0, Ss[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < narms_; ++i) {
    const double* arm = st + lay_.arm(i);
    Sn += arm[0];
    for (int j = 0; j < ns; ++j) Ss[j] += arm[1 + j];
  }
  const double dve = (lay_.dve >= 0) ? st[lay_.dve] : 0.0, yv = 1.0 - dve;
  out.d_ve = dve;
  out.ve_n = (Sn > 0.0) ? yv * Sn : Sn;
  // elastoplastic part, Eqs. 12-13
  const double k = p_.E0 * inv_L, ks = k * kr_inv_, y = st[Layout::YEP], en = st[Layout::EN];
  out.d_ep = -std::expm1(-st[Layout::XI]);
  out.ep_n = (en > 0.0) ? k * y * en : k * en;
  out.sig_n = out.ve_n + out.ep_n;  // Eq. 19
  for (int j = 0; j < ns; ++j) {
    out.ve_s[j] = yv * Ss[j];
    out.ep_s[j] = ks * y * st[Layout::ES + j];
    out.sig_s[j] = out.ve_s[j] + out.ep_s[j];  // Eq. 20
  }
}

namespace detail {

double ve_damage_bracket(double D0, double hi, double dtT, const PowerB& pw, double Pn, double Ps, double glo,
                         double ftol, int& iters) {
  auto g = [&](double D) { return ve_damage_residual(D, D0, dtT, pw, Pn, Ps); };
  const double ghi = g(hi).f;
  if (ghi <= 0.0) return std::fmin(hi, 1.0);
  auto S = bracket_solve(g, D0, hi, glo, ghi, ftol, 200);
  iters += S.iters;
  double D = S.x;
  if (D < D0) D = D0;
  if (D > 1.0) D = 1.0;
  return D;
}

}  // namespace detail
}  // namespace vepd
