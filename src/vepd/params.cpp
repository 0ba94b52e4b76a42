// vepd/params.cpp -- validation of the parameter sets.
#include "vepd/params.h"

#include <sstream>

namespace vepd {
namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

[[noreturn]] void fail(const std::string& msg) { throw ParameterError(msg); }

void positive(const std::string& name, double v, const std::string& unit, const std::string& why) {
  if (!(std::isfinite(v) && v > 0.0))
    fail(name + " = " + fmt(v) + unit + " must be finite and > 0 (" + why + ")");
}

}  // namespace

void validate(const LinearParams& p) {
  positive("E", p.E, " Pa", "normal stiffness k_n = E/L, Eq. 22");
  positive("k_ratio", p.k_ratio, "", "shear stiffness k_s = k_n/k_ratio, Eq. 23");
  if (!(std::isfinite(p.mu) && p.mu >= 0.0))
    fail("mu = " + fmt(p.mu) + " must be finite and >= 0 (Coulomb friction coefficient)");
}

void validate(const VepdParams& p) {
  for (std::size_t i = 0; i < p.arms.size(); ++i) {
    const std::string n = std::to_string(i + 1);
    positive("arms[" + std::to_string(i) + "].E_k (E_km^" + n + ")", p.arms[i].E_k, " Pa",
             "Maxwell spring stiffness K = E_k/L, Eq. 9");
    positive("arms[" + std::to_string(i) + "].E_c (E_cm^" + n + ")", p.arms[i].E_c, " Pa*s",
             "Maxwell dashpot C = E_c/L, relaxation time E_c/E_k");
  }
  if (!p.arms.empty())
    positive("ve_ratio", p.ve_ratio, "", "shear arm stiffness/viscosity = normal / ve_ratio, Table 2");
  positive("E0", p.E0, " Pa", "elastoplastic stiffness k0n = E0/L, Eq. 12");
  positive("k_ratio", p.k_ratio, "", "k0s = k0n/k_ratio, Eq. 13");
  positive("sigma0t", p.sigma0t, " Pa", "tensile strength, Eq. 14");
  if (!(std::isfinite(p.phi_deg) && p.phi_deg > 0.0 && p.phi_deg < 90.0))
    fail("phi_deg = " + fmt(p.phi_deg) + " must lie in (0, 90) degrees (Eq. 14 needs 0 < tan(phi) < inf)");
  if (!(std::isfinite(p.psi_deg) && p.psi_deg >= 0.0 && p.psi_deg < 90.0))
    fail("psi_deg = " + fmt(p.psi_deg) + " must lie in [0, 90) degrees (Eq. 17)");
  if (p.psi_deg > p.phi_deg)
    fail("psi_deg = " + fmt(p.psi_deg) + " must not exceed phi_deg = " + fmt(p.phi_deg) +
         " (psi <= phi keeps the plastic dissipation >= 0 on the yield surface, Eqs. 14-17)");
  const double t = std::tan(p.phi_deg * kPi / 180.0);
  if (!(std::isfinite(p.C0) && p.C0 > p.sigma0t * t))
    fail("C0 = " + fmt(p.C0) + " Pa must exceed sigma0t*tan(phi) = " + fmt(p.sigma0t * t) +
         " Pa (Eq. 15 requires a real beta and a smooth tensile apex)");
  positive("uc_n", p.uc_n, " m", "normal softening displacement, Eq. 18");
  positive("uc_s", p.uc_s, " m", "shear softening displacement, Eq. 18");
  if (!(std::isfinite(p.T) && p.T >= 0.0))
    fail("T = " + fmt(p.T) + " must be finite and >= 0 (Eq. 11 damage rate; 0 switches VE damage off)");
  if (p.ve_damage_on()) {
    positive("sigma_max_n", p.sigma_max_n, " Pa", "VE damage threshold, Eq. 11 (T > 0)");
    positive("sigma_max_s", p.sigma_max_s, " Pa", "VE damage threshold, Eq. 11 (T > 0)");
    positive("B", p.B, "", "VE damage exponent, Eq. 11 (T > 0)");
  }
  if (!(std::isfinite(p.break_eps) && p.break_eps > 0.0 && p.break_eps < 1.0))
    fail("break_eps = " + fmt(p.break_eps) + " must lie in (0, 1) (bond broken when D >= 1 - eps)");
  if (!(p.break_distance > 0.0))
    fail("break_distance = " + fmt(p.break_distance) + " m must be > 0 (infinite = no distance rule)");
  if (!(std::isfinite(p.ep_rtol) && p.ep_rtol > 0.0 && p.ep_rtol < 1e-3))
    fail("ep_rtol = " + fmt(p.ep_rtol) + " must lie in (0, 1e-3)");
  if (p.ep_max_iter < 10) fail("ep_max_iter = " + std::to_string(p.ep_max_iter) + " must be >= 10");
  if (p.ep_max_depth < 0 || p.ep_max_depth > 30)
    fail("ep_max_depth = " + std::to_string(p.ep_max_depth) + " must lie in [0, 30]");
}

SofteningCheck check_softening(const VepdParams& p, double L) {
  SofteningCheck c;
  c.L = L;
  c.yield_disp_n = p.sigma0t * L / p.E0;
  c.yield_disp_s = p.C0 * p.k_ratio * L / p.E0;
  c.L_max_n = p.uc_n * p.E0 / p.sigma0t;
  c.L_max_s = p.uc_s * p.E0 / (p.C0 * p.k_ratio);
  c.ok_n = p.uc_n > c.yield_disp_n;
  c.ok_s = p.uc_s > c.yield_disp_s;
  if (!c.ok_n)
    c.message += "uc_n = " + fmt(p.uc_n) + " m must exceed the normal yield displacement sigma0t*L/E0 = " +
                 fmt(c.yield_disp_n) + " m at L = " + fmt(L) +
                 " m (softening steeper than the elastic branch: snap-back; holds for L < " +
                 fmt(c.L_max_n) + " m). ";
  if (!c.ok_s)
    c.message += "uc_s = " + fmt(p.uc_s) + " m is below the shear yield displacement C0*k_ratio*L/E0 = " +
                 fmt(c.yield_disp_s) + " m at L = " + fmt(L) + " m (holds for L < " + fmt(c.L_max_s) +
                 " m). ";
  return c;
}

void require_softening(const VepdParams& p, double L, bool shear_too) {
  if (!(std::isfinite(L) && L > 0.0)) fail("L = " + fmt(L) + " m must be finite and > 0 (Eq. 22)");
  const SofteningCheck c = check_softening(p, L);
  if (!c.ok_n || (shear_too && !c.ok_s)) fail(c.message);
}

std::string locked_in_warning(double overlap_max, double r_min, double yield_min, const std::string& file,
                              double limit) {
  if (!(yield_min > 0.0) || !(overlap_max > limit * yield_min)) return "";
  return "the packing's unbonded contacts overlap by up to " + fmt(overlap_max) + " m, " +
         fmt(overlap_max / yield_min) + " times the smallest normal yield displacement sigma0t L/E0 = " +
         fmt(yield_min) + " m of its bonds (" + file + "): released, these overlaps stretch the bonds past "
         "their strength before any load, and the sample breaks up.  The sample does not fit this file's "
         "moduli and strengths: re-pack it so that its unbonded overlaps stay below about " + fmt(yield_min) +
         " m (" + fmt(yield_min / r_min) + " of the smaller radius: tools/make_sample.py --max-overlap " +
         fmt(yield_min / r_min) + " checks it), e.g. settle it under these moduli before the bonds are made, "
         "or use the parameter file it was packed for";
}

}  // namespace vepd
