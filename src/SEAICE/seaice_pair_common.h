/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// What the package's contact pair styles (floe_coulomb, ridge) share on the LAMMPS side: the
// per-atom heat tally, the contact history fix, the stored history of one pair, the cutoff.

#ifndef LMP_SEAICE_PAIR_COMMON_H
#define LMP_SEAICE_PAIR_COMMON_H

#include <cstdio>
#include <initializer_list>
#include <string>

namespace LAMMPS_NS {
class FixNeighHistory;
class LAMMPS;
class NeighList;
class Pair;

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
  // replaced in the first init_style(), and whichever exists is deleted with the pair style
  void reserve_history_fix(LAMMPS *lmp, const std::string &id);
  FixNeighHistory *make_history_fix(LAMMPS *lmp, Pair *pair, const std::string &id, int nvalues);
  void delete_history_fix(LAMMPS *lmp, FixNeighHistory *fix, const std::string &id);

  // the n history values of the pair (i, j): from i's neighbors, or negated from j's
  void stored_history(LAMMPS *lmp, NeighList *list, FixNeighHistory *fix, int i, int j, int n,
                      double *out);

  // per type pair coefficients: to and from a restart file (setflag[i][j], then the arrays'
  // values where it is set), and to a data file (one line per type, or per pair with all)
  using Coeffs = std::initializer_list<double **>;
  void write_coeffs(LAMMPS *lmp, FILE *fp, int **setflag, Coeffs arrays);
  void read_coeffs(LAMMPS *lmp, FILE *fp, int **setflag, Coeffs arrays);
  void write_data_coeffs(LAMMPS *lmp, FILE *fp, Coeffs arrays, bool all);

  // cumulative global values pvector[k], k in which (each rank tallies its own share, compute
  // pair sums them): gather() puts their sums on rank 0, which writes restart files
  // (collective: at init, and in compute() on a step that writes a restart file); write() and
  // read() carry them through the file, onto rank 0
  using Counters = std::initializer_list<int>;
  void gather_counters(LAMMPS *lmp, double *pvector, Counters which);
  bool restart_step(LAMMPS *lmp);
  void write_counters(FILE *fp, const double *pvector, Counters which);
  void read_counters(LAMMPS *lmp, FILE *fp, double *pvector, Counters which);

  // the largest radius of each type on all ranks (maxrad[1..ntypes])
  void max_radius_per_type(LAMMPS *lmp, double *maxrad);

}    // namespace Seaice
}    // namespace LAMMPS_NS

#endif
