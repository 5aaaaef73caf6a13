/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: test scenes shared by more than one test file.
------------------------------------------------------------------------- */

#ifndef SEAICE_TEST_FIELDS_H
#define SEAICE_TEST_FIELDS_H

#include "seaice_test.h"

#include <string>

namespace SeaiceTest {

// a plan-view field for pair ridge: 200 floes of varying size (9.0-10.2 m) and thickness
// (0.6-1.0 m) on a 20 x 10 lattice of 9.5 m, with masses 916 pi r^2 h, moving at up to 0.5 m/s
// so that they squeeze together (many contacts fail, some stay intact); the pair style and
// the run are the caller's
inline std::string squeezed_floes()
{
  std::string d = "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
                  "comm_modify vel yes\nneighbor 2.0 bin\n"
                  "region box block 0 190 0 95 -0.5 0.5\ncreate_box 1 box\n"
                  "fix th all property/atom d_thickness\n";
  for (int i = 0; i < 20; i++)
    for (int j = 0; j < 10; j++)
      d += "create_atoms 1 single " + num(9.5 * (i + 0.5)) + " " + num(9.5 * (j + 0.5)) + " 0\n";
  return d + "variable dd atom 9.6+0.6*sin(7.3*id)\nset group all diameter v_dd\n"
             "variable h atom 0.6+0.4*(0.5+0.5*sin(3.3*id))\nset group all d_thickness v_h\n"
             "variable m atom 916*PI*(0.5*v_dd)^2*v_h\nset group all mass v_m\n"
             "variable vx atom 0.5*sin(3.1*id)\nvariable vy atom 0.5*cos(2.3*id)\n"
             "velocity all set v_vx v_vy 0\n";
}

}    // namespace SeaiceTest

#endif
