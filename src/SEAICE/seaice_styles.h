/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The one table of the package's styles.  Both ways of loading them use it: the launcher
// lmp_seaice registers them into a LAMMPS instance's style maps (register_styles), and
// seaiceplugin.so hands them to 'plugin load'.  A traditional in-tree build finds the styles
// through their FixStyle/PairStyle/BondStyle macros instead.
//
// SEAICE_STYLES(X) calls X(kind, name, class, description) once per style, kind one of
// pair, bond, fix, compute, command.

#ifndef LMP_SEAICE_STYLES_H
#define LMP_SEAICE_STYLES_H

#include "bond_seaice_beam.h"
#include "compute_seaice_beam_local.h"
#include "compute_seaice_buckling.h"
#include "compute_seaice_energy.h"
#include "compute_seaice_ridge.h"
#include "fix_buoyancy_drag.h"
#include "fix_seaice_beam_state.h"
#include "fix_seaice_timestep.h"
#include "fix_seaice_wall.h"
#include "fix_seaice_work.h"
#include "pair_floe_coulomb.h"
#include "pair_ridge.h"
#include "seaice_state.h"

#define SEAICE_STYLES(X)                                                                           \
  X(bond, "seaice_beam", BondSeaiceBeam,                                                           \
    "beam bonds between ice particles: stretch, shear, bending, twist; breaking")                  \
  X(fix, "buoyancy/drag", FixBuoyancyDrag,                                                         \
    "buoyancy of the submerged volume and water/air drag on ice floes")                            \
  X(pair, "floe_coulomb", PairFloeCoulomb,                                                         \
    "elastic contacts with Coulomb friction between unbonded ice particles")                       \
  X(pair, "ridge", PairRidge,                                                                      \
    "fracture-toughness ridging of plan-view floes: elastic, then Coulomb sliding")                \
  X(fix, "SEAICE_BEAM_STATE", FixSeaiceBeamState,                                                  \
    "internal: particle orientations and bond references of seaice_beam")                          \
  X(compute, "seaice/beam/local", ComputeSeaiceBeamLocal,                                          \
    "per-bond loads of seaice_beam bonds and their utilisation of the breaking criterion")         \
  X(compute, "seaice/ridge", ComputeSeaiceRidge,                                                   \
    "ridge sail height, keel depth and the blocks (bonded pieces) of a side-view scene")           \
  X(compute, "seaice/buckling", ComputeSeaiceBuckling,                                             \
    "dominant wavelength and amplitude of the deflection of a floating sheet (FFTW)")              \
  X(fix, "seaice/timestep", FixSeaiceTimestep,                                                     \
    "critical timestep of bonds, contacts and buoyancy; warns or stops above a safety fraction")   \
  X(compute, "seaice/energy", ComputeSeaiceEnergy,                                                 \
    "energy ledger: kinetic, elastic, potential and dissipated energy per mechanism")              \
  X(fix, "seaice/work", FixSeaiceWork,                                                             \
    "work done on the scene by atoms whose motion is prescribed (fix move), for the ledger")       \
  X(fix, "seaice/wall", FixSeaiceWall,                                                             \
    "moving plane wall for plan-view floe fields: elastic, frictionless or with Coulomb friction") \
  X(command, "seaice_state", SeaiceState,                                                          \
    "write or read the seaice_beam state that data files lack (orientations, bond references)")

namespace LAMMPS_NS {
class LAMMPS;
namespace Seaice {

  // put every SEAICE style into lmp's pair, bond, fix, compute and command maps (as 'plugin load'
  // does)
  void register_styles(LAMMPS *lmp);

  // the package version, for the launcher's banner and the plugin's records
  extern const char version[];

}    // namespace Seaice
}    // namespace LAMMPS_NS

#endif
