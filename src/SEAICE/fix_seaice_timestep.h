/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(seaice/timestep,FixSeaiceTimestep);
// clang-format on
#else

#ifndef LMP_FIX_SEAICE_TIMESTEP_H
#define LMP_FIX_SEAICE_TIMESTEP_H

#include "fix.h"
#include "seaice_beam.h"
#include "seaice_stability.h"

namespace LAMMPS_NS {

// the critical timestep 2/omega_max of velocity Verlet for each mechanism present (beam
// bonds, contacts, buoyancy), at setup and every N steps, with a warning or an error when
// the timestep exceeds a safety fraction of it
class FixSeaiceTimestep : public Fix {
 public:
  FixSeaiceTimestep(class LAMMPS *, int, char **);
  ~FixSeaiceTimestep() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  enum Mechanism { NONE, BOND, FLOE_COULOMB, RIDGE, BUOYANCY, NMECH };

  // the highest omega^2 of a beam bond's element of stiffness bm and length len: axial (2x2),
  // bending in a plane (4x4: the two transverse displacements and end rotations of the
  // Timoshenko element, Eigen) and twist (2x2, 3d), against the masses ma, mb and moments of
  // inertia ia, ib
  static double beam_omega2(const SeaiceBeam::Beam &bm, double len, double ma, double mb, double ia,
                            double ib, bool dim3);

 private:
  double safety;     // warn or stop when dt > safety dt_crit
  int action;        // WARN, ERROR, QUIET
  double icoef;      // moment of inertia factor, I = icoef m r^2
  bool warned;       // a warning since the last check that passed
  bigint checked;    // step of the values
  double values[9];
  int nmax;         // length of nelem
  double *nelem;    // elements (intact bonds, contacts) of each local and ghost atom, >= 1

  enum { WARN, ERROR, QUIET };
  void check(bool report);
  class PairSeaiceContact *contacts(int mechanism);
  void count_elements();
};

}    // namespace LAMMPS_NS

#endif
#endif
