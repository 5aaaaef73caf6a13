/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   seaiceplugin.so: every style of the package's table for 'plugin load'
   in a LAMMPS built with the PLUGIN package.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "seaice_styles.h"

using namespace LAMMPS_NS;

namespace {
template <class T> void *plugin_pair(void *lmp)
{
  return new T((LAMMPS *)lmp);
}
template <class T> void *plugin_bond(void *lmp)
{
  return new T((LAMMPS *)lmp);
}
template <class T> void *plugin_fix(void *lmp, int narg, char **arg)
{
  return new T((LAMMPS *)lmp, narg, arg);
}
template <class T> void *plugin_compute(void *lmp, int narg, char **arg)
{
  return new T((LAMMPS *)lmp, narg, arg);
}
template <class T> void *plugin_command(void *lmp)
{
  return new T((LAMMPS *)lmp);
}
// pair and bond styles and commands take the one-argument factory, fixes and computes the
// three-argument one
template <class T> void set_pair(lammpsplugin_t &p)
{
  p.creator.v1 = (lammpsplugin_factory1 *)&plugin_pair<T>;
}
template <class T> void set_bond(lammpsplugin_t &p)
{
  p.creator.v1 = (lammpsplugin_factory1 *)&plugin_bond<T>;
}
template <class T> void set_command(lammpsplugin_t &p)
{
  p.creator.v1 = (lammpsplugin_factory1 *)&plugin_command<T>;
}
template <class T> void set_fix(lammpsplugin_t &p)
{
  p.creator.v2 = (lammpsplugin_factory2 *)&plugin_fix<T>;
}
template <class T> void set_compute(lammpsplugin_t &p)
{
  p.creator.v2 = (lammpsplugin_factory2 *)&plugin_compute<T>;
}
}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc)regfunc;
  lammpsplugin_t plugin;
#define SEAICE_PLUGIN(kind, stylename, cls, description)                                           \
  plugin.version = LAMMPS_VERSION;                                                                 \
  plugin.style = #kind;                                                                            \
  plugin.name = stylename;                                                                         \
  plugin.info = "SEAICE: " description;                                                            \
  plugin.author = "SEAICE developers";                                                             \
  plugin.handle = handle;                                                                          \
  set_##kind<cls>(plugin);                                                                         \
  (*reg)(&plugin, lmp);
  SEAICE_STYLES(SEAICE_PLUGIN)
#undef SEAICE_PLUGIN
}
