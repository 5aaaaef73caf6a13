/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(ridge,PairRidge);
// clang-format on
#else

#ifndef LMP_PAIR_RIDGE_H
#define LMP_PAIR_RIDGE_H

#include "pair.h"
#include "seaice_contact.h"
#include "seaice_pair_common.h"
#include "seaice_stability.h"

#include <string>

namespace LAMMPS_NS {

class PairRidge : public Pair, public Seaice::StableStepSource {
 public:
  PairRidge(class LAMMPS *);
  ~PairRidge() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // the stiffest current contact (fix seaice/timestep)
  Seaice::StepLimit stable_step(int groupbit, double icoef) override;

  // area of the intersection of two disks of radii ri, rj whose centres are d apart
  static double overlap_area(double ri, double rj, double d);

 private:
  std::string thickness_name;
  int ithickness;
  double rho_w, gravity;
  int persist, heat;
  double **youngs, **poisson, **friction, **toughness, **zeta_n, **zeta_t;
  double **ktfac, **dampn, **dampt;    // derived per type pair in init_one()
  double *maxrad;
  double dt;
  class FixNeighHistory *fix_history;
  Seaice::HeatTally heat_tally;    // per-atom heat before and after failure
  int nmax;
  double *hall;    // thickness of local and ghost atoms (forward comm at reneighboring)
  Seaice::SetupWarnings setup_warnings;

  void scan(int groupbit, double icoef, Seaice::StepLimit &limit, Seaice::StepLimit &overlap);
  void gather_counters();

  void allocate();
  void refresh_thickness();
  template <int EVFLAG> void eval();
  struct Pairwise;
  void interact(int, int, int, int, Seaice::ContactGeometry &, double *, bool, bool, Pairwise &);
};

}    // namespace LAMMPS_NS

#endif
#endif
