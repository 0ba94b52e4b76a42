// vepd/stability.h -- two-sided stability bounds of velocity Verlet in a packing, from
// the contacts one particle sees (the pair style checks them at the set-up of a run).
//
// Linearised, undamped: u'' = -M^-1 K u with, per particle, translation and rotation
// (I = c m R^2).  A contact's normal stretch is n.(u_i - u_j), its tangential stretch
// t.(u_i - u_j) - (R_i th_i + R_j th_j).(n x t) for every tangent t.  Velocity Verlet
// is stable iff dt < 2/omega_max, omega_max^2 = lambda_max(M^-1/2 K M^-1/2).
//  * stable below   dt_stable   = min_i packing_timestep(m_i, sum_c kn + (1 + 1/c) kt)
//    (timestep.h: an upper bound of omega_max^2);
//  * unstable above dt_unstable = 2/sqrt(max_i lambda_max(M_i^-1/2 K_ii M_i^-1/2)): the
//    diagonal block of one particle (its own contacts, the others held) has a largest
//    eigenvalue below the whole matrix's (Cauchy interlacing), so it is a lower bound.
#pragma once

namespace vepd {

// Per-particle accumulator: the upper triangle of the 6 x 6 block K_ii (DOFs ux uy uz
// thx thy thz; 2D uses ux uy thz) and the stiffness sum of timestep.h.  Plain doubles,
// so that an adapter can communicate ghost contributions.
struct ParticleStiffness {
  static constexpr int SIZE = 22;
  // one contact of this particle: kn, kt [N/m], unit normal n, the particle's radius
  static void add_contact(double* acc, int dim, double kn, double kt, const double n[3], double R,
                          double c_inertia);
  // the two bounds for this particle (infinite without contacts)
  static void bounds(const double* acc, double m, double R, double c_inertia, double& dt_stable,
                     double& dt_unstable);
};

}  // namespace vepd
