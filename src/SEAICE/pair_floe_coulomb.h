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

#include "seaice_contact.h"
#include "seaice_contact_pair.h"

#include <vector>

namespace LAMMPS_NS {

class PairFloeCoulomb : public PairSeaiceContact {
 public:
  PairFloeCoulomb(class LAMMPS *);
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  double memory_usage() override;

 private:
  double width;                     // out-of-plane length of a 2d disk (m)
  int dissipation;                  // tally the dissipated energy at all
  int hertz;                        // 3d Hertz-Mindlin instead of the linear contact
  bool any_damped, any_friction;    // features of the scene's type pairs (init_one())
  int simd;                         // the simd keyword: 0 no, 1 yes, 2 avx2
  int kernels;                      // the kernels it runs here (Seaice::simd_kernels, at init)
  int freeze_group_bit;
  // the neighbor list as flat arrays of pairs p (flatten_pairs())
  std::vector<int> pair_i, pair_j;    // the two atoms
  std::vector<int> pair_first;        // per local atom i: p of its first neighbor
  std::vector<int> pair_state;        // bit 0: touching (the history fix's flag, mirrored),
                                      // bit 1: joined by a bond
  bool pairs_made;                    // the arrays exist (flatten_pairs() remakes them)
  std::vector<double> packed;         // the atoms as {x, y, z, r} (the vector kernels)
  bigint bonds_broken_seen;           // beam bonds broken when they were last flagged

  void scan(const std::function<void(const Touch &)> &visit) override;
  double size_of(int i) const override;
  bool new_contact(const Stand &, const Stand &, double &, double &) const override;
  void flatten_pairs();
  void mark_bonded();

  // the kernel, specialised for the features a scene uses (chosen in compute()), for any
  // processor (VEC 0), for AVX-512 (1) and for AVX2 (2)
  template <int VEC, int DIM, int HERTZ, int DAMP, int FRIC, int TALLY> void eval();
  template <int DIM, int HERTZ, int DAMP, int FRIC, int TALLY> void eval_generic();
#ifdef SEAICE_AVX512
  template <int DIM, int HERTZ, int DAMP, int FRIC, int TALLY> void eval_avx512();
  template <int DIM, int HERTZ, int DAMP, int FRIC, int TALLY> void eval_avx2();
#endif
  using Eval = void (PairFloeCoulomb::*)();
  template <int DIM, int HERTZ> static Eval kernel(int damp, int fric, int tally, int kernels);
  template <int DIM, int HERTZ, int DAMP>
  static void law(const TypeLaw &, double, double, double, double, Seaice::ContactLaw &);
  template <int DIM> void law(int, int, double, double, double, double, Seaice::ContactLaw &) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
