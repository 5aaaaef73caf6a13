/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: tests of fix seaice/timestep against closed forms of the
   highest frequency of each mechanism, and of its warning and error.
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

using namespace SeaiceTest;

namespace {

const double PI = 3.14159265358979323846;

// n (2 or 3) equal particles of radius r, 1 m apart along x, joined by seaice_beam bonds of
// damping ratio zeta
std::string bonded_pair(int dim, double r, double e, double nu, int n = 2, double zeta = 0.0)
{
  std::string d = "units si\n";
  d += (dim == 2) ? "dimension 2\n" : "";
  d += "atom_style hybrid sphere bond\natom_modify map array\ncomm_modify vel yes cutoff 3.0\n"
       "neighbor 1.0 bin\n";
  d += (dim == 2) ? "boundary f f p\nregion box block -2 3 -10 10 -0.5 0.5\n"
                  : "boundary f f f\nregion box block -2 3 -10 10 -10 10\n";
  d += "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 8\n"
       "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1 0 0\n" +
       std::string(n == 3 ? "create_atoms 1 single 2 0 0\n" : "") + "set group all diameter " +
       num(2 * r) + "\n";
  d += (dim == 2) ? "set group all density/disc 900\n" : "set group all density 900\n";
  d += "special_bonds lj 0 1 1\npair_style floe_coulomb\npair_coeff * * 1e9 0.3 0.5 0.1\n"
       "bond_style seaice_beam\nbond_coeff 1 " +
       num(e) + " " + num(nu) + " 1.0 " + num(zeta) +
       " never\n"
       "create_bonds many all all 1 0.99 1.01\ntimestep 1e-9\n";
  return d;
}

// two 2d disks (or 3d spheres) of radius r whose centres are d apart, mass m each
std::string contact_pair(int dim, double r, double d, double m, const std::string &pair)
{
  std::string s = "units si\n";
  s += (dim == 2) ? "dimension 2\n" : "";
  s += "atom_style sphere\natom_modify map array\ncomm_modify vel yes\nneighbor 0.5 bin\n";
  s += (dim == 2) ? "boundary f f p\nregion box block -20 20 -20 20 -0.5 0.5\n"
                  : "boundary f f f\nregion box block -20 20 -20 20 -20 20\n";
  s += "create_box 1 box\nfix th all property/atom d_thickness\n"
       "create_atoms 1 single 0 0 0\ncreate_atoms 1 single " +
       num(d) +
       " 0 0\n"
       "set group all diameter " +
       num(2 * r) + "\nset group all mass " + num(m) + "\nset group all d_thickness 0.5\n" + pair +
       "timestep 1e-9\n";
  return s;
}

// n disks of radius 1 and mass m in a row along x, 1.9 m apart: each touches its neighbours
std::string row_of_disks(int n, double m, const std::string &pair)
{
  std::string s = contact_pair(2, 1.0, 1.9, m, pair);
  for (int k = 2; k < n; k++)
    s += "create_atoms 1 single " + num(1.9 * k) + " 0 0\nset atom " + std::to_string(k + 1) +
         " diameter 2 mass " + num(m) + " d_thickness 0.5\n";
  return s;
}

// the highest omega^2 of the assembled row: translations x, y and rotation of each disk, the
// normal springs kn between the centres and the tangential springs kt at the contact points
// (slip (y_j - r theta_j) - (y_i + r theta_i)), masses m and disks' inertia m r^2/2 (r = 1)
double row_omega2(int n, double m, double kn, double kt)
{
  const int dof = 3 * n;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(dof, dof);
  for (int c = 0; c + 1 < n; c++) {
    Eigen::VectorXd bn = Eigen::VectorXd::Zero(dof), bt = Eigen::VectorXd::Zero(dof);
    bn(3 * c) = -1.0;
    bn(3 * c + 3) = 1.0;
    bt(3 * c + 1) = -1.0;
    bt(3 * c + 2) = -1.0;
    bt(3 * c + 4) = 1.0;
    bt(3 * c + 5) = -1.0;
    k += kn * bn * bn.transpose() + kt * bt * bt.transpose();
  }
  Eigen::VectorXd s(dof);    // M^-1/2
  for (int i = 0; i < n; i++) {
    s(3 * i) = s(3 * i + 1) = 1.0 / std::sqrt(m);
    s(3 * i + 2) = 1.0 / std::sqrt(0.5 * m);
  }
  const Eigen::MatrixXd a = s.asDiagonal() * k * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().maxCoeff();
}

class Timestep : public Fixture {
 protected:
  void fresh()
  {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
  }
};

// ---------------------------------------------------------------- beam bonds

// the two-disk Timoshenko element in closed form: axial 2 ka/m; bending, rotations alike
// and ends apart (psi_a = psi_b): 6 kb (4/(m L^2) + 1/I); rotations opposite, ends together:
// 2 kb (1+phi)/I = 2 EI/(L I); twist (3d) 2 ktw / I
double beam_omega2(int dim, double r, double e, double nu, double m)
{
  const double g = e / (2 * (1 + nu)), len = 1.0;
  double a, i, j, kappa;
  if (dim == 2) {
    a = 2 * r;
    i = 2.0 / 3.0 * r * r * r;
    j = 0.0;
    kappa = 5.0 / 6.0;
  } else {
    a = PI * r * r;
    i = PI * r * r * r * r / 4;
    j = 2 * i;
    kappa = 0.9;
  }
  const double ka = e * a / len, phi = 12 * e * i / (kappa * g * a * len * len);
  const double kb = e * i / (len * (1 + phi)), ktw = g * j / len;
  const double irot = (dim == 2 ? 0.5 : 0.4) * m * r * r;
  double w2 =
      std::max({2 * ka / m, 6 * kb * (4 / (m * len * len) + 1 / irot), 2 * kb * (1 + phi) / irot});
  if (dim == 3) w2 = std::max(w2, 2 * ktw / irot);
  return w2;
}

TEST_F(Timestep, BondOfTwoEqualParticlesMatchesTheElementsClosedForm)
{
  // r = 0.5 (touching): the axial mode binds; r = 0.25 (apart): the bending mode with the
  // rotations alike binds, and in 3d r = 0.2 with nu = 0.45 too
  for (int dim : {2, 3})
    for (double r : {0.5, 0.25, 0.2}) {
      fresh();
      deck(bonded_pair(dim, r, 1e9, 0.3));
      deck("fix ts all seaice/timestep 0\nrun 0\n");
      const double m = eval("mass[1]");
      const double expect = 2.0 / std::sqrt(beam_omega2(dim, r, 1e9, 0.3, m));
      EXPECT_NEAR(eval("f_ts[6]") / expect, 1.0, 1e-9) << "dim " << dim << " r " << r;
      EXPECT_NEAR(eval("f_ts[1]") / expect, 1.0, 1e-9);
      EXPECT_EQ(eval("f_ts[3]"), 1.0);    // bonds bind
      EXPECT_EQ(eval("f_ts[4]"), 1.0);
      EXPECT_EQ(eval("f_ts[5]"), 2.0);
      EXPECT_NEAR(eval("f_ts[2]"), 1e-9 / expect, 1e-12);
      EXPECT_TRUE(std::isinf(eval("f_ts[7]")));    // no contact touching
      EXPECT_TRUE(std::isinf(eval("f_ts[9]")));    // no buoyancy
    }
}

TEST_F(Timestep, ChainOfThreeIsBoundByTheSharedMassElement)
{
  // three touching disks in a row: the assembled axial modes are 0, ka/m, 3 ka/m; the middle
  // disk's mass shared between its two bonds gives the element ka (1/m + 2/m) = 3 ka/m, the
  // assembled maximum exactly (a per-element estimate with full masses says 2 ka/m)
  deck(bonded_pair(2, 0.5, 1e9, 0.3, 3));
  deck("fix ts all seaice/timestep 0\nrun 0\n");
  const double m = eval("mass[1]"), ka = 1e9 * 1.0 / 1.0;
  EXPECT_NEAR(eval("f_ts[6]") * std::sqrt(3 * ka / m) / 2.0, 1.0, 1e-9);
}

TEST_F(Timestep, DampingLowersTheLimitOfVelocityVerlet)
{
  // one damped mode, x'' = -w^2 x - 2 z w v with v at the half step as LAMMPS's verlet has
  // it: stable for w dt < 2 (sqrt(1+z^2) - z); a single bond: no sharing, z = zeta
  const double zeta = 0.2;
  deck(bonded_pair(2, 0.5, 1e9, 0.3, 2, zeta));
  deck("fix ts all seaice/timestep 0\nrun 0\n");
  const double m = eval("mass[1]");
  const double expect =
      2.0 / std::sqrt(beam_omega2(2, 0.5, 1e9, 0.3, m)) * (std::sqrt(1 + zeta * zeta) - zeta);
  EXPECT_NEAR(eval("f_ts[6]") / expect, 1.0, 1e-9);
}

TEST_F(Timestep, BendingModeBindsForSmallParticles)
{
  // check that the case r = 0.25 is indeed bending-bound (the test above covers a mode that
  // is not the axial one)
  const double m = 900 * PI * 0.25 * 0.25;
  const double axial = 2 * 1e9 * 0.5 / m;
  EXPECT_GT(beam_omega2(2, 0.25, 1e9, 0.3, m), 1.2 * axial);
}

// ---------------------------------------------------------------- contacts

TEST_F(Timestep, FloeCoulombContactIsSqrtKnOverMeff)
{
  const double m = 50.0, e = 1e8, nu = 0.3;
  // frictionless: the normal mode k_n = E w, m_eff = m/2
  deck(contact_pair(2, 1.0, 1.9, m, "pair_style floe_coulomb\npair_coeff * * 1e8 0.3 0 0\n"));
  deck("fix ts all seaice/timestep 0\nrun 0\n");
  EXPECT_NEAR(eval("f_ts[7]") / (2.0 / std::sqrt(e / (m / 2))), 1.0, 1e-12);
  EXPECT_EQ(eval("f_ts[3]"), 2.0);
  EXPECT_EQ(eval("f_ts[4]") + eval("f_ts[5]"), 3.0);
  // with friction: the tangential spring with the rotation of two disks, k_t 3 (2/m)
  fresh();
  deck(contact_pair(2, 1.0, 1.9, m, "pair_style floe_coulomb\npair_coeff * * 1e8 0.3 0.5 0\n"));
  deck("fix ts all seaice/timestep 0\nrun 0\n");
  const double kt = e * 2 * (1 - nu) / (2 - nu);
  EXPECT_NEAR(eval("f_ts[7]") / (2.0 / std::sqrt(3 * kt * 2 / m)), 1.0, 1e-12);
  // apart: no limit
  fresh();
  deck(contact_pair(2, 1.0, 2.1, m, "pair_style floe_coulomb\npair_coeff * * 1e8 0.3 0.5 0\n"));
  deck("fix ts all seaice/timestep 0\nrun 0\n");
  EXPECT_TRUE(std::isinf(eval("f_ts[7]")));
  EXPECT_EQ(eval("f_ts[3]"), 0.0);
  EXPECT_EQ(eval("f_ts[2]"), 0.0);
}

TEST_F(Timestep, ContactsShareTheMassesOfTheirAtoms)
{
  // a row of touching disks, frictionless: each disk's mass shared among its contacts.  Three
  // disks: the middle contact element k_n (1/m + 2/m) is the assembled 3 k_n/m exactly (full
  // masses say 2 k_n/m); four: 4 k_n/m, above the assembled (2 + sqrt 2) k_n/m
  const double m = 50.0, e = 1e8, nu = 0.3, kt = e * 2 * (1 - nu) / (2 - nu);
  const std::string frictionless = "pair_style floe_coulomb\npair_coeff * * 1e8 0.3 0 0\n";
  for (int n : {3, 4}) {
    fresh();
    deck(row_of_disks(n, m, frictionless) + "fix ts all seaice/timestep 0\nrun 0\n");
    const double bound = 2.0 / std::sqrt((n == 3 ? 3 : 4) * e / m);
    const double exact = 2.0 / std::sqrt(row_omega2(n, m, e, 0.0));
    EXPECT_NEAR(eval("f_ts[7]") / bound, 1.0, 1e-12) << n;
    EXPECT_LE(eval("f_ts[7]"), exact * (1 + 1e-12)) << n;
    if (n == 3) {
      EXPECT_NEAR(exact / bound, 1.0, 1e-9);
    }
    EXPECT_NEAR(eval("f_ts[1]"), eval("f_ts[7]"), 0.0);
  }
  // with friction, three disks: the tangential mode of the middle element, k_t (1/m + 2/m)
  // (1 + 2) = 9 k_t/m, bounds the assembled system with its rotations
  fresh();
  deck(row_of_disks(3, m, "pair_style floe_coulomb\npair_coeff * * 1e8 0.3 0.5 0\n") +
       "fix ts all seaice/timestep 0\nrun 0\n");
  EXPECT_NEAR(eval("f_ts[7]") / (2.0 / std::sqrt(9 * kt / m)), 1.0, 1e-12);
  EXPECT_LE(eval("f_ts[7]"), 2.0 / std::sqrt(row_omega2(3, m, e, kt)));
}

TEST_F(Timestep, HertzContactUsesItsTangentStiffness)
{
  const double m = 50.0, e = 1e8, nu = 0.3, r = 1.0, delta = 0.1;
  deck(contact_pair(3, r, 2 * r - delta, m,
                    "pair_style floe_coulomb normal hertz\npair_coeff * * 1e8 0.3 0 0\n"));
  deck("fix ts all seaice/timestep 0\nrun 0\n");
  // dF/d delta of F = 4/3 E* sqrt(R* delta) delta: 2 E* sqrt(R* delta), E* = E / (2(1-nu^2))
  const double estar = e / (2 * (1 - nu * nu)), k = 2 * estar * std::sqrt(0.5 * r * delta);
  EXPECT_NEAR(eval("f_ts[7]") / (2.0 / std::sqrt(k / (m / 2))), 1.0, 1e-9);
}

TEST_F(Timestep, RidgeContactIsSqrtEhOverMeff)
{
  const double m = 50.0, e = 2e7;
  deck(contact_pair(2, 1.0, 1.9, m, "pair_style ridge\npair_coeff * * 2e7 0.185 0 0\n"));
  deck("fix ts all seaice/timestep 0\nrun 0\n");
  EXPECT_NEAR(eval("f_ts[8]") / (2.0 / std::sqrt(e * 0.5 / (m / 2))), 1.0, 1e-12);
  EXPECT_EQ(eval("f_ts[3]"), 3.0);
}

// ---------------------------------------------------------------- buoyancy

TEST_F(Timestep, BuoyancyIsTheWaterLineSpring)
{
  // a disk of radius 1 whose centre is u = 0.3 above the sea level: k = rho_w g 2 sqrt(r^2-u^2)
  const double m = 800.0, u = 0.3;
  deck("units si\ndimension 2\natom_style sphere\natom_modify map array\nboundary f f p\n"
       "region box block -5 5 -5 5 -0.5 0.5\ncreate_box 1 box\ncreate_atoms 1 single 0 " +
       num(u) + " 0\nset atom 1 diameter 2\nset atom 1 mass " + num(m) +
       "\nfix bd all buoyancy/drag side lin_drag 10\ntimestep 1e-3\n"
       "fix ts all seaice/timestep 0\nrun 0\n");
  const double k = 1000.0 * 9.81 * 2 * std::sqrt(1 - u * u);
  EXPECT_NEAR(eval("f_ts[9]") / (2.0 / std::sqrt(k / m)), 1.0, 1e-12);
  EXPECT_EQ(eval("f_ts[3]"), 4.0);
  EXPECT_EQ(eval("f_ts[4]"), 1.0);
  EXPECT_EQ(eval("f_ts[5]"), 0.0);
}

// ---------------------------------------------------------------- warning and error

TEST_F(Timestep, WarnsAboveTheSafetyFractionAndNotBelow)
{
  const double m = 50.0, e = 1e8;
  const double dtc = 2.0 / std::sqrt(e / (m / 2));
  const std::string pair = "pair_style floe_coulomb\npair_coeff * * 1e8 0.3 0 0\n";
  // below: 0.45 dt_crit with the default safety 0.5
  deck(contact_pair(2, 1.0, 1.99, m, pair));
  std::string out = screen_of("fix nve all nve/sphere disc\nfix ts all seaice/timestep 5\n"
                              "timestep " +
                              num(0.45 * dtc) + "\nrun 0\n");
  EXPECT_NEAR(eval("f_ts[2]"), 0.45, 1e-9);
  out += screen_of("run 10\n");
  EXPECT_THAT(out, ::testing::Not(::testing::HasSubstr("Fix seaice/timestep")));
  // above: 0.55 dt_crit
  fresh();
  deck(contact_pair(2, 1.0, 1.99, m, pair));
  out = screen_of("fix nve all nve/sphere disc\nfix ts all seaice/timestep 5\ntimestep " +
                  num(0.55 * dtc) + "\nrun 10\n");
  EXPECT_THAT(out, ::testing::HasSubstr("WARNING: Fix seaice/timestep"));
  EXPECT_THAT(out, ::testing::HasSubstr("floe_coulomb contacts (atoms 1 2)"));
  EXPECT_THAT(out, ::testing::HasSubstr("safety fraction 0.5"));
  // a stricter safety fraction warns at 0.45 too
  fresh();
  deck(contact_pair(2, 1.0, 1.99, m, pair));
  out = screen_of("fix ts all seaice/timestep 0 safety 0.4\ntimestep " + num(0.45 * dtc) +
                  "\nrun 0\n");
  EXPECT_THAT(out, ::testing::HasSubstr("WARNING: Fix seaice/timestep"));
}

TEST_F(Timestep, ActionErrorStops)
{
  const double m = 50.0, dtc = 2.0 / std::sqrt(1e8 / (m / 2));
  deck(contact_pair(2, 1.0, 1.99, m, "pair_style floe_coulomb\npair_coeff * * 1e8 0.3 0 0\n"));
  deck("fix ts all seaice/timestep 0 action error\ntimestep " + num(0.6 * dtc) + "\n");
  EXPECT_LMP_ERROR("the timestep .* s is 0.6 times the critical timestep", deck("run 0"));
}

// ---------------------------------------------------------------- MPI: 1 vs 2 ranks

TEST(TimestepMPI, TwoRanksGiveTheLimitsOfOne)
{
  // a bonded chain of 4 disks (r = 0.5, 1 m apart) continued by 2 touching ones (0.95 m
  // apart), split between the ranks at x = 3.5: the binding contact 4-5 (atom 4 has a bond
  // and a contact, atom 5 two contacts) and its atoms' element counts cross the boundary
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  std::string d = "units si\ndimension 2\natom_style hybrid sphere bond\natom_modify map array\n"
                  "comm_modify vel yes cutoff 3.0\nneighbor 1.0 bin\nboundary f f p\n"
                  "region box block -2 9 -5 5 -0.5 0.5\n"
                  "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 8\n";
  for (double x : {0.0, 1.0, 2.0, 3.0, 3.95, 4.9})
    d += "create_atoms 1 single " + num(x) + " 0 0\n";
  d += "set group all diameter 1.0\nset group all density/disc 900\n"
       "special_bonds lj 0 1 1\npair_style floe_coulomb\npair_coeff * * 1e9 0.3 0.5 0.1\n"
       "bond_style seaice_beam\nbond_coeff 1 1e9 0.3 1.0 0 never\n"
       "create_bonds many all all 1 0.99 1.01\ntimestep 1e-9\n"
       "fix ts all seaice/timestep 0\nthermo_style custom step f_ts[1] f_ts[6] f_ts[7]\nrun 0\n";
  auto lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, "processors 2 1 1\n" + d);
  const int nlocal = lmp->atom->nlocal;
  double two[10];
  for (int k = 1; k <= 9; k++) two[k] = SeaiceTest::eval(lmp, "f_ts[" + std::to_string(k) + "]");
  delete lmp;
  if (me != 0) return;
  EXPECT_GT(nlocal, 0);
  EXPECT_LT(nlocal, 6);
  auto ref = make_lammps(MPI_COMM_SELF);
  run_deck(ref, d);
  for (int k : {1, 2, 3, 6, 7, 8, 9}) {    // (4), (5): the atoms, which ties may swap
    const double one = SeaiceTest::eval(ref, "f_ts[" + std::to_string(k) + "]");
    if (std::isinf(one))
      EXPECT_TRUE(std::isinf(two[k])) << k;
    else
      EXPECT_NEAR(two[k], one, 1e-12 * one) << k;
  }
  EXPECT_FALSE(std::isinf(SeaiceTest::eval(ref, "f_ts[6]")));
  EXPECT_FALSE(std::isinf(SeaiceTest::eval(ref, "f_ts[7]")));
  delete ref;
}

TEST_F(Timestep, BadArguments)
{
  deck(contact_pair(2, 1.0, 1.99, 50.0, "pair_style floe_coulomb\npair_coeff * * 1e8 0.3 0 0\n"));
  EXPECT_LMP_ERROR("expected N", deck("fix ts all seaice/timestep"));
  EXPECT_LMP_ERROR("N = -1: must be >= 0", deck("fix ts all seaice/timestep -1"));
  EXPECT_LMP_ERROR("keyword 'fraction'", deck("fix ts all seaice/timestep 10 fraction 0.5"));
  EXPECT_LMP_ERROR("safety 2: must lie in", deck("fix ts all seaice/timestep 10 safety 2"));
  EXPECT_LMP_ERROR("action 'stop'", deck("fix ts all seaice/timestep 10 action stop"));
  EXPECT_LMP_ERROR("inertia 'ring'", deck("fix ts all seaice/timestep 10 inertia ring"));
  EXPECT_LMP_ERROR("safety: needs a value", deck("fix ts all seaice/timestep 10 safety"));
}

}    // namespace
