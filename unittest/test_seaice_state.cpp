/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: unit tests of the seaice_state command: the bond state of
   bond_style seaice_beam written beside a data file and read back, on 1 and 2 ranks
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace SeaiceTest;

namespace {

using StateFile = Fixture;

// ---------------------------------------------------------------- data files: seaice_state

// a chain of 6 that vibrates (a transverse velocity wave, one particle spinning), run 300
// steps: the state written at that point continues 300 more steps in a new instance
std::string moving_chain(int dim)
{
  std::string d = beam_chain(dim, 6, "1e9 0.3 1.0 0.1 elastic 5e5 1e12") +
                  "variable vy atom 0.02*sin(0.9*id)\nvariable vz atom 0.01*cos(1.3*id)\n";
  if (dim == 2)
    d += "velocity all set 0 v_vy 0\nset atom 3 omega 0 0 0.4\n"
         "fix nve all nve/sphere disc\nfix 2d all enforce2d\n";
  else
    d += "velocity all set 0 v_vy v_vz\nset atom 3 omega 0.3 -0.2 0.4\nfix nve all nve/sphere\n";
  return d + "timestep 2e-5\nrun 300\nmass * 1.0\n";
}

std::string read_chain(int dim, const std::string &data)
{
  std::string d = "units si\n";
  d += (dim == 2) ? "dimension 2\n" : "";
  d += "atom_style hybrid sphere bond\natom_modify map array\ncomm_modify vel yes cutoff 3.0\n"
       "neighbor 0.2 bin\nspecial_bonds lj 0 1 1\npair_style floe_coulomb\n"
       "bond_style seaice_beam\nread_data " +
       data + "\n";
  d += (dim == 2) ? "fix nve all nve/sphere disc\nfix 2d all enforce2d\n"
                  : "fix nve all nve/sphere\n";
  return d + "thermo_style custom step ebond f_SEAICE_BEAM_STATE\ntimestep 2e-5\n";
}

// the largest difference in position after the continuation from write_data (+ seaice_state
// write when with_state) to the continuation in the writing instance
double data_round_trip(int dim, bool with_state)
{
  auto lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, moving_chain(dim) + "write_data test_state.data\n" +
                    (with_state ? "seaice_state write test_state.txt\n" : "") + "run 300\n");
  const auto x1 = gather(lmp, "x", 3);
  const double e1 = eval(lmp, "ebond");
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, read_chain(dim, "test_state.data") +
                    (with_state ? "seaice_state read test_state.txt\n" : "") + "run 300\n");
  const auto x2 = gather(lmp, "x", 3);
  double diff = 0.0;
  for (size_t i = 0; i < x1.size(); i++) diff = std::max(diff, std::fabs(x1[i] - x2[i]));
  if (with_state) {
    EXPECT_NEAR(eval(lmp, "ebond"), e1, 1e-9 * e1);
  }
  delete lmp;
  remove_shared("test_state.data");
  remove_shared("test_state.txt");
  return diff;
}

TEST(StateFileRoundTrip, DataFileRoundTripContinuesLikeARestart)
{
  for (int dim : {2, 3}) {
    EXPECT_LT(data_round_trip(dim, true), 1e-12) << dim << "d";
    // without the state file the bonds restart unstressed, the spinning particle unturned
    EXPECT_GT(data_round_trip(dim, false), 1e-6) << dim << "d";
  }
}

TEST_F(StateFile, StateFileKeepsTheBrokenCount)
{
  deck(beam_chain(2, 4, "1e9 0.3 1.0 0.0 elastic 1e6 1e12"));
  deck("run 0\nset atom 4 x 3.01\nrun 1\nrun 0\nmass * 1.0\n"
       "write_data test_broken.data\nseaice_state write test_broken.txt\n");
  ASSERT_EQ(eval("v_nbroken"), 1.0);
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(read_chain(2, "test_broken.data") + "seaice_state read test_broken.txt\nrun 0\n");
  EXPECT_EQ(eval("f_SEAICE_BEAM_STATE"), 1.0);
  EXPECT_EQ(lmp->atom->nbonds, 2);
  remove_shared("test_broken.data");
  remove_shared("test_broken.txt");
}

TEST_F(StateFile, StateFileErrors)
{
  deck(moving_chain(2) + "seaice_state write test_err.txt\n");
  EXPECT_LMP_ERROR("Illegal seaice_state command", deck("seaice_state print test_err.txt"));
  EXPECT_LMP_ERROR("cannot open file no_such_file", deck("seaice_state read no_such_file"));
  EXPECT_LMP_ERROR("write: cannot open file /no/such/dir/x",
                   deck("seaice_state write /no/such/dir/x"));
  FILE *out = fopen("test_err_bad.txt", "w");
  fputs("2 dimension\n1 orientations\n0 references\n0 broken\n0 damped\n0 released\n\n"
        "Orientations\n\n1 1 0 0\n",
        out);
  fclose(out);
  EXPECT_LMP_ERROR("line 10 of test_err_bad.txt is not 5 numbers",
                   deck("seaice_state read test_err_bad.txt"));
  out = fopen("test_err_bad.txt", "w");
  fputs("2 dimension\n1 orientations\n0 broken\n\nOrientations\n\n1 1 0 0 0\n", out);
  fclose(out);
  EXPECT_LMP_ERROR("has no 'references' line", deck("seaice_state read test_err_bad.txt"));
  // fewer atoms, another dimension, no seaice_beam
  auto fresh = [&](const std::string &d) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(d);
  };
  fresh(beam_chain(2, 4, "1e9 0.3 1.0 0.0 never"));
  EXPECT_LMP_ERROR("2 of the 6 atom IDs of the Orientations",
                   deck("seaice_state read test_err.txt"));
  fresh(beam_chain(2, 6, "1e9 0.3 1.0 0.0 never"));
  // before a run the bonds have no reference: none written, a warning when read
  deck("seaice_state write test_err_norefs.txt\n");
  EXPECT_THAT(screen_of("seaice_state read test_err_norefs.txt\n"),
              ::testing::HasSubstr("5 bonds have no reference in test_err_norefs.txt"));
  deck("delete_bonds all bond 1 remove\n");
  EXPECT_LMP_ERROR("5 of the 5 References in test_err.txt are not bonds",
                   deck("seaice_state read test_err.txt"));
  fresh(beam_chain(3, 6, "1e9 0.3 1.0 0.0 never"));
  EXPECT_LMP_ERROR("is a 2d state, the simulation is 3d", deck("seaice_state read test_err.txt"));
  fresh("units si\natom_style hybrid sphere bond\nregion box block 0 1 0 1 0 1\n"
        "create_box 1 box bond/types 1\n");
  EXPECT_LMP_ERROR("requires bond_style seaice_beam", deck("seaice_state write test_err.txt"));
  remove_shared("test_err.txt");
  remove_shared("test_err_bad.txt");
  remove_shared("test_err_norefs.txt");
}

// ---------------------------------------------------------------- MPI: 1 vs 2 ranks

TEST(StateFileMPI, StateWrittenOnTwoRanksReadOnOneAndTwo)
{
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  for (int dim : {2, 3}) {
    auto lmp = make_lammps(MPI_COMM_WORLD);
    run_deck(lmp, "processors 2 1 1\n" + moving_chain(dim) +
                      "write_data test_mpi_state.data\nseaice_state write test_mpi_state.txt\n"
                      "run 300\n");
    const auto x1 = gather(lmp, "x", 3);
    delete lmp;
    // read on 2 ranks, split the other way
    lmp = make_lammps(MPI_COMM_WORLD);
    run_deck(lmp, "processors 1 2 1\n" + read_chain(dim, "test_mpi_state.data") +
                      "seaice_state read test_mpi_state.txt\nrun 300\n");
    const auto x2 = gather(lmp, "x", 3);
    for (size_t i = 0; i < x1.size(); i++) EXPECT_NEAR(x1[i], x2[i], 1e-12) << dim << "d " << i;
    delete lmp;
    if (me == 0) {
      auto one = make_lammps(MPI_COMM_SELF);
      run_deck(one, read_chain(dim, "test_mpi_state.data") +
                        "seaice_state read test_mpi_state.txt\nrun 300\n");
      const auto x3 = gather(one, "x", 3);
      for (size_t i = 0; i < x1.size(); i++) EXPECT_NEAR(x1[i], x3[i], 1e-12) << dim << "d " << i;
      delete one;
    }
    remove_shared("test_mpi_state.data");
    remove_shared("test_mpi_state.txt");
  }
}

}    // namespace
