/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(buoyancy/drag,FixBuoyancyDrag);
// clang-format on
#else

#ifndef LMP_FIX_BUOYANCY_DRAG_H
#define LMP_FIX_BUOYANCY_DRAG_H

#include "fix.h"
#include "seaice_stability.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace Seaice {
  class GridFlow;
}

class FixBuoyancyDrag : public Fix, public Seaice::StableStepSource {
 public:
  FixBuoyancyDrag(class LAMMPS *, int, char **);
  ~FixBuoyancyDrag() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  void final_integrate() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  // the stiffest water-line spring rho_w g chord of the particles of groupbit (side view; the
  // drag is implicit and sets no limit)
  Seaice::StepLimit stable_step(int groupbit, double icoef) override;
  bool has_buoyancy() const { return mode == SIDE; }
  // its own check of the timestep (at setup) and guard (during the run)
  const Seaice::StepCheck &timestep_check() const { return step_check; }

  // submerged part of a disk (per unit length) or a sphere of radius r whose lowest point lies
  // d below the water line: volume and hydrostatic potential energy / (rho_w g)
  static double submerged_volume(int dim, double r, double d);
  static double submerged_potential(int dim, double r, double d);

 private:
  enum Mode { SIDE, PLAN, BOTH };
  enum Style { CONSTANT, EQUAL, ATOM };

  // a velocity field (water current or wind) given per component as a number or a variable
  struct Flow {
    int style[3] = {CONSTANT, CONSTANT, CONSTANT};
    double value[3] = {0.0, 0.0, 0.0};
    std::string name[3];
    int ivar[3] = {-1, -1, -1};
    double *peratom[3] = {nullptr, nullptr, nullptr};
    bool varying = false;                // any component from a variable
    bool zero = true;                    // all components constant zero
    std::vector<std::string> netcdf;     // keyword netcdf: the file, then the variables
    Seaice::GridFlow *grid = nullptr;    // ... read from it (per atom)
  };

  int mode, dim, vert;
  bool integrate;    // plan view: move the floes itself, the drag in the final half kick
  double sea_level, rho_w, rho_a, gravity;
  double cd, clin, crot;                                        // side view
  double co_form, co_skin, ca_form, ca_skin, draft_fraction;    // plan view
  std::string thickness_name;
  int thickness_index;
  Flow current, wind;
  double grid_time_offset, grid_lon0, grid_lat0;    // keywords time_offset, origin
  bool grid_origin;
  int nmax;
  Seaice::StepCheck step_check;    // against the stiffest water-line spring

  double ediss;         // energy taken out of the particles by drag on this rank (J)
  double epending;      // work of the last drag force on the coming initial half kick
  double fsum[4];       // buoyancy (vertical) and drag (x,y,z) forces on this rank, this step
  double vec_all[5];    // reduced global vector
  bigint vec_step;

  int parse_flow(Flow &, int, int, char **);
  void make_grid(Flow &, const char *);
  void init_flow(Flow &, const char *);
  void eval_flow(Flow &, const char *);
  double flow_at(const Flow &, int, int) const;
  void finish_tally(double, double);
  void check_finite();
  // the water-line spring of a particle of radius r whose centre is u above the sea level
  double spring(double r, double u) const;
  void side_view();
  void plan_view(bool kick);
};

}    // namespace LAMMPS_NS

#endif
#endif
