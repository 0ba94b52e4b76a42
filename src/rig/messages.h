// rig/messages.h -- what fix wheel/track says (log lines, warnings, errors), as text
// built from the rig's data: LAMMPS-free, so the adapter only decides when to say it.
#pragma once

#include <cstdint>
#include <string>

#include "rig/wheel_track.h"
#include "vepd/params.h"

namespace rig {

// printf's %.<prec>g
std::string g(double v, int prec);
// the rig as laid out (the log line at the first set-up)
std::string describe(const RigSettings& s, const RigGeometry& geo, double wheel_y);
// "" or the error for the worst start overlap / radius of each surface
std::string start_overlap_error(const double worst[NSURF], const RigSettings& s, const RigGeometry& geo,
                                double wheel_y, double wheel_clear);
// the full-load event (the log line)
std::string full_load_message(const WheelTrack& r, std::int64_t step);
// the wheel follows the load: the log line (carried; "" for a haversine pulse) or the
// warning (lagging past full/wait)
std::string follow_message(const WheelTrack& r, bool carried, std::int64_t step, double dt);
// the end of a run whose wheel does not carry the applied full load yet
std::string unfinished_full_load(const WheelTrack& r);
// The packing's largest unbonded contact force at the start (per unit thickness, N/m,
// between atoms i and j) against the wheel's load P: "" up to limit P, else the warning
// (the run would measure the packing's own relaxation, not the load's effect)
std::string locked_force_warning(double largest, std::int64_t i, std::int64_t j, double load, double limit = 10.0);
// a particle whose centre is inside a surface
// 3D free wheel: dt^2 K / I > 1 (its spin update would not be stable)
std::string spin_unstable_error(const WheelTrack& r, std::int64_t step, double dt);
std::string inside_error(std::int64_t tag, int surface, double overlap_radii, std::int64_t step);
// the geometry keywords of a command after read_restart; cmd: the command's settings
std::string restart_geometry_warning(const RigSettings& cmd, const RigGeometry& from_file);
// the fix's own wall law of an atom type against the pair's ("" if they agree)
// The wheel must be above the sample (some centre under it: centre_under) and its bottom
// above the plate; "" if it is.
std::string wheel_position_error(const RigGeometry& g, bool centre_under, double wheel_y, const std::string& group);
// Take the pair's slab thickness unless the fix set its own; a different one is an error.
std::string adopt_thickness(RigSettings& s, double pair_thickness);
std::string wall_law_disagreement(int type, const std::string& mat, const vepd::LinearParams& law,
                                  const std::string& file, const std::string& pair_mat,
                                  const vepd::LinearParams& pair_law, const std::string& pair_file);

}  // namespace rig
