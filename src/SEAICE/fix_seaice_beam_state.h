/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Internal fix of bond_style seaice_beam (made by the bond style, not by users): the per-atom
// orientation of every particle (a quaternion integrated from its angular velocity) and the
// reference state of each of its bonds, kept per bond slot.  Both migrate with the atoms and go
// to restart files; ghosts get the orientations by forward communication.  Its global scalar
// is the number of bonds broken so far; its per-atom vector the number of intact bonds of each
// atom; its local array holds the bonds broken in the current output window
// (id1 id2 time x y z) for dump local.

#ifdef FIX_CLASS
// clang-format off
FixStyle(SEAICE_BEAM_STATE,FixSeaiceBeamState);
// clang-format on
#else

#ifndef LMP_FIX_SEAICE_BEAM_STATE_H
#define LMP_FIX_SEAICE_BEAM_STATE_H

#include "fix.h"

#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixSeaiceBeamState : public Fix {
 public:
  // reference of one bond, stored on the atom that holds the bond, a = the lower tag:
  // partner tag (0 = not set), L0, then in the body frames of a and b the bond axis t and a
  // perpendicular s, as they were when the bond was made
  enum { TAG = 0, LENGTH = 1, TA = 2, SA = 5, TB = 8, SB = 11, NREF = 14 };

  // its fix ID and style, reserved; the one way to find it: the fix of that ID and style
  // (nullptr when there is none)
  static constexpr const char *ID = "SEAICE_BEAM_STATE";
  static FixSeaiceBeamState *find(class Modify *modify);

  FixSeaiceBeamState(class LAMMPS *, int, char **);
  ~FixSeaiceBeamState() override;
  int setmask() override;
  void init() override;
  void post_integrate() override;
  double compute_scalar() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // advance the orientations of local atoms by omega dt (once per step, not in setup),
  // send them to the ghosts and make the rotation matrices of local and ghost atoms (in 2d
  // the orientation is a turn about z, by omega_z dt, and its matrix is cs: cos, sin)
  void update_orientations();
  // one reference per bond slot of atom->bond_per_atom (at init, and before seaice_state read)
  void fit_bond_slots();
  // the reference of the bond stored on atom i with partner tag jtag (nullptr: none)
  double *reference(int i, tagint jtag);
  // drop slot m of atom i's bonds (bond_atom, bond_type and the reference)
  void remove_bond(int i, int m);
  // bonds per atom (its per-atom vector): zero them, count a bond, sum the ghosts' counts
  void clear_counts();
  void count(int i) { nbond[i] += 1.0; }
  void finish_counts();
  // the owners' counts to the ghosts (after finish_counts())
  void share_counts();
  // the bonds that broke on this rank, as (owner, partner) of the bond list (collective):
  // out of the atoms' bonds and special lists, counted, handed over to the pair style and
  // recorded; ledger: their energy, less that of the contacts they become, into ebreak
  void break_bonds(const std::vector<std::pair<int, int>> &bonds, bool ledger);

  double **quat;     // orientation of each atom (w, x, y, z)
  double **rot;      // its rotation matrix (row-major), local and ghost atoms (3d)
  double **cs;       // 2d: cos and sin of its turn about z, local and ghost atoms
  double **ref;      // bond references, NREF per bond slot
  double *nbond;     // intact bonds per atom, both ends (local and ghost atoms)
  bigint nbroken;    // bonds broken so far (all ranks)
  double edamp;      // energy taken out by the bond dampers on this rank (J; J/m in 2d)
  double ebreak;     // elastic energy of the bonds that broke on this rank (J; J/m in 2d)
  int window;        // store/local: steps per output window (0: keep nothing)

 private:
  int maxbond, nmax_atom, nmax_rot;
  bool forward_counts;    // forward comm of nbond instead of the orientations
  bigint last_update;
  std::vector<double> records;    // 6 values per bond broken in this window on this rank
  double **local;                 // their view for dump local
  int nmax_local;
  void refresh_local();
  void record_broken(const std::vector<tagint> &tags, const std::vector<double> &where);
  void hand_over(const std::vector<tagint> &);
};

}    // namespace LAMMPS_NS

#endif
#endif
