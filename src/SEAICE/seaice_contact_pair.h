/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// What the package's contact pair styles (floe_coulomb, ridge) share on the LAMMPS side: their
// base class PairSeaiceContact (the Pair interface they both declare, their constructor flags,
// coefficients, restart and data files, history fix, heat tally, cutoff and timestep check),
// and the helpers it is made of.

#ifndef LMP_SEAICE_CONTACT_PAIR_H
#define LMP_SEAICE_CONTACT_PAIR_H

#include "pair.h"
#include "seaice_stability.h"

#include <cstdio>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class FixNeighHistory;
class LAMMPS;
class NeighList;

namespace Seaice {

  // Energy dissipated per atom in two columns: custom vectors d_<name0>, d_<name1> of a fix
  // property/atom (made with fix ID fix_id unless the deck made them), which migrate with the
  // atoms and go to restart files.  Each step: begin(), add() per contact, finish().
  class HeatTally {
   public:
    HeatTally(const char *fix_id, const char *name0, const char *name1);
    ~HeatTally();
    void attach(LAMMPS *lmp, const char *style);
    void begin(LAMMPS *lmp);
    void add(int i, int j, int column, double q)
    {
      buf[i][column] += 0.5 * q;
      buf[j][column] += 0.5 * q;
    }
    int pack_reverse(int n, int first, double *out) const;
    void unpack_reverse(int n, int *list, const double *in);
    void finish(LAMMPS *lmp, Pair *pair);    // ghost shares to their owners, then onto the vectors
    double memory_usage() const { return 2.0 * nmax * sizeof(double); }

   private:
    std::string id, names[2];
    int index[2], nmax;
    double **buf;
    LAMMPS *owner;
  };

  // the contact history fix "<id>" (nvalues per contact): its placeholder "<id>_DUMMY" is made
  // by the pair style's constructor (so that the fix keeps that place in the list of fixes),
  // replaced in the first init_style(), and whichever exists is deleted with the pair style; a
  // fix of the deck's with that ID is an error naming the style
  void reserve_history_fix(LAMMPS *lmp, const std::string &id);
  FixNeighHistory *make_history_fix(LAMMPS *lmp, Pair *pair, const char *style,
                                    const std::string &id, int nvalues);
  void delete_history_fix(LAMMPS *lmp, FixNeighHistory *fix, const std::string &id);

  // the n history values of the pair (i, j): from i's neighbors, or negated from j's
  void stored_history(LAMMPS *lmp, NeighList *list, FixNeighHistory *fix, int i, int j, int n,
                      double *out);

  // per type pair coefficients: to and from a restart file (setflag[i][j], then the arrays'
  // values where it is set), and to a data file (one line per type, or per pair with all)
  using Coeffs = std::vector<double **>;
  void write_coeffs(LAMMPS *lmp, FILE *fp, int **setflag, Coeffs arrays);
  void read_coeffs(LAMMPS *lmp, FILE *fp, int **setflag, Coeffs arrays);
  void write_data_coeffs(LAMMPS *lmp, FILE *fp, Coeffs arrays, bool all);

  // cumulative global values pvector[k], k in which (each rank tallies its own share, compute
  // pair sums them): gather() puts their sums on rank 0, which writes restart files
  // (collective: at init, and in compute() on a step that writes a restart file); write() and
  // read() carry them through the file, onto rank 0
  using Counters = std::vector<int>;
  void gather_counters(LAMMPS *lmp, double *pvector, Counters which);
  bool restart_step(LAMMPS *lmp);
  void write_counters(FILE *fp, const double *pvector, Counters which);
  void read_counters(LAMMPS *lmp, FILE *fp, double *pvector, Counters which, const char *style);

  // the largest radius of each type on all ranks (maxrad[1..ntypes])
  void max_radius_per_type(LAMMPS *lmp, double *maxrad);

}    // namespace Seaice

// The base of the package's contact pair styles.  pair_coeff I J E nu mu [K_Ic] zeta_n [zeta_t]:
// the derived style parses its arguments with set_coeffs(); coefficients are kept per type pair
// in the arrays named by the derived constructor (in pair_coeff's order, for restart and data
// files), unlike types mixed by mix(); each style's init_one() fills the table of laws the
// kernels read.
class PairSeaiceContact : public Pair {
 public:
  ~PairSeaiceContact() override;
  void init_style() override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // fix seaice/timestep: this rank's current contacts (of non-zero stiffness) added to count
  // (local and ghost atoms) at both atoms, a pair that two ranks hold at its local atom only;
  // and the stiffest contact with an atom in groupbit, each atom's mass and inertia divided
  // by share (its elements)
  void count_contacts(double *count);
  Seaice::StepLimit stable_step(int groupbit, double icoef, const double *share);
  // the style's own check of the timestep (at setup) and guard (during the run)
  const Seaice::StepCheck &timestep_check() const { return step_check; }

 protected:
  // style: its name in messages; nhistory: values per contact; nsingle, nextra: the lengths
  // of svector and pvector; heat_names: the fix ID and the two per-atom heat vectors
  PairSeaiceContact(LAMMPS *, const char *style, const char *history_id, int nhistory, int nsingle,
                    int nextra, const char *heat_fix, const char *heat0, const char *heat1);

  // the law of a type pair as the kernels read it (init_one()): k_n factor, k_t / k_n (or its
  // factor), dashpot factors, friction, fracture toughness
  struct TypeLaw {
    double kfac, ktfac, dampn, dampt, mu, kic;
  };
  const TypeLaw &type_law(int itype, int jtype) const { return laws[itype * ntp1 + jtype]; }
  // k_t / k_n of the linear contacts of both styles: 2(1-nu)/(2-nu), the ratio of Mindlin's
  // tangential to Hertz's normal (tangent) stiffness of two like spheres
  static double kt_over_kn(double nu) { return 2.0 * (1.0 - nu) / (2.0 - nu); }

  const char *style;
  std::string history_id;
  int nhistory;
  int heat;    // tally per-atom dissipated energy
  double **youngs, **poisson, **friction, **zeta_n, **zeta_t;
  std::vector<double ***> coeff_arrays;    // pair_coeff's order (restart, data files)
  std::vector<TypeLaw> laws;               // [itype * ntp1 + jtype]
  int ntp1;                                // ntypes + 1
  double *maxrad;                          // largest radius per type (cutoff)
  double dt;
  class FixNeighHistory *fix_history;
  Seaice::HeatTally heat_tally;
  Seaice::StepCheck step_check;
  std::string overlap_note;    // what a start overlap past the smaller radius does
  bool warned_overlap;

  void allocate();
  // E, nu, mu, zeta_n, zeta_t (and the derived style's extra values) for types I, J (checked)
  void set_coeffs(char **arg, double e, double nu, double mu, double zn, double zt,
                  std::initializer_list<std::pair<double **, double>> extra = {});
  // the coefficients of types i, j (i <= j) in both orders; unset, mixed from i,i and j,j: E, nu
  // harmonic means, mu (and the derived style's extra values, K_Ic) the smaller, zeta
  // arithmetic means
  void mix(int i, int j);
  Seaice::Counters counters;    // the pvector values that accumulate (restart files)
  // at the end of compute(): in a run's setup, the timestep and the start overlaps; before a
  // restart file, the counters onto rank 0
  void end_of_compute();
  // a touching pair i, j of this rank: its normal (tangent) and tangential (0 if frictionless)
  // stiffness, masses (inf: frozen) and overlap / smaller radius; scan() visits each
  struct Touch {
    int i, j;
    double kn, kt, mi, mj, overlap;
  };
  virtual void scan(const std::function<void(const Touch &)> &visit) = 0;
  // An atom that stands for its type in the setup estimate of the stiffest contact: per type
  // the lightest, the largest and the largest per mass (size: the radius, or what the style's
  // stiffness grows with, size_of()); prescribed atoms (fix move, fix freeze) have mass inf
  struct Stand {
    double m, r, size;
    tagint tag;
    int type;
  };
  virtual double size_of(int i) const = 0;
  // the stiffness of a new contact between a and b (k_t 0 when frictionless); false when it
  // depends on the overlap (Hertz: then the touching pairs alone are estimated)
  virtual bool new_contact(const Stand &a, const Stand &b, double &kn, double &kt) const = 0;
  Seaice::StepLimit stiffest_new_contact();
  Seaice::Coeffs coeff_values() const;
};

}    // namespace LAMMPS_NS

#endif
