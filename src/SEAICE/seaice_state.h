/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Command seaice_state write|read FILE: the state of bond_style seaice_beam that a LAMMPS data
// file has no room for (the orientation of every particle, the reference of every bond, the
// count of broken bonds and the ledger's bond tallies), in a text file beside the data file,
// so that write_data + seaice_state write, then read_data + seaice_state read, goes on as a
// restart does.

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(seaice_state,SeaiceState);
// clang-format on
#else

#ifndef LMP_SEAICE_STATE_H
#define LMP_SEAICE_STATE_H

#include "command.h"

#include <cstdio>
#include <functional>
#include <string>

namespace LAMMPS_NS {

class SeaiceState : public Command {
 public:
  SeaiceState(class LAMMPS *lmp) : Command(lmp), state(nullptr), fp(nullptr), line(0) {}
  void command(int, char **) override;

 private:
  class FixSeaiceBeamState *state;
  FILE *fp;       // rank 0: the open file
  bigint line;    // rank 0: its current line number
  std::string file;

  void write();
  void read();
  // rank 0: the next line that is not blank or a comment, false at the end of the file
  bool next_line(std::string &text);
  // read n rows of ncols numbers in chunks; every rank gets each chunk
  void read_rows(bigint n, int ncols, const char *section,
                 const std::function<void(const double *)> &row);
};

}    // namespace LAMMPS_NS

#endif
#endif
