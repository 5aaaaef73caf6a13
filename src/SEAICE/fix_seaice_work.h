/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(seaice/work,FixSeaiceWork);
// clang-format on
#else

#ifndef LMP_FIX_SEAICE_WORK_H
#define LMP_FIX_SEAICE_WORK_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

// the work done on a scene by atoms whose motion is prescribed (fix move, or a fix setforce
// defined after this one): the change of their kinetic energy less the work of the forces and
// torques the scene and the other styles put on them (taken at this fix's post_force), summed
// over the steps by the trapezoidal rule; compute seaice/energy counts it as the energy put in
class FixSeaiceWork : public Fix {
 public:
  FixSeaiceWork(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  double icoef;      // moment of inertia / (m r^2)
  double wsum;       // this rank's share of -integral sum(f.v + tau.omega) dt
  double power;      // this rank's sum(f.v + tau.omega) now
  double ke_base;    // the group's kinetic energy when the work was 0 (all ranks)
  bool started;
  std::vector<double> stored;    // f and torque of the group's local atoms at post_force()
  double kinetic() const;        // the group's kinetic energy (all ranks)
  double stored_power() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
