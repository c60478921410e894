/* Entry point called by LAMMPS's `plugin load`: registers hertz/mindlin/2d. */
#include "lammps.h"
#include "lammpsplugin_abi.h"
#include "pair_hertz_mindlin_2d.h"

#ifndef HM2D_LAMMPS_VERSION
#error "HM2D_LAMMPS_VERSION must name the LAMMPS version string the plugin is built for"
#endif

using namespace LAMMPS_NS;

static void *create_pair(void *lmp)
{
  return new PairHertzMindlin2D(static_cast<LAMMPS *>(lmp));
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  hm2d_plugin_t plugin;
  plugin.version = HM2D_LAMMPS_VERSION;
  plugin.style = "pair";
  plugin.name = "hertz/mindlin/2d";
  plugin.info = "Hertz-Mindlin frictional disks, models A and B (Lemaitre et al. PRB 103, 054110)";
  plugin.author = "stress-correlations study";
  plugin.creator.v1 = &create_pair;
  plugin.handle = handle;
  (*reinterpret_cast<hm2d_regfunc>(regfunc))(&plugin, lmp);
}
