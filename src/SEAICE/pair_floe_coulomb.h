/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(floe_coulomb,PairFloeCoulomb);
// clang-format on
#else

#ifndef LMP_PAIR_FLOE_COULOMB_H
#define LMP_PAIR_FLOE_COULOMB_H

#include "pair.h"
#include "seaice_contact.h"
#include "seaice_pair_common.h"
#include "seaice_stability.h"

#include <vector>

namespace LAMMPS_NS {

class PairFloeCoulomb : public Pair, public Seaice::StableStepSource {
 public:
  PairFloeCoulomb(class LAMMPS *);
  ~PairFloeCoulomb() override;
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
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // the stiffest current contact (fix seaice/timestep)
  Seaice::StepLimit stable_step(int groupbit, double icoef) override;

 private:
  double width;       // out-of-plane length of a 2d disk (m)
  int heat;           // tally per-atom dissipated energy
  int dissipation;    // tally the dissipated energy at all
  int hertz;          // 3d Hertz-Mindlin instead of the linear contact
  double **youngs, **poisson, **friction, **zeta_n, **zeta_t;
  // the law of a type pair as the kernel reads it (init_one()): k_n, k_t and dashpot factors
  struct TypeLaw {
    double kfac, ktfac, dampn, dampt, mu;
  };
  std::vector<TypeLaw> laws;        // [itype * ntp1 + jtype]
  int ntp1;                         // ntypes + 1
  bool any_damped, any_friction;    // features of the scene's type pairs (init_one())
  double *maxrad;                              // largest radius per type (cutoff)
  double dt;
  int freeze_group_bit;
  class FixNeighHistory *fix_history;
  Seaice::HeatTally heat_tally;     // per-atom friction and damping heat
  std::vector<int> bonded_first;    // offset of atom i's neighbors in bonded
  std::vector<char> bonded;         // 1 for a neighbor pair joined by a bond
  bigint bonds_broken_seen;         // beam bonds broken when they were last flagged
  Seaice::SetupWarnings setup_warnings;

  // the stiffest contact and the largest overlap / smaller radius of this rank
  void scan(int groupbit, double icoef, Seaice::StepLimit &limit, Seaice::StepLimit &overlap);

  void allocate();
  void mark_bonded();
  void mix(int, int);
  // the kernel, specialised for the features a scene uses (chosen in compute())
  template <int DIM, int HERTZ, int DAMP, int FRIC, int TALLY> void eval();
  using Eval = void (PairFloeCoulomb::*)();
  template <int DIM, int HERTZ> static Eval kernel(int damp, int fric, int tally);
  const TypeLaw &type_law(int itype, int jtype) const
  {
    return laws[itype * ntp1 + jtype];
  }
  template <int DIM, int HERTZ, int DAMP>
  static void law(const TypeLaw &, double, double, double, double, Seaice::ContactLaw &);
  template <int DIM> void law(int, int, double, double, double, double, Seaice::ContactLaw &) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
