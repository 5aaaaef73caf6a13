/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The stable timestep of velocity Verlet, dt_crit = 2 / omega_max, per mechanism: what the
// package's styles report about their stiffest element (fix seaice/timestep gathers them; the
// styles also check their own, StepCheck).  Each source gives the largest omega^2 of its
// elements on this rank and the atoms that set it; reduce_max() takes the largest of all ranks.

#ifndef LMP_SEAICE_STABILITY_H
#define LMP_SEAICE_STABILITY_H

#include "lmptype.h"

#include <cmath>
#include <limits>
#include <string>

namespace LAMMPS_NS {
class LAMMPS;
namespace Seaice {

  struct StepLimit {
    double omega2 = 0.0;      // largest omega^2 (1/s^2); 0: nothing present
    tagint id[2] = {0, 0};    // the atoms that set it (id[1] = 0 for a one-atom element)
    void consider(double w2, tagint a, tagint b)
    {
      if (w2 > omega2) {
        omega2 = w2;
        id[0] = a;
        id[1] = b;
      }
    }
  };

  // the largest of all ranks, with its atoms, on every rank (collective)
  StepLimit reduce_max(LAMMPS *lmp, const StepLimit &local);

  // two particles i, j (local indices) of a contact style at the same position: an error
  // (error->one) naming them, the style and the step, instead of a NaN force
  void coincident_error(LAMMPS *lmp, const char *style, int i, int j);

  // a style whose running sum of what it computed is inf or NaN: finds the local atom (in
  // groupbit) with a non-finite position, velocity or force and stops (error->one) naming it,
  // the style and the step; returns if there is none on this rank (the cause is elsewhere)
  void check_finite(LAMMPS *lmp, const char *style, int groupbit = 1);

  // a number for a message (%.6g)
  std::string gnum(double x);

  // 2 / omega, infinite when there is no such element
  inline double critical_dt(double omega2)
  {
    return omega2 > 0.0 ? 2.0 / std::sqrt(omega2) : std::numeric_limits<double>::infinity();
  }

  // one contact of normal stiffness kn (tangent, N/m) and tangential stiffness kt (0 when
  // frictionless) between particles of masses mi, mj and moments of inertia icoef m r^2: the
  // normal mode kn (1/mi + 1/mj), the tangential one kt (1/mi + 1/mj + ri^2/Ii + rj^2/Ij)
  inline double contact_omega2(double kn, double kt, double mi, double mj, double icoef)
  {
    const double inv = 1.0 / mi + 1.0 / mj;
    return std::fmax(kn * inv, kt * inv * (1.0 + 1.0 / icoef));
  }

  // the package's moment of inertia factor: 1/2 for 2d disks (fix nve/sphere disc), 2/5 for
  // spheres
  inline double default_inertia(int dimension)
  {
    return dimension == 2 ? 0.5 : 0.4;
  }
  // the value of an 'inertia disc|sphere' keyword of style (0.5 or 0.4), else error->all
  double inertia_coef(LAMMPS *lmp, const std::string &style, const std::string &value);

  // the value of a style's 'simd yes|no|avx2' keyword (1, 0, 2), else error->all naming the
  // style (as "pair_style floe_coulomb") and the value; also for avx2 where this processor or
  // this build has no AVX2 kernels
  int simd_setting(LAMMPS *lmp, const std::string &style, const std::string &value);
  // the kernels a simd setting runs on this processor: 0 those for any processor, 1 AVX-512
  // (yes, where it has AVX-512), 2 AVX2 (yes without AVX-512, or avx2); said in the log by
  // rank 0, after the style's name (as "Pair floe_coulomb")
  int simd_kernels(LAMMPS *lmp, const std::string &style, int setting);

  // this rank's translational and rotational kinetic energy of the local atoms in groupbit
  // (energy units), with I = icoef m r^2
  void kinetic_energy(LAMMPS *lmp, int groupbit, double icoef, double &trans, double &rot);

  // Something that limits the timestep with one-atom elements (fix buoyancy/drag): the largest
  // omega^2 of its elements on this rank that touch an atom of groupbit
  class StableStepSource {
   public:
    virtual StepLimit stable_step(int groupbit, double icoef) = 0;

   protected:
    // never deleted through this interface; non-virtual so that the styles keep the exception
    // specification of their LAMMPS base class's destructor
    ~StableStepSource() = default;
  };

  // A style's own check of the timestep, on by default and cheap.  setup(): at each run's
  // setup, from the style's estimate of the stiffest element it can meet (this rank's limit;
  // collective), a warning on rank 0 (once per timestep value) when dt exceeds 2/omega; a
  // negative timestep is an error.  During the run, the style's guards call blown_up() with
  // what they saw, and guard_motion() stops the run when an atom moved further than half its
  // radius, or turned by more than half a radian, in one step: both name dt / dt_crit.
  class StepCheck {
   public:
    // style: "Bond seaice_beam"; element: "bond", "contact", "water-line spring"
    StepCheck(const char *style, const char *element) : style(style), element(element) {}
    void setup(LAMMPS *lmp, const StepLimit &limit);
    // this rank saw a blow-up (cause: "bond 3-4 is 2.5 times its length"): error->one
    void blown_up(LAMMPS *lmp, const std::string &cause) const;
    // the local atoms in groupbit: their displacement and turn in the last step (v dt, omega dt);
    // with axis >= 0 only the displacement along that axis (the heave of a water-line spring)
    void guard_motion(LAMMPS *lmp, int groupbit, int axis = -1) const;
    // what the checks of the package's styles present (and self's) say of the timestep: the
    // largest dt / dt_crit of the last setup, and a timestep to use ("" when none estimated)
    static std::string diagnosis(LAMMPS *lmp, const StepCheck *self);
    // the estimate of the last setup (inf: none) and the atoms that set it
    double dt_crit() const { return dtc; }

   private:
    std::string style, element;
    std::string atoms() const;
    double dtc = std::numeric_limits<double>::infinity();
    tagint id[2] = {0, 0};
    double warned_dt = -1.0;
  };

}    // namespace Seaice
}    // namespace LAMMPS_NS

#endif
