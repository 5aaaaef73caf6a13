/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: tests of pair_style ridge redistribute yes, the
   overlap area of failed pairs turned into thickness at constant volume.
------------------------------------------------------------------------- */

#include "seaice_test.h"
#include "seaice_test_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace SeaiceTest;

namespace {

const double PI = 3.14159265358979323846;

// independent closed form of the lens area of two disks (MathWorld, circle-circle intersection)
double lens(double r1, double r2, double d)
{
  if (d >= r1 + r2) return 0.0;
  if (d <= std::fabs(r1 - r2)) return PI * std::pow(std::min(r1, r2), 2);
  return r1 * r1 * std::acos((d * d + r1 * r1 - r2 * r2) / (2 * d * r1)) +
         r2 * r2 * std::acos((d * d + r2 * r2 - r1 * r1) / (2 * d * r2)) -
         0.5 * std::sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2));
}

// two floes (radii r1, r2, thicknesses h1, h2) d apart along x; failure at once (K_Ic = 1)
std::string two_floes(double d, double r1, double r2, double h1, double h2,
                      const std::string &style = "pair_style ridge redistribute yes\n")
{
  return "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
         "comm_modify vel yes\nneighbor 1.0 bin\n"
         "region box block -20 20 -20 20 -0.5 0.5\ncreate_box 1 box\n"
         "fix th all property/atom d_thickness\n"
         "create_atoms 1 single 0 0 0\ncreate_atoms 1 single " +
         num(d) + " 0 0\nset atom 1 diameter " + num(2 * r1) + "\nset atom 2 diameter " +
         num(2 * r2) + "\nset atom 1 d_thickness " + num(h1) + "\nset atom 2 d_thickness " +
         num(h2) + "\nset atom 1 mass " + num(916 * PI * r1 * r1 * h1) + "\nset atom 2 mass " +
         num(916 * PI * r2 * r2 * h2) + "\ngroup f1 id 1\ngroup f2 id 2\n" + style +
         "pair_coeff * * 2e7 0.185 0.4 1.0\ncompute rp all pair ridge\n"
         "thermo_style custom step c_rp[3] c_rp[7]\ntimestep 1e-3\n";
}

// the squeezed field with the pair style `style` (K_Ic = 1.285e6, zeta 0.1), integrated
std::string field(const std::string &style)
{
  return squeezed_floes() + style +
         "pair_coeff * * 2e7 0.185 0.4 1285e3 0.1\n"
         "compute rp all pair ridge\nthermo_style custom step c_rp[3] c_rp[5] c_rp[7]\n"
         "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 0.002\n";
}

struct Floes {
  std::vector<double> r, h, m, x;
};

class Redistribute : public Fixture {
 protected:
  Floes floes()
  {
    Floes f;
    f.r = gather("radius", 1);
    f.h = gather("d_thickness", 1);
    f.m = gather("rmass", 1);
    f.x = gather("x", 3);
    return f;
  }
  static double volume(const Floes &f)
  {
    double v = 0.0;
    for (size_t i = 0; i < f.r.size(); i++) v += PI * f.r[i] * f.r[i] * f.h[i];
    return v;
  }
  static double area(const Floes &f)
  {
    double a = 0.0;
    for (double r : f.r) a += PI * r * r;
    return a;
  }
};

// ---------------------------------------------------------------- one pair, closed form

TEST_F(Redistribute, FailureStepMovesTheWholeLensIntoTheThinnerFloe)
{
  // floe 1 thinner: on the failure step it gives up the lens, floe 2 keeps its shape
  const double r1 = 1.0, r2 = 1.5, h1 = 0.5, h2 = 0.8, d = 2.3;
  deck(two_floes(d, r1, r2, h1, h2));
  deck("run 1\n");
  ASSERT_EQ(eval("c_rp[3]"), 1.0);
  const Floes f = floes();
  const double a = lens(r1, r2, d);
  ASSERT_GT(a, 0.0);
  EXPECT_NEAR(f.r[0] * f.r[0], r1 * r1 - a / PI, 1e-14);
  EXPECT_EQ(f.r[1], r2);
  EXPECT_EQ(f.h[1], h2);
  EXPECT_NEAR(PI * f.r[0] * f.r[0] * f.h[0], PI * r1 * r1 * h1, 1e-14);
  EXPECT_NEAR(f.h[0], h1 * r1 * r1 / (r1 * r1 - a / PI), 1e-13);
  EXPECT_EQ(f.m[0], 916 * PI * r1 * r1 * h1);    // the mass stays
  EXPECT_NEAR(eval("c_rp[7]"), a, 1e-14);
}

TEST_F(Redistribute, EqualFloesGiveHalfEachAndApproachAddsTheLensGain)
{
  // equal floes: half the lens each on the failure step; then floe 2 moved closer by hand:
  // the gain is the lens at the new distance less the lens at the old one, both with the radii
  // of after the first step
  const double r = 1.0, h = 0.5, d1 = 1.9, d2 = 1.7;
  deck(two_floes(d1, r, r, h, h));
  deck("run 1\n");
  Floes f = floes();
  const double a1 = lens(r, r, d1);
  const double rr = std::sqrt(r * r - 0.5 * a1 / PI);
  EXPECT_NEAR(f.r[0], rr, 1e-14);
  EXPECT_NEAR(f.r[1], rr, 1e-14);
  deck("set atom 2 x " + num(d2) + "\nrun 1\n");
  f = floes();
  const double a2 = lens(rr, rr, d2) - lens(rr, rr, d1);
  EXPECT_NEAR(f.r[0] * f.r[0], rr * rr - 0.5 * a2 / PI, 1e-13);
  EXPECT_NEAR(eval("c_rp[7]"), a1 + a2, 1e-13);
  // moved apart a little (still touching): no gain, nothing changes
  const double before = f.r[0];
  deck("set atom 2 x " + num(d2 + 0.05) + "\nrun 1\n");
  EXPECT_EQ(floes().r[0], before);
}

TEST_F(Redistribute, WithoutTheKeywordNothingChanges)
{
  deck(two_floes(2.3, 1.0, 1.5, 0.5, 0.8, "pair_style ridge\n"));
  deck("run 5\n");
  const Floes f = floes();
  EXPECT_EQ(f.r[0], 1.0);
  EXPECT_EQ(f.h[0], 0.5);
  EXPECT_EQ(eval("c_rp[7]"), 0.0);
}

// ---------------------------------------------------------------- a field

TEST_F(Redistribute, FieldKeepsItsVolumeToRoundOffAndLosesTheAreaItCounts)
{
  deck(field("pair_style ridge redistribute yes\n"));
  const Floes f0 = floes();
  deck("run 1000\n");
  const Floes f1 = floes();
  ASSERT_GT(eval("c_rp[5]"), 10.0);    // failures
  const double v0 = volume(f0), v1 = volume(f1);
  EXPECT_NEAR(v1, v0, 1e-13 * v0);
  const double lost = area(f0) - area(f1);
  EXPECT_GT(lost, 0.0);
  EXPECT_NEAR(eval("c_rp[7]"), lost, 1e-9 * lost);
  int thicker = 0;
  for (size_t i = 0; i < f0.r.size(); i++) {
    EXPECT_LE(f1.r[i], f0.r[i]);
    EXPECT_GE(f1.h[i], f0.h[i]);
    EXPECT_EQ(f1.m[i], f0.m[i]);
    // each floe keeps its own volume
    EXPECT_NEAR(f1.r[i] * f1.r[i] * f1.h[i], f0.r[i] * f0.r[i] * f0.h[i],
                1e-13 * f0.r[i] * f0.r[i] * f0.h[i]);
    if (f1.h[i] > f0.h[i]) thicker++;
  }
  EXPECT_GT(thicker, 10);
}

TEST_F(Redistribute, StateThroughRestart)
{
  // 500 steps, a restart file, 500 more, against 1000 in one go (the restart orders the
  // neighbor lists differently: round-off grows to about 1e-9 in this many steps; a lost state,
  // the last step's distances of the failed pairs, would move whole lenses, 1e-3 and more)
  const std::string d = field("pair_style ridge redistribute yes\n");
  deck(d + "run 1000\n");
  const Floes ref = floes();
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(d + "run 500\nrun 0\nwrite_restart test_redistribute.restart\n");
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("read_restart test_redistribute.restart\nneighbor 2.0 bin\n"
       "fix th all property/atom d_thickness\ncompute rp all pair ridge\n"
       "fix nve all nve/sphere disc\nfix 2d all enforce2d\nrun 500\n");
  const Floes f = floes();
  for (size_t i = 0; i < f.r.size(); i++) {
    EXPECT_NEAR(f.r[i], ref.r[i], 1e-7 * ref.r[i]) << i;
    EXPECT_NEAR(f.h[i], ref.h[i], 1e-7 * ref.h[i]) << i;
  }
  for (size_t i = 0; i < f.x.size(); i++) EXPECT_NEAR(f.x[i], ref.x[i], 1e-5) << i;
  remove("test_redistribute.restart");
}

TEST_F(Redistribute, Errors)
{
  deck("units si\ndimension 2\natom_style sphere\nregion box block 0 1 0 1 -0.5 0.5\n"
       "create_box 1 box\n");
  EXPECT_LMP_ERROR("redistribute value 'maybe'", deck("pair_style ridge redistribute maybe"));
  EXPECT_LMP_ERROR("redistribute needs yes or no", deck("pair_style ridge redistribute"));
}

// ---------------------------------------------------------------- MPI: 1 vs 2 ranks

TEST(RedistributeMPI, TwoRanksMatchOneRank)
{
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  for (const char *newton : {"on", "off"}) {
    const std::string d = std::string("newton ") + newton + "\n" +
                          field("pair_style ridge redistribute yes\n") + "run 1000\n";
    auto lmp = make_lammps(MPI_COMM_WORLD);
    run_deck(lmp, d);
    auto r = gather(lmp, "radius", 1);
    auto h = gather(lmp, "d_thickness", 1);
    const double a = eval(lmp, "c_rp[7]");
    delete lmp;
    if (me == 0) {
      auto ref = make_lammps(MPI_COMM_SELF);
      run_deck(ref, d);
      EXPECT_GT(a, 0.0);
      EXPECT_NEAR(a, eval(ref, "c_rp[7]"), 1e-9 * a) << newton;
      auto r1 = gather(ref, "radius", 1);
      auto h1 = gather(ref, "d_thickness", 1);
      for (size_t i = 0; i < r.size(); i++) {
        EXPECT_NEAR(r[i], r1[i], 1e-9 * r1[i]) << i << newton;
        EXPECT_NEAR(h[i], h1[i], 1e-9 * h1[i]) << i << newton;
      }
      delete ref;
    }
  }
}

}    // namespace
