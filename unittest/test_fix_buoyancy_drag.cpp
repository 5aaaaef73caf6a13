/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: tests of fix buoyancy/drag against closed forms.
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

using namespace SeaiceTest;

namespace {

const double PI = 3.14159265358979323846;
const double RHO_W = 1000.0, G = 9.81;

// independent closed forms (written here again, not taken from the style)
double segment_area(double r, double d)    // circular segment of depth d
{
  if (d <= 0.0) return 0.0;
  if (d >= 2.0 * r) return PI * r * r;
  const double a = 2.0 * acos((r - d) / r);
  return 0.5 * r * r * (a - sin(a));
}
double cap_volume(double r, double d)    // spherical cap of height d
{
  if (d <= 0.0) return 0.0;
  if (d >= 2.0 * r) return 4.0 / 3.0 * PI * r * r * r;
  return PI * d * d * (3.0 * r - d) / 3.0;
}
// draft d at which the submerged fraction equals ratio (bisection to round-off)
template <class F> double draft_for(F frac, double r, double ratio)
{
  double lo = 0.0, hi = 2.0 * r;
  for (int it = 0; it < 200; it++) {
    const double mid = 0.5 * (lo + hi);
    (frac(r, mid) < ratio ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// a number as a deck needs it: all 17 digits
std::string side2d(double y, double r, double mass)
{
  return "units si\n"
         "dimension 2\n"
         "atom_style sphere\n"
         "atom_modify map array\n"
         "region box block -50 50 -50 50 -0.5 0.5\n"
         "create_box 1 box\n"
         "create_atoms 1 single 0 " +
         num(y) +
         " 0\n"
         "set atom 1 diameter " +
         num(2 * r) +
         "\n"
         "set atom 1 mass " +
         num(mass) +
         "\n"
         "fix nve all nve/sphere disc\n"
         "timestep 0.001\n";
}

std::string side3d(double z, double r, double mass)
{
  return "units si\n"
         "atom_style sphere\n"
         "atom_modify map array\n"
         "region box block -100 100 -100 100 -100 100\n"
         "create_box 1 box\n"
         "create_atoms 1 single 0 0 " +
         num(z) +
         "\n"
         "set atom 1 diameter " +
         num(2 * r) +
         "\n"
         "set atom 1 mass " +
         num(mass) +
         "\n"
         "fix nve all nve/sphere\n"
         "timestep 0.001\n";
}

std::string plan2d(double r, double h, double mass)
{
  return "units si\n"
         "dimension 2\n"
         "atom_style sphere\n"
         "atom_modify map array\n"
         "region box block -500 500 -500 500 -0.5 0.5\n"
         "create_box 1 box\n"
         "create_atoms 1 single 0 0 0\n"
         "fix th all property/atom d_thickness\n"
         "set atom 1 diameter " +
         num(2 * r) +
         "\n"
         "set atom 1 mass " +
         num(mass) +
         "\n"
         "set atom 1 d_thickness " +
         num(h) +
         "\n"
         "fix nve all nve/sphere disc\n"
         "timestep 1.0\n";
}

class BuoyancyDrag : public Fixture {};

// ---------------------------------------------------------------- floating equilibrium

TEST_F(BuoyancyDrag, FloatingDisk2DMatchesArchimedes)
{
  const double r = 0.5, rho_i = 900.0, mass = rho_i * PI * r * r;
  deck(side2d(0.3, r, mass));
  deck("fix g all gravity 9.81 vector 0 -1 0\n"
       "fix bd all buoyancy/drag side lin_drag 4600 drag 1\n"
       "fix 2d all enforce2d\n"
       "run 12000\n");
  const double expect = draft_for(
      [](double rr, double d) { return segment_area(rr, d) / (PI * rr * rr); }, r, rho_i / RHO_W);
  const double draft = r - eval("y[1]");
  EXPECT_NEAR(draft / expect, 1.0, 1.0e-6) << "draft " << draft << " expected " << expect;
  EXPECT_NEAR(eval("f_bd[1]"), mass * G, 1.0e-6 * mass * G);
}

TEST_F(BuoyancyDrag, FloatingSphere3DMatchesArchimedes)
{
  const double r = 0.5, rho_i = 917.0, mass = rho_i * 4.0 / 3.0 * PI * r * r * r;
  deck(side3d(0.2, r, mass));
  deck("fix g all gravity 9.81 vector 0 0 -1\n"
       "fix bd all buoyancy/drag side lin_drag 3000 drag 1\n"
       "run 12000\n");
  const double expect = draft_for(
      [](double rr, double d) { return cap_volume(rr, d) / (4.0 / 3.0 * PI * rr * rr * rr); }, r,
      rho_i / RHO_W);
  const double draft = r - eval("z[1]");
  EXPECT_NEAR(draft / expect, 1.0, 1.0e-6) << "draft " << draft << " expected " << expect;
}

TEST_F(BuoyancyDrag, FloatingDraftForSeveralDensities)
{
  // the particle sits at the depth where rho_w V_sub = m, whatever the density
  for (double ratio : {0.2, 0.5, 0.917}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    const double r = 1.0, mass = ratio * RHO_W * PI * r * r;
    deck(side2d(0.0, r, mass));
    deck("fix g all gravity 9.81 vector 0 -1 0\n"
         "fix bd all buoyancy/drag side lin_drag 8000\n"
         "fix 2d all enforce2d\n"
         "run 15000\n");
    const double expect = draft_for(
        [](double rr, double d) { return segment_area(rr, d) / (PI * rr * rr); }, r, ratio);
    EXPECT_NEAR((r - eval("y[1]")) / expect, 1.0, 1.0e-6) << "rho_i/rho_w = " << ratio;
  }
}

// ---------------------------------------------------------------- buoyancy force

TEST_F(BuoyancyDrag, FullySubmergedGetsRhoGV)
{
  const double r = 0.4, mass = 123.0;
  deck(side2d(-3.0, r, mass));
  deck("fix bd all buoyancy/drag side g 9.81\n"
       "run 0\n");
  EXPECT_DOUBLE_EQ(eval("f_bd[1]"), RHO_W * G * PI * r * r);
  EXPECT_DOUBLE_EQ(eval("fy[1]"), RHO_W * G * PI * r * r);
  EXPECT_EQ(eval("fx[1]"), 0.0);
  EXPECT_EQ(gather("torque", 3)[2], 0.0);
}

TEST_F(BuoyancyDrag, FullySubmergedSphereGetsRhoGV)
{
  const double r = 0.3, mass = 10.0;
  deck(side3d(-5.0, r, mass));
  deck("fix bd all buoyancy/drag side rho_water 1025 sea_level 2.0 g 9.8\n"
       "run 0\n");
  EXPECT_DOUBLE_EQ(eval("fz[1]"), 1025.0 * 9.8 * 4.0 / 3.0 * PI * r * r * r);
}

TEST_F(BuoyancyDrag, AboveWaterGetsNone)
{
  const double r = 0.4, mass = 100.0;
  deck(side2d(0.41, r, mass));    // lowest point 1 cm above the water line
  deck("fix g all gravity 9.81 vector 0 -1 0\n"
       "fix bd all buoyancy/drag side\n"
       "velocity all set 1.0 0.5 0.0\n"
       "run 0\n");
  EXPECT_EQ(eval("f_bd[1]"), 0.0);
  EXPECT_EQ(eval("f_bd[2]"), 0.0);    // and no water drag either
  EXPECT_NEAR(eval("fy[1]"), -mass * G, 1e-12 * mass * G);
  EXPECT_EQ(eval("fx[1]"), 0.0);
}

TEST_F(BuoyancyDrag, PartialSubmersionIsTheCircularSegment)
{
  const double r = 0.7, mass = 100.0;
  for (double y : {0.5, 0.0, -0.2, -0.69}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(side2d(y, r, mass));
    deck("fix bd all buoyancy/drag side\n"
         "run 0\n");
    const double yy = eval("y[1]");    // as LAMMPS stored it
    EXPECT_NEAR(eval("f_bd[1]"), RHO_W * G * segment_area(r, r - yy), 1e-10 * RHO_W * G)
        << "centre at " << y;
  }
}

TEST_F(BuoyancyDrag, PartialSubmersionIsTheSphericalCap)
{
  const double r = 0.7, mass = 100.0;
  for (double z : {0.6, 0.1, -0.3}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(side3d(z, r, mass));
    deck("fix bd all buoyancy/drag side\n"
         "run 0\n");
    const double zz = eval("z[1]");
    EXPECT_NEAR(eval("f_bd[1]"), RHO_W * G * cap_volume(r, r - zz), 1e-10 * RHO_W * G);
  }
}

TEST_F(BuoyancyDrag, UndampedBobbingConservesEnergy)
{
  // without drag, buoyancy is conservative: KE + m g y + the fix's hydrostatic potential
  // (vector element 5) stays constant; a wrong potential or force breaks it at O(1)
  const double r = 0.5, mass = 0.6 * RHO_W * PI * r * r;
  deck(side2d(0.45, r, mass));
  deck("fix g all gravity 9.81 vector 0 -1 0\n"
       "fix bd all buoyancy/drag side drag 0\n"
       "fix 2d all enforce2d\n"
       "timestep 0.0002\n"
       "variable e equal 0.5*mass[1]*(vx[1]^2+vy[1]^2)+mass[1]*9.81*y[1]+f_bd[5]\n"
       "run 0\n");
  const double e0 = eval("v_e");
  double emax = 0.0, ymin = 1e9, ymax = -1e9;
  for (int k = 0; k < 40; k++) {
    deck("run 500\n");
    emax = std::max(emax, std::fabs(eval("v_e") - e0));
    ymin = std::min(ymin, eval("y[1]"));
    ymax = std::max(ymax, eval("y[1]"));
  }
  EXPECT_GT(ymax - ymin, 0.1);    // it really bobbed
  // bound: velocity Verlet energy error ~ (omega dt)^2 of the oscillation energy
  const double amplitude_energy = mass * G * (ymax - ymin);
  EXPECT_LT(emax, 1e-5 * amplitude_energy) << "energy drift " << emax;
}

// ---------------------------------------------------------------- drag

TEST_F(BuoyancyDrag, TerminalVelocityOfASinkingSphere)
{
  const double r = 0.1, rho_p = 2500.0, cd = 0.8;
  const double vol = 4.0 / 3.0 * PI * r * r * r, mass = rho_p * vol;
  deck(side3d(-20.0, r, mass));
  deck("fix g all gravity 9.81 vector 0 0 -1\n"
       "fix bd all buoyancy/drag side drag 0.8 sea_level 50\n"
       "timestep 0.01\n"
       "run 3000\n");
  const double vt = sqrt(2.0 * (mass - RHO_W * vol) * G / (RHO_W * cd * PI * r * r));
  EXPECT_NEAR(-eval("vz[1]") / vt, 1.0, 1e-9) << "vz " << eval("vz[1]") << " vt " << vt;
  EXPECT_NEAR(eval("f_bd[4]"), (mass - RHO_W * vol) * G, 1e-8 * mass * G);
}

TEST_F(BuoyancyDrag, QuadraticDragDecay)
{
  // fully submerged, no gravity: m dv/dt = -1/2 rho_w cd A v^2 -> v = v0 / (1 + b v0 t)
  const double r = 0.2, mass = 50.0, cd = 1.2, v0 = 3.0;
  deck(side3d(0.0, r, mass));
  deck("fix bd all buoyancy/drag side drag 1.2 g 0 sea_level 10\n"
       "velocity all set 3.0 0 0\n"
       "timestep 0.0001\n"
       "run 20000\n");
  const double b = 0.5 * RHO_W * cd * PI * r * r / mass, t = 2.0;
  EXPECT_NEAR(eval("vx[1]") / (v0 / (1.0 + b * v0 * t)), 1.0, 1e-6);
  // the drag took exactly the kinetic energy that was lost (velocity Verlet's half kicks)
  const double lost = 0.5 * mass * (v0 * v0 - eval("vx[1]") * eval("vx[1]"));
  EXPECT_NEAR(eval("f_bd") / lost, 1.0, 1e-12);
  EXPECT_NEAR(eval("ecouple") / lost, 1.0, 1e-12);
}

TEST_F(BuoyancyDrag, LinearDragDecay)
{
  const double r = 0.2, mass = 50.0, b = 400.0, v0 = 3.0;
  deck(side2d(-5.0, r, mass));
  deck("fix bd all buoyancy/drag side drag 0 lin_drag 400 g 0\n"
       "velocity all set 3.0 0 0\n"
       "timestep 0.0001\n"
       "run 10000\n");
  const double c = b * 2.0 * r / mass, t = 1.0;    // area 2r per unit length in 2d
  // backward Euler is first order: the bound is (c dt) (c t) / 2
  EXPECT_NEAR(eval("vx[1]") / (v0 * exp(-c * t)), 1.0, 0.6 * c * 1e-4 * c * t);
}

TEST_F(BuoyancyDrag, CurrentCarriesAParticle)
{
  // a free particle in a uniform current ends at the current's velocity, without overshoot
  const double r = 0.2, mass = 5.0;
  deck(side2d(-5.0, r, mass));
  deck("variable ux equal 0.3\n"
       "fix bd all buoyancy/drag side drag 1 lin_drag 50 g 0 current v_ux -0.1\n"
       "timestep 0.01\n"
       "run 3000\n");
  EXPECT_NEAR(eval("vx[1]"), 0.3, 1e-6);
  EXPECT_NEAR(eval("vy[1]"), -0.1, 1e-6);
}

TEST_F(BuoyancyDrag, RotationalDragDecay)
{
  // T = -Cr rho_w r^4 |w| w (2d, per unit length), I = m r^2 / 2 -> w = w0 / (1 + k w0 t)
  const double r = 0.3, mass = 20.0, crot = 0.5, w0 = 4.0;
  deck(side2d(-5.0, r, mass));
  deck("fix bd all buoyancy/drag side drag 0 rot_drag 0.5 g 0\n"
       "set atom 1 omega 0 0 4.0\n"
       "timestep 0.0001\n"
       "run 10000\n");
  const double k = crot * RHO_W * r * r * r * r / (0.5 * mass * r * r), t = 1.0;
  EXPECT_NEAR(gather("omega", 3)[2] / (w0 / (1.0 + k * w0 * t)), 1.0, 1e-6);
}

TEST_F(BuoyancyDrag, StiffDragIsStable)
{
  // drag relaxation time m / c ~ 1e-6 s, 1e5 times below the timestep: the particle takes the
  // current's velocity at once and never overshoots.  It moves 20-500 radii a step across;
  // the heave of its first step (0.01 m) is below half its radius, where the fix's guard would
  // call it a blow-up of the water-line spring (the neighbor list is built every step)
  const double r = 0.05, mass = 0.5 * RHO_W * PI * r * r;
  deck(side2d(0.0, r, mass));
  deck("neigh_modify delay 0 every 1 check no\n"
       "fix g all gravity 9.81 vector 0 -1 0\n"
       "fix bd all buoyancy/drag side lin_drag 1e8 drag 100 current 2.0 0\n"
       "fix 2d all enforce2d\n"
       "velocity all set 50 -0.2 0\n"
       "timestep 0.1\n");
  for (int k = 0; k < 20; k++) {
    deck("run 5\n");
    const double vx = eval("vx[1]"), vy = eval("vy[1]");
    ASSERT_TRUE(std::isfinite(vx) && std::isfinite(vy));
    EXPECT_NEAR(vx, 2.0, 1e-6);
    EXPECT_LT(std::fabs(vy), 1e-3);
  }
}

TEST_F(BuoyancyDrag, StiffDragSettlesAtTheDraft)
{
  // m / c ~ 1e-3 s against a 0.1 s timestep, and still the exact Archimedes draft
  const double r = 0.05, mass = 0.5 * RHO_W * PI * r * r;
  deck(side2d(0.02, r, mass));
  deck("fix g all gravity 9.81 vector 0 -1 0\n"
       "fix bd all buoyancy/drag side lin_drag 9e4 drag 100\n"
       "fix 2d all enforce2d\n"
       "timestep 0.1\n"
       "run 3000\n");
  const double expect =
      draft_for([](double rr, double d) { return segment_area(rr, d) / (PI * rr * rr); }, r, 0.5);
  EXPECT_NEAR((r - eval("y[1]")) / expect, 1.0, 1e-6);
}

// ---------------------------------------------------------------- plan view

TEST_F(BuoyancyDrag, PlanViewDragMatchesFormula)
{
  // F = rho_o (c_ov 2 pi r 0.9h + c_oh pi r^2)|u_o - v|(u_o - v) + rho_a (...)|u_a - v|(u_a - v)
  const double r = 20.0, h = 1.0, mass = 916.0 * PI * r * r * h;
  deck(plan2d(r, h, mass));
  deck("fix bd all buoyancy/drag plan current 0.1 -0.2 wind 10 5\n"
       "velocity all set 0.5 0.25 0\n"
       "set atom 1 omega 0 0 0.01\n"
       "timestep 1e-6\n"
       "run 0\n");
  const double v[2] = {0.5, 0.25}, uo[2] = {0.1, -0.2}, ua[2] = {10.0, 5.0};
  const double ko = RHO_W * (0.85 * 2 * PI * r * 0.9 * h + 5e-4 * PI * r * r);
  const double ka = 1.2754 * (0.4 * 2 * PI * r * 0.1 * h + 2.5e-4 * PI * r * r);
  const double so = std::hypot(uo[0] - v[0], uo[1] - v[1]);
  const double sa = std::hypot(ua[0] - v[0], ua[1] - v[1]);
  for (int k = 0; k < 2; k++) {
    const double expect = ko * so * (uo[k] - v[k]) + ka * sa * (ua[k] - v[k]);
    EXPECT_NEAR(eval(k == 0 ? "fx[1]" : "fy[1]") / expect, 1.0, 1e-6);
    EXPECT_NEAR(eval(k == 0 ? "f_bd[2]" : "f_bd[3]") / expect, 1.0, 1e-6);
  }
  const double w = 0.01;
  const double kt =
      PI * pow(r, 4) *
      (RHO_W * (5e-4 * r / 5 + 0.85 * 0.9 * h) + 1.2754 * (2.5e-4 * r / 5 + 0.4 * 0.1 * h));
  EXPECT_NEAR(gather("torque", 3)[2] / (-kt * w * w), 1.0, 1e-6);
}

TEST_F(BuoyancyDrag, PlanViewThinFloeFollowsCurrentStably)
{
  // quadratic ocean drag relaxes the relative velocity as dv0 / (1 + (k/m)|dv0| t); here its
  // time scale m / (k |dv0|) ~ 0.2 s is five times below the 1 s timestep
  const double r = 1.0, h = 0.01, mass = 916.0 * PI * r * r * h;
  deck(plan2d(r, h, mass));
  // 3 m a step, 3 radii: the plan view's drag has no guard of its own (no spring; the contact
  // styles guard motion), with the neighbor list built every step
  deck("neigh_modify delay 0 every 1 check no\n"
       "variable uy atom 0.05+0*x\n"
       "fix bd all buoyancy/drag plan current 0.2 v_uy air_drag 0 0\n"
       "velocity all set -3 0 0\n");
  const double k = RHO_W * (0.85 * 2 * PI * r * 0.9 * h + 5e-4 * PI * r * r);
  const double dv0[2] = {3.2, 0.05}, s0 = std::hypot(dv0[0], dv0[1]);
  for (int n = 1; n <= 10; n++) {
    deck("run 20\n");
    const double t = 20.0 * n, shrink = 1.0 / (1.0 + k / mass * s0 * t);
    const double dvx = 0.2 - eval("vx[1]"), dvy = 0.05 - eval("vy[1]");
    ASSERT_GT(dvx, 0.0) << "overshoot at t = " << t;
    // the half-step start-up shifts the algebraic decay by at most one step: dt / t
    EXPECT_NEAR(dvx / (dv0[0] * shrink), 1.0, 1.0 / t) << "t = " << t;
    EXPECT_NEAR(dvy / (dv0[1] * shrink), 1.0, 1.0 / t) << "t = " << t;
  }
}

// integrate yes: the fix moves its floes itself, the drag in the final half kick's pass; the
// same bits as fix nve/sphere disc + the drag in post_force + fix enforce2d, on a field of
// 144 floes in contact (floe_coulomb), with a per-atom current (and with uniform flows)
std::string plan_field(const std::string &integrator, const std::string &current)
{
  std::string d = "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
                  "comm_modify vel yes\nboundary p p p\nneighbor 2.0 bin\n"
                  "region box block 0 114 0 114 -0.5 0.5\ncreate_box 1 box\n";
  for (int i = 0; i < 12; i++)
    for (int j = 0; j < 12; j++)
      d += "create_atoms 1 single " + num(9.5 * i + 4.75 + 0.3 * std::sin(1.3 * (i + 12 * j))) +
           " " + num(9.5 * j + 4.75) + " 0\n";
  d += "fix th all property/atom d_thickness\n"
       "variable d atom 9.6+0.6*sin(7.3*id)\nset group all diameter v_d\n"
       "variable m atom 916*PI*(v_d/2)^2*(1+0.2*cos(id))\nset group all mass v_m\n"
       "variable h atom 1+0.2*cos(id)\nset group all d_thickness v_h\n"
       "variable vx atom 0.8*sin(3.1*id)\nvariable vy atom 0.8*cos(2.3*id)\n"
       "velocity all set v_vx v_vy 0\nvariable w atom 0.05*sin(1.7*id)\n"
       "set group all omega 0 0 0.02\n"
       "pair_style floe_coulomb\npair_coeff * * 1e6 0.3 0.3 0.1\n"
       "variable ux atom 0.1+0.001*y\n" +
       integrator + "\n" + "fix bd all buoyancy/drag plan current " + current + " 0.05 wind 5 -8" +
       (integrator.empty() ? " integrate yes" : "") + "\n" +
       (integrator.empty() ? "" : "fix 2d all enforce2d\n") + "timestep 0.01\n";
  return d;
}

TEST(BuoyancyDragIntegrate, SameBitsAsNveSphereAndTheDrag)
{
  for (const char *current : {"v_ux", "0.1"}) {
    std::vector<std::vector<double>> seen[2];
    for (int pass = 0; pass < 2; pass++) {
      auto lmp = make_lammps(MPI_COMM_WORLD);
      run_deck(lmp, plan_field(pass == 0 ? "fix nve all nve/sphere disc" : "", current));
      for (int s = 0; s < 4; s++) {
        run_deck(lmp, "run " + std::to_string(s == 0 ? 0 : 100) + "\n");
        for (const char *name : {"x", "v", "f", "omega", "torque"})
          seen[pass].push_back(gather(lmp, name, 3));
        seen[pass].push_back({eval(lmp, "f_bd"), eval(lmp, "f_bd[2]"), eval(lmp, "f_bd[3]")});
      }
      delete lmp;
    }
    ASSERT_EQ(seen[0].size(), seen[1].size());
    for (size_t k = 0; k < seen[0].size(); k++)
      for (size_t i = 0; i < seen[0][k].size(); i++)
        ASSERT_EQ(seen[0][k][i], seen[1][k][i]) << "current " << current << ": checkpoint " << k / 6
                                                << ", value " << k % 6 << " [" << i << "]";
  }
}

// ---------------------------------------------------------------- restart

TEST_F(BuoyancyDrag, RestartKeepsDissipatedEnergy)
{
  const double r = 0.2, mass = 50.0;
  deck(side2d(-5.0, r, mass));
  deck("fix bd all buoyancy/drag side g 0 drag 1\n"
       "velocity all set 2.0 0 0\n"
       "run 500\n");
  const double before = eval("f_bd");
  ASSERT_GT(before, 0.0);
  const std::string file = "test_buoyancy_drag.restart";
  deck("write_restart " + file + "\n");
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("read_restart " + file +
       "\n"
       "compute_modify thermo_temp extra/dof 0\n"    // read_restart keeps 3d's default of 3
       "fix bd all buoyancy/drag side g 0 drag 1\n"
       "fix nve all nve/sphere disc\n"
       "run 0\n");
  EXPECT_DOUBLE_EQ(eval("f_bd"), before);
  remove(file.c_str());
}

// ---------------------------------------------------------------- errors

// ---------------------------------------------------------------- extreme input

TEST_F(BuoyancyDrag, ZeroTimestepIsAnError)
{
  deck(side2d(0.0, 1.0, 500.0) + "fix bd all buoyancy/drag side lin_drag 10\ntimestep 0\n");
  EXPECT_LMP_ERROR("the timestep is 0 s: its implicit drag needs a timestep > 0", deck("run 0"));
}

TEST_F(BuoyancyDrag, InfiniteCurrentIsAnError)
{
  deck(side2d(0.0, 1.0, 500.0) + "variable u equal exp(1000)\n"
                                 "fix bd all buoyancy/drag side lin_drag 10 current v_u 0\n");
  EXPECT_LMP_ERROR("current: variable u evaluates to a non-finite velocity on step 0",
                   deck("run 0"));
}

TEST_F(BuoyancyDrag, InfinitePerAtomCurrentIsAnError)
{
  deck(side2d(0.0, 1.0, 500.0) + "variable u atom exp(1000*id)\n"
                                 "fix bd all buoyancy/drag side lin_drag 10 current v_u 0\n");
  EXPECT_LMP_ERROR("non-finite velocity at atom 1 on step 0", deck("run 0"));
}

TEST_F(BuoyancyDrag, InfiniteForceStopsTheRun)
{
  deck(side2d(0.0, 1.0, 500.0) + "variable big equal exp(1000)\n"
                                 "fix push all addforce v_big 0 0\n"
                                 "fix bd all buoyancy/drag side\n");
  EXPECT_LMP_ERROR("Fix buoyancy/drag: atom 1 has a non-finite force on step 0: the run has "
                   "blown up",
                   deck("run 10"));
}

TEST_F(BuoyancyDrag, NaNVelocityStopsTheRun)
{
  deck(side2d(0.0, 1.0, 500.0) + "variable nan equal exp(1000)-exp(1000)\n"
                                 "fix bd all buoyancy/drag side\n"
                                 "run 0\n"
                                 "velocity all set v_nan 0 0\n");
  EXPECT_LMP_ERROR("Fix buoyancy/drag: atom 1 has a non-finite velocity on step 0", deck("run 10"));
}

TEST_F(BuoyancyDrag, NaNVelocityStopsAPlanViewRun)
{
  deck(plan2d(10.0, 1.0, 3e5) + "variable nan equal exp(1000)-exp(1000)\n"
                                "fix bd all buoyancy/drag plan wind 10 0\n"
                                "run 0\n"
                                "velocity all set 0 v_nan 0\n");
  EXPECT_LMP_ERROR("Fix buoyancy/drag: atom 1 has a non-finite velocity on step 0", deck("run 10"));
}

TEST_F(BuoyancyDrag, TwoFixesOnTheSameAtomsWarn)
{
  deck(side2d(0.0, 1.0, 500.0) + "group one id 1\nfix bd all buoyancy/drag side\n");
  std::string out = screen_of("run 0\n");
  EXPECT_THAT(out, ::testing::Not(::testing::HasSubstr("counted twice")));
  out = screen_of("fix bd2 one buoyancy/drag side\nrun 0\n");
  EXPECT_THAT(out, ::testing::HasSubstr("WARNING: Fix buoyancy/drag bd2 and fix bd act on the "
                                        "same 1 atoms: their buoyancy is counted twice"));
}

TEST_F(BuoyancyDrag, ErrorInOtherUnits)
{
  deck("units metal\ndimension 2\natom_style sphere\nregion box block 0 10 0 10 -0.5 0.5\n"
       "create_box 1 box\n");
  EXPECT_LMP_ERROR("Fix buoyancy/drag requires 'units si'.*not units metal",
                   deck("fix bd all buoyancy/drag side"));
}

TEST_F(BuoyancyDrag, Errors)
{
  deck(side2d(0.0, 0.5, 10.0));
  EXPECT_LMP_ERROR("expected 'side' or 'plan'", deck("fix bd all buoyancy/drag"));
  EXPECT_LMP_ERROR("mode 'up': must be 'side' or 'plan'", deck("fix bd all buoyancy/drag up"));
  EXPECT_LMP_ERROR("rho_water value -1: must be > 0",
                   deck("fix bd all buoyancy/drag side rho_water -1"));
  EXPECT_LMP_ERROR("drag value -0.5: must be >= 0",
                   deck("fix bd all buoyancy/drag side drag -0.5"));
  EXPECT_LMP_ERROR("keyword 'colour'", deck("fix bd all buoyancy/drag side colour 1"));
  EXPECT_LMP_ERROR("keyword 'drag' needs 1 value", deck("fix bd all buoyancy/drag side drag"));
  EXPECT_LMP_ERROR("'wind' is only valid with 'plan'",
                   deck("fix bd all buoyancy/drag side wind 1 0"));
  EXPECT_LMP_ERROR("'sea_level' is only valid with 'side'",
                   deck("fix bd all buoyancy/drag plan sea_level 1"));
  EXPECT_LMP_ERROR("'current' needs 2 values", deck("fix bd all buoyancy/drag side current 1"));
  // three values in 2d: the third is not taken for a keyword
  EXPECT_LMP_ERROR("current: it takes 2 values in 2d \\(one per dimension\\), not '0' as well",
                   deck("fix bd3 all buoyancy/drag side current 1 0 0"));
  EXPECT_LMP_ERROR("takes 2 values in 2d.*not 'v_w' as well",
                   deck("fix bdw all buoyancy/drag plan wind 1 0 v_w"));
  EXPECT_LMP_ERROR("draft value 1.5: must be in \\(0,1\\]",
                   deck("fix bd all buoyancy/drag plan draft 1.5"));
  EXPECT_LMP_ERROR("Variable nope for fix buoyancy/drag current does not exist",
                   deck("fix bd all buoyancy/drag side current v_nope 0\nrun 0"));
  EXPECT_LMP_ERROR(
      "must be an equal-style or atom-style",
      deck("variable s string abc\nfix bd all buoyancy/drag side current v_s 0\nrun 0"));
  EXPECT_LMP_ERROR("requires a per-atom floe thickness.*d_thickness",
                   deck("fix bd all buoyancy/drag plan\nrun 0"));
  EXPECT_LMP_ERROR("thickness d_h <= 0",
                   deck("fix h all property/atom d_h\n"
                        "fix bd all buoyancy/drag plan thickness d_h\nrun 0"));
  // a thickness stored as an integer vector: said so, not asked for as d_i_h
  EXPECT_LMP_ERROR("thickness i_h: a thickness \\(m\\) is a floating-point per-atom vector",
                   deck("fix bdi all buoyancy/drag plan thickness i_h"));
  EXPECT_LMP_ERROR(
      "floe thickness d_thickness \\(m\\), which is an integer vector i_thickness",
      deck("fix hi all property/atom i_thickness\nfix bd all buoyancy/drag plan\nrun 0"));
  EXPECT_LMP_ERROR("1 point particles", deck("unfix nve\nset atom 1 diameter 0.0\n"
                                             "fix bd all buoyancy/drag side\nrun 0"));
}

TEST_F(BuoyancyDrag, ErrorsOnAtomStyleAndDimension)
{
  deck("units si\natom_style atomic\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n");
  EXPECT_LMP_ERROR("requires an atom style with radius", deck("fix bd all buoyancy/drag side"));
}

TEST_F(BuoyancyDrag, ErrorIntegrateWithAnotherIntegrator)
{
  deck(plan2d(10.0, 1.0, 3e5));
  EXPECT_LMP_ERROR("integrate yes moves 1 atoms that fix nve",
                   deck("fix bd all buoyancy/drag plan integrate yes\nrun 0"));
  EXPECT_LMP_ERROR("'integrate' is only valid with 'plan'",
                   deck("fix bds all buoyancy/drag side integrate yes"));
}

TEST_F(BuoyancyDrag, ErrorPlanIn3D)
{
  deck(side3d(0.0, 0.5, 10.0));
  EXPECT_LMP_ERROR("plan requires a 2d simulation", deck("fix bd all buoyancy/drag plan"));
}

// ---------------------------------------------------------------- MPI: 1 vs 2 ranks

// atoms made one by one, so that their IDs do not depend on the decomposition
std::string mpi_deck()
{
  std::string d = "units si\n"
                  "dimension 2\n"
                  "atom_style sphere\n"
                  "atom_modify map array\n"
                  "region box block -20 20 -10 10 -0.5 0.5\n"
                  "create_box 1 box\n";
  for (int i = 0; i < 60; i++)
    d += "create_atoms 1 single " + num(-19.5 + 0.65 * i) + " " + num(-3.0 + 0.1 * (i % 13)) +
         " 0\n";
  d += "set group all diameter 0.6\n"
       "variable m atom 60+40*(id%5)\n"
       "set group all mass v_m\n"
       "variable vx atom 2.0*sin(1.7*id)\n"
       "variable vy atom cos(0.9*id)\n"
       "velocity all set v_vx v_vy 0\n"
       "variable ux atom 0.05*y\n"
       "fix nve all nve/sphere disc\n"
       "fix g all gravity 9.81 vector 0 -1 0\n"
       "fix bd all buoyancy/drag side drag 1 lin_drag 50 rot_drag 0.2 current v_ux 0\n"
       "fix 2d all enforce2d\n"
       "timestep 0.002\n"
       "run 400\n";
  return d;
}

TEST(BuoyancyDragMPI, TwoRanksMatchOneRank)
{
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";

  auto lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, mpi_deck());
  auto x = gather(lmp, "x", 3), v = gather(lmp, "v", 3), w = gather(lmp, "omega", 3);
  const double e = eval(lmp, "f_bd"), fb = eval(lmp, "f_bd[1]");
  delete lmp;

  if (me == 0) {
    auto ref = make_lammps(MPI_COMM_SELF);
    run_deck(ref, mpi_deck());
    auto x1 = gather(ref, "x", 3), v1 = gather(ref, "v", 3), w1 = gather(ref, "omega", 3);
    for (size_t i = 0; i < x.size(); i++) {
      EXPECT_NEAR(x[i], x1[i], 1e-10) << "x " << i;
      EXPECT_NEAR(v[i], v1[i], 1e-10) << "v " << i;
      EXPECT_NEAR(w[i], w1[i], 1e-10) << "omega " << i;
    }
    EXPECT_NEAR(e, eval(ref, "f_bd"), 1e-9 * std::fabs(e));
    EXPECT_NEAR(fb, eval(ref, "f_bd[1]"), 1e-9 * std::fabs(fb));
    delete ref;
  }
}

}    // namespace
