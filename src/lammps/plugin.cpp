/* asphalt-dem: entry point of the plugin build, for a LAMMPS with the PLUGIN package:
     plugin load /path/to/asphaltdemplugin.so
   A style name the host LAMMPS already has is left to the host (LAMMPS 2023+ has its
   own fix damping/cundall); ours stays reachable as damping/cundall/asphalt. */

#include "asphalt_styles.h"
#include "lmp_compat.h"

#include "lammps.h"
#include "utils.h"

#include <cstring>

extern "C" void lammpsplugin_init(void *ptr, void *handle, void *regfunc)
{
  auto lmp = static_cast<LAMMPS_NS::LAMMPS *>(ptr);
  auto reg = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  for (const auto &s : asphalt_dem::styles()) {
    if (strcmp(s.style, "fix") == 0 && asphalt_dem::host_has_fix_style(lmp, s.name)) {
      LAMMPS_NS::utils::logmesg(lmp, "asphalt-dem plugin: this LAMMPS has its own fix {}; it is kept, "
                                     "and asphalt-dem's is fix {}\n", s.name, asphalt_dem::DAMPING_ALIAS);
      continue;
    }
    lammpsplugin_t p = s;
    p.handle = handle;
    (*reg)(&p, lmp);
  }
}
