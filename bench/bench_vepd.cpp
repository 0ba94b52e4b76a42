// One contact update of the VEPD core: 2D/3D, 3 arms (Table 2, mastic-mastic),
// VE damage off/on, elastic vs plastic step; plus the linear law.
// Each iteration restores the bond state from a prepared copy (so every
// iteration does the same work); BM_RestoreOnly measures that copy alone.
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

#include "vepd/vepd.h"

using namespace vepd;

namespace {

VepdParams table2(bool damage) {
  VepdParams p;
  p.arms = {{80.0e6, 0.4e6}, {8.0e6, 4.0e6}, {0.16e6, 40.0e6}};
  p.sigma_max_n = p.sigma_max_s = 4.05e3;
  p.T = damage ? 0.02 : 0.0;
  p.B = 1.5;
  p.E0 = 16.0e3;
  p.sigma0t = p.C0 = 100.0;
  p.phi_deg = 30.0;
  p.psi_deg = 10.0;
  p.uc_n = p.uc_s = 1.5e-5;
  return p;
}

enum Kind { kElastic = 0, kPlasticShear = 1, kPlasticTension = 2 };

void BM_Bond(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const bool damage = state.range(1) != 0;
  const Kind kind = static_cast<Kind>(state.range(2));
  const double L = 2e-3, invL = 1 / L, dt = 4e-6;
  BondLaw law(table2(damage), dim, dt);
  std::vector<double> st(law.state_size()), tmpl;
  law.init_bond(st.data(), L);
  BondOutput o;
  const double k = 16e3 / L, ks = k / 2.4;
  double du_n = 0, du_s[3] = {0, 0, 0};
  if (kind == kElastic) {
    law.update(st.data(), invL, -0.5 * 100 / k, du_s, o);  // compressed, below yield
    du_s[0] = 1e-3 * 100 / ks;
    du_n = -1e-3 * 100 / k;
  } else if (kind == kPlasticShear) {
    law.update(st.data(), invL, -2.0 * 100 / k, du_s, o);  // sigma_n = -200 Pa
    for (int i = 0; i < 60; ++i) {                         // shear onto the surface
      double d[3] = {0.05 * 100 / ks, 0.0, 0.0};
      law.update(st.data(), invL, 0.0, d, o);
    }
    du_s[0] = 0.01 * 100 / ks;  // every further increment is a plastic return
  } else {
    double d[3] = {1e-3 * 100 / ks, 0.0, 0.0};
    law.update(st.data(), invL, 1.05 * 100 / k, d, o);  // just beyond the apex
    du_n = 0.01 * 100 / k;
    du_s[0] = 1e-4 * 100 / ks;
  }
  tmpl = st;
  law.update(st.data(), invL, du_n, du_s, o);
  if ((kind != kElastic) != o.plastic || o.broken) state.SkipWithError("benchmark state not as intended");
  Stats stats;
  for (auto _ : state) {
    std::memcpy(st.data(), tmpl.data(), sizeof(double) * st.size());
    law.update(st.data(), invL, du_n, du_s, o, &stats);
    benchmark::DoNotOptimize(o.sig_n);
    benchmark::ClobberMemory();
  }
  state.counters["iters/return"] =
      stats.plastic_returns ? double(stats.ep_iterations) / double(stats.plastic_returns) : 0.0;
  state.counters["inner/return"] =
      stats.plastic_returns ? double(stats.inner_iterations) / double(stats.plastic_returns) : 0.0;
  state.SetLabel(std::string(dim == 2 ? "2D" : "3D") + (damage ? " VEdmg" : " noVEdmg") +
                 (kind == kElastic ? " elastic" : kind == kPlasticShear ? " plastic-comp-shear" : " plastic-tension"));
}

void BM_RestoreOnly(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  BondLaw law(table2(true), dim, 4e-6);
  std::vector<double> st(law.state_size()), tmpl(law.state_size(), 1.0);
  for (auto _ : state) {
    std::memcpy(st.data(), tmpl.data(), sizeof(double) * st.size());
    benchmark::DoNotOptimize(st.data());
    benchmark::ClobberMemory();
  }
}

void BM_Linear(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const bool sliding = state.range(1) != 0;
  LinearLaw law(LinearParams{160e6, 2.4, 0.5});
  const LinearStiffness k = law.stiffness(2.2e-3, dim == 2 ? contact_area_2d(1.1e-3) : contact_area_3d(1.1e-3));
  double h[3] = {0, 0, 0}, du[3] = {sliding ? 1e-3 : 1e-9, 0, 0};
  const double n[3] = {0, 0, 1}, delta = 1e-5;
  LinearOutput o;
  double sgn = 1;
  for (auto _ : state) {
    du[0] = sgn * (sliding ? 1e-3 : 1e-9);
    sgn = -sgn;
    law.update(dim, h, k, delta, du, n, o);
    benchmark::DoNotOptimize(o.Fs[0]);
  }
  state.SetLabel(std::string(dim == 2 ? "2D" : "3D") + (sliding ? " sliding" : " sticking"));
}

}  // namespace

BENCHMARK(BM_Bond)->ArgsProduct({{2, 3}, {0, 1}, {kElastic, kPlasticShear, kPlasticTension}});
BENCHMARK(BM_RestoreOnly)->Arg(2)->Arg(3);
BENCHMARK(BM_Linear)->ArgsProduct({{2, 3}, {0, 1}});
BENCHMARK_MAIN();
