/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: tests of pair_style ridge against closed forms
   and Granular.jl's compressive-failure tests.
------------------------------------------------------------------------- */

#include "seaice_test.h"
#include "seaice_test_fields.h"

#include "force.h"
#include "pair.h"
#ifndef SEAICE_PLUGIN_PATH
#include "seaice_contact_pair.h"
#endif

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace SeaiceTest;

namespace {

const double PI = 3.14159265358979323846;
const double E = 2e7, NU = 0.185, MU = 0.4, KIC = 1285e3, RHO_I = 916.0, RHO_W = 1000.0, G = 9.81;

// independent closed form of the lens area of two disks (MathWorld, circle-circle intersection)
double lens(double r1, double r2, double d)
{
  if (d >= r1 + r2) return 0.0;
  if (d <= std::fabs(r1 - r2)) return PI * std::pow(std::min(r1, r2), 2);
  return r1 * r1 * std::acos((d * d + r1 * r1 - r2 * r2) / (2 * d * r1)) +
         r2 * r2 * std::acos((d * d + r2 * r2 - r1 * r1) / (2 * d * r2)) -
         0.5 * std::sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2));
}

// two floes: 1 at the origin, 2 at (x2, y2); radii, thicknesses; masses rho_i pi r^2 h
std::string two_floes(double x2, double y2, double r1, double r2, double h1, double h2,
                      const std::string &style = "pair_style ridge\n",
                      const std::string &coeff = "pair_coeff * * 2e7 0.185 0.4 1285e3\n")
{
  return "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
         "comm_modify vel yes\nneighbor 1.0 bin\n"
         "region box block -200 200 -200 200 -0.5 0.5\ncreate_box 2 box\n"
         "fix th all property/atom d_thickness\n"
         "create_atoms 1 single 0 0 0\ncreate_atoms 2 single " +
         num(x2) + " " + num(y2) +
         " 0\n"
         "set atom 1 diameter " +
         num(2 * r1) + "\nset atom 2 diameter " + num(2 * r2) +
         "\n"
         "set atom 1 d_thickness " +
         num(h1) + "\nset atom 2 d_thickness " + num(h2) +
         "\n"
         "set atom 1 mass " +
         num(RHO_I * PI * r1 * r1 * h1) +
         "\n"
         "set atom 2 mass " +
         num(RHO_I * PI * r2 * r2 * h2) +
         "\n"
         "group f1 id 1\ngroup f2 id 2\n" +
         style + coeff +
         (style.empty() ? std::string()
                        : "compute rp all pair ridge\n"
                          "thermo_style custom step c_rp[1] c_rp[2] c_rp[3] c_rp[4] c_rp[5]\n") +
         "timestep 1e-3\n";
}

class Ridge : public Fixture {
 protected:
  double fx(int id) { return eval("fx[" + std::to_string(id) + "]"); }
  double fy(int id) { return eval("fy[" + std::to_string(id) + "]"); }
  double tqz(int id) { return gather("torque", 3)[3 * (id - 1) + 2]; }
  double nfailed() { return eval("c_rp[3]"); }
  // a fresh two-floe deck at distance d whose contact fails at once (tiny K_Ic), then run
  void failing_pair(double r1, double r2, double d, const std::string &run)
  {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(two_floes(d, 0.0, r1, r2, 1.0, 1.0, "pair_style ridge\n",
                   "pair_coeff * * 2e7 0.185 0.4 1.0\n"));
    deck(run);
  }
};

// ---------------------------------------------------------------- failure threshold

TEST_F(Ridge, HeadOnFailureAtExactlyKIcHminToTheThreeHalves)
{
  for (double h2 : {0.5, 1.0}) {    // equal floes, and a thicker second floe: h_min governs
    const double h1 = 0.5, hmin = 0.5, kn = E * hmin, fmax = KIC * std::pow(hmin, 1.5);
    for (double factor : {1.0 - 1e-9, 1.0 + 1e-9}) {
      delete lmp;
      lmp = make_lammps(MPI_COMM_WORLD);
      const double overlap = factor * fmax / kn;    // k_n delta = factor F_max, no motion
      deck(two_floes(2.0 - overlap, 0.0, 1.0, 1.0, h1, h2));
      deck("run 1\n");
      if (factor < 1.0) {
        EXPECT_EQ(nfailed(), 0.0) << "h2 " << h2;
        EXPECT_NEAR(-fx(1) / fmax, factor, 1e-12);
      } else {
        EXPECT_EQ(nfailed(), 1.0) << "h2 " << h2;
        EXPECT_EQ(eval("c_rp[5]"), 1.0);    // one failure event
        EXPECT_LT(fx(1), 0.0);
      }
      EXPECT_EQ(fy(1), 0.0);
      EXPECT_EQ(tqz(1), 0.0);
      EXPECT_EQ(tqz(2), 0.0);
    }
  }
}

TEST_F(Ridge, HeadOnCompressionAtOneMeterPerSecond)
{
  // Granular.jl's test: r = 1, h = 0.5, driven together at 1 m/s: one failure, F_x < 0 on the
  // first floe, F_y = 0, no torques
  deck(two_floes(2.01, 0.0, 1.0, 1.0, 0.5, 0.5));
  deck("fix m1 f1 move linear 0 0 0\nfix m2 f2 move linear -1.0 0 0\n"
       "timestep 1e-5\nrun 10000\n");
  EXPECT_EQ(eval("c_rp[5]"), 1.0);
  EXPECT_EQ(nfailed(), 1.0);
  EXPECT_LT(fx(1), 0.0);
  EXPECT_NEAR(fy(1), 0.0, 1e-9 * std::fabs(fx(1)));
  EXPECT_NEAR(tqz(1), 0.0, 1e-9);
  EXPECT_NEAR(tqz(2), 0.0, 1e-9);
}

TEST_F(Ridge, ObliqueApproachFailsInShear)
{
  // floe 2 slides up past floe 1 at 1 m/s: the contact normal leans towards y and the
  // tangential spring builds up until the contact fails
  deck(two_floes(1.0, -1.72, 1.0, 1.0, 0.5, 0.5));    // just touching, below and to the right
  deck("fix m1 f1 move linear 0 0 0\nfix m2 f2 move linear 0 1.0 0\ntimestep 1e-5\nrun 0\n");
  int steps = 0;
  while (eval("c_rp[5]") < 1.0 && steps < 200000) {
    deck("run 500\n");
    steps += 500;
  }
  ASSERT_EQ(eval("c_rp[5]"), 1.0) << "no failure";
  EXPECT_GT(std::fabs(fy(1)), std::fabs(fx(1)));
  const double t1 = tqz(1), t2 = tqz(2);
  EXPECT_NE(t1, 0.0);
  EXPECT_GT(t1 * t2, 0.0);    // same sign
}

// ---------------------------------------------------------------- after failure

TEST_F(Ridge, PostFailureForceIsCoulombOnTheOverlapArea)
{
  const double r = 1.0, h = 0.5, hmin = 0.5, kn = E * hmin, fmax = KIC * std::pow(hmin, 1.5);
  const double overlap = 1.001 * fmax / kn;
  deck(two_floes(2.0 - overlap, 0.0, r, r, h, h));
  deck("run 1\n");
  ASSERT_EQ(nfailed(), 1.0);
  const double tau = MU * (RHO_W - RHO_I) * G * (h + h);
  const double fpost = tau * lens(r, r, 2.0 - overlap);
  EXPECT_NEAR(std::hypot(fx(1), fy(1)) / fpost, 1.0, 1e-12);
  EXPECT_GT(fmax / fpost, 100.0);
  // and single() agrees, with the overlap area
  double fforce;
  const double d = 2.0 - overlap;
  lmp->force->pair->single(lmp->atom->map(1), lmp->atom->map(2), 1, 2, d * d, 1, 1, fforce);
  EXPECT_EQ(lmp->force->pair->svector[5], 1.0);
  EXPECT_NEAR(lmp->force->pair->svector[6] / lens(r, r, d), 1.0, 1e-12);
}

TEST_F(Ridge, OverlapAreaCases)
{
  // complete overlap of equal disks, partial overlap, a small disk inside a large one
  struct Case {
    double r1, r2, d;
  } cases[] = {
      {1.0, 1.0, 1e-6}, {1.0, 1.0, 1.2}, {1.0, 1.0, 1.9}, {5.0, 0.1, 2.0}, {3.0, 2.0, 4.0}};
  for (const auto &c : cases) {
    failing_pair(c.r1, c.r2, c.d, "run 1\n");
    ASSERT_EQ(nfailed(), 1.0);
    const double tau = MU * (RHO_W - RHO_I) * G * 2.0;
    const double area = lens(c.r1, c.r2, c.d);
    EXPECT_NEAR(std::hypot(fx(1), fy(1)) / (tau * area), 1.0, 1e-9)
        << c.r1 << " " << c.r2 << " " << c.d;
    if (c.d <= std::fabs(c.r1 - c.r2)) {
      EXPECT_NEAR(area, PI * 0.01, 1e-15);
    }
  }
}

// the lens area by quadrature in long double, independent of the closed form: each disk's
// segment beyond the common chord (half-length h, at a from the centre; the major segment, pi
// r^2 less the minor one, when a < 0), the minor one integrated across the chord by Simpson's
// rule as (h^2 - y^2)/(sqrt(r^2 - y^2) + |a|), without cancellation
long double lens_quadrature(long double ri, long double rj, long double d)
{
  const long double h2 =
      (ri + rj - d) * (d + ri - rj) * (d - ri + rj) * (d + ri + rj) / (4 * d * d);
  const long double h = std::sqrt(h2), ai = (d * d + ri * ri - rj * rj) / (2 * d);
  auto segment = [&](long double r, long double a) {
    const int n = 4000;
    long double sum = 0;
    for (int k = 0; k <= n; k++) {
      const long double y = -h + 2 * h * k / n, w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
      sum += w * (h2 - y * y) / (std::sqrt(r * r - y * y) + std::fabs(a));
    }
    const long double minor = sum * 2 * h / n / 3;
    return a >= 0 ? minor : 3.14159265358979323846264338L * r * r - minor;
  };
  return segment(ri, ai) + segment(rj, d - ai);
}

TEST_F(Ridge, OverlapAreaToRoundOff)
{
  // single()'s A_h of a failed pair against the quadrature, to 1e-12: small overlaps of the
  // paper's 50 m floes (where r^2 acos(.) cancels against the chord term), unequal disks, a
  // centre inside the other disk, deep overlaps
  struct Case {
    double r1, r2, d;
  } cases[] = {{50.0, 50.0, 100.0 - 1e-4},
               {50.0, 50.0, 99.94},
               {39.0, 40.5, 79.45},
               {1.0, 1.0, 1.9},
               {1.0, 1.0, 1.2},
               {5.0, 0.5, 4.7},
               {5.0, 0.5, 5.3},
               {3.0, 2.0, 4.0},
               {3.0, 2.0, 1.5}};
  for (const auto &c : cases) {
    failing_pair(c.r1, c.r2, c.d, "run 0\n");
    double fforce;
    lmp->force->pair->single(lmp->atom->map(1), lmp->atom->map(2), 1, 2, c.d * c.d, 1, 1, fforce);
    ASSERT_EQ(lmp->force->pair->svector[5], 1.0);
    const double ref = (double)lens_quadrature(c.r1, c.r2, c.d);
    EXPECT_NEAR(lmp->force->pair->svector[6] / ref, 1.0, 1e-12)
        << c.r1 << " " << c.r2 << " " << c.d;
  }
}

TEST_F(Ridge, PaperParametersDropByMoreThanTwoOrders)
{
  // h = 1 m, r = 50 m floes: F_max / F_post = K_Ic h^1.5 / (mu (rho_w - rho_i) g 2h A_h) with
  // A_h = 0.154 m^2 at failure: 1.27e4 for rho_i = 916 (1.6e4 for 934; doc/pair_ridge.rst)
  const double r = 50.0, h = 1.0, kn = E * h, fmax = KIC;
  const double overlap = 1.0001 * fmax / kn;
  deck(two_floes(2 * r - overlap, 0.0, r, r, h, h));
  deck("run 1\n");
  ASSERT_EQ(nfailed(), 1.0);
  const double ratio = fmax / std::hypot(fx(1), fy(1));
  EXPECT_GT(ratio, 1e4);
  EXPECT_LT(ratio, 3e4);
}

TEST_F(Ridge, SlidingAfterFailureStaysAtTheLimitAndGrowsWithArea)
{
  deck(two_floes(1.99, 0.0, 1.0, 1.0, 0.5, 0.5, "pair_style ridge\n",
                 "pair_coeff * * 2e7 0.185 0.4 1.0\n"));
  deck("fix m1 f1 move linear 0 0 0\nfix m2 f2 move linear -0.5 0.2 0\n"
       "timestep 1e-4\nrun 1\n");
  ASSERT_EQ(nfailed(), 1.0);
  double last = 0.0;
  for (int k = 0; k < 10; k++) {
    deck("run 200\n");
    const double d = std::hypot(eval("x[2]") - eval("x[1]"), eval("y[2]") - eval("y[1]"));
    const double fpost = MU * (RHO_W - RHO_I) * G * 1.0 * lens(1.0, 1.0, d);
    const double f = std::hypot(fx(1), fy(1));
    EXPECT_NEAR(f / fpost, 1.0, 1e-9) << "step " << 200 * k;
    EXPECT_GT(f, last);    // overriding: the overlap area grows
    last = f;
    // the friction opposes the relative motion of floe 2
    EXPECT_GT(fx(2), 0.0);
    EXPECT_LT(fy(2), 0.0);
  }
  EXPECT_GT(eval("c_rp[2]"), 0.0);    // post-failure dissipation tallied
}

// ---------------------------------------------------------------- mixing of unlike types

// Two unlike floes (types 1 and 2, r = 1 m, h = 0.5 and 0.8 m, along x; no integrator: the
// positions and the velocities stay) against the closed form with the mixed (or the explicit
// pair_coeff 1 2) coefficients.  Before failure: F_n = E h_min delta + 2 zeta_n sqrt(m k_n) u_n,
// F_t = 2 zeta_t sqrt(m k_t) u_t at setup (spring 0), mu F_n while sliding, the spring's growth
// k_t u_t dt per step, with k_n = E h_min, k_t = k_n 2(1-nu)/(2-nu), m = m1 m2/(m1+m2); failure
// at K_Ic h_min^1.5; after failure mu (rho_w - rho_i) g (h1 + h2) A_h.
struct RidgeCoeffs {
  double e, nu, mu, kic, zn, zt;
};

class RidgeMixing : public Ridge {
 protected:
  const double r = 1.0, h1 = 0.5, h2 = 0.8, hmin = 0.5, dt = 1e-3;
  const double m1 = RHO_I * PI * r * r * h1, m2 = RHO_I * PI * r * r * h2;
  const double meff = m1 * m2 / (m1 + m2);
  void two(const std::string &coeffs, double overlap, double un, double ut)
  {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(two_floes(2 * r - overlap, 0.0, r, r, h1, h2, "pair_style ridge\n", coeffs));
    deck("set atom 2 vx " + num(-un) + "\nset atom 2 vy " + num(ut) + "\ntimestep " + num(dt) +
         "\nrun 0\n");
  }
  double kn(const RidgeCoeffs &c) { return c.e * hmin; }
  double kt(const RidgeCoeffs &c) { return kn(c) * 2 * (1 - c.nu) / (2 - c.nu); }
  void expect_setup(const RidgeCoeffs &c, double overlap, double un, double ut, const char *what)
  {
    const double fn = kn(c) * overlap + 2 * c.zn * std::sqrt(meff * kn(c)) * un;
    const double ft = std::min(2 * c.zt * std::sqrt(meff * kt(c)) * ut, c.mu * fn);
    EXPECT_NEAR(-fx(1) / fn, 1.0, 1e-12) << what;
    EXPECT_NEAR(fy(1) / ft, 1.0, 1e-12) << what;
  }
  // sliding before failure: the spring grown past the cap (100 steps at 1 m/s), F_t = mu F_n
  void expect_sliding(const RidgeCoeffs &c, double overlap, double un, const char *what)
  {
    deck("run 100\n");
    EXPECT_EQ(nfailed(), 0.0) << what;
    const double fn = kn(c) * overlap + 2 * c.zn * std::sqrt(meff * kn(c)) * un;
    EXPECT_NEAR(-fx(1) / fn, 1.0, 1e-12) << what;
    EXPECT_NEAR(fy(1) / fn, c.mu, 1e-12) << what;
  }
  void expect_spring(const RidgeCoeffs &c, double ut, const char *what)
  {
    deck("run 100\n");
    const double f1 = fy(1);
    deck("run 100\n");
    EXPECT_EQ(nfailed(), 0.0) << what;
    EXPECT_NEAR((fy(1) - f1) / (kt(c) * ut * 100 * dt), 1.0, 1e-9) << what;
  }
  // a static overlap just below and just above the failure force of the pair's K_Ic, then
  // the residual strength on the overlap area
  void expect_failure(const std::string &coeffs, const RidgeCoeffs &c, const char *what)
  {
    const double fmax = c.kic * std::pow(hmin, 1.5);
    for (double factor : {1.0 - 1e-6, 1.0 + 1e-6}) {
      const double overlap = factor * fmax / kn(c);
      two(coeffs, overlap, 0.0, 0.0);
      deck("run 1\n");
      EXPECT_EQ(nfailed(), factor > 1.0 ? 1.0 : 0.0) << what << ", F / F_max = " << factor;
      if (factor > 1.0) {
        const double fpost = c.mu * (RHO_W - RHO_I) * G * (h1 + h2) * lens(r, r, 2 * r - overlap);
        EXPECT_NEAR(std::hypot(fx(1), fy(1)) / fpost, 1.0, 1e-9) << what;
      } else {
        EXPECT_NEAR(-fx(1) / fmax, factor, 1e-9) << what;
      }
    }
  }
};

const std::string unlike_floes = "pair_coeff 1 1 2e7 0.1 0.3 1e6 0.1 0.05\n"
                                 "pair_coeff 2 2 8e7 0.4 0.6 2e6 0.5 0.25\n";
// the documented rule: E, nu harmonic means, mu and K_Ic the smaller, zeta_n, zeta_t
// arithmetic means
const RidgeCoeffs mixed_floes = {2 * 2e7 * 8e7 / 1e8, 2 * 0.1 * 0.4 / 0.5, 0.3, 1e6, 0.3, 0.15};

TEST_F(RidgeMixing, MixedDampersAndStiffness)
{
  two(unlike_floes, 1e-3, 0.01, 0.01);
  expect_setup(mixed_floes, 1e-3, 0.01, 0.01, "mixed");
}

TEST_F(RidgeMixing, MixedPoissonRatioInTheTangentialSpring)
{
  two(unlike_floes, 1e-3, 0.0, 0.001);
  expect_spring(mixed_floes, 0.001, "mixed");
}

TEST_F(RidgeMixing, MixedFrictionIsTheSmaller)
{
  two(unlike_floes, 1e-3, 0.01, 1.0);
  expect_sliding(mixed_floes, 1e-3, 0.01, "mixed");
}

TEST_F(RidgeMixing, MixedToughnessIsTheSmaller)
{
  // zeta 0 in the failure test (a static overlap: no damper force anyway)
  expect_failure("pair_coeff 1 1 2e7 0.1 0.3 1e6\npair_coeff 2 2 8e7 0.4 0.6 2e6\n", mixed_floes,
                 "mixed");
  // the toughness alone: E, nu, mu alike
  expect_failure("pair_coeff 1 1 2e7 0.2 0.4 2e6\npair_coeff 2 2 2e7 0.2 0.4 1e6\n",
                 {2e7, 0.2, 0.4, 1e6, 0.0, 0.0}, "K_Ic only");
  // K_Ic = 0 on one side disables failure for the pair
  two("pair_coeff 1 1 2e7 0.2 0.4 0\npair_coeff 2 2 2e7 0.2 0.4 1e6\n",
      2.0 * 1e6 * std::pow(hmin, 1.5) / (2e7 * hmin), 0.0, 0.0);
  deck("run 1\n");
  EXPECT_EQ(nfailed(), 0.0);
}

TEST_F(RidgeMixing, ExplicitPairCoeffOverridesTheMixing)
{
  const RidgeCoeffs own = {5e7, 0.3, 0.5, 1.5e6, 0.2, 0.1};
  const std::string coeffs = unlike_floes + "pair_coeff 1 2 5e7 0.3 0.5 1.5e6 0.2 0.1\n";
  two(coeffs, 1e-3, 0.01, 0.01);
  expect_setup(own, 1e-3, 0.01, 0.01, "pair_coeff 1 2");
  two(coeffs, 1e-3, 0.0, 0.001);
  expect_spring(own, 0.001, "pair_coeff 1 2");
  two(coeffs, 1e-3, 0.01, 1.0);
  expect_sliding(own, 1e-3, 0.01, "pair_coeff 1 2");
  expect_failure("pair_coeff 1 1 2e7 0.1 0.3 1e6\npair_coeff 2 2 8e7 0.4 0.6 2e6\n"
                 "pair_coeff 1 2 5e7 0.3 0.5 1.5e6\n",
                 {5e7, 0.3, 0.5, 1.5e6, 0.0, 0.0}, "pair_coeff 1 2");
}

// ---------------------------------------------------------------- separation

TEST_F(Ridge, SeparationResetsByDefaultAndPersistKeepsTheFailure)
{
  for (int persist = 0; persist < 2; persist++) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    const double hmin = 0.5, fmax = KIC * std::pow(hmin, 1.5), overlap = 1.01 * fmax / (E * hmin);
    deck(two_floes(2.0 - overlap, 0.0, 1.0, 1.0, 0.5, 0.5,
                   persist ? "pair_style ridge persist yes\n" : "pair_style ridge\n"));
    deck("run 1\n");
    ASSERT_EQ(nfailed(), 1.0);
    deck("set atom 2 x 2.1\nrun 1\n");    // apart (still neighbors: skin 1 m)
    EXPECT_EQ(fx(1), 0.0);
    deck("set atom 2 x " + num(2.0 - 0.5 * overlap) + "\nrun 1\n");    // touching again
    if (persist) {
      // still failed: a static overlap slips nowhere, so no force (intact, it would push back)
      EXPECT_EQ(nfailed(), 1.0);
      EXPECT_EQ(fx(1), 0.0);
    } else {
      EXPECT_EQ(nfailed(), 0.0);
      EXPECT_NEAR(-fx(1), E * hmin * 0.5 * overlap, 1e-6);    // intact, elastic again
    }
  }
}

// ---------------------------------------------------------------- K_Ic = 0

TEST(RidgeVsFloeCoulomb, WithoutTheCapItIsTheElasticFrictionalContact)
{
  // equal thickness h = w: k_n = E h in both; the same packing, the same steps
  std::string base = "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
                     "comm_modify vel yes\nneighbor 0.3 bin\n"
                     "region box block 0 9.5 0 9.5 -0.5 0.5\ncreate_box 1 box\n"
                     "fix th all property/atom d_thickness\n";
  for (int i = 0; i < 10; i++)
    for (int j = 0; j < 10; j++)
      base +=
          "create_atoms 1 single " + num(0.95 * (i + 0.5)) + " " + num(0.95 * (j + 0.5)) + " 0\n";
  base += "variable d atom 0.95+0.1*sin(7.3*id)\nset group all diameter v_d\n"
          "set group all density/disc 900\nset group all d_thickness 0.7\n"
          "variable vx atom sin(3.1*id)\nvariable vy atom cos(2.3*id)\n"
          "velocity all set v_vx v_vy 0\nfix nve all nve/sphere disc\nfix 2d all enforce2d\n"
          "timestep 0.0005\n";
  // one instance at a time: a LAMMPS with PLUGIN loads a plugin into one instance at a time
  auto run = [&](const std::string &pair) {
    auto l = make_lammps(MPI_COMM_WORLD);
    run_deck(l, base + pair + "run 200\n");
    std::vector<std::vector<double>> out;
    for (const char *name : {"x", "v", "omega", "f", "torque"}) out.push_back(gather(l, name, 3));
    delete l;
    return out;
  };
  auto va = run("pair_style ridge\npair_coeff * * 1e5 0.3 0.5 0.0 0.2 0.1\n");
  auto vb = run("pair_style floe_coulomb width 0.7\npair_coeff * * 1e5 0.3 0.5 0.2 0.1\n");
  for (size_t n = 0; n < va.size(); n++) {
    double scale = 0;
    for (double q : vb[n]) scale = std::max(scale, std::fabs(q));
    for (size_t i = 0; i < va[n].size(); i++)
      ASSERT_NEAR(va[n][i], vb[n][i], 1e-10 * scale) << "array " << n << " [" << i << "]";
  }
}

// ---------------------------------------------------------------- pair/local

TEST_F(Ridge, AtTheCoulombLimitOnEveryStepOfSteadySliding)
{
  // a failed contact sliding steadily: its force sits at the cap mu (rho_w - rho_i) g (h_i +
  // h_j) A_h on every step, and single() says so on every step (it flickered 0/1 with the
  // round-off of the capped spring read back)
  deck(two_floes(1.9, 0.0, 1.0, 1.0, 0.5, 0.5));
  deck("fix m1 f1 move linear 0 0 0\nfix m2 f2 move linear -0.01 0.3 0\ntimestep 1e-4\n"
       "run 2\n");
  ASSERT_EQ(nfailed(), 1.0);
  auto pair = lmp->force->pair;
  for (int step = 0; step < 40; step++) {
    deck("run 1\n");
    const double dx = eval("x[1]") - eval("x[2]"), dy = eval("y[1]") - eval("y[2]");
    const double r = std::hypot(dx, dy);
    double fforce;
    pair->single(lmp->atom->map(1), lmp->atom->map(2), 1, 1, r * r, 1.0, 1.0, fforce);
    const double cap = MU * (RHO_W - RHO_I) * G * 1.0 * lens(1.0, 1.0, r);
    ASSERT_NEAR(std::hypot(pair->svector[2], pair->svector[3]) / cap, 1.0, 1e-9) << step;
    EXPECT_EQ(pair->svector[7], 1.0) << "step " << step;
  }
}

// ---------------------------------------------------------------- restart

TEST_F(Ridge, FailedStateThroughRestart)
{
  const double hmin = 0.5, fmax = KIC * std::pow(hmin, 1.5), overlap = 1.01 * fmax / (E * hmin);
  deck(two_floes(2.0 - overlap, 0.0, 1.0, 1.0, 0.5, 0.5));
  deck("run 1\nrun 0\n");    // run 0: see HistoryThroughRestart of floe_coulomb
  ASSERT_EQ(nfailed(), 1.0);
  const double f1 = fx(1);
  ASSERT_NE(f1, 0.0);
  deck("write_restart test_ridge.restart\n");
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("read_restart test_ridge.restart\nneighbor 1.0 bin\n"
       "fix th all property/atom d_thickness\n"    // LAMMPS restores its values
       "compute rp all pair ridge\nthermo_style custom step c_rp[3]\nrun 1\n");
  EXPECT_EQ(nfailed(), 1.0);
  EXPECT_NEAR(fx(1), f1, 1e-12 * std::fabs(f1));
  remove("test_ridge.restart");
}

// ---------------------------------------------------------------- the first step

TEST_F(Ridge, StartOverlapBeyondTheCapIsCappedOnTheFirstStep)
{
  // a 1 m floe (r = 0.5) inside a 100 m floe (r = 50): intact, the spring would push it with
  // E h (r1 + r2 - d) ~ 5e8 N; the setup force is capped like any other: the contact fails on
  // the first step and the small floe is not shot out
  const double h = 0.5, fmax = KIC * std::pow(h, 1.5);
  deck(two_floes(10.0, 0.0, 50.0, 0.5, h, h));
  deck("run 0\n");
  const double f2 = std::hypot(fx(2), fy(2));
  EXPECT_LE(f2, fmax);
  EXPECT_NEAR(f2, MU * (RHO_W - RHO_I) * G * 2 * h * PI * 0.25, 1e-9 * f2);    // A_h = pi r2^2
  EXPECT_EQ(eval("c_rp[5]"), 0.0);    // not failed yet: nothing has moved
  deck("fix nve all nve/sphere disc\nrun 1\n");
  EXPECT_EQ(eval("c_rp[5]"), 1.0);
  EXPECT_EQ(nfailed(), 1.0);
  EXPECT_LE(std::hypot(fx(2), fy(2)), fmax);
  deck("run 999\n");
  EXPECT_LT(std::hypot(eval("vx[2]"), eval("vy[2]")), 0.01);
}

// ---------------------------------------------------------------- setup warnings

TEST_F(Ridge, WarnsAtSetupForTooLargeATimestepAndStartOverlaps)
{
  // k_n = E h_min = 1e7, m_eff = m/2: dt_crit = 2/sqrt(2 k_n/m); frictionless
  const double h = 0.5, m = RHO_I * PI * h, dtc = 2.0 / std::sqrt(2 * E * h / m);
  deck(two_floes(1.99, 0.0, 1.0, 1.0, h, h, "pair_style ridge\n",
                 "pair_coeff * * 2e7 0.185 0 1285e3\n"));
  std::string out = screen_of("timestep " + num(0.9 * dtc) + "\nrun 0\n");
  EXPECT_THAT(out, ::testing::Not(::testing::HasSubstr("critical timestep")));
  EXPECT_THAT(out, ::testing::Not(::testing::HasSubstr("overlap by")));
  out = screen_of("timestep " + num(1.1 * dtc) + "\nrun 0\nrun 0\n");
  EXPECT_THAT(out, ::testing::HasSubstr("WARNING: Pair ridge: timestep"));
  EXPECT_THAT(out, ::testing::HasSubstr("stiffest contact (atoms 1 2)"));
  // once for one timestep
  EXPECT_EQ(out.find("critical timestep"), out.rfind("critical timestep"));
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(two_floes(0.5, 0.0, 1.0, 1.0, h, h));
  out = screen_of("run 0\n");
  EXPECT_THAT(out, ::testing::HasSubstr("Pair ridge: atoms 1 2 overlap by 1.5 times"));
}

// ---------------------------------------------------------------- coincident floes

TEST_F(Ridge, FloesAtTheSamePositionAreAnError)
{
  deck(two_floes(0.0, 0.0, 1.0, 1.0, 0.5, 0.5));
  EXPECT_LMP_ERROR("Pair ridge: atoms 1 and 2 are at the same position on step 0", deck("run 0"));
}

// ---------------------------------------------------------------- counters through restart

TEST_F(Ridge, CountersThroughRestart)
{
  // a failure and sliding: failures so far [5] and the dissipated and released energies [1],
  // [2], [6] survive
  deck(two_floes(2.01, 0.0, 1.0, 1.0, 0.5, 0.5));
  deck("fix m1 f1 move linear 0 0 0\nfix m2 f2 move linear -1.0 0 0\n"
       "timestep 1e-5\nrun 12000\nrun 0\n");
  const double q1 = eval("c_rp[1]"), q2 = eval("c_rp[2]"), n5 = eval("c_rp[5]");
  const double q6 = eval("c_rp[6]");
  ASSERT_EQ(n5, 1.0);
  ASSERT_GT(q2, q6);
  ASSERT_GT(q6, 0.0);
  deck("write_restart test_ridge_counters.restart\n");
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("read_restart test_ridge_counters.restart\nneighbor 1.0 bin\n"
       "fix th all property/atom d_thickness\n"
       "compute rp all pair ridge\nthermo_style custom step c_rp[1] c_rp[2] c_rp[5] c_rp[6]\n"
       "run 0\n");
  EXPECT_EQ(eval("c_rp[5]"), n5);
  EXPECT_DOUBLE_EQ(eval("c_rp[1]"), q1);
  EXPECT_DOUBLE_EQ(eval("c_rp[2]"), q2);
  EXPECT_DOUBLE_EQ(eval("c_rp[6]"), q6);
  remove("test_ridge_counters.restart");
}

#ifndef SEAICE_PLUGIN_PATH    // the package's functions are linked in only without the plugin
TEST_F(Ridge, CountersOfAnotherVersionStop)
{
  // a restart file whose counters are not this version's (here 2 written, 3 expected) stops
  // with a message instead of being misread
  deck("units si\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n");
  const char *file = "test_counters.bin";
  double pv[6] = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  FILE *out = fopen(file, "wb");
  LAMMPS_NS::Seaice::write_counters(out, pv, {0, 1});
  fclose(out);
  FILE *in = fopen(file, "rb");
  LAMMPS_NS::Seaice::read_counters(lmp, in, pv, {4, 5}, "ridge");    // the same number: read
  fclose(in);
  EXPECT_EQ(pv[4], 1.0);
  EXPECT_EQ(pv[5], 2.0);
  in = fopen(file, "rb");
  EXPECT_LMP_ERROR("Pair ridge: the restart file does not hold this version's 3 cumulative "
                   "counters",
                   LAMMPS_NS::Seaice::read_counters(lmp, in, pv, {0, 1, 4}, "ridge"));
  fclose(in);
  remove(file);
}
#endif

TEST_F(Ridge, MPICountersThroughPeriodicRestart)
{
  // restart files written during a run on 2 ranks (restart N) carry the sums of all ranks
  deck(two_floes(2.01, 0.0, 1.0, 1.0, 0.5, 0.5));
  deck("fix m1 f1 move linear 0 0 0\nfix m2 f2 move linear -1.0 0 0\n"
       "timestep 1e-5\nrestart 12000 test_ridge_mpi.*.restart\nrun 12000\n");
  const double q2 = eval("c_rp[2]"), n5 = eval("c_rp[5]");
  ASSERT_EQ(n5, 1.0);
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("read_restart test_ridge_mpi.12000.restart\nneighbor 1.0 bin\n"
       "fix th all property/atom d_thickness\n"
       "compute rp all pair ridge\nthermo_style custom step c_rp[2] c_rp[5]\nrun 0\n");
  EXPECT_EQ(eval("c_rp[5]"), n5);
  EXPECT_NEAR(eval("c_rp[2]"), q2, 1e-12 * q2);
  remove_shared("test_ridge_mpi.12000.restart");
}

// ---------------------------------------------------------------- errors

TEST_F(Ridge, ErrorInOtherUnits)
{
  // rho_water and g default to SI: units metal ran on with them (and lost atoms)
  deck("units metal\ndimension 2\natom_style sphere\nregion box block 0 10 0 10 -0.5 0.5\n"
       "create_box 1 box\n");
  EXPECT_LMP_ERROR("Pair ridge requires 'units si' \\(its coefficients are SI\\), not units metal",
                   deck("pair_style ridge"));
}

TEST_F(Ridge, Errors)
{
  deck(two_floes(1.9, 0.0, 1.0, 1.0, 0.5, 0.5, "", ""));
  EXPECT_LMP_ERROR("keyword 'colour'", deck("pair_style ridge colour 1"));
  EXPECT_LMP_ERROR("rho_water -1: must be > 0", deck("pair_style ridge rho_water -1"));
  EXPECT_LMP_ERROR("persist value 'maybe'", deck("pair_style ridge persist maybe"));
  deck("pair_style ridge");
  EXPECT_LMP_ERROR("pair_coeff I J E nu mu K_Ic", deck("pair_coeff * * 2e7 0.3 0.4"));
  EXPECT_LMP_ERROR("fracture toughness K_Ic = -1", deck("pair_coeff * * 2e7 0.3 0.4 -1"));
  EXPECT_LMP_ERROR("Young's modulus E = 0", deck("pair_coeff * * 0 0.3 0.4 1e6"));
  EXPECT_LMP_ERROR("thickness d_h <= 0", deck("fix h all property/atom d_h\n"
                                              "pair_style ridge thickness d_h\n"
                                              "pair_coeff * * 2e7 0.3 0.4 1e6\nrun 0"));
  EXPECT_LMP_ERROR("requires a per-atom floe thickness.*d_hh",
                   deck("pair_style ridge thickness hh\npair_coeff * * 2e7 0.3 0.4 1e6\nrun 0"));
  EXPECT_LMP_ERROR("Pair ridge thickness i_h: a thickness \\(m\\) is a floating-point",
                   deck("pair_style ridge thickness i_h"));
  EXPECT_LMP_ERROR("d_hi \\(m\\), which is an integer vector i_hi",
                   deck("fix hi all property/atom i_hi\npair_style ridge thickness hi\n"
                        "pair_coeff * * 2e7 0.3 0.4 1e6\nrun 0"));
}

TEST_F(Ridge, ErrorUserFixWithTheHeatID)
{
  // the deck's fix before the pair style (after it, LAMMPS's own fix replacement error)
  deck(two_floes(1.9, 0.0, 1.0, 1.0, 0.5, 0.5, "", "") + "fix SEAICE_RIDGE_HEAT all nve\n");
  EXPECT_LMP_ERROR("Pair ridge heat yes: fix ID SEAICE_RIDGE_HEAT is reserved for the per-atom "
                   "heat vectors.*style nve with that ID must be renamed",
                   deck("pair_style ridge heat yes\npair_coeff * * 2e7 0.185 0.4 1285e3\nrun 0"));
}

TEST_F(Ridge, ErrorIn3D)
{
  deck("units si\natom_style sphere\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n"
       "pair_style ridge\npair_coeff * * 2e7 0.3 0.4 1e6\n");
  EXPECT_LMP_ERROR("requires dimension 2", deck("run 0"));
}

// ---------------------------------------------------------------- MPI: 1 vs 2 ranks

TEST(RidgeMPI, TwoRanksMatchOneRank)
{
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  // floes of varying size and thickness squeezed together: many fail, some stay intact
  const std::string d =
      squeezed_floes() +
      "pair_style ridge heat yes\npair_coeff * * 2e7 0.185 0.4 1285e3 0.1\n"
      "compute rp all pair ridge\nthermo_style custom step c_rp[1] c_rp[2] c_rp[3] c_rp[5]\n"
      "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 0.002\nrun 1000\n";

  auto lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, d);
  auto x = gather(lmp, "x", 3);
  auto q = gather(lmp, "d_ridge_heat_failed", 1);
  const double nf = eval(lmp, "c_rp[3]"), ne = eval(lmp, "c_rp[5]"), qi = eval(lmp, "c_rp[1]");
  delete lmp;
  if (me == 0) {
    auto ref = make_lammps(MPI_COMM_SELF);
    run_deck(ref, d);
    EXPECT_GT(eval(ref, "c_rp[5]"), 0.0);
    EXPECT_EQ(nf, eval(ref, "c_rp[3]"));
    EXPECT_EQ(ne, eval(ref, "c_rp[5]"));
    EXPECT_NEAR(qi, eval(ref, "c_rp[1]"), 1e-9 * std::fabs(qi));
    auto x1 = gather(ref, "x", 3);
    auto q1 = gather(ref, "d_ridge_heat_failed", 1);
    for (size_t i = 0; i < x.size(); i++) EXPECT_NEAR(x[i], x1[i], 1e-9) << i;
    for (size_t i = 0; i < q.size(); i++) EXPECT_NEAR(q[i], q1[i], 1e-8 * (1 + std::fabs(q1[i])));
    delete ref;
  }
}

}    // namespace
