/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: test harness.

   A fixture that makes a LAMMPS instance in-process (-log none -screen none),
   loads the package's styles (registered directly for Debian's 29Sep2021,
   through 'plugin load seaiceplugin.so' for current LAMMPS), runs deck lines
   and reads back per-atom arrays and fix or compute values.
------------------------------------------------------------------------- */

#ifndef SEAICE_TEST_H
#define SEAICE_TEST_H

#include "atom.h"
#include "input.h"
#include "lammps.h"
#include "library.h"
#include "seaice_compat.h"
#include "seaice_contact.h"
#include "variable.h"

#if SEAICE_HAVE_EXCEPTIONS
#include "exceptions.h"
#endif
#ifndef SEAICE_PLUGIN_PATH
#include "seaice_styles.h"
#endif

#include "gmock/gmock.h"
#include "gtest/gtest.h"

#include <cstdio>
#include <cstdlib>
#include <mpi.h>
#include <sstream>
#include <string>
#include <vector>

namespace SeaiceTest {

// a number as LAMMPS input text, to round-off
inline std::string num(double x)
{
  char buf[32];
  snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

// section of a seaice_beam bond between particles of radius r (lambda = 1): 2d rectangle
// 2r x 1, 3d circle; its area, moment of inertia, polar moment and shear factor
struct Section {
  double A, I, J, kappa;
};
inline Section section(int dim, double r)
{
  const double pi = 3.14159265358979323846;
  if (dim == 2) return {2 * r, 2.0 / 3.0 * r * r * r, 0.0, 5.0 / 6.0};
  return {pi * r * r, pi * r * r * r * r / 4, pi * r * r * r * r / 2, 0.9};
}

// n particles of radius 0.5 in a row along x (1 m apart), bonded neighbour to neighbour by
// bond_style seaice_beam with the given bond_coeff (after type 1), special_bonds lj 0 1 1 while
// the bonds are made and `special` after; v_nbroken is the count of broken bonds
inline std::string beam_chain(int dim, int n, const std::string &coeff,
                              const std::string &special = "0 1 1")
{
  std::string d = "units si\n";
  d += (dim == 2) ? "dimension 2\n" : "";
  d += "atom_style hybrid sphere bond\natom_modify map array\ncomm_modify vel yes cutoff 3.0\n"
       "neighbor 0.2 bin\n";
  d += (dim == 2) ? "boundary f f p\nregion box block -2 " + num(n + 2) + " -10 10 -0.5 0.5\n"
                  : "boundary f f f\nregion box block -2 " + num(n + 2) + " -10 10 -10 10\n";
  d += "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 8\n";
  for (int i = 0; i < n; i++) d += "create_atoms 1 single " + num(i) + " 0 0\n";
  d += "set group all diameter 1.0\n";
  d += (dim == 2) ? "set group all density/disc 900\n" : "set group all density 900\n";
  d += "special_bonds lj 0 1 1\npair_style floe_coulomb\npair_coeff * * 1e9 0.3 0.5 0.1\n"
       "bond_style seaice_beam\nbond_coeff 1 " +
       coeff + "\ncreate_bonds many all all 1 0.99 1.01\n";
  if (special != "0 1 1") d += "special_bonds lj " + special + "\n";
  return d + "variable nbroken equal f_SEAICE_BEAM_STATE\n"
             "thermo_style custom step ebond\ntimestep 1e-5\n";
}

// SEAICE_TEST_SCREEN=1 in the environment shows LAMMPS's screen output (to debug a test).
// With the plugin, only one instance at a time has the styles (LAMMPS keeps one global list
// of loaded plugins and ignores a second load): tests run SEAICE instances one after another.
inline LAMMPS_NS::LAMMPS *make_lammps(MPI_Comm comm)
{
  const bool screen = getenv("SEAICE_TEST_SCREEN") != nullptr;
  const char *args[] = {"seaice_test", "-log", "none", "-nocite", "-screen", "none", nullptr};
  auto lmp = new LAMMPS_NS::LAMMPS(screen ? 4 : 6, const_cast<char **>(args), comm);
#ifdef SEAICE_PLUGIN_PATH
  lmp->input->one(std::string("plugin load ") + SEAICE_PLUGIN_PATH);
#else
  LAMMPS_NS::Seaice::register_styles(lmp);
#endif
  return lmp;
}

// runs a deck given as one string, line by line
inline void run_deck(LAMMPS_NS::LAMMPS *lmp, const std::string &deck)
{
  std::istringstream in(deck);
  std::string line;
  while (std::getline(in, line)) lmp->input->one(line);
}

// a per-atom array gathered on every rank, ordered by atom ID (count values per atom)
inline std::vector<double> gather(LAMMPS_NS::LAMMPS *lmp, const char *name, int count)
{
  std::vector<double> out(count * lmp->atom->natoms);
  std::string n(name);
  lammps_gather_atoms(lmp, &n[0], 1, count, out.data());
  return out;
}

// an equal-style expression evaluated now, e.g. "f_bd[2]" or "vy[1]"
inline double eval(LAMMPS_NS::LAMMPS *lmp, const std::string &expr)
{
  return lmp->input->variable->compute_equal(expr);
}

// a file that all ranks have finished with, removed by rank 0
inline void remove_shared(const char *path)
{
  MPI_Barrier(MPI_COMM_WORLD);
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) remove(path);
}

// the log line that names the kernels a simd setting runs here (Seaice::simd_kernels), for a
// style as the log names it ("Bond seaice_beam", "Pair floe_coulomb")
inline std::string kernels_of(const std::string &style, const std::string &simd)
{
  using namespace LAMMPS_NS::Seaice;
  const bool avx512 = simd == "yes" && have_avx512(), avx2 = simd != "no" && have_avx2();
  return style + ": simd " + simd + ", the kernels compiled for " +
         (avx512 ? "AVX-512"
          : avx2 ? "AVX2"
                 : "any processor");
}

// a deck with every line that starts with `command` (as "bond_style seaice_beam") given the
// simd keyword
inline std::string with_simd(const std::string &text, const std::string &command,
                             const std::string &simd)
{
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.rfind(command, 0) == 0) line += " simd " + simd;
    out += line + "\n";
  }
  return out;
}

// what LAMMPS prints to the screen (warnings among it) while running a deck; rank 0's
inline std::string screen_of(LAMMPS_NS::LAMMPS *lmp, const std::string &text)
{
  FILE *out = tmpfile();
  FILE *old = lmp->screen;
  lmp->screen = out;
  run_deck(lmp, text);
  lmp->screen = old;
  std::string all;
  if (!out) return all;
  fflush(out);
  rewind(out);
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), out)) > 0) all.append(buf, n);
  fclose(out);
  return all;
}

class Fixture : public ::testing::Test {
 protected:
  LAMMPS_NS::LAMMPS *lmp = nullptr;
  void SetUp() override { lmp = make_lammps(MPI_COMM_WORLD); }
  void TearDown() override
  {
    delete lmp;
    lmp = nullptr;
  }
  void deck(const std::string &text) { run_deck(lmp, text); }
  double eval(const std::string &expr) { return SeaiceTest::eval(lmp, expr); }
  // what LAMMPS prints to the screen (warnings among it) while running a deck; rank 0's
  std::string screen_of(const std::string &text) { return SeaiceTest::screen_of(lmp, text); }
  std::vector<double> gather(const char *name, int count)
  {
    return SeaiceTest::gather(lmp, name, count);
  }
};

}    // namespace SeaiceTest

// EXPECT_LMP_ERROR(regex, statement): the statement ends in error->all() with a message that
// matches regex.  With exceptions (current LAMMPS) the error is caught; without (Debian's
// 29Sep2021, where error->all() finalizes MPI and exits) it runs as a death test in a fresh
// process, with the instance's screen sent to stderr for the match.
#if SEAICE_HAVE_EXCEPTIONS
#define EXPECT_LMP_ERROR(regex, statement)                                                         \
  do {                                                                                             \
    try {                                                                                          \
      statement;                                                                                   \
      ADD_FAILURE() << "no LAMMPS error, expected one matching: " << regex;                        \
    } catch (LAMMPS_NS::LAMMPSException & e) {                                                     \
      EXPECT_THAT(e.what(), ::testing::ContainsRegex(regex));                                      \
    }                                                                                              \
  } while (0)
#else
#define EXPECT_LMP_ERROR(regex, statement)                                                         \
  EXPECT_EXIT(                                                                                     \
      {                                                                                            \
        lmp->screen = stderr;                                                                      \
        statement;                                                                                 \
      },                                                                                           \
      ::testing::ExitedWithCode(1), regex)
#endif

#endif
