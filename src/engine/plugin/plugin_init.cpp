/* Entry point called by LAMMPS's `plugin load`: registers pair hertz/mindlin/2d and
 * its companion fix hm2d/history. */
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

static void *create_fix(void *lmp, int argc, char **argv)
{
  return new FixHM2DHistory(static_cast<LAMMPS *>(lmp), argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  hm2d_plugin_t plugin;
  plugin.version = HM2D_LAMMPS_VERSION;
  plugin.style = "pair";
  plugin.name = hm2d::names::PAIR_STYLE;
  plugin.info = "Hertz-Mindlin frictional disks, models A and B (Lemaitre et al. PRB 103, 054110)";
  plugin.author = "stress-correlations study";
  plugin.creator.v1 = &create_pair;
  plugin.handle = handle;
  auto register_plugin = reinterpret_cast<hm2d_regfunc>(regfunc);
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = hm2d::names::HISTORY_FIX_STYLE;
  plugin.info = "keeps the hertz/mindlin/2d contact history in per-atom arrays across exchanges";
  plugin.creator.v2 = &create_fix;
  (*register_plugin)(&plugin, lmp);
}
