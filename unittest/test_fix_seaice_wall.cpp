/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: tests of fix seaice/wall against closed forms.
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace SeaiceTest;

namespace {

const double PI = 3.14159265358979323846, E = 2e7, RHO = 916.0;

// one floe of radius r and thickness h at (x, y), free (nve/sphere disc)
std::string one_floe(double x, double y, double r, double h)
{
  return "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
         "comm_modify vel yes\nboundary f p p\nneighbor 1.0 bin\n"
         "region box block -100 100 -100 100 -0.5 0.5\ncreate_box 1 box\n"
         "fix th all property/atom d_thickness\ncreate_atoms 1 single " +
         num(x) + " " + num(y) + " 0\nset atom 1 diameter " + num(2 * r) +
         "\nset atom 1 d_thickness " + num(h) + "\nset atom 1 mass " + num(RHO * PI * r * r * h) +
         "\npair_style zero 1.0\npair_coeff * *\n"
         "fix nve all nve/sphere disc\nfix 2d all enforce2d\n";
}

class Wall : public Fixture {};

TEST_F(Wall, StaticOverlapGivesEhDelta)
{
  // a floe overlapping each kind of wall by delta: the force E h delta along the wall's normal
  const double r = 10.0, h = 0.7, delta = 0.03;
  struct Case {
    const char *face;
    double x, y, wall;
    int axis;
    double sign;
  };
  for (const Case &c : {Case{"xlo", -5.0 + r - delta, 0.0, -5.0, 0, 1.0},
                        Case{"xhi", 5.0 - r + delta, 0.0, 5.0, 0, -1.0},
                        Case{"ylo", 0.0, -5.0 + r - delta, -5.0, 1, 1.0},
                        Case{"yhi", 0.0, 5.0 - r + delta, 5.0, 1, -1.0}}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(one_floe(c.x, c.y, r, h) + "fix w all seaice/wall " + c.face + " " + num(c.wall) +
         " 2e7\nthermo_style custom step f_w f_w[3] f_w[4]\nrun 0\n");
    const double f = E * h * delta;
    EXPECT_NEAR(eval(c.axis == 0 ? "fx[1]" : "fy[1]"), c.sign * f, 1e-9 * f) << c.face;
    EXPECT_EQ(eval(c.axis == 0 ? "fy[1]" : "fx[1]"), 0.0) << c.face;
    EXPECT_NEAR(eval("f_w"), f, 1e-9 * f) << c.face;
    EXPECT_EQ(eval("f_w[3]"), c.wall);
    EXPECT_EQ(eval("f_w[4]"), 1.0);
  }
}

TEST_F(Wall, FloeBouncesOffAFixedWallAsAHalfOscillation)
{
  // a free floe at speed u into a frictionless undamped wall: the contact is half a period of
  // the spring E h on the floe's mass, pi sqrt(m / (E h)); it leaves at -u
  const double r = 10.0, h = 1.0, u = 0.5, m = RHO * PI * r * r * h;
  const double tc = PI * std::sqrt(m / (E * h)), dt = tc / 2000.0;
  deck(one_floe(-r - 0.01, 0.0, r, h) + "velocity all set " + num(u) + " 0 0\n" +
       "fix w all seaice/wall xhi 0.0 2e7\ntimestep " + num(dt) + "\n" +
       "variable touch equal f_w[4]\nthermo_style custom step v_touch\n"
       "run 2500\n");
  EXPECT_NEAR(eval("vx[1]"), -u, 1e-4 * u);
  // the work of a fixed wall is zero
  EXPECT_EQ(eval("f_w[5]"), 0.0);
}

TEST_F(Wall, MovingWallKicksAFloeToTwiceItsSpeedAndReportsItsWork)
{
  // an undamped wall moving at v meets a floe at rest: elastic collision with an infinite
  // mass, the floe leaves at 2 v; the wall's work is the floe's kinetic energy 2 m v^2; the
  // wall's position moves by v t
  const double r = 10.0, h = 1.0, v = 0.2, m = RHO * PI * r * r * h;
  const double tc = PI * std::sqrt(m / (E * h)), dt = tc / 2000.0;
  deck(one_floe(-80.0 + r, 0.0, r, h) + "fix w all seaice/wall xlo -80.0 2e7 vel " + num(v) +
       "\ntimestep " + num(dt) + "\nthermo_style custom step f_w\nrun 3000\n");
  EXPECT_NEAR(eval("vx[1]"), 2 * v, 1e-4 * v);
  EXPECT_EQ(eval("f_w[4]"), 0.0);    // apart again
  EXPECT_NEAR(eval("f_w[3]"), -80.0 + v * dt * 3000, 1e-9);
  EXPECT_NEAR(eval("f_w[5]"), 2 * m * v * v, 1e-3 * m * v * v);
}

TEST_F(Wall, SlidingWallDragsWithMuTimesTheNormalForce)
{
  // a floe pressed on a sliding wall with a constant force: while it slips, the tangential
  // force is mu F; the contact point catches up with the wall
  const double r = 10.0, h = 1.0, press = 1e5, mu = 0.3;
  deck(one_floe(0.0, -40.0 + r - press / (E * h), r, h) + "fix p all addforce 0 " + num(-press) +
       " 0\n"
       "fix w all seaice/wall ylo -40.0 2e7 slide 1.0 mu " +
       num(mu) +
       " zeta 1.0\n"
       "timestep 0.01\nthermo_style custom step f_w f_w[2]\nrun 1\n");
  EXPECT_NEAR(eval("fx[1]"), mu * eval("f_w"), 1e-9 * press);
  EXPECT_NEAR(eval("f_w[2]"), -mu * eval("f_w"), 1e-9 * press);
  EXPECT_GT(eval("f_w"), 0.5 * press);
  deck("run 5000\n");
  // carried along: the contact point moves with the wall, vx - r omega = 1 (the floe rolls
  // and slides until its contact point is carried)
  const double vx = eval("vx[1]"), w = gather("omega", 3)[2];
  EXPECT_NEAR(vx + r * w, 1.0, 2e-3);
}

TEST_F(Wall, PushedWallSettlesWhereTheIceHoldsItsForce)
{
  // a wall pushed with F onto a floe that does not move (no integrator), damped at the
  // contact: it settles at the overlap F / (E h) and the ice holds F
  const double r = 10.0, h = 0.8, F = 2e5, m = RHO * PI * r * r * h;
  deck(one_floe(0.0, 0.0, r, h) + "unfix nve\nfix w all seaice/wall xhi " + num(r + 0.5) +
       " 2e7 force " + num(F) + " mass " + num(m) +
       " zeta 1.0\ntimestep 0.005\n"
       "thermo_style custom step f_w f_w[3] f_w[6]\nrun 20000\n");
  EXPECT_NEAR(eval("f_w[3]"), r - F / (E * h), 1e-6);
  EXPECT_NEAR(eval("f_w"), F, 1e-6 * F);
  EXPECT_NEAR(eval("f_w[6]"), 0.0, 1e-8);
}

// a column of n floes of radius r, h = 1 m along x, touching, from x = 0 (pair ridge, K_Ic
// = 0, damped), a fixed damped wall at x = 0; the caller adds the other wall
std::string column(int n, double r)
{
  std::string d = "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
                  "comm_modify vel yes\nboundary f p p\nneighbor 1.0 bin\n"
                  "region box block -10 " +
                  num(2 * r * n + 50) +
                  " -50 50 -0.5 0.5\ncreate_box 1 box\n"
                  "fix th all property/atom d_thickness\n";
  for (int i = 0; i < n; i++) d += "create_atoms 1 single " + num(r * (2 * i + 1)) + " 0 0\n";
  return d + "set group all diameter " + num(2 * r) + "\nset group all d_thickness 1.0\n" +
         "set group all mass " + num(RHO * PI * r * r) +
         "\npair_style ridge\npair_coeff * * 2e7 0.185 0.4 0 0.5\n"
         "fix 2d all enforce2d\nfix wl all seaice/wall xlo 0.0 2e7 zeta 0.5\n"
         "timestep 0.005\n";
}

TEST_F(Wall, ServoWallHoldsItsForceOnASpringColumn)
{
  // n floes in a row between a fixed wall and a servo wall that holds F: at rest every
  // contact carries F, the wall springs E h and the floe contacts E h_min overlap by F / (E h),
  // so the servo wall stands at 2 n r - (n + 1) F / (E h); it starts 2 m away, out of contact
  // (it closes at vmax), and holds F whatever the gain up to its stability limit (1, its own
  // dashpot counted in the stiffness)
  const int n = 4;
  const double r = 10.0, F = 3e5, k = E * 1.0;
  for (double gain : {0.05, 1.0}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(column(n, r) + "fix nve all nve/sphere disc\nfix wr all seaice/wall xhi " +
         num(2 * n * r + 2.0) + " 2e7 zeta 0.3 servo " + num(F) + " vmax 0.5 gain " + num(gain) +
         "\nthermo_style custom step f_wr f_wr[3] f_wr[6]\nrun 30000\n");
    EXPECT_NEAR(eval("f_wr"), F, 1e-6 * F) << gain;
    EXPECT_NEAR(eval("f_wr[3]"), 2 * n * r - (n + 1) * F / k, 1e-6) << gain;
    EXPECT_NEAR(eval("f_wr[6]"), 0.0, 1e-8) << gain;
    EXPECT_NEAR(eval("f_wl"), F, 1e-6 * F) << gain;
  }
}

TEST_F(Wall, ServoWallCarryingAFloePushesTheColumnThroughIt)
{
  // the same column with its last floe glued to the servo wall (carry): the ice's force on
  // that floe is the wall's; at rest it stands at r - F / k + (n - 1)(2 r - F / k), the plane
  // (placed 5 m beyond it, touching none) moves with it; a carried floe has the wall's
  // velocity (not the one it was given) and does not turn.  The gain is below the limit that
  // the contact's dashpot sets (2 / (1 + 2 beta), beta = gamma_n / (k_n dt) = 17 here)
  const int n = 4;
  const double r = 10.0, F = 3e5, k = E * 1.0;
  deck(column(n, r) + "group glued id " + std::to_string(n) +
       "\ngroup free subtract all glued\nfix nve free nve/sphere disc\n"
       "velocity glued set 0 0.3 0\nfix wr free seaice/wall xhi " +
       num(2 * n * r + 5.0) + " 2e7 servo " + num(F) +
       " vmax 0.5 gain 0.02 mass 1e7 carry glued\n"
       "thermo_style custom step f_wr f_wr[3]\nrun 30000\n");
  const double xc = r - F / k + (n - 1) * (2 * r - F / k);
  EXPECT_NEAR(eval("f_wr"), F, 1e-6 * F);
  EXPECT_NEAR(eval("x[" + std::to_string(n) + "]"), xc, 1e-6);
  EXPECT_NEAR(eval("f_wr[3]"), xc + r + 5.0, 1e-6);
  EXPECT_EQ(eval("vy[" + std::to_string(n) + "]"), 0.0);
  EXPECT_EQ(gather("omega", 3)[3 * (n - 1) + 2], 0.0);
  EXPECT_NEAR(eval("f_wl"), F, 1e-6 * F);
}

TEST_F(Wall, ServoWallThroughRestart)
{
  // the servo's state is the wall's position and velocity: a run cut by a restart file goes on
  // as the uncut run (positions and the wall to round-off)
  const int n = 4;
  const double r = 10.0;
  const std::string servo = "fix nve all nve/sphere disc\nfix wr all seaice/wall xhi 82.0 2e7 "
                            "servo 3e5 vmax 0.5\nthermo_style custom step f_wr[3] f_wr[6]\n";
  deck(column(n, r) + servo + "run 400\n");
  const double pos = eval("f_wr[3]"), x4 = eval("x[4]");
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(column(n, r) + servo + "run 200\nrun 0\nwrite_restart test_servo.restart\n");
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("read_restart test_servo.restart\nfix th all property/atom d_thickness\n"
       "neighbor 1.0 bin\nfix 2d all enforce2d\nfix wl all seaice/wall xlo 0.0 2e7 zeta 0.5\n" +
       servo + "run 200\n");
  EXPECT_NEAR(eval("f_wr[3]"), pos, 1e-9);
  EXPECT_NEAR(eval("x[4]"), x4, 1e-9);
  remove("test_servo.restart");
}

TEST_F(Wall, PositionThroughRestart)
{
  const double r = 10.0, h = 1.0;
  deck(one_floe(0.0, 0.0, r, h) +
       "fix w all seaice/wall xhi 50.0 2e7 vel -0.5\n"
       "timestep 0.1\nthermo_style custom step f_w[3]\nrun 100\nwrite_restart test_wall.restart\n");
  const double x = eval("f_w[3]");
  EXPECT_NEAR(x, 45.0, 1e-12);
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("read_restart test_wall.restart\nfix th all property/atom d_thickness\n"
       "pair_style zero 1.0\npair_coeff * *\n"
       "fix w all seaice/wall xhi 50.0 2e7 vel -0.5\nthermo_style custom step f_w[3]\nrun 0\n");
  EXPECT_NEAR(eval("f_w[3]"), x, 1e-12);
  deck("run 100\n");
  EXPECT_NEAR(eval("f_w[3]"), 40.0, 1e-12);
  remove("test_wall.restart");
}

TEST_F(Wall, Errors)
{
  deck(one_floe(0.0, 0.0, 1.0, 1.0));
  EXPECT_LMP_ERROR("face 'left'", deck("fix w all seaice/wall left 0 2e7"));
  EXPECT_LMP_ERROR("needs face", deck("fix w all seaice/wall xlo 0"));
  EXPECT_LMP_ERROR("Young's modulus E = -1", deck("fix w all seaice/wall xlo 0 -1"));
  EXPECT_LMP_ERROR("keyword 'speed'", deck("fix w all seaice/wall xlo 0 2e7 speed 1"));
  EXPECT_LMP_ERROR("mu -0.1: must be >= 0", deck("fix w all seaice/wall xlo 0 2e7 mu -0.1"));
  EXPECT_LMP_ERROR("vel needs a value", deck("fix w all seaice/wall xlo 0 2e7 vel"));
  EXPECT_LMP_ERROR("force -1: must be > 0", deck("fix w all seaice/wall xlo 0 2e7 force -1"));
  EXPECT_LMP_ERROR("mass 0: must be > 0", deck("fix w all seaice/wall xlo 0 2e7 mass 0"));
  EXPECT_LMP_ERROR("servo: needs vmax", deck("fix w all seaice/wall xlo 0 2e7 servo 1e5"));
  EXPECT_LMP_ERROR("gain 1.5: must be > 0 and <= 1",
                   deck("fix w all seaice/wall xlo 0 2e7 servo 1e5 vmax 1 gain 1.5"));
  EXPECT_LMP_ERROR("force and servo exclude each other",
                   deck("fix w all seaice/wall xlo 0 2e7 servo 1e5 vmax 1 force 1e5"));
  EXPECT_LMP_ERROR("carry rows: no such group", deck("fix w all seaice/wall xlo 0 2e7 carry rows"));
  EXPECT_LMP_ERROR("requires a per-atom floe thickness.*d_hh",
                   deck("fix w all seaice/wall xlo 0 2e7 thickness hh\nrun 0"));
}

TEST_F(Wall, ErrorIn3D)
{
  deck("units si\natom_style sphere\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n");
  EXPECT_LMP_ERROR("requires dimension 2", deck("fix w all seaice/wall xlo 0 2e7"));
}

// ---------------------------------------------------------------- MPI: 1 vs 2 ranks

TEST(WallMPI, TwoRanksMatchOneRank)
{
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  // a column of floes pushed by a moving wall onto a fixed one, with friction
  std::string d = "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
                  "comm_modify vel yes\nboundary f p p\nneighbor 2.0 bin\n"
                  "region box block 0 200 0 40 -0.5 0.5\ncreate_box 1 box\n"
                  "fix th all property/atom d_thickness\n";
  for (int i = 0; i < 18; i++)
    for (int j = 0; j < 4; j++)
      d += "create_atoms 1 single " + num(10.0 * (i + 1)) + " " + num(10.0 * (j + 0.5)) + " 0\n";
  d += "variable dd atom 9.6+0.3*sin(7.3*id)\nset group all diameter v_dd\n"
       "set group all d_thickness 1.0\nvariable m atom 916*PI*(0.5*v_dd)^2\n"
       "set group all mass v_m\npair_style ridge\npair_coeff * * 2e7 0.185 0.4 1285e3 0.1\n"
       "fix nve all nve/sphere disc\nfix 2d all enforce2d\n"
       "fix wl all seaice/wall xlo 4.0 2e7 mu 0.2 slide 0.3\n"
       "fix wr all seaice/wall xhi 186.0 2e7 vel -3.0 zeta 0.1\n"
       "thermo_style custom step f_wl f_wr f_wr[5]\ntimestep 0.002\nrun 2000\n";
  auto lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, d);
  auto x = gather(lmp, "x", 3);
  const double fl = eval(lmp, "f_wl"), w = eval(lmp, "f_wr[5]");
  delete lmp;
  if (me == 0) {
    auto ref = make_lammps(MPI_COMM_SELF);
    run_deck(ref, d);
    EXPECT_GT(w, 0.0);
    EXPECT_NEAR(fl, eval(ref, "f_wl"), 1e-8 * fl + 1e-6);
    EXPECT_NEAR(w, eval(ref, "f_wr[5]"), 1e-8 * std::fabs(w));
    auto x1 = gather(ref, "x", 3);
    for (size_t i = 0; i < x.size(); i++) EXPECT_NEAR(x[i], x1[i], 1e-8) << i;
    delete ref;
  }
}

}    // namespace
