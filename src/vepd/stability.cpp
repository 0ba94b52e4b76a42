// vepd/stability.cpp -- see stability.h.
#include "vepd/stability.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "vepd/timestep.h"

namespace vepd {

namespace {
inline int upper(int a, int b) {  // index of (a, b), a <= b, in the packed upper triangle
  if (a > b) std::swap(a, b);
  return a * 6 - a * (a - 1) / 2 + (b - a);
}
inline void add_outer(double* acc, const double b[6], double k) {
  for (int a = 0; a < 6; ++a)
    for (int c = a; c < 6; ++c) acc[upper(a, c)] += k * b[a] * b[c];
}
}  // namespace

void ParticleStiffness::add_contact(double* acc, int dim, double kn, double kt, const double n[3], double R,
                                    double c_inertia) {
  acc[21] += contact_stiffness_sum(kn, kt, c_inertia);
  const double bn[6] = {n[0], n[1], dim == 3 ? n[2] : 0.0, 0.0, 0.0, 0.0};
  add_outer(acc, bn, kn);
  // tangents: 2D t = (-n_y, n_x), n x t = e_z; 3D two orthonormal vectors normal to n
  double t[2][3];
  int nt = 1;
  if (dim == 2) {
    t[0][0] = -n[1], t[0][1] = n[0], t[0][2] = 0.0;
  } else {
    nt = 2;
    const Eigen::Vector3d nv(n[0], n[1], n[2]);
    const Eigen::Vector3d a = std::fabs(n[0]) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d t1 = nv.cross(a).normalized(), t2 = nv.cross(t1);
    for (int d = 0; d < 3; ++d) t[0][d] = t1[d], t[1][d] = t2[d];
  }
  for (int k = 0; k < nt; ++k) {
    const double nxt[3] = {n[1] * t[k][2] - n[2] * t[k][1], n[2] * t[k][0] - n[0] * t[k][2],
                           n[0] * t[k][1] - n[1] * t[k][0]};
    const double bt[6] = {t[k][0], t[k][1], t[k][2], -R * nxt[0], -R * nxt[1], -R * nxt[2]};
    add_outer(acc, bt, kt);
  }
}

void ParticleStiffness::bounds(const double* acc, double m, double R, double c_inertia, double& dt_stable,
                               double& dt_unstable) {
  const double inf = std::numeric_limits<double>::infinity();
  dt_stable = packing_timestep(m, acc[21]);
  Eigen::Matrix<double, 6, 6> A;
  const double w[6] = {1.0 / std::sqrt(m), 1.0 / std::sqrt(m), 1.0 / std::sqrt(m),
                       1.0 / std::sqrt(c_inertia * m * R * R), 1.0 / std::sqrt(c_inertia * m * R * R),
                       1.0 / std::sqrt(c_inertia * m * R * R)};
  for (int a = 0; a < 6; ++a)
    for (int c = 0; c < 6; ++c) A(a, c) = w[a] * w[c] * acc[upper(a, c)];
  const double lmax = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(A, Eigen::EigenvaluesOnly)
                          .eigenvalues()
                          .maxCoeff();
  dt_unstable = lmax > 0.0 ? 2.0 / std::sqrt(lmax) : inf;
}

}  // namespace vepd
