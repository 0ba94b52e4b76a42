// The floor of the production step's benchmark (issue 18): the same VEPD physics on the
// same packing, in a stand-alone loop without LAMMPS, the rig, the damping or the
// unbonded contacts.  Not a test: bench/stock_deck.py --floor runs it beside the decks.
//
//   floor_vepd DATA PARAMS [--steps 4000] [--dt 4e-6] [--mscale 1] [--gap 0.05]
//              [--strain-rate 1.0] [--repeat 3]
//
// The bonds are made as pair gran/vepd makes them (surface gap <= gap R_min, stress-free,
// type 1 aggregate, type 2 mastic, thickness 1 m) and walked by vepd::BondList, the
// production step's own loop (kinematics, arms, VE damage, EP check, forces and torques).
// The disks then move with velocity Verlet (translation and spin) under the bond forces
// and a uniform vertical compression imposed on their velocities at the start (strain
// rate --strain-rate, about what the wheel's load gives the sample at first), so that the
// bonds load, pass the VE-damage threshold and stay loaded, as in the deck's first window.
// Prints the best microseconds per step of --repeat runs of --steps steps (each from the
// packing) and what the bonds did.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "vepd/bond_list.h"
#include "vepd/param_file.h"

namespace {

struct Disk {
  double x[3], v[3], w[3], f[3], t[3];
  double r, m, inertia;
  int type;
};

std::vector<Disk> read_disks(const std::string& path, double mscale) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::vector<Disk> d;
  bool atoms = false;
  while (std::getline(in, line)) {
    if (line.rfind("Atoms", 0) == 0) {
      atoms = true;
      continue;
    }
    if (!atoms) continue;
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      if (!d.empty()) break;
      continue;
    }
    std::istringstream s(line);
    long id;
    Disk k{};
    double diam, rho;
    if (!(s >> id >> k.type >> diam >> rho >> k.x[0] >> k.x[1] >> k.x[2])) break;  // Velocities
    k.r = 0.5 * diam;
    k.m = mscale * rho * M_PI * k.r * k.r;  // a disc: the data file's density is per area (2D)
    k.inertia = 0.5 * k.m * k.r * k.r;
    k.x[2] = 0.0;
    d.push_back(k);
  }
  if (d.empty()) throw std::runtime_error(path + ": no atoms");
  return d;
}

struct Setup {
  std::vector<vepd::Contact> cats;  // [ti * 2 + tj] for types 1, 2 (only the bonded ones used)
  std::vector<std::pair<int, int>> pairs;
};

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: floor_vepd DATA PARAMS [--steps N] [--dt S] [--mscale M] [--gap G] "
                         "[--strain-rate R] [--repeat K]\n");
    return 2;
  }
  int steps = 4000, repeat = 3;
  double dt = 4e-6, mscale = 1.0, gap = 0.05, rate = 1.0;
  for (int k = 3; k + 1 < argc; k += 2) {
    const std::string o = argv[k];
    const double val = std::atof(argv[k + 1]);
    if (o == "--steps") steps = (int) val;
    else if (o == "--dt") dt = val;
    else if (o == "--mscale") mscale = val;
    else if (o == "--gap") gap = val;
    else if (o == "--strain-rate") rate = val;
    else if (o == "--repeat") repeat = (int) val;
    else {
      std::fprintf(stderr, "floor_vepd: unknown option %s\n", o.c_str());
      return 2;
    }
  }
  const std::vector<Disk> packing = read_disks(argv[1], mscale);
  const vepd::ParameterSet ps = vepd::read_parameter_file(argv[2]);
  const std::string mat[2] = {"aggregate", "mastic"};
  // one Contact per unordered material pair, as the pair style's categories
  std::vector<vepd::Contact> cats;
  int cat_of[2][2];
  for (int a = 0; a < 2; ++a)
    for (int b = a; b < 2; ++b) {
      cat_of[a][b] = cat_of[b][a] = (int) cats.size();
      cats.emplace_back(vepd::Contact::PAIR, 2, (int) cats.size(), *ps.linear(mat[a], mat[b]),
                        ps.vepd(mat[a], mat[b]), dt, 1.0);
    }
  const int n = (int) packing.size();
  std::vector<std::pair<int, int>> pairs;  // the bondable pairs within the gap
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const vepd::Contact& c = cats[cat_of[packing[i].type - 1][packing[j].type - 1]];
      if (!c.bondable()) continue;
      const double dx = packing[i].x[0] - packing[j].x[0], dy = packing[i].x[1] - packing[j].x[1];
      const double r = std::sqrt(dx * dx + dy * dy);
      if (r - (packing[i].r + packing[j].r) <= gap * std::min(packing[i].r, packing[j].r)) pairs.emplace_back(i, j);
    }
  double best = 1e300;
  vepd::Stats stats;
  std::size_t damaged = 0, broken = 0;
  for (int rep = 0; rep < repeat; ++rep) {
    std::vector<Disk> d = packing;
    double ymid = 0.0;
    for (const auto& k : d) ymid += k.x[1] / n;
    for (auto& k : d) k.v[1] = -rate * (k.x[1] - ymid);  // a uniform vertical compression
    std::vector<std::vector<double>> hist(pairs.size());
    vepd::BondList list;
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const auto [i, j] = pairs[p];
      const vepd::Contact& c = cats[cat_of[d[i].type - 1][d[j].type - 1]];
      hist[p].assign(c.history_size(), 0.0);
      const double dx = d[i].x[0] - d[j].x[0], dy = d[i].x[1] - d[j].x[1];
      c.try_bond(hist[p].data(), std::sqrt(dx * dx + dy * dy), d[i].r, d[j].r, gap);
      list.add(c, i, j, hist[p].data(), d[i].r, d[j].r, (int) p);
    }
    std::vector<const double*> x(n), v(n), w(n);
    std::vector<double*> f(n), t(n);
    for (int i = 0; i < n; ++i) {
      x[i] = d[i].x, v[i] = d[i].v, w[i] = d[i].w;
      f[i] = d[i].f, t[i] = d[i].t;
    }
    const vepd::AtomArrays arrays{x.data(), v.data(), w.data(), f.data(), t.data(), n};
    std::vector<vepd::BondList::Note> notes;
    stats = vepd::Stats{};
    auto forces = [&]() {
      for (auto& k : d)
        for (int c = 0; c < 3; ++c) k.f[c] = k.t[c] = 0.0;
      list.compute<2>(arrays, dt, 1e300, false, &stats, notes);
    };
    forces();
    const double t0 = now();
    for (int s = 0; s < steps; ++s) {  // velocity Verlet, translation and spin (nve/sphere)
      for (auto& k : d) {
        const double hm = 0.5 * dt / k.m, hi = 0.5 * dt / k.inertia;
        k.v[0] += hm * k.f[0], k.v[1] += hm * k.f[1];
        k.x[0] += dt * k.v[0], k.x[1] += dt * k.v[1];
        k.w[2] += hi * k.t[2];
      }
      forces();
      for (auto& k : d) {
        const double hm = 0.5 * dt / k.m, hi = 0.5 * dt / k.inertia;
        k.v[0] += hm * k.f[0], k.v[1] += hm * k.f[1];
        k.w[2] += hi * k.t[2];
      }
    }
    best = std::min(best, (now() - t0) / steps);
    damaged = broken = 0;
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const vepd::Contact& c = cats[cat_of[d[pairs[p].first].type - 1][d[pairs[p].second].type - 1]];
      if (c.was_bond(hist[p].data())) ++broken;
      else if (c.bond()->D_ve(c.bond_state(hist[p].data())) > 0.0) ++damaged;
    }
  }
  std::printf("floor_vepd: %d disks, %zu bonds, %d steps of %g s: best of %d %.1f us/step; after the run: "
              "%zu bonds past the VE-damage threshold, %zu broken, %.2f VE-damage solves per bond-step\n",
              n, pairs.size(), steps, dt, repeat, best * 1e6, damaged, broken,
              (double) stats.ve_damage_solves / (double) std::max<std::uint64_t>(1, stats.updates));
  return 0;
}
