/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(seaice/beam/local,ComputeSeaiceBeamLocal);
// clang-format on
#else

#ifndef LMP_COMPUTE_SEAICE_BEAM_LOCAL_H
#define LMP_COMPUTE_SEAICE_BEAM_LOCAL_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

// one row per intact seaice_beam bond of the group (both atoms in it), on the rank that
// holds the bond: ids, type, lengths, strain, internal forces and the utilisation of the
// breaking criterion
class ComputeSeaiceBeamLocal : public Compute {
 public:
  ComputeSeaiceBeamLocal(class LAMMPS *, int, char **);
  ~ComputeSeaiceBeamLocal() override;
  void init() override;
  void compute_local() override;
  double memory_usage() override;

  enum { ID1, ID2, TYPE, L0, LENGTH, STRAIN, AXIAL, MOMENT, SHEAR, TWIST, UTIL };

 private:
  std::vector<int> which;
  int nmax;
  double *vlocal;
  double **alocal;
  class BondSeaiceBeam *beam;
  class FixSeaiceBeamState *state;
};

}    // namespace LAMMPS_NS

#endif
#endif
