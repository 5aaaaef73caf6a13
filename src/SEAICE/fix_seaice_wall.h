/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(seaice/wall,FixSeaiceWall);
// clang-format on
#else

#ifndef LMP_FIX_SEAICE_WALL_H
#define LMP_FIX_SEAICE_WALL_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

// a plane wall x = const or y = const that closes one side of a plan-view floe field and
// moves at constant velocity: elastic normal spring k_n = E h_i per floe (Granular.jl's
// frictionless linear wall), an optional dashpot, optional Coulomb friction regularised by a
// tangential dashpot (to drive shear); or pushed by a constant force instead of moving at a
// constant velocity (Granular.jl's normal-stress wall), or moved by a servo to hold a normal
// force; optionally carrying a group of floes glued to it (a rough wall)
class FixSeaiceWall : public Fix {
 public:
  FixSeaiceWall(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // the energy k_n delta^2 / 2 of the spring of local floe i against the wall at this step's
  // position, were its radius r and its thickness h (0 for a floe not in the group)
  double spring_energy(int i, double r, double h) const;

 private:
  static constexpr int RESTART_VALUES = 6;    // the wall's state in a restart file
  int axis;                                   // 0: x, 1: y
  double side;               // +1: the wall closes the low side (pushes towards +axis), -1: high
  double pos;                // the wall's position now (m)
  bigint pos_step;           // the step pos belongs to
  double vnormal, vslide;    // the wall's velocity along its axis and along the other (m/s)
  double youngs, zeta, mu;
  double push, wall_mass;      // force keyword: the wall pushed towards the field (N), its mass
  double servo, gain, vmax;    // servo keyword: the normal force the wall's motion holds (N),
                               // the fraction of the error it corrects per step, its top speed
  double vservo;    // the servo's integral: its velocity inwards without this step's error (m/s)
  int carry, carrybit;    // the group of floes glued to the wall (-1: none)
  std::string thickness_name;
  int ithickness;
  double local[6];        // this rank's: normal force on the wall, tangential force, contacts, the
                          // energy in its springs, the power its dashpot and friction take out,
                          // the stiffness of its contacts (N, N, -, J, W, N/m)
  double force_old[2];    // this rank's force on the floes along the axis and the wall (N)
  double work;            // the wall's work on the ice so far, trapezoidal (J)
  double dissipated;      // this rank's energy taken out by the dashpot and friction (J)
  double all[6];
  bigint all_step;
  void advance();
  void reduce();
};

}    // namespace LAMMPS_NS

#endif
#endif
