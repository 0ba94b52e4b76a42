// vepd/bond_list.h -- the intact bonds of a rank as a flat list, walked every step in
// place of the neighbour list (issue 18).  LAMMPS-free: the caller (pair gran/vepd)
// fills it at each reneighbouring from its neighbour list and history, and gives the
// per-atom arrays.
//
// Each entry caches what does not change between reneighbourings: the two atoms, the
// history pointer, the radii and the contact constants (L, 1/L, A_c; Eqs. 21-22).  The
// entries are grouped by category, and each group runs a loop compiled for its bond
// law's arm count and damage switch (FixedKernel): the bond kernel is inlined, and the
// kernel writes only what the forces need.  The physics is vepd::Contact's, the same
// compute_kind() every other caller uses; the results are the same to the bit as
// Contact::compute() with the law's own kernel.
//
// A bond that breaks in the step, or whose gap grows past the caller's limit, is
// reported back (Note).  A broken bond stays in the list until the next reneighbouring
// and is skipped: the caller treats it as an ordinary contact from the step after its
// break on (broken bonds are rare).
#pragma once

#include <vector>

#include "vepd/contact.h"

namespace vepd {

// The per-atom arrays, as rows of 3 (LAMMPS's x, v, omega, f, torque).
struct AtomArrays {
  const double* const* x = nullptr;
  const double* const* v = nullptr;
  const double* const* omega = nullptr;
  double* const* f = nullptr;
  double* const* torque = nullptr;
  int nforce = 0;  // atoms j < nforce receive their share (newton off: the local atoms)
};

struct BondEntry {
  int i = 0, j = 0;
  double* hist = nullptr;       // the pair's history (Contact's layout)
  double Ri = 0.0, Rj = 0.0;
  ContactConstants cc;          // Eqs. 21-22 for these radii
  double d_ve = 0.0, d_ep = 0.0;  // the damages after the last step that counted (count = true)
  int slot = 0;                 // the caller's own index (its neighbour-list entry)
};

class BondList {
 public:
  enum What : int {
    BROKE = 1,  // broke in this step (its forces are applied; the caller tallies the break
                // and computes it as an ordinary contact from the next step on)
    GAP = 2,    // intact, but its gap has grown past max_gap (the caller stops the run)
  };
  struct Note {
    int group, index;
    What what;
  };

  void clear();  // no entries (at each reneighbouring)
  void reset();  // no entries and no groups (the caller's categories were made anew)
  // an intact bond of category c (bondable) between i and j
  void add(const Contact& c, int i, int j, double* hist, double Ri, double Rj, int slot);
  int size() const { return size_; }
  int groups() const { return (int) groups_.size(); }
  const Contact& contact(int group) const { return *groups_[group].c; }
  const std::vector<BondEntry>& entries(int group) const { return groups_[group].e; }
  const BondEntry& entry(const Note& n) const { return groups_[n.group].e[n.index]; }

  // One step of every intact bond: the bond law advanced (update) and the forces and
  // torques added to a.f and a.torque.  count: record each bond's damages in its entry.
  // Notes are appended to notes (cleared first).
  template <int DIM>
  void compute(const AtomArrays& a, double dt, double max_gap, bool count, Stats* stats,
               std::vector<Note>& notes);

 private:
  struct Group;
  template <int DIM>
  using Loop = void (*)(Group&, int, const AtomArrays&, double, double, bool, Stats*, std::vector<Note>&);
  struct Group {
    const Contact* c = nullptr;
    std::vector<BondEntry> e;
    Loop<2> loop2 = nullptr;
    Loop<3> loop3 = nullptr;
    std::vector<double> geo;  // the step's r and n per entry (scratch)
  };
  template <int DIM, int NA, bool DMG>
  static void loop(Group& grp, int group, const AtomArrays& a, double dt, double max_gap, bool count,
                   Stats* stats, std::vector<Note>& notes);
  template <int DIM>
  static Loop<DIM> pick(int narms, bool dmg);

  std::vector<Group> groups_;
  std::vector<int> group_of_;  // category id -> group, -1 none
  int size_ = 0;
};

}  // namespace vepd
