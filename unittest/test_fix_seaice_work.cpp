/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: tests of fix seaice/work, the work done on a scene by atoms
   whose motion is prescribed.  Against the energy the scene gains (a driven disk pushing a
   free one through a frictionless, undamped contact), the work-energy theorem (atoms that
   are integrated do no net work), 1 and 2 ranks alike, across a restart, and its errors.
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include <cmath>
#include <string>

using namespace SeaiceTest;

namespace {

// two disks of radius 1 m in a plan-view plane: 1 driven at 0.5 m/s along +x, 2 free 0.1 m
// ahead; a frictionless, undamped floe_coulomb contact.  driver "move": fix move; "setforce":
// integrated with its forces set to 0 by a fix setforce after fix seaice/work; otherwise the
// fix given, before fix seaice/work
std::string push(double dt, const std::string &driver = "move")
{
  std::string d = "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
                  "comm_modify vel yes\nboundary p p p\nneighbor 0.5 bin\n"
                  "region box block -10 20 -10 10 -0.5 0.5\ncreate_box 2 box\n"
                  "create_atoms 1 single 0 0 0\ncreate_atoms 2 single 2.1 0.2 0\n"
                  "set group all diameter 2.0\nset group all density/disc 900\n"
                  "group driver type 1\ngroup free type 2\n"
                  "pair_style floe_coulomb\npair_coeff * * 1.0e6 0.3 0.0 0.0\n"
                  "fix nve free nve/sphere disc\nfix 2d all enforce2d\n";
  // (the driver moves at its speed from the start: fix move sets it only from the first
  // step on, and its own kinetic energy would count as work put in)
  d += "velocity driver set 0.5 0 0 units box\n";
  if (driver == "move")
    d += "fix drive driver move linear 0.5 0 0 units box\nfix work driver seaice/work\n";
  else if (driver == "setforce")
    d += "fix nvd driver nve/sphere disc\nfix work driver seaice/work\n"
         "fix drive driver setforce 0 0 0\n";
  else
    d += "fix drive driver " + driver + "\nfix work driver seaice/work\n";
  d += "compute om all property/atom omegaz\nvariable erot atom 0.25*mass*c_om^2\n"
       "compute ke free ke\ncompute erot free reduce sum v_erot\n"
       "variable kefree equal c_ke+c_erot\n"
       "thermo_style custom step pe f_work v_kefree\ntimestep " +
       num(dt) + "\n";
  return d;
}

class Work : public Fixture {};

TEST_F(Work, DrivenDiskGivesTheEnergyTheFreeOneGains)
{
  // the free disk's kinetic energy plus the contact's elastic energy is what the driver
  // put in; the error of the trapezoidal sum falls with dt
  double err[2];
  for (int k = 0; k < 2; k++) {
    const double dt = 2e-3 / (1 << k);
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(push(dt));
    double worst = 0.0, scale = 0.0;
    for (int n = 0; n < 20; n++) {
      deck("run " + std::to_string((int)std::lround(0.05 / dt)) + "\n");
      const double gained = eval("v_kefree") + eval("pe");
      worst = std::max(worst, std::fabs(eval("f_work") - gained));
      scale = std::max(scale, gained);
    }
    ASSERT_GT(scale, 1.0) << "the disks never touched";
    err[k] = worst / scale;
  }
  EXPECT_LT(err[0], 1e-3);    // 7.9e-5 at dt = 2e-3 s, 1.8e-5 at 1e-3 s: second order
  EXPECT_LT(err[1], 0.35 * err[0]);
}

TEST_F(Work, SetforceAfterTheFixDrivesAsFixMoveDoes)
{
  // the same constant-velocity driver, by fix move or by forces set to 0 after this fix has
  // taken them: the same work
  deck(push(1e-3) + "run 2000\n");
  const double w = eval("f_work");
  ASSERT_GT(w, 1.0);
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(push(1e-3, "setforce") + "run 2000\n");
  EXPECT_NEAR(eval("f_work"), w, 1e-9 * w);
}

TEST_F(Work, IntegratedAtomsDoNoNetWork)
{
  // for atoms that fix nve/sphere integrates the change of their kinetic energy is the work
  // of their forces (the work-energy theorem): their 'work' is only the integration error
  deck(push(1e-3) + "unfix work\nfix work free seaice/work\nrun 1000\n");
  const double ke = eval("v_kefree");
  ASSERT_GT(ke, 1.0);
  EXPECT_LT(std::fabs(eval("f_work")), 1e-3 * ke);
}

TEST_F(Work, RestartKeepsTheWork)
{
  deck(push(1e-3) + "run 500\nwrite_restart test_work.restart\nrun 500\n");
  const double w1 = eval("f_work");
  ASSERT_GT(w1, 1.0);
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("read_restart test_work.restart\nneighbor 0.5 bin\ncomm_modify vel yes\n"
       "pair_coeff * * 1.0e6 0.3 0.0 0.0\n"
       "fix nve free nve/sphere disc\nfix 2d all enforce2d\n"
       "fix drive driver move linear 0.5 0 0 units box\nfix work driver seaice/work\n"
       "timestep 1e-3\nrun 500\n");
  EXPECT_NEAR(eval("f_work"), w1, 1e-6 * w1);
  remove_shared("test_work.restart");
}

TEST_F(Work, Errors)
{
  EXPECT_LMP_ERROR("fix drive \\(freeze\\) resets the forces on atoms of group driver before "
                   "this fix takes them: define fix seaice/work before it",
                   deck(push(1e-3, "freeze") + "run 0\n"));
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  EXPECT_LMP_ERROR("fix push \\(addforce\\) adds its forces on atoms of group driver after this "
                   "fix takes them: define fix seaice/work after it",
                   deck(push(1e-3) + "fix push all addforce 1 0 0\nrun 0\n"));
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(push(1e-3));
  EXPECT_LMP_ERROR("keyword 'colour': must be inertia", deck("fix w2 all seaice/work colour 1\n"));
  EXPECT_LMP_ERROR("inertia: needs a value", deck("fix w2 all seaice/work inertia\n"));
}

TEST(WorkMPI, TwoRanksMatchOneRank)
{
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  // the boundary between the ranks at x = 5: the free disk crosses it
  auto lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, "processors 2 1 1\n" + push(1e-3) + "run 6000\n");
  const double w2 = eval(lmp, "f_work"), x2 = eval(lmp, "x[2]");
  delete lmp;
  if (me == 0) {
    auto one = make_lammps(MPI_COMM_SELF);
    run_deck(one, push(1e-3) + "run 6000\n");
    EXPECT_GT(eval(one, "x[2]"), 5.5) << "the free disk stayed on one rank";
    EXPECT_NEAR(eval(one, "x[2]"), x2, 1e-9);
    EXPECT_NEAR(eval(one, "f_work"), w2, 1e-9 * std::fabs(w2));
    delete one;
  }
}

}    // namespace
