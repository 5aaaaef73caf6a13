/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(seaice_beam,BondSeaiceBeam);
// clang-format on
#else

#ifndef LMP_BOND_SEAICE_BEAM_H
#define LMP_BOND_SEAICE_BEAM_H

#include "bond.h"
#include "seaice_beam.h"
#include "seaice_stability.h"

#include <vector>

namespace LAMMPS_NS {

class BondSeaiceBeam : public Bond {
 public:
  BondSeaiceBeam(class LAMMPS *);
  ~BondSeaiceBeam() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) override;

  // the elastic loads (no dampers, as single()) of bond slot m of local atom i and its
  // utilisation; false if the bond has no reference yet or its partner is not present here
  bool loads(int i, int m, SeaiceBeam::Beam &bm, double &util);
  // utilisation of the breaking criterion of a bond of this type: 1 at failure, 0 for never
  double utilisation(int type, const SeaiceBeam::Beam &bm) const;
  // compute seaice/energy: tally, every step of the coming run, the work of the dampers and
  // the elastic energy of the bonds that break (into the state fix's edamp and ebreak)
  void tally_energy() { ledger = true; }
  // fix seaice/timestep: the intact bonds of a local atom as counted at the last force
  // evaluation (0 when not counted yet), and the stiffest bond element with an end in
  // groupbit, the masses and inertias (icoef m r^2) divided by share (local and ghost atoms)
  double bonds_at(int i) const;
  Seaice::StepLimit stable_step(int groupbit, double icoef, const double *share);
  const Seaice::StepCheck &timestep_check() const { return step_check; }

 private:
  // per-bond constants of the bonds in the neighbor bond list, made when the list is built
  // (a run's setup, each neighbor list build) and streamed through by compute()
  struct Item {
    int owner, partner;            // as in the bond list (for a check)
    int a, b;                      // the ends, a = the lower tag
    double l0, ka, c1, c2, ktw;    // L0, EA/L, kb (4+phi), kb (2-phi), GJ/L
    double cax, cbx, ctx;          // dampers 2 zeta sqrt(m k): axial, bending, twist
    double area, inva, ic, cj;     // A, 1/A, I/c, c/J (for the breaking pre-check)
  };
  std::vector<Item> items;
  struct Key {
    tagint owner, partner;
    int type;
  };
  std::vector<Key> keys;         // the bond of each item (to keep its constants at a list build)
  std::vector<double> dirs;      // t_a (s_a), t_b (s_b) of each item in the body frames
  std::vector<double> chords;    // L and 1/L of each item, this step
  int **items_list;              // the bond list they were made for
  int items_n;
  bigint items_lastcall, items_ncalls;
  bool any_damped, any_breaking;
  bool ledger;                                 // tally_energy() was asked for this run
  std::vector<double> smin_half, tauc_half;    // per type: pre-check thresholds

  double width;    // out-of-plane width of a 2d bond (m)
  int window;      // store/local: steps per output window of broken bonds
  int simd;        // the simd keyword: 0 no, 1 yes, 2 avx2 (Seaice::simd_setting)
  int kernels;     // the loops it runs here (Seaice::simd_kernels, at init)
  double *youngs, *poisson, *lambda, *zeta, *sigma_t, *tau_c, *sigma_c;
  int *mode;
  double *maxlength;
  class FixSeaiceBeamState *state;
  bool state_before_restart_data;    // made by read_restart, before the file's fix data
  double comm_cutoff;                // the ghost cutoff (init)
  bool stretch_warned;               // a bond grew longer than it in this run
  Seaice::StepCheck step_check;      // the timestep against the stiffest bond, the guards

  void allocate();
  void attach_state();
  void check_stretch();
  void check_setup();
  void make_reference(int, int, double *);
  void section(int, int, int, double, SeaiceBeam::Beam &) const;
  void constants(int, int, int, double, bool, Item &, SeaiceBeam::Beam &);
  void make_item(int, Item &, double *);
  void make_items();
  // the bond list loop, specialised for the features a scene uses (chosen in compute()), for
  // any processor, for AVX-512 and for AVX2 (the same operations: the same bits)
  template <int DIM, int DAMP, int BREAK, int EVFLAG> void eval_generic(std::vector<int> &);
  template <int DIM, int DAMP, int BREAK, int EVFLAG> void eval_avx512(std::vector<int> &);
  template <int DIM, int DAMP, int BREAK, int EVFLAG> void eval_avx2(std::vector<int> &);
  using Eval = void (BondSeaiceBeam::*)(std::vector<int> &);
  template <int DIM> static Eval kernel(int damp, int brk, int ev, int kernels);
  template <class V, int DIM, int DAMP, int BREAK, int EVFLAG> void eval_lanes(std::vector<int> &);
  template <class V, int DAMP, int BREAK, int EVFLAG, class F>
  void beam_lanes(const int *, F &, V &, V &);
  void beam(int, int, int, const double *, bool, SeaiceBeam::Beam &);
  bool breaks(int, const SeaiceBeam::Beam &) const;
  double utilisation(int, const SeaiceBeam::Beam &, bool) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
