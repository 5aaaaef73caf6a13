/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: unit tests of fix SEAICE_BEAM_STATE, the internal fix of
   bond_style seaice_beam: its per-atom bond counts, broken-bond records, global count,
   restart and ID checks
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include "fix.h"
#include "modify.h"

#include <cstdio>
#include <string>
#include <vector>

using namespace SeaiceTest;

namespace {

using StateFix = Fixture;

TEST_F(StateFix, BondsPerAtomAndBrokenBondRecords)
{
  // a chain of 4 pulled apart at the right end: the last bond breaks
  deck(beam_chain(2, 4, "1e9 0.3 1.0 0.0 elastic 1e6 1e12"));
  deck("bond_style seaice_beam store/local 10\nbond_coeff 1 1e9 0.3 1.0 0.0 elastic 1e6 1e12\n"
       "run 0\n");
  auto fix = lmp->modify->fix[lmp->modify->find_fix("SEAICE_BEAM_STATE")];
  auto per_atom = [&]() {
    std::vector<double> n;
    for (int id = 1; id <= 4; id++) n.push_back(fix->vector_atom[lmp->atom->map(id)]);
    return n;
  };
  EXPECT_EQ(per_atom(), (std::vector<double>{1, 2, 2, 1}));
  deck("set atom 4 x 3.01\nrun 1\n");
  EXPECT_EQ(eval("v_nbroken"), 1.0);
  EXPECT_EQ(per_atom(), (std::vector<double>{1, 2, 1, 0}));
  ASSERT_EQ(fix->size_local_rows, 1);
  EXPECT_EQ(fix->array_local[0][0], 3.0);    // ids
  EXPECT_EQ(fix->array_local[0][1], 4.0);
  EXPECT_NEAR(fix->array_local[0][2], 1e-5, 1e-15);                  // time of the break
  EXPECT_NEAR(fix->array_local[0][3], 0.5 * (2.0 + 3.01), 1e-12);    // where (midpoint)
  deck("run 10\n");    // the next output window starts empty
  EXPECT_EQ(fix->size_local_rows, 0);
}

TEST_F(StateFix, DumpLocalOfBrokenBondsAtAnotherNIsAnError)
{
  // store/local 100 with a dump local every 10 steps wrote each broken bond 10 times
  deck(beam_chain(2, 4, "1e9 0.3 1.0 0.0 elastic 1e6 1e12"));
  deck("bond_style seaice_beam store/local 100\nbond_coeff 1 1e9 0.3 1.0 0.0 elastic 1e6 1e12\n"
       "dump broken all local 10 test_beam_broken.dump f_SEAICE_BEAM_STATE[1] "
       "f_SEAICE_BEAM_STATE[2]\n");
  EXPECT_LMP_ERROR("Dump local and fix.* not computed at compatible times", deck("run 10"));
  deck("undump broken\ndump broken all local 100 test_beam_broken.dump f_SEAICE_BEAM_STATE[1] "
       "f_SEAICE_BEAM_STATE[2]\nrun 0\n");
  remove("test_beam_broken.dump");
}

TEST_F(StateFix, RestartKeepsReferencesAndOrientations)
{
  const std::string setup =
      beam_chain(2, 5, "1e9 0.3 1.0 0.1 elastic 5e5 1e12") +
      "variable vy atom 0.02*sin(0.9*id)\nvelocity all set 0 v_vy 0\nset atom 3 omega 0 0 0.4\n"
      "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 2e-5\nrun 300\nrun 0\n";
  deck(setup);
  deck("write_restart test_beam.restart\nrun 300\n");
  auto x1 = gather("x", 3), w1 = gather("omega", 3);
  const double e1 = eval("ebond");
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("read_restart test_beam.restart\nneighbor 0.2 bin\n"
       "fix nve all nve/sphere disc\nfix 2d all enforce2d\nthermo_style custom step ebond\n"
       "run 300\n");
  auto x2 = gather("x", 3), w2 = gather("omega", 3);
  for (size_t i = 0; i < x1.size(); i++) {
    EXPECT_NEAR(x1[i], x2[i], 1e-12) << i;
    EXPECT_NEAR(w1[i], w2[i], 1e-9) << i;
  }
  EXPECT_NEAR(eval("ebond"), e1, 1e-9 * e1);
  remove("test_beam.restart");
}

TEST_F(StateFix, ForThermoBeforeTheFirstRun)
{
  // f_SEAICE_BEAM_STATE in a thermo_style or a variable right after read_restart or
  // read_data, before any run ("Could not find thermo custom fix ID"); after read_restart the
  // count of broken bonds and the per-atom state come back at the first run
  deck(beam_chain(2, 4, "1e9 0.3 1.0 0.0 elastic 1e6 1e12"));
  deck("run 0\nset atom 4 x 3.01\nrun 1\nrun 0\n");
  ASSERT_EQ(eval("v_nbroken"), 1.0);
  // per-type masses (unused: the per-atom masses govern) so that write_data writes valid ones
  deck("mass * 1.0\nwrite_restart test_beam_state.restart\nwrite_data test_beam_state.data\n");
  const auto x1 = gather("x", 3);
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("read_restart test_beam_state.restart\nneighbor 0.2 bin\n"
       "compute nbond all reduce sum f_SEAICE_BEAM_STATE\n"
       "thermo_style custom step ebond f_SEAICE_BEAM_STATE c_nbond\n"
       "variable nb equal f_SEAICE_BEAM_STATE\nrun 0\n");
  EXPECT_EQ(eval("v_nb"), 1.0);
  EXPECT_EQ(eval("c_nbond"), 4.0);    // 2 intact bonds, both ends
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("units si\ndimension 2\natom_style hybrid sphere bond\natom_modify map array\n"
       "comm_modify vel yes cutoff 3.0\nneighbor 0.2 bin\npair_style floe_coulomb\n"
       "bond_style seaice_beam\n"
       "read_data test_beam_state.data\n"
       "thermo_style custom step ebond f_SEAICE_BEAM_STATE\n"
       "variable nb equal f_SEAICE_BEAM_STATE\nrun 0\n");
  EXPECT_EQ(eval("v_nb"), 0.0);    // a data file does not carry it
  EXPECT_EQ(gather("x", 3), x1);
  remove("test_beam_state.restart");
  remove("test_beam_state.data");
}

TEST_F(StateFix, ErrorUserFixWithTheStateID)
{
  // a user's fix under the internal ID, defined before the bond style, was taken for the state
  // fix (a segfault in init)
  std::string d = beam_chain(2, 2, "1e9 0.3 1.0 0.0 never");
  d.insert(d.find("bond_style seaice_beam"), "fix SEAICE_BEAM_STATE all nve\n");
  EXPECT_LMP_ERROR("fix ID SEAICE_BEAM_STATE is reserved.*nve.*must be renamed", deck(d));
}

TEST_F(StateFix, ErrorUnfixOfTheStateFix)
{
  // the references and orientations go with it (thermo then said "Could not find thermo
  // custom fix ID")
  deck(beam_chain(2, 2, "1e9 0.3 1.0 0.0 never") +
       "thermo_style custom step f_SEAICE_BEAM_STATE\nrun 0\nunfix SEAICE_BEAM_STATE\n");
  EXPECT_LMP_ERROR(
      "Bond seaice_beam: its internal fix SEAICE_BEAM_STATE was deleted \\(unfix\\?\\)",
      deck("run 0"));
}

// ---------------------------------------------------------------- MPI: 2 ranks

TEST(StateFixMPI, CountsAndRecordsOfABondBrokenAcrossRanks)
{
  // a chain of 5, split between 2 ranks at x = 2.5; atoms 4 and 5 moved by 0.01 m breaks bond
  // 3-4, whose atoms are on different ranks: both ends' counts drop, the global count is 1
  // (not 2), one rank records it once
  int nprocs;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  auto lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, "processors 2 1 1\n" + beam_chain(2, 5, "1e9 0.3 1.0 0.0 elastic 1e6 1e12") +
                    "bond_style seaice_beam store/local 10\n"
                    "bond_coeff 1 1e9 0.3 1.0 0.0 elastic 1e6 1e12\n"
                    "run 0\n");
  auto fix = lmp->modify->fix[lmp->modify->find_fix("SEAICE_BEAM_STATE")];
  auto counts = [&]() {    // the per-atom vector, from the rank that owns each atom
    std::vector<double> mine(5, 0.0), n(5);
    for (int id = 1; id <= 5; id++) {
      const int i = lmp->atom->map(id);
      if (i >= 0 && i < lmp->atom->nlocal) mine[id - 1] = fix->vector_atom[i];
    }
    MPI_Allreduce(mine.data(), n.data(), 5, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return n;
  };
  EXPECT_EQ(counts(), (std::vector<double>{1, 2, 2, 2, 1}));
  const bool has3 = lmp->atom->map(3) >= 0 && lmp->atom->map(3) < lmp->atom->nlocal;
  const bool has4 = lmp->atom->map(4) >= 0 && lmp->atom->map(4) < lmp->atom->nlocal;
  ASSERT_NE(has3, has4) << "atoms 3 and 4 on one rank";
  run_deck(lmp, "group right id 4:5\ndisplace_atoms right move 0.01 0 0\nrun 1\n");
  EXPECT_EQ(eval(lmp, "v_nbroken"), 1.0);
  EXPECT_EQ(counts(), (std::vector<double>{1, 2, 1, 1, 1}));
  int rows = fix->size_local_rows, all = 0;
  MPI_Allreduce(&rows, &all, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(all, 1);
  if (rows == 1) {
    EXPECT_EQ(fix->array_local[0][0], 3.0);
    EXPECT_EQ(fix->array_local[0][1], 4.0);
  }
  delete lmp;
}

}    // namespace
