/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(seaice/ridge,ComputeSeaiceRidge);
// clang-format on
#else

#ifndef LMP_COMPUTE_SEAICE_RIDGE_H
#define LMP_COMPUTE_SEAICE_RIDGE_H

#include "compute.h"

namespace LAMMPS_NS {

// a side-view ridge: sail height, keel depth, and the blocks (pieces of the group connected
// through intact bonds)
class ComputeSeaiceRidge : public Compute {
 public:
  ComputeSeaiceRidge(class LAMMPS *, int, char **);
  ~ComputeSeaiceRidge() override;
  void init() override {}
  void compute_vector() override;
  void compute_array() override;

 private:
  double level;    // sea level (m)
  int vert;        // vertical axis: 1 (y) or 2 (z)
  int nstrip;      // strips along y (3d), 0: none
  double values[9];
  double **strip;    // per strip: centre y, sail height, keel depth
  void heights();
  void blocks(double *);
};

}    // namespace LAMMPS_NS

#endif
#endif
