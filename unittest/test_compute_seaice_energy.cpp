/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: tests of compute seaice/energy, the energy ledger.  Each term
   against its closed form or LAMMPS's own computes; the total constant over a breaking, a
   floating (side view) and a ridging (plan view) scene, to a tolerance that falls with the
   timestep; the work of plane walls against its closed form and the ledger closing with
   them; 1 and 2 ranks alike; the dissipation tallies across a restart.
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace SeaiceTest;

namespace {

const double PI = 3.14159265358979323846;

// the ledger's columns (1-based, as c_led[k])
enum {
  TOTAL = 1,
  KE_TRANS,
  KE_ROT,
  BOND,
  CONTACT,
  GRAVITY,
  BUOYANCY,
  DRAG,
  FRICTION,
  CONTACT_DAMPING,
  RIDGE_INTACT,
  RIDGE_FAILED,
  BOND_DAMPING,
  BOND_BREAKING,
  RIDGE_RELEASED,
  WORK_IN,
  WALL_WORK,
  WALL_ELASTIC,
  WALL_DISSIPATED,
  RIDGE_REDISTRIBUTED,
  NVALUES = RIDGE_REDISTRIBUTED
};

// a 2d side-view box of hex-packed, bonded disks (d = 0.25 m); the regions are given by
// the caller
std::string side_box(const std::string &regions, const std::string &bondcoeff)
{
  return "units si\ndimension 2\natom_style hybrid sphere bond\natom_modify map array\n"
         "comm_modify vel yes cutoff 1.0\nboundary f f p\nneighbor 0.05 bin\n"
         "region box block -5 5 -5 5 -0.5 0.5\n"
         "create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 40\n"
         "lattice hex 0.25\n" +
         regions +
         "set group all diameter 0.2498\nset group all density/disc 917\n"
         "special_bonds lj 0 1 1\npair_style floe_coulomb\n"
         "pair_coeff * * 1.0e8 0.3 0.4 0.2\nbond_style seaice_beam\nbond_coeff 1 " +
         bondcoeff +
         "\ncreate_bonds many all all 1 0.2475 0.2525\n"
         "special_bonds lj 0 1 1 coul 1 1 1\n";
}

// two bonded floes collide at 4 m/s: bonds break (in tension and compression), the pieces
// rub and bounce (friction and damping of the contacts, damping of the bonds)
std::string breaking_scene()
{
  return side_box("region f1 block -3.0 -0.6 -0.3 0.2 -0.1 0.1 units box\n"
                  "region f2 block 0.0 2.4 -0.3 0.2 -0.1 0.1 units box\n"
                  "create_atoms 1 region f1\ncreate_atoms 1 region f2\n"
                  "group f1 region f1\ngroup f2 region f2\n",
                  "1.0e8 0.3 1.0 0.1 elastic 2.0e5 4.0e5") +
         "velocity f1 set 3.0 0.3 0 units box\nvelocity f2 set -1.0 0 0 units box\n"
         "fix nve all nve/sphere disc\nfix 2d all enforce2d\n";
}

// a bonded floe thrown into the water, tilted and spinning: gravity, buoyancy, drag
// (quadratic, linear and rotational), damped bonds
std::string floating_scene()
{
  return side_box("region f1 block -1.5 1.5 0.3 0.8 -0.1 0.1 units box\n"
                  "create_atoms 1 region f1\n",
                  "1.0e8 0.3 1.0 0.1 never") +
         "velocity all set 0.5 -1.0 0 units box\n"
         "velocity all ramp vy -1.5 0.5 x -1.5 1.5 units box\n"
         "fix nve all nve/sphere disc\nfix g all gravity 9.81 vector 0 -1 0\n"
         "fix water all buoyancy/drag side rho_water 1025 drag 1.0 lin_drag 20 rot_drag 0.1\n"
         "fix 2d all enforce2d\n";
}

// plan view: 16 floes of 40-60 m on a square lattice converge at up to 2.4 m/s, with random
// velocities on top: contacts fail and slide (pair ridge), floes turn
std::string ridging_scene()
{
  return "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
         "comm_modify vel yes\nboundary f f p\nneighbor 5.0 bin\n"
         "region box block -300 300 -300 300 -0.5 0.5\ncreate_box 1 box\n"
         "fix th all property/atom d_thickness\nlattice sq 60\n"
         "region field block -2 2 -2 2 -0.5 0.5\ncreate_atoms 1 region field\n"
         "variable d atom 50+10*sin(7*id)\nset group all diameter v_d\n"
         "set group all d_thickness 1.0\nvariable m atom 916*PI*(v_d/2)^2\n"
         "set group all mass v_m\n"
         "velocity all create 1.0 4 dist gaussian mom no rot no units box\n"
         "variable vx atom -x*0.02\nvariable vy atom -y*0.02\n"
         "velocity all set v_vx v_vy NULL sum yes units box\n"
         "pair_style ridge\npair_coeff * * 2e7 0.185 0.4 1285e3\n"
         "fix nve all nve/sphere disc\nfix 2d all enforce2d\ncompute rp all pair ridge\n";
}

// plan view: two floes of radius 1 m and h = 0.5 m, centres d apart, moving towards each
// other at v each, pair ridge with friction mu (E = 2e7 Pa, nu = 0.185, K_Ic = 1.285e6 Pa m^0.5)
const double R_E = 2e7, R_NU = 0.185, R_KIC = 1.285e6, R_H = 0.5, R_RHO = 916.0;
std::string two_floes(double d, double v, double mu)
{
  return "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
         "comm_modify vel yes\nboundary f f p\nneighbor 0.5 bin\n"
         "region box block -10 10 -10 10 -0.5 0.5\ncreate_box 1 box\n"
         "fix th all property/atom d_thickness\ncreate_atoms 1 single 0 0 0\n"
         "create_atoms 1 single " +
         num(d) + " 0 0\nset group all diameter 2.0\nset group all d_thickness " + num(R_H) +
         "\nset group all mass " + num(R_RHO * PI * R_H) + "\nset atom 1 vx " + num(v) +
         "\nset atom 2 vx " + num(-v) + "\npair_style ridge\npair_coeff * * " + num(R_E) + " " +
         num(R_NU) + " " + num(mu) + " " + num(R_KIC) +
         "\nfix nve all nve/sphere disc\nfix 2d all enforce2d\ncompute rp all pair ridge\n"
         "compute led all seaice/energy\nthermo_style custom step c_led[1] c_rp[6]\n";
}

// plan view: a disk of radius 1 m driven by fix move at 0.5 m/s pushes a free one (0.2 m off
// its line: it slides and turns) through a frictional, damped floe_coulomb contact; ocean and
// air drag on the free disk; with fix seaice/work on the driver when 'work'
std::string driven_scene(bool work)
{
  return std::string("units si\ndimension 2\natom_style sphere\natom_modify map array\n"
                     "comm_modify vel yes\nboundary p p p\nneighbor 0.5 bin\n"
                     "region box block -10 20 -10 10 -0.5 0.5\ncreate_box 2 box\n"
                     "fix th all property/atom d_thickness\n"
                     "create_atoms 1 single 0 0 0\ncreate_atoms 2 single 2.1 0.2 0\n"
                     "set group all diameter 2.0\nset group all density/disc 900\n"
                     "set group all d_thickness 1.0\ngroup driver type 1\ngroup free type 2\n"
                     "pair_style floe_coulomb\npair_coeff * * 1.0e6 0.3 0.4 0.1\n"
                     "fix nve free nve/sphere disc\nfix 2d all enforce2d\n"
                     "fix drag free buoyancy/drag plan\n"
                     "velocity driver set 0.5 0 0 units box\n"
                     "fix drive driver move linear 0.5 0 0 units box\n") +
         (work ? "fix work driver seaice/work\n" : "");
}

class Ledger : public Fixture {
 protected:
  void fresh()
  {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
  }
  double led(int k) { return eval("c_led[" + std::to_string(k) + "]"); }

  // runs a scene for a time with the ledger sampled every 1/50 of it (and thermo columns
  // more at the end): the largest departure of the total from its start, relative to it
  double departure(const std::string &scene, double dt, double time, const std::string &more = "")
  {
    double e0;
    const double worst = largest_change(scene, dt, time, more, e0);
    return worst / e0;
  }
  // the same, absolute; e0 the total at the start
  double largest_change(const std::string &scene, double dt, double time, const std::string &more,
                        double &e0)
  {
    fresh();
    deck(scene);
    const int steps = (int)std::lround(time / dt), every = steps / 50;
    deck("compute led all seaice/energy\nthermo_style custom step c_led[1] " + more +
         "\ntimestep " + num(dt) + "\nrun 0\n");
    e0 = led(TOTAL);
    deck("fix v all vector " + std::to_string(every) + " c_led[1]\nthermo " +
         std::to_string(steps) + "\nrun " + std::to_string(steps) + "\n");
    double worst = 0.0;
    for (int k = 1; k <= steps / every; k++)
      worst = std::max(worst, std::fabs(eval("f_v[" + std::to_string(k) + "]") - e0));
    return worst;
  }
};

// ---------------------------------------------------------------- driven scenes

TEST_F(Ledger, DrivenSceneClosesWithTheWorkPutIn)
{
  // the driver's work (column 16) against the energy the scene gained and dissipated; the
  // departure of the total, relative to the work, falls with dt; without fix seaice/work the
  // total grows by the work
  double rel[2], work = 0.0;
  for (int k = 0; k < 2; k++) {
    double e0;
    const double worst = largest_change(driven_scene(true), 2e-3 / (1 << k), 5.0, "c_led[16]", e0);
    work = led(WORK_IN);
    ASSERT_GT(work, 10.0 * e0) << "the driver did little work";
    EXPECT_GT(led(FRICTION), 0.0);
    EXPECT_GT(led(CONTACT_DAMPING), 0.01 * work);
    EXPECT_GT(led(DRAG), 0.0);
    rel[k] = worst / work;
  }
  EXPECT_LT(rel[0], 2e-3);    // measured 3.0e-4 and 1.4e-4 of the 3.6 kJ put in
  EXPECT_LT(rel[1], 0.7 * rel[0]);
  // without the fix: the same run, the total grows by what the driver put in
  double e0;
  largest_change(driven_scene(false), 1e-3, 5.0, "", e0);
  EXPECT_NEAR(led(TOTAL) - e0, work, 0.01 * work);
  EXPECT_EQ(led(WORK_IN), 0.0);
}

// ---------------------------------------------------------------- plane walls

// one free floe of radius 10 m, h = 1 m (rho 916 kg/m^3) touching a wall at x = -80 that
// moves along +x at v (fix seaice/wall, undamped, frictionless)
std::string floe_and_wall(double v, double dt)
{
  return "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
         "comm_modify vel yes\nboundary f p p\nneighbor 1.0 bin\n"
         "region box block -100 100 -100 100 -0.5 0.5\ncreate_box 1 box\n"
         "fix th all property/atom d_thickness\ncreate_atoms 1 single -70 0 0\n"
         "set atom 1 diameter 20\nset atom 1 d_thickness 1.0\nset atom 1 mass " +
         num(R_RHO * PI * 100.0) +
         "\npair_style zero 1.0\npair_coeff * *\nfix nve all nve/sphere disc\n"
         "fix 2d all enforce2d\nfix w all seaice/wall xlo -80.0 2e7 vel " +
         num(v) + "\ncompute led all seaice/energy\ntimestep " + num(dt) +
         "\nthermo_style custom step c_led[1] f_w\n";
}

TEST_F(Ledger, WallWorkIsTheIntegralOfItsForceTimesItsVelocity)
{
  // the wall at v meets the floe at rest: the overlap is (v / w) sin(w t), w = sqrt(k_n / m),
  // k_n = E h, for t < pi / w; the wall's force k_n (v / w) sin(w t) times v integrates to
  // W(t) = m v^2 (1 - cos(w t)): m v^2 at a quarter period (half of it in the wall's spring,
  // E = m v^2 / 2, half in the floe's motion), 2 m v^2 when the floe leaves at 2 v.  The
  // ledger's column 17 is that work, 18 the spring's energy, and the total stays at 0
  const double v = 0.3, m = R_RHO * PI * 100.0, w = std::sqrt(2e7 / m), tc = PI / w;
  const double dt = tc / 4000.0;
  deck(floe_and_wall(v, dt) + "run 0\n");
  EXPECT_EQ(led(TOTAL), 0.0);
  for (double t : {0.25 * tc, 0.5 * tc, 0.8 * tc, 1.2 * tc}) {
    const int steps = (int)std::lround(t / dt) - (int)std::lround(eval("step"));
    deck("run " + std::to_string(steps) + "\n");
    const double now = eval("step") * dt, wt = std::min(w * now, PI);
    const double work = m * v * v * (1 - std::cos(wt));
    const double spring = 0.5 * m * v * v * std::pow(std::sin(wt), 2);
    EXPECT_NEAR(led(WALL_WORK), work, 2e-3 * m * v * v) << t / tc;
    EXPECT_NEAR(eval("f_w[5]"), led(WALL_WORK), 1e-12 * m * v * v);
    EXPECT_NEAR(led(WALL_ELASTIC), spring, 2e-3 * m * v * v) << t / tc;
    EXPECT_NEAR(eval("f_w[7]"), led(WALL_ELASTIC), 1e-12 * m * v * v);
    EXPECT_EQ(led(WALL_DISSIPATED), 0.0);
    EXPECT_NEAR(led(TOTAL), 0.0, 1e-3 * m * v * v) << t / tc;
  }
  EXPECT_NEAR(eval("vx[1]"), 2 * v, 1e-3 * v);
  EXPECT_NEAR(led(KE_TRANS), 2 * m * v * v, 1e-3 * m * v * v);
}

TEST_F(Ledger, PushedWallOscillatingOnAFloeKeepsTheTotal)
{
  // a floe of radius 10 m squeezed between a fixed frictionless wall and one pushed with F =
  // 1e6 N (a body of 1e6 kg, sliding at 0.5 m/s with friction): the wall and the floe
  // oscillate undamped on the springs k_n = E h, the floe rolls with the sliding wall.  The
  // work counted as the mean force over a step times the wall's displacement in it keeps the
  // total within 2% of F^2 / k_n (measured 9e-3); counted as the mean of the power at the
  // step's ends, it drifted by 2.8 F^2 / k_n in the same 50 s (the pushed wall's velocity
  // changes within the step)
  const double F = 1e6, kn = 2e7;
  fresh();
  deck("units si\ndimension 2\natom_style sphere\natom_modify map array\n"
       "comm_modify vel yes\nboundary p f p\nneighbor 1.0 bin\n"
       "region box block -100 100 -100 100 -0.5 0.5\ncreate_box 1 box\n"
       "fix th all property/atom d_thickness\ncreate_atoms 1 single 0 0 0\n"
       "set atom 1 diameter 20\nset atom 1 d_thickness 1.0\nset atom 1 mass 287770\n"
       "pair_style zero 1.0\npair_coeff * *\nfix nve all nve/sphere disc\n"
       "fix 2d all enforce2d\nfix bot all seaice/wall ylo -10.01 2e7\n"
       "fix top all seaice/wall yhi 10.01 2e7 slide 0.5 mu 0.4 force 1e6 mass 1e6\n"
       "compute led all seaice/energy\nthermo_style custom step c_led[1]\ntimestep 0.01\n"
       "run 0\n");
  const double e0 = led(TOTAL);
  deck("fix v all vector 100 c_led[1] c_led[18]\nthermo 5000\nrun 5000\n");
  double worst = 0.0, spring = 0.0;
  for (int k = 1; k <= 50; k++) {
    worst = std::max(worst, std::fabs(eval("f_v[" + std::to_string(k) + "][1]") - e0));
    spring = std::max(spring, eval("f_v[" + std::to_string(k) + "][2]"));
  }
  EXPECT_GT(spring, 2.0 * F * F / kn);    // it oscillates
  EXPECT_LT(worst, 0.02 * F * F / kn);
}

// 25 floes of 40-60 m moving down at 0.3 m/s in a box closed by four plane walls: xhi moving
// in at 1 m/s with a dashpot, ylo sliding along +x at 0.5 m/s with friction (0.5 m below the
// lowest floe), yhi pushed down with 2e5 N (damped, as a mass of 1e6 kg), xlo fixed; pair
// ridge among the floes
std::string walled_scene(const std::string &style = "pair_style ridge\n")
{
  return "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
         "comm_modify vel yes\nboundary f f p\nneighbor 5.0 bin\n"
         "region box block -400 400 -400 400 -0.5 0.5\ncreate_box 1 box\n"
         "fix th all property/atom d_thickness\nlattice sq 60\n"
         "region field block -2 2 -2 2 -0.5 0.5\ncreate_atoms 1 region field\n"
         "variable d atom 50+10*sin(7*id)\nset group all diameter v_d\n"
         "set group all d_thickness 1.0\nvariable m atom 916*PI*(v_d/2)^2\n"
         "set group all mass v_m\nvelocity all set 0 -0.3 0 units box\n" +
         style +
         "pair_coeff * * 2e7 0.185 0.4 1285e3\n"
         "fix nve all nve/sphere disc\nfix 2d all enforce2d\n"
         "fix xlo all seaice/wall xlo -160 2e7\n"
         "fix xhi all seaice/wall xhi 160 2e7 vel -1.0 zeta 0.2\n"
         "fix ylo all seaice/wall ylo -150.5 2e7 slide 0.5 mu 0.3\n"
         "fix yhi all seaice/wall yhi 160 2e7 force 2e5 mass 1e6 zeta 0.5\n";
}

TEST_F(Ledger, PlaneWallsCloseTheLedger)
{
  // the walls' work (17) against what the floes gained, the walls' springs (18) and their
  // dashpots and friction (19) and the ridging: the departure of the total, relative to the
  // work put in, falls with dt (first order, as the dissipation tallies)
  double rel[2];
  for (int k = 0; k < 2; k++) {
    double e0;
    const double worst = largest_change(walled_scene(), 2e-3 / (1 << k), 60.0, "c_led[17]", e0);
    const double work = led(WALL_WORK);
    ASSERT_GT(work, 5.0 * e0) << "the walls did little work";
    EXPECT_GT(led(WALL_DISSIPATED), 0.01 * work);
    for (const char *id : {"xhi", "ylo", "yhi"})    // the dashpots and the friction
      EXPECT_GT(eval(std::string("f_") + id + "[8]"), 1e-3 * work) << id;
    EXPECT_GT(led(RIDGE_FAILED) + led(RIDGE_INTACT), 0.01 * work);
    double sum = 0.0;
    for (const char *id : {"xlo", "xhi", "ylo", "yhi"}) sum += eval(std::string("f_") + id + "[5]");
    EXPECT_NEAR(led(WALL_WORK), sum, 1e-12 * std::fabs(sum));
    rel[k] = worst / work;
  }
  EXPECT_LT(rel[0], 5e-3);    // measured 1.7e-3 and 8.7e-4 of the 38 MJ put in
  EXPECT_LT(rel[1], 0.7 * rel[0]);
}

TEST_F(Ledger, RedistributingFloesBetweenPlaneWallsCloseTheLedger)
{
  // the walled scene with redistribute yes: the floes that thicken shrink, which unloads their
  // contacts, the walls' springs and their rotation; value 20 counts it, and the total stays
  // as close as without redistribution, falling with dt
  double rel[2];
  for (int k = 0; k < 2; k++) {
    double e0;
    const double worst = largest_change(
        walled_scene("pair_style ridge redistribute yes\ncompute rp all pair ridge\n"),
        2e-3 / (1 << k), 60.0, "c_led[17] c_led[20] c_rp[7]", e0);
    const double work = led(WALL_WORK);
    ASSERT_GT(work, 5.0 * e0) << "the walls did little work";
    ASSERT_GT(eval("c_rp[7]"), 100.0) << "little area redistributed";
    // without value 20 the total would be off by it: more than five times the closure
    // (measured 4.4e5 J, 1.3% of the work, 6.7 and 13 times the closure)
    EXPECT_GT(std::fabs(led(RIDGE_REDISTRIBUTED)), 5.0 * worst);
    rel[k] = worst / work;
  }
  EXPECT_LT(rel[0], 5e-3);    // measured 2.0e-3 and 9.8e-4 of the 34 MJ put in
  EXPECT_LT(rel[1], 0.7 * rel[0]);
}

// ---------------------------------------------------------------- each term

TEST_F(Ledger, KineticEnergyOfDisksAndSpheres)
{
  // three disks moving and spinning: translational as thermo ke, rotational with the disk's
  // I = m r^2 / 2 (LAMMPS's erotate/sphere uses 2/5 m r^2 also in 2d: 4/5 of it)
  deck("units si\ndimension 2\natom_style sphere\nboundary f f p\n"
       "region box block -10 10 -10 10 -0.5 0.5\ncreate_box 1 box\n"
       "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 3 0 0\ncreate_atoms 1 single 6 0 0\n"
       "set atom 1 diameter 1.0\nset atom 2 diameter 2.0\nset atom 3 diameter 0.5\n"
       "set group all density/disc 900\n"
       "velocity all set 0.3 -0.2 0 units box\nset atom 1 omega 0 0 2.0\n"
       "set atom 2 omega 0 0 -1.0\nset atom 3 omega 0 0 5.0\n"
       "compute led all seaice/energy\ncompute ls all seaice/energy inertia sphere\n"
       "compute er all erotate/sphere\n"
       "thermo_style custom step ke c_led[1] c_ls[1] c_er\nrun 0\n");
  double rot = 0.0, trans = 0.0;
  const double r[3] = {0.5, 1.0, 0.25}, w[3] = {2.0, -1.0, 5.0};
  for (int i = 0; i < 3; i++) {
    const double m = 900 * PI * r[i] * r[i];
    trans += 0.5 * m * (0.3 * 0.3 + 0.2 * 0.2);
    rot += 0.5 * (0.5 * m * r[i] * r[i]) * w[i] * w[i];
  }
  EXPECT_NEAR(led(KE_TRANS), trans, 1e-12 * trans);
  EXPECT_NEAR(eval("ke"), trans, 1e-12 * trans);
  EXPECT_NEAR(led(KE_ROT), rot, 1e-12 * rot);
  EXPECT_NEAR(eval("c_er"), 0.8 * rot, 1e-12 * rot);
  EXPECT_NEAR(eval("c_ls[3]"), 0.8 * rot, 1e-12 * rot);
  EXPECT_NEAR(led(TOTAL), trans + rot, 1e-12 * (trans + rot));
  for (int k = BOND; k <= NVALUES; k++) EXPECT_EQ(led(k), 0.0) << k;
}

TEST_F(Ledger, PotentialsAreThoseOfTheStyles)
{
  // the floating floe at its start: gravity as fix gravity's m g y, buoyancy as fix
  // buoyancy/drag's potential, bonds and contacts as LAMMPS's ebond and evdwl
  deck(floating_scene() + "compute led all seaice/energy\n"
                          "variable mgy atom mass*9.81*y\ncompute mgy all reduce sum v_mgy\n"
                          "thermo_style custom step ebond evdwl f_g f_water[5] c_mgy c_led[1]\n"
                          "timestep 1e-5\nrun 2000\n");
  EXPECT_NEAR(led(GRAVITY), eval("c_mgy"), 1e-10 * std::fabs(eval("c_mgy")));
  EXPECT_DOUBLE_EQ(led(GRAVITY), eval("f_g"));
  EXPECT_DOUBLE_EQ(led(BUOYANCY), eval("f_water[5]"));
  EXPECT_DOUBLE_EQ(led(DRAG), eval("f_water"));
  EXPECT_DOUBLE_EQ(led(BOND), eval("ebond"));
  EXPECT_DOUBLE_EQ(led(CONTACT), eval("evdwl"));
  EXPECT_GT(led(BOND_DAMPING), 0.0);
}

// ---------------------------------------------------------------- the total is conserved

TEST_F(Ledger, BreakingSceneTotalFallsWithDt)
{
  const double e1 = departure(breaking_scene(), 2e-5, 0.4);
  // every dissipating mechanism of the scene took part
  EXPECT_GT(eval("f_SEAICE_BEAM_STATE"), 20.0);
  for (int k : {FRICTION, CONTACT_DAMPING, BOND_DAMPING, BOND_BREAKING})
    EXPECT_GT(led(k), 0.02 * led(TOTAL)) << k;
  const double e2 = departure(breaking_scene(), 1e-5, 0.4);
  EXPECT_LT(e1, 0.006);    // measured 0.0040 and 0.0020
  EXPECT_LT(e2, 0.65 * e1);
}

TEST_F(Ledger, FloatingSceneTotalFallsWithDt)
{
  const double e1 = departure(floating_scene(), 2e-5, 1.0);
  for (int k : {GRAVITY, BUOYANCY, DRAG, BOND_DAMPING})
    EXPECT_GT(std::fabs(led(k)), 1e-4 * led(TOTAL)) << k;
  EXPECT_GT(led(DRAG), 0.5 * led(TOTAL));
  const double e2 = departure(floating_scene(), 1e-5, 1.0);
  EXPECT_LT(e1, 4e-6);    // measured 2.0e-6 and 1.1e-6
  EXPECT_LT(e2, 0.65 * e1);
}

TEST_F(Ledger, RidgingSceneTotalFallsWithDt)
{
  const double e1 = departure(ridging_scene(), 2e-3, 20.0, "c_rp[5]");
  EXPECT_GT(eval("c_rp[5]"), 20.0);    // contacts failed
  EXPECT_GT(led(RIDGE_FAILED), 0.2 * led(TOTAL));
  EXPECT_GT(led(KE_ROT), 0.0);
  const double e2 = departure(ridging_scene(), 1e-3, 20.0, "c_rp[5]");
  EXPECT_LT(e1, 1.5e-3);    // measured 6.8e-4 and 3.4e-4
  EXPECT_LT(e2, 0.65 * e1);
}

// ---------------------------------------------------------------- failing ridge contacts

TEST_F(Ledger, FailingRidgeContactReleasesItsElasticEnergy)
{
  // two floes at rest overlapping by delta, k_n delta = 1.5 K_Ic h^1.5: the contact fails on
  // the first step and releases its elastic energy k_n delta^2 / 2 less that of its slip
  // spring k_t loaded to the residual strength mu |rho_w - rho_i| g (2h) A_h (A_h the lens
  // of the two disks): nothing of it is sliding.  Frictionless, all of it.
  const double kn = R_E * R_H, kt = kn * 2 * (1 - R_NU) / (2 - R_NU);
  const double delta = 1.5 * R_KIC * std::pow(R_H, 1.5) / kn, d = 2.0 - delta;
  const double lens = 2 * std::acos(d / 2) - 0.5 * d * std::sqrt(4 - d * d);
  for (double mu : {0.0, 0.4}) {
    fresh();
    deck(two_floes(d, 0.0, mu) + "timestep 1e-9\nrun 1\n");
    const double cap = mu * (1000.0 - R_RHO) * 9.81 * 2 * R_H * lens;
    const double released = 0.5 * kn * delta * delta - 0.5 * cap * cap / kt;
    EXPECT_EQ(eval("c_rp[3]"), 1.0) << mu;    // failed
    EXPECT_NEAR(led(RIDGE_RELEASED) / released, 1.0, 1e-9) << mu;
    EXPECT_DOUBLE_EQ(eval("c_rp[6]"), led(RIDGE_RELEASED));
    EXPECT_NEAR(led(RIDGE_FAILED), 0.0, 1e-12 * released) << mu;
    EXPECT_DOUBLE_EQ(eval("c_rp[2]"), led(RIDGE_FAILED) + led(RIDGE_RELEASED));
  }
}

TEST_F(Ledger, HeadOnRidgeFailureClosesTheLedger)
{
  // frictionless floes driven together at 5 m/s each: the contact loads up to K_Ic h^1.5 and
  // fails, releasing at least F^2 / (2 k_n) (at most one step's overshoot more); then the
  // floes pass through each other with the kinetic energy that is left.  The total holds to
  // first order in dt: the force drops to 0 within the step (measured 5.3e-4 at 1e-5 s and
  // 2.7e-4 at 5e-6 s: the half kick F v_rel dt / 2 that the step does not take)
  const double v = 5.0, kn = R_E * R_H, f = R_KIC * std::pow(R_H, 1.5);
  double worst[2];
  for (int n = 0; n < 2; n++) {
    const double dt = n ? 5e-6 : 1e-5;
    const int steps = (int)std::lround(0.02 / dt);
    fresh();
    deck(two_floes(2.001, v, 0.0) + "timestep " + num(dt) + "\nrun 0\n");
    const double e0 = led(TOTAL);
    EXPECT_NEAR(e0, R_RHO * PI * R_H * v * v, 1e-12 * e0);
    deck("thermo " + std::to_string(steps) + "\nfix t all vector " + std::to_string(steps / 20) +
         " c_led[1]\nrun " + std::to_string(steps) + "\n");
    EXPECT_EQ(eval("c_rp[5]"), 1.0);    // one failure
    const double released = led(RIDGE_RELEASED), fmax = f + kn * 2 * v * dt;
    EXPECT_GE(released, 0.5 * f * f / kn);
    EXPECT_LE(released, 0.5 * fmax * fmax / kn);
    EXPECT_EQ(led(RIDGE_FAILED), 0.0);
    EXPECT_EQ(led(CONTACT), 0.0);
    EXPECT_NEAR(led(KE_TRANS) + released, led(TOTAL), 1e-12 * e0);
    worst[n] = 0.0;
    for (int k = 1; k <= 20; k++)
      worst[n] = std::max(worst[n], std::fabs(eval("f_t[" + std::to_string(k) + "]") - e0) / e0);
  }
  EXPECT_LT(worst[0], 1e-3);
  EXPECT_LT(worst[1], 0.6 * worst[0]);
}

// ---------------------------------------------------------------- restart, ranks, errors

TEST_F(Ledger, DissipationSurvivesRestart)
{
  deck(breaking_scene() + "compute led all seaice/energy\nthermo_style custom step c_led[1]\n"
                          "timestep 2e-5\nthermo 10000\nrun 10000\nrun 0\n");
  const double damp = led(BOND_DAMPING), brk = led(BOND_BREAKING), fric = led(FRICTION),
               cdamp = led(CONTACT_DAMPING);
  deck("write_restart test_ledger.restart\n");
  ASSERT_GT(damp, 0.0);
  ASSERT_GT(brk, 0.0);
  fresh();
  deck("read_restart test_ledger.restart\nneighbor 0.05 bin\ncomm_modify vel yes cutoff 1.0\n"
       "fix nve all nve/sphere disc\nfix 2d all enforce2d\n"
       "compute led all seaice/energy\nthermo_style custom step c_led[1]\nrun 0\n");
  EXPECT_NEAR(led(BOND_DAMPING), damp, 1e-12 * damp);
  EXPECT_NEAR(led(BOND_BREAKING), brk, 1e-12 * brk);
  EXPECT_NEAR(led(FRICTION), fric, 1e-12 * fric);
  EXPECT_NEAR(led(CONTACT_DAMPING), cdamp, 1e-12 * cdamp);
  remove("test_ledger.restart");
}

TEST_F(Ledger, MPITwoRanksGiveTheLedgerOfOne)
{
  const std::string d = breaking_scene() +
                        "compute led all seaice/energy\nthermo_style custom step c_led[1]\n"
                        "timestep 2e-5\nthermo 5000\nrun 20000\n";
  deck(d);
  std::vector<double> two(NVALUES + 1);
  for (int k = 1; k <= NVALUES; k++) two[k] = led(k);
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  delete lmp;
  lmp = nullptr;
  if (me == 0) {
    auto ref = make_lammps(MPI_COMM_SELF);
    run_deck(ref, d);
    EXPECT_GT(SeaiceTest::eval(ref, "f_SEAICE_BEAM_STATE"), 0.0);
    for (int k = 1; k <= NVALUES; k++) {
      const double one = SeaiceTest::eval(ref, "c_led[" + std::to_string(k) + "]");
      EXPECT_NEAR(two[k], one, 1e-7 * std::fabs(two[TOTAL])) << "column " << k;
    }
    delete ref;
  }
  lmp = make_lammps(MPI_COMM_WORLD);
}

TEST_F(Ledger, Errors)
{
  deck(breaking_scene());
  EXPECT_LMP_ERROR("must use group all", deck("compute led f1 seaice/energy"));
  EXPECT_LMP_ERROR("keyword 'heat': must be inertia", deck("compute led all seaice/energy heat"));
  EXPECT_LMP_ERROR("inertia: needs a value", deck("compute led all seaice/energy inertia"));
  EXPECT_LMP_ERROR("inertia 'cube': must be disc or sphere",
                   deck("compute led all seaice/energy inertia cube"));
}

}    // namespace
