/* asphalt-dem: fix wheel/track -- the (modified) wheel-tracking rig of the seed (section 2,
   section 3.3, Figs. 1, 6, 7), a thin adapter of the LAMMPS-free src/rig (settings,
   geometry, surfaces, load program, outputs); each particle-surface contact is
   vepd::Contact (WALL kind).  2D for now.  See docs/commands/fix_wheel_track.md. */

#ifndef ASPHALT_FIX_WHEEL_TRACK_H
#define ASPHALT_FIX_WHEEL_TRACK_H

#include "fix.h"

#include "rig/wheel_track.h"
#include "vepd/contact.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixWheelTrack : public Fix {
 public:
  FixWheelTrack(class LAMMPS *, int, char **);
  ~FixWheelTrack() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void post_run() override;
  void reset_dt() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  void post_constructor() override;
  void set_arrays(int) override;

 private:
  rig::RigSettings settings;
  rig::WheelTrack rig;
  std::string param_path;                    // the fix's own file, if given
  std::vector<std::string> type_material;    // 1..ntypes, from the file arguments if given
  std::vector<vepd::LinearParams> file_walls;    // their wall laws (checked against the pair's)
  std::vector<vepd::Contact> walls;          // one WALL contact per atom type (index type - 1)
  std::vector<vepd::Contact> plate_walls;    // the same with keyword plate/mu's friction (empty: walls')
  bool warned_full;
  double wheel_clear;      // lowest wheel bottom that clears every particle (first set-up)
  bigint gauge_step;
  double gauge_now[rig::NMEASURED];    // the atoms measured for the outputs (rig::NMEASURED)
  int nhist;               // history doubles per surface (vepd::Contact's WALL layout)
  class Fix *store;        // per atom NSURF * nhist (LAMMPS migrates, sorts, restarts it)

  int parse_file_arguments(int narg, char **arg);
  std::vector<int> output_var;    // the output variables' indices (init)
  void define_output_variables();
  void update_output_variables();
  void init_walls();
  void set_geometry();
  void check_overlaps();
  void contacts_now(bool update_history);
  template <int DIM, int NS> void contacts(bool update_history);
  void measure_gauges(double measured[rig::NMEASURED]);
  rig::LocalParticles particles() const;
};

}    // namespace LAMMPS_NS

#endif
