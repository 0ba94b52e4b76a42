/* asphalt-dem: the registry of this project's LAMMPS styles.
   Both our `lmp` and the plugin .so register exactly this list. */

#ifndef ASPHALT_STYLES_H
#define ASPHALT_STYLES_H

#include "lammpsplugin.h"

#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace asphalt_dem {

// fix damping/cundall's second name: a LAMMPS with a damping/cundall of its own keeps
// it when it loads the plugin, and ours is reached under this name (plugin.cpp)
constexpr const char *DAMPING_ALIAS = "damping/cundall/asphalt";

// Every style of the project, once, in LAMMPS's plugin description format.
const std::vector<lammpsplugin_t> &styles();

// Insert one style into a running LAMMPS instance's style maps (what the PLUGIN
// package's `plugin load` does); usable as a lammpsplugin_regfunc.
void register_style(lammpsplugin_t *style, void *lmp);

// Register every style of the project with `lmp`.
void register_styles(LAMMPS_NS::LAMMPS *lmp);

}    // namespace asphalt_dem

#endif
