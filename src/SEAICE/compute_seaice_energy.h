/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(seaice/energy,ComputeSeaiceEnergy);
// clang-format on
#else

#ifndef LMP_COMPUTE_SEAICE_ENERGY_H
#define LMP_COMPUTE_SEAICE_ENERGY_H

#include "compute.h"

namespace LAMMPS_NS {

// the energy ledger of a SEAICE scene: kinetic (translational, rotational), elastic (bonds,
// contacts, the springs of plane walls), gravitational and buoyancy potential, and the energy
// dissipated so far by each mechanism; their sum less the work put in is conserved
class ComputeSeaiceEnergy : public Compute {
 public:
  enum {
    TOTAL,
    KE_TRANS,
    KE_ROT,
    BOND,
    CONTACT,
    GRAVITY,
    BUOYANCY,
    DRAG,
    FRICTION,
    CONTACT_DAMPING,
    RIDGE_INTACT,
    RIDGE_FAILED,
    BOND_DAMPING,
    BOND_BREAKING,
    RIDGE_RELEASED,
    WORK_IN,
    WALL_WORK,
    WALL_ELASTIC,
    WALL_DISSIPATED,
    RIDGE_REDISTRIBUTED,
    NVALUES
  };

  ComputeSeaiceEnergy(class LAMMPS *, int, char **);
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

 private:
  double icoef;    // moment of inertia / (m r^2)
  double values[NVALUES];
  class BondSeaiceBeam *bond;
  class FixSeaiceBeamState *state;
};

}    // namespace LAMMPS_NS

#endif
#endif
