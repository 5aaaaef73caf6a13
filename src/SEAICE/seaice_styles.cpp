/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "seaice_styles.h"

#include "force.h"
#include "input.h"
#include "modify.h"

using namespace LAMMPS_NS;

const char Seaice::version[] = "0.1";

namespace {
template <class T> Pair *make_pair(LAMMPS *lmp)
{
  return new T(lmp);
}
template <class T> Bond *make_bond(LAMMPS *lmp)
{
  return new T(lmp);
}
template <class T> Fix *make_fix(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T> Compute *make_compute(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T> Command *make_command(LAMMPS *lmp)
{
  return new T(lmp);
}
template <class T> void add_pair(LAMMPS *lmp, const char *name)
{
  (*lmp->force->pair_map)[name] = &make_pair<T>;
}
template <class T> void add_bond(LAMMPS *lmp, const char *name)
{
  (*lmp->force->bond_map)[name] = &make_bond<T>;
}
template <class T> void add_fix(LAMMPS *lmp, const char *name)
{
  (*lmp->modify->fix_map)[name] = &make_fix<T>;
}
template <class T> void add_compute(LAMMPS *lmp, const char *name)
{
  (*lmp->modify->compute_map)[name] = &make_compute<T>;
}
template <class T> void add_command(LAMMPS *lmp, const char *name)
{
  (*lmp->input->command_map)[name] = &make_command<T>;
}
}    // namespace

void Seaice::register_styles(LAMMPS *lmp)
{
#define SEAICE_REGISTER(kind, name, cls, info) add_##kind<cls>(lmp, name);
  SEAICE_STYLES(SEAICE_REGISTER)
#undef SEAICE_REGISTER
}
