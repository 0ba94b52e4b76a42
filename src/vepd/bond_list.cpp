// vepd/bond_list.cpp -- see bond_list.h.
#include "vepd/bond_list.h"

#include <cmath>

namespace vepd {

void BondList::clear() {
  for (auto& g : groups_) g.e.clear();
  size_ = 0;
}

void BondList::reset() {
  groups_.clear();
  group_of_.clear();
  size_ = 0;
}

void BondList::add(const Contact& c, int i, int j, double* hist, double Ri, double Rj, int slot) {
  const int id = c.id();
  if (id >= (int) group_of_.size()) group_of_.resize(id + 1, -1);
  if (group_of_[id] < 0) {  // a category seen for the first time
    const int g = (int) groups_.size();
    groups_.emplace_back();
    group_of_[id] = g;
    Group& grp = groups_[g];
    grp.c = &c;
    grp.e.clear();
    const BondLaw& law = *c.bond();
    grp.loop2 = pick<2>(law.narms(), law.ve_damage_on());
    grp.loop3 = pick<3>(law.narms(), law.ve_damage_on());
  }
  BondEntry b;
  b.i = i;
  b.j = j;
  b.hist = hist;
  b.Ri = Ri;
  b.Rj = Rj;
  b.cc = c.constants(Ri, Rj);
  b.slot = slot;
  groups_[group_of_[id]].e.push_back(b);
  ++size_;
}

template <int DIM>
void BondList::compute(const AtomArrays& a, double dt, double max_gap, bool count, Stats* stats,
                       std::vector<Note>& notes) {
  notes.clear();
  for (int g = 0; g < (int) groups_.size(); ++g) {
    Group& grp = groups_[g];
    if (grp.e.empty()) continue;
    if constexpr (DIM == 2)
      grp.loop2(grp, g, a, dt, max_gap, count, stats, notes);
    else
      grp.loop3(grp, g, a, dt, max_gap, count, stats, notes);
  }
}

template <int DIM, int NA, bool DMG>
void BondList::loop(Group& grp, int group, const AtomArrays& a, double dt, double max_gap, bool count,
                    Stats* stats, std::vector<Note>& notes) {
  constexpr auto PAIR = Contact::PAIR;
  std::vector<BondEntry>& e = grp.e;
  const Contact& c = *grp.c;
  const int n = (int) e.size();
  // First every bond's distance and normal, in a short loop of its own: the square root
  // and the division of one bond then overlap with those of the next (inside the long
  // loop below they stood in its critical path).  The same arithmetic as pair_geometry.
  std::vector<double>& geo = grp.geo;
  geo.resize(4 * (std::size_t) n);
  for (int k = 0; k < n; ++k) {
    const double *xi = a.x[e[k].i], *xj = a.x[e[k].j];
    const double delx = xi[0] - xj[0], dely = xi[1] - xj[1];
    const double delz = (DIM == 3) ? xi[2] - xj[2] : 0.0;
    const double r = std::sqrt(delx * delx + dely * dely + delz * delz);
    const double rinv = 1.0 / r;
    double* const gk = &geo[4 * (std::size_t) k];
    gk[0] = r;
    gk[1] = delx * rinv;
    gk[2] = dely * rinv;
    gk[3] = delz * rinv;
  }
  ContactResult res;  // (out of the loop: its zero-initialisation is not free)
  ContactGeometry g;
  g.intact = true;
  std::uint64_t updates = 0;
  for (int k = 0; k < n; ++k) {
    BondEntry& b = e[k];
    double* const hist = b.hist;
    // broken since the list was made: an ordinary contact now, the caller's
    if (hist[Contact::BOND + Layout::FLAG] != 1.0) continue;
    ++updates;
    // an intact bond always acts (pair_geometry)
    const double* const gk = &geo[4 * (std::size_t) k];
    g.r = gk[0];
    g.n[0] = gk[1];
    g.n[1] = gk[2];
    g.n[2] = gk[3];
    g.overlap = (b.Ri + b.Rj) - g.r;
    g.Ri = b.Ri;
    g.Rj = b.Rj;
    c.compute_kind<DIM, PAIR, FixedKernel<NA, DMG>>(hist, g, b.cc, {a.v[b.i], a.omega[b.i]},
                                                     {a.v[b.j], a.omega[b.j]}, dt, true, res, stats);
    if (res.bond.just_broken) {
      // a bond broken in compression at a gap pushes until r >= r0: keep r0 within the
      // neighbour list's reach (Contact::cap_reach)
      c.cap_reach(hist, g, max_gap);
      notes.push_back({group, k, BROKE});
    } else if (-g.overlap > max_gap) {
      notes.push_back({group, k, GAP});
    }
    if (count && !res.bond.broken) {
      b.d_ve = res.bond.d_ve;
      b.d_ep = res.bond.d_ep;
    }
    double* const fi = a.f[b.i];
    double* const fj = a.f[b.j];
    const bool jforce = b.j < a.nforce;
    for (int d = 0; d < DIM; ++d) fi[d] += res.f[d];
    if (jforce)
      for (int d = 0; d < DIM; ++d) fj[d] -= res.f[d];
    double* const ti = a.torque[b.i];
    double* const tj = a.torque[b.j];
    for (int d = (DIM == 2 ? 2 : 0); d < 3; ++d) {
      ti[d] += res.ti[d];
      if (jforce) tj[d] += res.tj[d];
    }
  }
  if (stats) stats->updates += updates;  // (the kernel counts only with FULL = true)
}

template <int DIM>
BondList::Loop<DIM> BondList::pick(int narms, bool dmg) {
  switch (narms) {
    case 0: return dmg ? &loop<DIM, 0, true> : &loop<DIM, 0, false>;
    case 1: return dmg ? &loop<DIM, 1, true> : &loop<DIM, 1, false>;
    case 2: return dmg ? &loop<DIM, 2, true> : &loop<DIM, 2, false>;
    case 3: return dmg ? &loop<DIM, 3, true> : &loop<DIM, 3, false>;
    case 4: return dmg ? &loop<DIM, 4, true> : &loop<DIM, 4, false>;
    default: return dmg ? &loop<DIM, -1, true> : &loop<DIM, -1, false>;
  }
}

template void BondList::compute<2>(const AtomArrays&, double, double, bool, Stats*, std::vector<Note>&);
template void BondList::compute<3>(const AtomArrays&, double, double, bool, Stats*, std::vector<Note>&);

}  // namespace vepd
