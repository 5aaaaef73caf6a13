/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: main() of the unit tests, with MPI.
   Only rank 0 prints; a test failing on any rank fails the run.
------------------------------------------------------------------------- */

#include "gmock/gmock.h"
#include "gtest/gtest.h"

#include <mpi.h>

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleMock(&argc, argv);
  // death tests (error checks against a LAMMPS without exceptions) re-execute the binary
  // rather than fork a process that holds MPI state
  GTEST_FLAG_SET(death_test_style, "threadsafe");

  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me != 0) {
    auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  int rv = RUN_ALL_TESTS();
  int all = 0;
  MPI_Allreduce(&rv, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return all;
}
