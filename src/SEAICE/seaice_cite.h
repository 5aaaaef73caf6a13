/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifndef LMP_SEAICE_CITE_H
#define LMP_SEAICE_CITE_H

#include "citeme.h"
#include "domain.h"
#include "error.h"
#include "lammps.h"
#include "update.h"

#include <cstring>
#include <string>

namespace LAMMPS_NS {
namespace Seaice {

  // every SEAICE style reminds the user of the model's paper (LAMMPS prints it once)
  inline void cite(LAMMPS *lmp)
  {
    static const char text[] =
        "SEAICE package (floe-floe interactions and pressure ridging):\n\n"
        "@Article{Damsgaard_SeaIce_Ridging,\n"
        " author = {A. Damsgaard and O. Sergienko and A. Adcroft},\n"
        " title = {The effects of ice floe-floe interactions on pressure ridging in sea ice},\n"
        " journal = {Journal of Advances in Modeling Earth Systems},\n"
        " note = {model code: doi:10.5281/zenodo.3471354}\n"
        "}\n\n";
    if (lmp->citeme) lmp->citeme->add(text);
  }

  // styles with SI built in (defaults of rho_w, g, the drag laws' constants) need units si:
  // in other units a deck runs on with wrong values (and loses atoms)
  inline void require_si(LAMMPS *lmp, const char *style)
  {
    if (strcmp(lmp->update->unit_style, "si") != 0)
      lmp->error->all(FLERR, std::string(style) +
                                 " requires 'units si' (its coefficients are "
                                 "SI), not units " +
                                 lmp->update->unit_style);
  }

  // the 'vertical y|z' keyword of the side-view computes: the axis (1 or 2); z needs 3d
  inline int vertical_axis(LAMMPS *lmp, const std::string &style, const std::string &val)
  {
    if (val != "y" && val != "z")
      lmp->error->all(FLERR, "Illegal " + style + " vertical '" + val + "': must be y or z");
    if (val == "z" && lmp->domain->dimension == 2)
      lmp->error->all(FLERR, "Illegal " + style + " vertical z: a 2d run is vertical in y");
    return val == "y" ? 1 : 2;
  }

}    // namespace Seaice
}    // namespace LAMMPS_NS

#endif
