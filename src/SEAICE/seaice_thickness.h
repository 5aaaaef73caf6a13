/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The per-atom floe thickness of the plan-view styles (pair ridge, fix buoyancy/drag plan): a
// floating-point custom vector d_<name> of a fix property/atom.

#ifndef LMP_SEAICE_THICKNESS_H
#define LMP_SEAICE_THICKNESS_H

#include <string>

namespace LAMMPS_NS {
class LAMMPS;

namespace Seaice {

  // the name of a 'thickness' keyword's value, without its d_ prefix; an i_ vector is an error
  std::string thickness_name(LAMMPS *lmp, const std::string &style, const std::string &value);

  // the index of d_<name> in atom->dvector, or an error that says how to define it
  int find_thickness(LAMMPS *lmp, const std::string &style, const std::string &name);

}    // namespace Seaice
}    // namespace LAMMPS_NS

#endif
