/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: the cost of one invocation of each side-view diagnostic
   (compute seaice/beam/local, seaice/ridge, seaice/buckling) on the scene of bench/in.diag,
   timed in-process: each compute invoked K times at one step, best of R rounds.

     build/seaice_diag_cost [n columns (10 rows)] [K] [R]     (mpirun -np 2 works too)
------------------------------------------------------------------------- */

#include "seaice_styles.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <mpi.h>
#include <string>

using namespace LAMMPS_NS;

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  const std::string n = argc > 1 ? argv[1] : "1000";
  const int k = argc > 2 ? atoi(argv[2]) : 20, rounds = argc > 3 ? atoi(argv[3]) : 5;
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  const char *args[] = {"diag_cost", "-log", "none", "-screen", "none", "-nocite", nullptr};
  auto lmp = new LAMMPS(6, const_cast<char **>(args), MPI_COMM_WORLD);
  Seaice::register_styles(lmp);
  lmp->input->one("variable n index " + n);
  lmp->input->one("variable steps index 0");
  lmp->input->file(SEAICE_BENCH_DIR "/in.diag");

  auto time = [&](auto &&what) {
    double best = 1e30;
    for (int r = 0; r < rounds; r++) {
      MPI_Barrier(MPI_COMM_WORLD);
      const double t0 = MPI_Wtime();
      for (int i = 0; i < k; i++) what();
      MPI_Barrier(MPI_COMM_WORLD);
      best = std::min(best, (MPI_Wtime() - t0) / k);
    }
    return 1e3 * best;
  };
  auto compute = [&](const char *id) {
    return lmp->modify->compute[lmp->modify->find_compute(id)];
  };
  Compute *bl = compute("bl"), *ridge = compute("r"), *buck = compute("b");
  const double t_bl = time([&] { bl->compute_local(); });
  const double t_ridge = time([&] { ridge->compute_vector(); });
  const double t_buck = time([&] { buck->compute_vector(); });
  const double t_step = time([&] { lmp->input->one("run 1 pre no post no"); });
  if (me == 0) {
    printf("atoms %.0f bonds %.0f ranks %d: ms per invocation (best of %d rounds of %d)\n",
           lmp->atom->natoms * 1.0, lmp->atom->nbonds * 1.0, lmp->comm->nprocs, rounds, k);
    printf("  one step (pair + bonds, no integrator) %8.3f\n", t_step);
    printf("  compute seaice/beam/local util         %8.3f\n", t_bl);
    printf("  compute seaice/ridge                   %8.3f\n", t_ridge);
    printf("  compute seaice/buckling %s bins pad 8 %8.3f\n", n.c_str(), t_buck);
  }
  delete lmp;
  MPI_Finalize();
  return 0;
}
