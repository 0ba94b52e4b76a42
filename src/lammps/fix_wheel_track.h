/* asphalt-dem: fix wheel/track -- the (modified) wheel-tracking rig of the seed
   (seed section 2, section 3.3, Figs. 1, 6, 7): bottom plate, optional lateral walls,
   a rigid rectangular wheel under load control, and what the laboratory measures.
   2D only for now.  See docs/commands/fix_wheel_track.md. */

#ifndef ASPHALT_FIX_WHEEL_TRACK_H
#define ASPHALT_FIX_WHEEL_TRACK_H

#include "fix.h"

#include "vepd/linear_law.h"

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

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

  // the rig's surfaces; each has one tangential-history slot per atom
  enum Surface { PLATE = 0, LEFT = 1, RIGHT = 2, WHEEL = 3, NSURF = 4 };
  // the global vector (0-based here, 1-based in f_ID[n]); see the doc page.  Append new
  // outputs at the end: decks use the indices.
  enum Output {
    RUT_FULL = 0, RUT_CONTACT, WHEEL_FY, WHEEL_N, LEFT_FX, RIGHT_FX, GAUGE_LEFT, GAUGE_RIGHT,
    PLATE_FY, PASSES, CYCLES, LOAD_TIME, LOAD_NOW, WHEEL_Y, WHEEL_V, WALLS_FY, WHEEL_FX,
    PLATE_N, WALLS_N, PHASE,
    TEST_TIME,                     // 21: laboratory test time N * 60 / passes_per_min (Fig. 7)
    OUTLINE_LEFT, OUTLINE_RIGHT,   // 22, 23: the sample's outline at the gauge height (absolute x)
    // 24-32: the rig's fixed geometry (for viewers): plate top y and x range, wall x
    // positions, wheel x range and height, 1 if confined (walls present)
    PLATE_Y, PLATE_XLO, PLATE_XHI, WALL_XLO, WALL_XHI, WHEEL_XLO, WHEEL_XHI, WHEEL_H, CONFINED,
    NOUT
  };

 private:
  // ---- command ----
  std::string param_path;
  std::vector<std::string> type_material;    // 1..ntypes
  std::vector<vepd::LinearLaw> type_law;     // index type-1 (types 1..ntypes)
  std::vector<vepd::LinearStiffness> type_k; // index type-1: kn = 2 E t, kt (set in init)
  bool confined;
  bool cyclic;
  bool haversine;    // cyclic pulse shape: load sin^2(pi tm / pass), else a step
  bool servo_control;                        // false: control fixed (the wheel never moves)
  double load, ramp, t_pass, passes_per_min, alpha, vmax, full_tol, thickness, overlap_tol;
  double gauge_band;
  double full_wait;                          // full load declared at latest this long after applied
  bool user_thickness;                       // false: thickness from pair gran/vepd if active
  bool user_wheel_w, user_wheel_h;
  bool warned_pair, warned_full;
  // user geometry (set flags: false = default from the atoms at the first setup)
  bool user_sample[3], user_plate_y, user_plate_w, user_walls[2], user_wheel_x, user_wheel_y,
      user_gauge_y;
  double u_sample[3], u_plate_y, u_plate_w, u_walls[2], u_wheel_x, u_wheel_y, u_gauge_y;
  double wheel_w, wheel_h;

  // ---- rig geometry (set once, at the first setup, or from the restart file) ----
  bool geometry_set;
  double sample_xlo, sample_xhi, sample_ytop;
  double plate_y, plate_xlo, plate_xhi;
  double wall_xlo, wall_xhi;
  double wheel_x;
  double gauge_y;
  double wheel_clear;    // lowest wheel bottom that clears every particle (first setup only)

  // ---- wheel state (global restart) ----
  double wheel_y, wheel_v;    // bottom face, vertical velocity
  bool started;               // the wheel has touched the sample: the loading clock runs
  double t_load;              // loading time since the first contact
  double t_base;              // t_load = t_base + (ntimestep - step_base) dt_base: an exact
  bigint step_base;           //   clock, rebased when dt changes (reset_dt) or the step
  double dt_base;             //   counter does not continue (reset_timestep)
  double y_first;             // wheel bottom at the first contact
  bool full;                  // the wheel has carried the full load
  double y_full;              // wheel bottom when it first carried the full load
  double gauge_ref[2];        // sample outline at the gauge height at full load (left, right)

  // ---- this step's measures (identical on every rank) ----
  double sums[11];    // S_COUNT of fix_wheel_track.cpp
  double load_now;
  bigint gauge_step;
  double gauge_now[2];

  // ---- per-atom tangential history, one slot per surface ----
  double **hist;

  void read_parameters(const char *file);
  void set_geometry();
  void check_overlaps();
  double schedule(double t) const;
  bool full_load_applied(double t) const;
  void pass_phase(double t, double &k, double &tm) const;
  bool in_pass(double tm) const;
  void check_pair();
  double passes(double t) const;
  void contacts(bool update_history);
  void measure_gauges(double edges[2]);
};

}    // namespace LAMMPS_NS

#endif
