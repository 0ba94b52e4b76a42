/* asphalt-dem: entry point of the plugin build, for a LAMMPS with the PLUGIN package:
     plugin load /path/to/asphaltdemplugin.so                                        */

#include "asphalt_styles.h"

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  for (const auto &s : asphalt_dem::styles()) {
    lammpsplugin_t p = s;
    p.handle = handle;
    (*reg)(&p, lmp);
  }
}
