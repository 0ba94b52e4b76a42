// vepd/params.h -- parameters of the contact laws, validation, geometry (Eqs. 21-23).
//
// Units: SI as in the seed's Tables 1-2.  Effective moduli E in Pa, dashpot
// moduli E_c in Pa*s, strengths in Pa, angles in degrees (input only), u_c in m.
// Deformability method (Eq. 22-23): stiffness per unit contact area k = E/L
// [Pa/m]; shear values are normal values / k_ratio.
#pragma once

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace vepd {

// The contact law's version: every change of the physics (not of speed or layout) bumps
// it, so that a result can say which law made it (compute pair gran/vepd value 3, the
// expected-error report, the accuracy study's tables).
//   1: issues 1-16 (the broken contact's linear law measured from the bonding distance)
//   2: issue 17 (the break is continuous: the linear law starts at the bond's force)
constexpr int kLawVersion = 2;

// Thrown by the constructors of the laws; what() names the parameter and the rule.
class ParameterError : public std::invalid_argument {
 public:
  explicit ParameterError(const std::string& msg) : std::invalid_argument(msg) {}
};

constexpr double kPi = 3.14159265358979323846;

// ---- geometry: Eq. 22 (L) and Eq. 21 (A_c) ---------------------------------
inline double contact_length(double Ri, double Rj) { return Ri + Rj; }  // particle-particle
inline double contact_length_wall(double Ri) { return Ri; }             // particle-wall
inline double contact_area_2d(double Rmin, double thickness = 1.0) { return 2.0 * Rmin * thickness; }
inline double contact_area_3d(double Rmin) { return kPi * Rmin * Rmin; }

// ---- linear (unbonded) law, Table 1 -----------------------------------------
struct LinearParams {
  double E = 0.0;        // effective modulus [Pa]; k_n = E/L [Pa/m]
  double k_ratio = 2.4;  // k_n / k_s
  double mu = 0.0;       // Coulomb friction coefficient
};

// ---- VEPD bond, Table 2 -----------------------------------------------------
struct MaxwellArm {
  double E_k = 0.0;  // spring effective modulus E_km^i [Pa]      (K = E_k/L)
  double E_c = 0.0;  // dashpot effective modulus E_cm^i [Pa*s]   (C = E_c/L), tau = E_c/E_k
};

struct VepdParams {
  std::vector<MaxwellArm> arms;  // 0..any; the seed uses 3
  double ve_ratio = 2.4;         // K^n/K^s = C^n/C^s of the arms
  // viscoelastic damage, Eq. 11
  double sigma_max_n = 0.0;  // [Pa]
  double sigma_max_s = 0.0;  // [Pa]
  double T = 0.0;            // [1/s]; 0 switches VE damage off
  double B = 1.0;            // exponent, > 0
  bool ve_damage = true;     // VE damage is on iff ve_damage && T > 0
  // elastoplastic damage, Eqs. 12-18
  double E0 = 0.0;       // E_f^0 [Pa]; k0n = E0/L
  double k_ratio = 2.4;  // k0n/k0s
  double sigma0t = 0.0;  // tensile strength [Pa]
  double C0 = 0.0;       // cohesion [Pa]
  double phi_deg = 30.0;  // friction angle (0, 90)
  double psi_deg = 10.0;  // dilatancy angle [0, phi]
  double uc_n = 0.0;      // softening displacements [m]
  double uc_s = 0.0;
  // breakage (choice, vepd-model.md section 6)
  double break_eps = 1e-3;                                          // broken when D >= 1 - eps
  double break_distance = std::numeric_limits<double>::infinity();  // broken when u_n > this [m]
  // return-mapping controls
  double ep_rtol = 1e-12;   // relative yield residual accepted (see docs/vepd-core.md)
  int ep_max_iter = 200;    // per scalar solve
  int ep_max_depth = 10;    // substep bisection depth (<= 2^depth substeps) before the fallback

  bool ve_damage_on() const { return ve_damage && T > 0.0; }
};

// Result of the geometry-dependent check "softening displacement beyond the yield
// displacement" (k0n = E0/L depends on L, so it cannot be checked per type pair alone).
struct SofteningCheck {
  double L = 0.0;
  double yield_disp_n = 0.0;  // sigma0t / k0n = sigma0t L / E0
  double yield_disp_s = 0.0;  // C0 / k0s     = C0 k_ratio L / E0  (pure shear, sigma_n = 0)
  double L_max_n = 0.0;       // largest L with uc_n > yield_disp_n
  double L_max_s = 0.0;
  bool ok_n = true;
  bool ok_s = true;
  std::string message;  // empty if ok_n && ok_s
};

// Validation (throws ParameterError).  Exposed so adapters can validate early.
void validate(const LinearParams& p);
void validate(const VepdParams& p);
SofteningCheck check_softening(const VepdParams& p, double L);
// Throws ParameterError if uc_n <= sigma0t L/E0 (and, if shear_too, uc_s <= C0 k_ratio L/E0).
void require_softening(const VepdParams& p, double L, bool shear_too = false);

// A packing's locked-in forces against its bonds (issue 15): the unbonded (linear-law)
// contacts' overlaps at the first run, released, stretch the stress-free bonds around
// them by about as much.  overlap_max: the largest such overlap [m], r_min: the smaller
// radius of that contact [m]; yield_min: the smallest normal yield displacement
// sigma0t L / E0 of the intact bonds [m].  "" when overlap_max <= limit * yield_min, else
// the warning (the packing does not fit these moduli and strengths: re-pack it).
std::string locked_in_warning(double overlap_max, double r_min, double yield_min, const std::string& file,
                              double limit = 10.0);

}  // namespace vepd
