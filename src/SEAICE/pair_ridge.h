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

#include "seaice_contact.h"
#include "seaice_contact_pair.h"

#include <algorithm>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairRidge : public PairSeaiceContact {
 public:
  PairRidge(class LAMMPS *);
  ~PairRidge() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // area of the intersection of two disks of radii ri, rj whose centres are d apart
  static double overlap_area(double ri, double rj, double d);

 private:
  std::string thickness_name;
  int ithickness;
  double rho_w, gravity;
  int persist;
  double **toughness;
  int nmax;
  double *hall;    // thickness of local and ghost atoms (forward comm at reneighboring)

  // redistribute yes: the overlap area a failed pair gains each step leaves the thinner floe's
  // area for its thickness (each floe keeps its volume and mass)
  int redistribute;
  double *gained;         // area each local and ghost floe gives up this step (m^2)
  double *rold, *hold;    // the radii and thicknesses before the step's change
  bool reverse_area;      // reverse comm carries gained, not the heat tally
  std::vector<class FixSeaiceWall *> walls;
  void redistribute_areas();
  double released_energy();

  void scan(const std::function<void(const Touch &)> &visit) override;
  double size_of(int i) const override { return hall[i]; }
  bool new_contact(const Stand &, const Stand &, double &, double &) const override;

  // the stiffness of a contact of law l between floes of thicknesses hi, hj: k_n = E h_min
  // (E A / R with A = R h_min, Granular.jl), k_t = k_n k_t/k_n
  static void law(const TypeLaw &l, double hi, double hj, double &kn, double &kt)
  {
    kn = l.kfac * std::min(hi, hj);
    kt = kn * l.ktfac;
  }
  void refresh_thickness();
  template <int EVFLAG> void eval();
  struct Pairwise;
  void interact(int, int, const TypeLaw &, Seaice::ContactGeometry &, double *, bool, bool,
                Pairwise &);
};

}    // namespace LAMMPS_NS

#endif
#endif
