/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "seaice_thickness.h"

#include "atom.h"
#include "error.h"
#include "utils.h"

using namespace LAMMPS_NS;

std::string Seaice::thickness_name(LAMMPS *lmp, const std::string &style, const std::string &value)
{
  if (utils::strmatch(value, "^i_"))
    lmp->error->all(FLERR, style + " thickness " + value +
                               ": a thickness (m) is a floating-point per-atom vector: 'fix ID "
                               "all property/atom d_" +
                               value.substr(2) + "', named d_" + value.substr(2) + " here");
  return utils::strmatch(value, "^d_") ? value.substr(2) : value;
}

int Seaice::find_thickness(LAMMPS *lmp, const std::string &style, const std::string &name)
{
  int flag, cols;
  const int index = lmp->atom->find_custom(name.c_str(), flag, cols);
  if (index >= 0 && flag == 1 && cols == 0) return index;
  std::string what = "is not defined";
  if (index >= 0 && flag == 0) what = "is an integer vector i_" + name;
  if (index >= 0 && cols != 0) what = "is an array of " + std::to_string(cols) + " columns";
  lmp->error->all(FLERR, style + " requires a per-atom floe thickness d_" + name + " (m), which " +
                             what + ": define it with 'fix ID all property/atom d_" + name +
                             "' and set it");
  return -1;
}
