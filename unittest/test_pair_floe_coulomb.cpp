/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: tests of pair_style floe_coulomb against closed
   forms and against LAMMPS's gran/hooke/history.
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include "comm.h"
#include "force.h"
#include "pair.h"
#include "seaice_contact.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

using namespace SeaiceTest;

namespace {

const double PI = 3.14159265358979323846;

// a dense, overlapping 2d packing of n x n disks with radii and velocities from their IDs,
// made atom by atom so that IDs do not depend on the decomposition
std::string packing2d(int n, const std::string &diameter)
{
  std::string d = "units si\n"
                  "dimension 2\n"
                  "atom_style sphere\n"
                  "atom_modify map array\n"
                  "comm_modify vel yes\n"
                  "neighbor 0.3 bin\n"
                  "region box block 0 " +
                  num(0.95 * n) + " 0 " + num(0.95 * n) +
                  " -0.5 0.5\n"
                  "create_box 2 box\n";
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++)
      d += "create_atoms " + std::to_string(1 + (i + j) % 2) + " single " + num(0.95 * (i + 0.5)) +
           " " + num(0.95 * (j + 0.5)) + " 0\n";
  d += "variable d atom " + diameter +
       "\n"
       "set group all diameter v_d\n"
       "set group all density/disc 900\n"
       "variable vx atom sin(3.1*id)\n"
       "variable vy atom cos(2.3*id)\n"
       "velocity all set v_vx v_vy 0\n"
       "set group all omega 0 0 0.5\n"
       "fix nve all nve/sphere disc\n"
       "fix 2d all enforce2d\n"
       "timestep 0.0005\n";
  return d;
}

// the same in 3d: 5 x 5 x 5 spheres
std::string packing3d(const std::string &diameter)
{
  std::string d = "units si\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
                  "neighbor 0.3 bin\nregion box block 0 4.75 0 4.75 0 4.75\ncreate_box 1 box\n";
  for (int i = 0; i < 5; i++)
    for (int j = 0; j < 5; j++)
      for (int k = 0; k < 5; k++)
        d += "create_atoms 1 single " + num(0.95 * (i + 0.5)) + " " + num(0.95 * (j + 0.5)) + " " +
             num(0.95 * (k + 0.5)) + "\n";
  d += "variable d atom " + diameter +
       "\nset group all diameter v_d\nset group all density 900\n"
       "variable vx atom sin(3.1*id)\nvariable vy atom cos(2.3*id)\nvariable vz atom sin(1.3*id)\n"
       "velocity all set v_vx v_vy v_vz\nfix nve all nve/sphere\ntimestep 0.0005\n";
  return d;
}

class FloeCoulomb : public Fixture {};

// the kernels: for any processor (simd no), AVX2 (simd avx2) and the widest the processor has
// (simd yes: AVX-512 where it has it); a kernel the processor lacks is skipped
const char *const kernels[] = {"no", "avx2", "yes"};

bool kernel_runs(const std::string &simd)
{
  if (simd == "avx2") return LAMMPS_NS::Seaice::have_avx2();
  if (simd == "yes") return LAMMPS_NS::Seaice::have_avx512();
  return true;
}

// the kernels that a simd setting runs here, as the log names them
std::string kernels_of(const std::string &simd)
{
  return SeaiceTest::kernels_of("Pair floe_coulomb", simd);
}

// a deck with every pair_style floe_coulomb line given the kernel's simd keyword
std::string with_kernel(const std::string &text, const std::string &simd)
{
  return SeaiceTest::with_simd(text, "pair_style floe_coulomb", simd);
}

// the tests against closed forms, run with each kernel
class FloeCoulombKernel : public Fixture, public ::testing::WithParamInterface<const char *> {
 protected:
  void SetUp() override
  {
    if (!kernel_runs(GetParam())) GTEST_SKIP() << "this processor lacks the kernel";
    Fixture::SetUp();
  }
  void deck(const std::string &text) { Fixture::deck(with_kernel(text, GetParam())); }
};
INSTANTIATE_TEST_SUITE_P(Kernels, FloeCoulombKernel, ::testing::ValuesIn(kernels));

// ---------------------------------------------------------------- against gran/hooke/history

// same packing, same steps: forces, torques, positions agree to round-off
void compare_with_gran(const std::string &base, const std::string &ours, const std::string &gran,
                       int steps, const std::string &simd)
{
  auto a = make_lammps(MPI_COMM_WORLD), b = make_lammps(MPI_COMM_WORLD);
  run_deck(a, base + with_kernel(ours, simd));
  run_deck(b, base + gran);
  for (int s = 0; s <= steps; s += 20) {
    const std::string run = "run " + std::to_string(s == 0 ? 0 : 20) + "\n";
    run_deck(a, run);
    run_deck(b, run);
    for (const char *name : {"f", "torque", "x", "omega"}) {
      auto va = gather(a, name, 3), vb = gather(b, name, 3);
      double scale = 0.0;
      for (double q : vb) scale = std::max(scale, std::fabs(q));
      for (size_t i = 0; i < va.size(); i++)
        ASSERT_NEAR(va[i], vb[i], 1e-10 * scale)
            << name << "[" << i << "] step " << s << ", simd " << simd;
    }
  }
  delete a;
  delete b;
}

// with each kernel
class FloeCoulombVsGran : public ::testing::TestWithParam<const char *> {
 protected:
  void SetUp() override
  {
    if (!kernel_runs(GetParam())) GTEST_SKIP() << "this processor lacks the kernel";
  }
};
INSTANTIATE_TEST_SUITE_P(Kernels, FloeCoulombVsGran, ::testing::ValuesIn(kernels));

TEST_P(FloeCoulombVsGran, PolydisperseFrictional2D)
{
  // 2d: k_n = E w, k_t = k_n 2(1-nu)/(2-nu); no damping, so no mass mapping is needed
  const double e = 2e5, nu = 0.3, kn = e, kt = kn * 2 * (1 - nu) / (2 - nu);
  compare_with_gran(packing2d(10, "0.9+0.2*(0.5+0.5*sin(7.3*id))"),
                    "pair_style floe_coulomb\npair_coeff * * 2e5 0.3 0.4 0.0\n",
                    "pair_style gran/hooke/history " + num(kn) + " " + num(kt) +
                        " 0 0 0.4 1 limit_damping\npair_coeff * *\n",
                    100, GetParam());
}

TEST_P(FloeCoulombVsGran, MonodisperseDamped2D)
{
  // equal masses m: m_eff = m/2, gran's gamma = 2 zeta sqrt(k / m_eff) (1/s)
  const double e = 2e5, nu = 0.25, kn = e, kt = kn * 2 * (1 - nu) / (2 - nu);
  const double m = 900 * PI * 0.5 * 0.5, meff = 0.5 * m, zn = 0.3, zt = 0.2;
  compare_with_gran(packing2d(10, "1.0+0*id"),
                    "pair_style floe_coulomb\npair_coeff * * 2e5 0.25 0.5 0.3 0.2\n",
                    "pair_style gran/hooke/history " + num(kn) + " " + num(kt) + " " +
                        num(2 * zn * sqrt(kn / meff)) + " " + num(2 * zt * sqrt(kt / meff)) +
                        " 0.5 1 limit_damping\npair_coeff * *\n",
                    100, GetParam());
}

TEST_P(FloeCoulombVsGran, MonodisperseDamped3D)
{
  // 3d linear: k_n = pi E R_ij / 2 with R_ij = r for equal spheres
  const double e = 1e5, nu = 0.3, r = 0.5, kn = 0.5 * PI * e * r, kt = kn * 2 * (1 - nu) / (2 - nu);
  const double m = 900 * 4.0 / 3.0 * PI * r * r * r, meff = 0.5 * m, zn = 0.2;
  const std::string base = packing3d("1.0+0*id");
  compare_with_gran(base, "pair_style floe_coulomb\npair_coeff * * 1e5 0.3 0.5 0.2\n",
                    "pair_style gran/hooke/history " + num(kn) + " " + num(kt) + " " +
                        num(2 * zn * sqrt(kn / meff)) + " " + num(2 * zn * sqrt(kt / meff)) +
                        " 0.5 1 limit_damping\npair_coeff * *\n",
                    100, GetParam());
}

TEST_P(FloeCoulombVsGran, HertzPolydisperseFrictional3D)
{
  // normal hertz: F_n = 4/3 E* sqrt(R* delta) delta, k_t = 8 G* sqrt(R* delta), as
  // gran/hertz/history with Kn = 4/3 E*, Kt = 8 G* (no damping: the dampers differ)
  const double e = 1e5, nu = 0.3, estar = e / (2 * (1 - nu * nu));
  const double gstar = e / (2 * (1 + nu)) / (2 * (2 - nu));
  const std::string base = packing3d("0.95+0.1*sin(7.3*id)");
  compare_with_gran(base, "pair_style floe_coulomb normal hertz\npair_coeff * * 1e5 0.3 0.5 0.0\n",
                    "pair_style gran/hertz/history " + num(4.0 / 3.0 * estar) + " " +
                        num(8 * gstar) + " 0 0 0.5 1 limit_damping\npair_coeff * *\n",
                    100, GetParam());
}

// ---------------------------------------------------------------- the vector kernels

// the vector kernels (simd yes: AVX-512 where the processor has it; simd avx2) give the same
// bits as the kernels for any x86-64 (simd no): forces, torques, motion and the dissipated
// energies
void compare_simd(const std::string &base, const std::string &style, const std::string &coeffs,
                  int steps, const std::string &simd)
{
  // one instance after the other (the plugin's styles are in one instance at a time): the
  // values at each checkpoint
  std::vector<std::vector<double>> seen[2];
  for (int pass = 0; pass < 2; pass++) {
    auto lmp = make_lammps(MPI_COMM_WORLD);
    const std::string setting = (pass == 0) ? simd : "no";
    const std::string screen = screen_of(lmp, base + style + " simd " + setting + "\n" + coeffs +
                                                  "compute e all pair floe_coulomb\n"
                                                  "thermo_style custom step pe c_e[1] c_e[2]\n"
                                                  "run 0\n");
    if (lmp->comm->me == 0) {
      EXPECT_THAT(screen, ::testing::HasSubstr(kernels_of(setting)));
    }
    for (int s = 0; s <= steps; s += 25) {
      run_deck(lmp, "run " + std::to_string(s == 0 ? 0 : 25) + "\n");
      for (const char *name : {"f", "torque", "x", "v", "omega"})
        seen[pass].push_back(gather(lmp, name, 3));
      seen[pass].push_back({eval(lmp, "pe"), eval(lmp, "c_e[1]"), eval(lmp, "c_e[2]")});
    }
    delete lmp;
  }
  ASSERT_EQ(seen[0].size(), seen[1].size());
  for (size_t k = 0; k < seen[0].size(); k++) {
    ASSERT_EQ(seen[0][k].size(), seen[1][k].size());
    for (size_t i = 0; i < seen[0][k].size(); i++)
      ASSERT_EQ(seen[0][k][i], seen[1][k][i]) << style << " simd " << simd << ": checkpoint "
                                              << k / 6 << ", value " << k % 6 << " [" << i << "]";
  }
}

class FloeCoulombSimd : public ::testing::TestWithParam<const char *> {
 protected:
  void SetUp() override
  {
    if (!kernel_runs(GetParam())) GTEST_SKIP() << "this processor lacks the kernel";
  }
};
INSTANTIATE_TEST_SUITE_P(Kernels, FloeCoulombSimd, ::testing::Values("avx2", "yes"));

TEST_P(FloeCoulombSimd, SameBitsAsTheKernelsForAnyProcessor)
{
  const std::string poly2d = packing2d(20, "0.9+0.2*(0.5+0.5*sin(7.3*id))");
  const std::string poly3d = packing3d("0.95+0.1*sin(7.3*id)");
  // damped, frictional, the tally; one type pair frictionless (mu = 0 inside the frictional
  // kernel); undamped; frictionless; 3d linear and Hertz
  compare_simd(poly2d, "pair_style floe_coulomb dissipation yes",
               "pair_coeff * * 2e5 0.3 0.4 0.3 0.2\npair_coeff 1 2 2e5 0.3 0.0 0.3 0.2\n", 150,
               GetParam());
  compare_simd(poly2d, "pair_style floe_coulomb dissipation no", "pair_coeff * * 2e5 0.3 0.4 0.0\n",
               150, GetParam());
  compare_simd(poly2d, "pair_style floe_coulomb", "pair_coeff * * 2e5 0.3 0.0 0.3\n", 150,
               GetParam());
  compare_simd(poly3d, "pair_style floe_coulomb", "pair_coeff * * 1e5 0.3 0.5 0.2\n", 150,
               GetParam());
  compare_simd(poly3d, "pair_style floe_coulomb normal hertz dissipation yes",
               "pair_coeff * * 1e5 0.3 0.5 0.2 0.1\n", 150, GetParam());
}

// the same on 2 ranks: pairs with ghost atoms, with newton off also computed on both ranks (the
// tally's half shares)
TEST_P(FloeCoulombSimd, MPISameBitsOnTwoRanks)
{
  int nprocs;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  compare_simd("processors 2 1 1\n" + packing2d(20, "0.9+0.2*(0.5+0.5*sin(7.3*id))"),
               "pair_style floe_coulomb dissipation yes",
               "pair_coeff * * 2e5 0.3 0.4 0.3 0.2\npair_coeff 1 2 2e5 0.3 0.0 0.3 0.2\n", 150,
               GetParam());
  compare_simd("newton off\nprocessors 2 1 1\n" + packing3d("0.95+0.1*sin(7.3*id)"),
               "pair_style floe_coulomb", "pair_coeff * * 1e5 0.3 0.5 0.2\n", 150, GetParam());
}

TEST_P(FloeCoulombKernel, HertzNormalForceAndEnergy)
{
  const double e = 1e6, nu = 0.25, r1 = 0.5, r2 = 0.3, overlap = 0.01;
  deck("units si\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
       "region box block -5 5 -5 5 -5 5\ncreate_box 1 box\n"
       "create_atoms 1 single 0 0 0\ncreate_atoms 1 single " +
       num(r1 + r2 - overlap) +
       " 0 0\n"
       "set atom 1 diameter " +
       num(2 * r1) + "\nset atom 2 diameter " + num(2 * r2) +
       "\n"
       "set group all density 900\n"
       "pair_style floe_coulomb normal hertz\npair_coeff * * 1e6 0.25 0.5 0.3\n"
       "thermo_style custom step pe\nrun 0\n");
  const double estar = e / (2 * (1 - nu * nu)), rstar = r1 * r2 / (r1 + r2);
  const double fn = 4.0 / 3.0 * estar * std::sqrt(rstar) * std::pow(overlap, 1.5);
  EXPECT_NEAR(eval("fx[2]") / fn, 1.0, 1e-12);
  EXPECT_NEAR(eval("pe") / (8.0 / 15.0 * estar * std::sqrt(rstar) * std::pow(overlap, 2.5)), 1.0,
              1e-12);
}

// ---------------------------------------------------------------- friction

std::string sliding_block(double mu, double vx)
{
  // a disk (not rotating: fix nve) on a huge fixed disk, pressed by gravity
  return "units si\n"
         "dimension 2\n"
         "atom_style sphere\n"
         "atom_modify map array\n"
         "comm_modify vel yes\n"
         "boundary f f p\n"
         "neighbor 0.2 nsq\n"
         "region box block -100 100 -20020 20 -0.5 0.5\n"
         "create_box 2 box\n"
         "create_atoms 2 single 0 -10000 0\n"
         "create_atoms 1 single 0 0.4999 0\n"
         "set atom 1 diameter 20000\n"
         "set atom 2 diameter 1.0\n"
         "set atom 1 mass 1e12\n"
         "set atom 2 mass 785\n"
         "group block id 2\n"
         "pair_style floe_coulomb\n"
         "pair_coeff * * 1e7 0.3 " +
         num(mu) +
         " 1.0 1.0\n"
         "fix nve block nve\n"
         "fix g block gravity 9.81 vector 0 -1 0\n"
         "fix 2d all enforce2d\n"
         "timestep 1e-4\n"
         "run 5000\n"    // settle on the ground (critical normal damping)
         "velocity block set " +
         num(vx) + " 0 0\n";
}

TEST_P(FloeCoulombKernel, SlidingBlockDeceleratesAtMuG)
{
  const double mu = 0.3, v0 = 2.0, g = 9.81;
  deck(sliding_block(mu, v0));
  deck("run 2000\n");
  const double t1 = 0.2, v1 = eval("vx[2]");
  deck("run 2000\n");
  const double v2 = eval("vx[2]");
  EXPECT_NEAR((v1 - v2) / (0.2 * mu * g), 1.0, 1e-3) << "v1 " << v1 << " v2 " << v2;
  EXPECT_NEAR((v0 - v1) / (t1 * mu * g), 1.0, 1e-2);
  // it stops at v0 / (mu g) = 0.68 s and then sticks
  deck("run 5000\n");
  EXPECT_LT(std::fabs(eval("vx[2]")), 1e-4);
}

TEST_P(FloeCoulombKernel, AtTheCoulombLimitOnEveryStepOfSliding)
{
  // while the block slides, single() reports the Coulomb limit on every step (the capped
  // spring read back gives mu F_n only to round-off).  Undamped once settled: single() sees the
  // velocities after the step, and a dashpot's force at them is not the one compute() capped
  const double mu = 0.3;
  deck(sliding_block(mu, 2.0));
  deck("pair_coeff * * 1e7 0.3 " + num(mu) + " 0 0\nrun 5\n");
  auto pair = lmp->force->pair;
  for (int step = 0; step < 40; step++) {
    deck("run 1\n");
    const double rsq =
        std::pow(eval("x[2]") - eval("x[1]"), 2) + std::pow(eval("y[2]") - eval("y[1]"), 2);
    double fforce;
    pair->single(lmp->atom->map(2), lmp->atom->map(1), 1, 2, rsq, 1.0, 1.0, fforce);
    ASSERT_NEAR(pair->svector[1] / (mu * pair->svector[0]), 1.0, 1e-9) << step;
    EXPECT_EQ(pair->svector[6], 1.0) << "step " << step;
  }
}

TEST_P(FloeCoulombKernel, StickSlipAtMuFn)
{
  // a horizontal pull ramping at 2000 N/s: sliding starts when it reaches mu m g
  const double mu = 0.4, m = 785.0, g = 9.81;
  deck(sliding_block(mu, 0.0));
  deck("variable fpull equal 2000.0*(time-0.5)\n"
       "fix pull block addforce v_fpull 0 0\n");
  auto pair = lmp->force->pair;
  double fonset = -1.0;
  for (int k = 0; k < 400 && fonset < 0.0; k++) {
    deck("run 50\n");
    const double rsq =
        std::pow(eval("x[2]") - eval("x[1]"), 2) + std::pow(eval("y[2]") - eval("y[1]"), 2);
    double fforce;
    const int i = lmp->atom->map(2), j = lmp->atom->map(1);
    pair->single(i, j, 1, 2, rsq, 1.0, 1.0, fforce);
    const double fn = pair->svector[0], ft = pair->svector[1];
    if (pair->svector[6] > 0.5) {
      fonset = eval("v_fpull");
      EXPECT_NEAR(ft / (mu * fn), 1.0, 1e-9);
    } else {
      EXPECT_LE(ft, mu * fn * (1 + 1e-12));
    }
  }
  ASSERT_GT(fonset, 0.0) << "never slid";
  EXPECT_NEAR(fonset / (mu * m * g), 1.0, 0.01);
}

// ---------------------------------------------------------------- restitution

TEST_P(FloeCoulombKernel, RestitutionOfHeadOnCollision)
{
  // linear spring-dashpot that never pulls: the contact ends when the force reaches zero,
  // at omega_d t* = pi - atan(2 zeta sqrt(1-zeta^2) / (1 - 2 zeta^2)); e = -v(t*)/v0
  for (double zeta : {0.05, 0.2, 0.5}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck("units si\ndimension 2\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
         "neighbor 0.5 bin\nregion box block -10 10 -10 10 -0.5 0.5\ncreate_box 1 box\n"
         "create_atoms 1 single -0.5001 0 0\ncreate_atoms 1 single 0.5001 0 0\n"
         "set group all diameter 1.0\nset group all mass 100\n"
         "pair_style floe_coulomb\npair_coeff * * 1e6 0.3 0.5 " +
         num(zeta) +
         "\n"
         "fix nve all nve/sphere disc\nfix 2d all enforce2d\n"
         "velocity all set 0 0 0\nset atom 1 vx 1.0\nset atom 2 vx -1.0\n"
         "timestep 1e-6\nrun 40000\n");
    const double wd = std::sqrt(1 - zeta * zeta);
    const double phi = PI - std::atan(2 * zeta * wd / (1 - 2 * zeta * zeta));
    const double tau = phi / wd;    // omega t*
    const double e = -std::exp(-zeta * tau) * (std::cos(phi) - zeta / wd * std::sin(phi));
    EXPECT_NEAR(eval("vx[2]") / e, 1.0, 2e-3) << "zeta " << zeta;
    EXPECT_NEAR(eval("vx[1]"), -eval("vx[2]"), 1e-12);
  }
}

// ---------------------------------------------------------------- energy, Newton, single

TEST_P(FloeCoulombKernel, DissipationClosesTheEnergyBudget)
{
  // KE (translation + rotation of disks, I = m r^2 / 2) + elastic + dissipated = constant
  auto budget = [&](double dt) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(packing2d(10, "0.95+0.1*sin(7.3*id)"));
    deck("pair_style floe_coulomb heat yes\npair_coeff * * 1e5 0.3 0.5 0.1\n"
         "compute pe all pair floe_coulomb\ncompute ke all ke\n"
         "compute prop all property/atom radius omegaz\n"
         "variable erot atom 0.25*mass*c_prop[1]^2*c_prop[2]^2\n"
         "compute er all reduce sum v_erot\n"
         "compute q all property/atom d_floe_heat_fric d_floe_heat_damp\n"
         "compute heat all reduce sum c_q[1] c_q[2]\n"
         "variable etot equal c_ke+c_er+pe+c_pe[1]+c_pe[2]\n"
         "thermo_style custom step pe v_etot c_heat[1] c_heat[2]\n"
         "timestep " +
         num(dt) + "\nrun 0\n");
    const double e0 = eval("v_etot");
    deck("run " + std::to_string((int)std::lround(0.5 / dt)) + "\n");
    const double diss = eval("c_pe[1]+c_pe[2]");
    EXPECT_GT(eval("c_pe[1]"), 0.05 * diss);    // both kinds happened
    EXPECT_GT(eval("c_pe[2]"), 0.05 * diss);
    // the per-atom heat adds up to the totals
    EXPECT_NEAR(eval("c_heat[1]"), eval("c_pe[1]"), 1e-9 * diss);
    EXPECT_NEAR(eval("c_heat[2]"), eval("c_pe[2]"), 1e-9 * diss);
    return std::fabs(eval("v_etot") - e0) / diss;
  };
  const double err1 = budget(5e-4), err2 = budget(2.5e-4);
  // first order in dt (the work of the tangential spring at the end of each step)
  EXPECT_LT(err2, 3e-3) << "relative budget error " << err2;
  EXPECT_LT(err2, 0.7 * err1) << "not converging: " << err1 << " -> " << err2;
}

TEST_P(FloeCoulombKernel, DissipationNoSkipsTheTallyOnly)
{
  // the same forces with and without the tally; without it, nothing is counted
  std::vector<double> f[2];
  for (int k = 0; k < 2; k++) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(packing2d(8, "0.95+0.1*sin(7.3*id)"));
    deck(std::string("pair_style floe_coulomb dissipation ") + (k ? "no" : "yes") +
         "\npair_coeff * * 1e5 0.3 0.5 0.1\ncompute pe all pair floe_coulomb\n"
         "thermo_style custom step c_pe[1] c_pe[2]\nrun 200\n");
    f[k] = gather("f", 3);
    if (k == 0)
      EXPECT_GT(eval("c_pe[1]"), 0.0);
    else
      EXPECT_EQ(eval("c_pe[1]") + eval("c_pe[2]"), 0.0);
  }
  EXPECT_EQ(f[0], f[1]);
}

TEST_P(FloeCoulombKernel, NewtonsThirdLaw)
{
  for (const char *newton : {"on", "off"}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(std::string("newton ") + newton + "\n");
    deck(packing2d(8, "0.95+0.1*sin(7.3*id)"));
    deck("pair_style floe_coulomb\npair_coeff * * 1e5 0.3 0.5 0.2\nrun 200\n");
    auto f = gather("f", 3);
    double sum[2] = {0, 0}, scale = 0;
    for (size_t i = 0; i < f.size(); i += 3) {
      sum[0] += f[i];
      sum[1] += f[i + 1];
      scale = std::max(scale, std::fabs(f[i]));
    }
    EXPECT_NEAR(sum[0], 0.0, 1e-12 * scale * f.size()) << "newton " << newton;
    EXPECT_NEAR(sum[1], 0.0, 1e-12 * scale * f.size()) << "newton " << newton;
  }
}

TEST_P(FloeCoulombKernel, SingleEqualsCompute)
{
  // two disks, one sliding past the other with spin: single() gives what compute() applied
  deck("units si\ndimension 2\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
       "neighbor 0.5 bin\nregion box block -10 10 -10 10 -0.5 0.5\ncreate_box 2 box\n"
       "create_atoms 1 single 0 0 0\ncreate_atoms 2 single 0.9 0.1 0\n"
       "set atom 1 diameter 1.0\nset atom 2 diameter 0.9\nset group all density/disc 900\n"
       "set atom 2 vx -0.05\nset atom 2 vy 3.0\nset atom 1 omega 0 0 0.4\n"
       "pair_style floe_coulomb\npair_coeff 1 1 1e5 0.3 0.3 0.1\npair_coeff 2 2 2e5 0.2 0.6 0.3\n"
       "fix nve all nve/sphere disc\ntimestep 1e-4\n");
  auto pair = lmp->force->pair;
  int nslide = 0;
  for (int k = 0; k < 20; k++) {
    deck("run 25\nrun 0\n");    // setup: forces from the current velocities, as single()
    const int i = lmp->atom->map(1), j = lmp->atom->map(2);
    double **x = lmp->atom->x;
    const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], 0.0};
    const double rsq = del[0] * del[0] + del[1] * del[1];
    if (rsq >= 0.95 * 0.95) break;
    double fforce;
    pair->single(i, j, 1, 2, rsq, 1.0, 1.0, fforce);
    const double *sv = pair->svector;
    auto f = gather("f", 3);
    EXPECT_NEAR(del[0] * fforce + sv[2], f[0], 1e-9 * std::fabs(sv[0])) << "step " << 25 * k;
    EXPECT_NEAR(del[1] * fforce + sv[3], f[1], 1e-9 * std::fabs(sv[0]));
    EXPECT_NEAR(f[3], -f[0], 1e-12 * std::fabs(sv[0]));
    EXPECT_NEAR(sv[5], 0.95 - std::sqrt(rsq), 1e-15);
    EXPECT_LE(sv[1], 0.3 * sv[0] * (1 + 1e-12));    // Coulomb, mu = min(0.3, 0.6)
    nslide += (sv[1] > 0.999 * 0.3 * sv[0]);
  }
  EXPECT_GT(nslide, 0);    // it did reach the Coulomb limit
}

TEST_P(FloeCoulombKernel, MixingOfUnlikeTypes)
{
  deck("units si\ndimension 2\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
       "region box block -10 10 -10 10 -0.5 0.5\ncreate_box 2 box\n"
       "create_atoms 1 single 0 0 0\ncreate_atoms 2 single 0.9 0 0\n"
       "set group all diameter 1.0\nset group all density/disc 900\n"
       "pair_style floe_coulomb\npair_coeff 1 1 1e5 0.3 0.3 0.0\npair_coeff 2 2 3e5 0.2 0.6 0.0\n"
       "run 0\n");
  // harmonic mean of E: k_n = 2 E1 E2 / (E1 + E2) (w = 1): F = k_n * overlap 0.1
  EXPECT_NEAR(eval("fx[1]"), -1.5e5 * 0.1, 1e-6);
  EXPECT_NEAR(eval("pe"), 0.5 * 1.5e5 * 0.01, 1e-6);
}

// Two unlike disks (types 1 and 2, d = 1 m, 0.1 m overlap along x, no integrator: the
// positions stay, the velocities stay) and the closed form of the 2d contact with the mixed
// (or the explicit pair_coeff 1 2) coefficients: F_n = E w delta + 2 zeta_n sqrt(m k_n) u_n,
// F_t = 2 zeta_t sqrt(m k_t) u_t (spring 0 at setup), mu F_n while sliding, and the spring's growth
// k_t u_t dt per step, with k_n = E w, k_t = k_n 2(1-nu)/(2-nu), m = m1 m2/(m1+m2)
struct Coeffs {
  double e, nu, mu, zn, zt;
};

class FloeCoulombMixing : public FloeCoulombKernel {
 protected:
  const double overlap = 0.1, dt = 1e-3;
  double meff = 0.0;
  void two_disks(const std::string &coeffs, double un, double ut)
  {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck("units si\ndimension 2\natom_style sphere\natom_modify map array\n"
         "comm_modify vel yes\nneighbor 0.5 bin\n"
         "region box block -10 10 -10 10 -0.5 0.5\ncreate_box 2 box\n"
         "create_atoms 1 single 0 0 0\ncreate_atoms 2 single " +
         num(1.0 - overlap) +
         " 0 0\nset group all diameter 1.0\n"
         "set atom 1 mass 700\nset atom 2 mass 1500\n"
         "set atom 2 vx " +
         num(-un) + "\nset atom 2 vy " + num(ut) + "\npair_style floe_coulomb\n" + coeffs +
         "timestep " + num(dt) + "\nrun 0\n");
    meff = 700.0 * 1500.0 / 2200.0;
  }
  double kn(const Coeffs &c) { return c.e; }
  double kt(const Coeffs &c) { return c.e * 2 * (1 - c.nu) / (2 - c.nu); }
  // the contact at setup: normal force with its damper, tangential damper, Coulomb cap
  void expect_setup(const Coeffs &c, double un, double ut, const char *what)
  {
    const double fn = kn(c) * overlap + 2 * c.zn * std::sqrt(meff * kn(c)) * un;
    const double ft = std::min(2 * c.zt * std::sqrt(meff * kt(c)) * ut, c.mu * fn);
    EXPECT_NEAR(-eval("fx[1]") / fn, 1.0, 1e-12) << what;
    EXPECT_NEAR(eval("fy[1]") / ft, 1.0, 1e-12) << what;
  }
  // sliding: the spring grown past the cap (100 steps at u_t = 1 m/s), F_t = mu F_n.  (At
  // setup the spring is 0, and a damper force alone above the cap gives no tangential force:
  // gran/hooke/history's arithmetic.)
  void expect_sliding(const Coeffs &c, double un, const char *what)
  {
    deck("run 100\n");
    const double fn = kn(c) * overlap + 2 * c.zn * std::sqrt(meff * kn(c)) * un;
    EXPECT_NEAR(-eval("fx[1]") / fn, 1.0, 1e-12) << what;
    EXPECT_NEAR(eval("fy[1]") / fn, c.mu, 1e-12) << what;
  }
  // the tangential spring: over n steps it grows by k_t u_t n dt (below the Coulomb cap)
  void expect_spring(const Coeffs &c, double ut, const char *what)
  {
    deck("run 100\n");
    const double f1 = eval("fy[1]");
    deck("run 100\n");
    EXPECT_NEAR((eval("fy[1]") - f1) / (kt(c) * ut * 100 * dt), 1.0, 1e-9) << what;
  }
};

INSTANTIATE_TEST_SUITE_P(Kernels, FloeCoulombMixing, ::testing::ValuesIn(kernels));

const std::string unlike = "pair_coeff 1 1 1e5 0.1 0.3 0.1 0.05\n"
                           "pair_coeff 2 2 4e5 0.4 0.6 0.5 0.25\n";
// the documented rule: E, nu harmonic means, mu the smaller, zeta_n, zeta_t arithmetic means
const Coeffs mixed = {2 * 1e5 * 4e5 / 5e5, 2 * 0.1 * 0.4 / 0.5, 0.3, 0.3, 0.15};

TEST_P(FloeCoulombMixing, MixedDampersAndStiffness)
{
  two_disks(unlike, 0.05, 0.01);
  expect_setup(mixed, 0.05, 0.01, "mixed");
}

TEST_P(FloeCoulombMixing, MixedPoissonRatioInTheTangentialSpring)
{
  two_disks(unlike, 0.0, 0.001);
  expect_setup(mixed, 0.0, 0.001, "mixed, setup");
  expect_spring(mixed, 0.001, "mixed");
}

TEST_P(FloeCoulombMixing, MixedFrictionIsTheSmaller)
{
  two_disks(unlike, 0.05, 1.0);
  expect_sliding(mixed, 0.05, "mixed");
}

TEST_P(FloeCoulombMixing, ExplicitPairCoeffOverridesTheMixing)
{
  const Coeffs own = {2e5, 0.3, 0.5, 0.2, 0.1};
  const std::string coeffs = unlike + "pair_coeff 1 2 2e5 0.3 0.5 0.2 0.1\n";
  two_disks(coeffs, 0.05, 0.01);
  expect_setup(own, 0.05, 0.01, "pair_coeff 1 2");
  two_disks(coeffs, 0.0, 0.001);
  expect_spring(own, 0.001, "pair_coeff 1 2");
  two_disks(coeffs, 0.05, 1.0);
  expect_sliding(own, 0.05, "pair_coeff 1 2");
  // zeta_t defaults to zeta_n in an explicit pair_coeff too
  two_disks(unlike + "pair_coeff 1 2 2e5 0.3 0.5 0.2\n", 0.05, 0.01);
  expect_setup({2e5, 0.3, 0.5, 0.2, 0.2}, 0.05, 0.01, "pair_coeff 1 2 without zeta_t");
}

TEST_P(FloeCoulombKernel, FrictionlessContactIsNormalOnly)
{
  // mu = 0: disks sliding and spinning past each other feel only the normal force
  deck("units si\ndimension 2\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
       "neighbor 0.5 bin\nregion box block -10 10 -10 10 -0.5 0.5\ncreate_box 1 box\n"
       "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0.9 0.05 0\n"
       "set group all diameter 1.0\nset group all density/disc 900\n"
       "set atom 2 vy 2.0\nset atom 1 omega 0 0 3.0\n"
       "pair_style floe_coulomb\npair_coeff * * 1e5 0.3 0.0 0.2\n"
       "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 1e-4\nrun 100\n");
  const double dx = eval("x[1]") - eval("x[2]"), dy = eval("y[1]") - eval("y[2]");
  EXPECT_NEAR(eval("fx[1]") * dy - eval("fy[1]") * dx, 0.0, 1e-9 * std::fabs(eval("fx[1]")));
  EXPECT_EQ(gather("torque", 3)[2], 0.0);
  EXPECT_EQ(gather("omega", 3)[2], 3.0);
}

TEST_P(FloeCoulombKernel, WidthScalesTheStiffness)
{
  deck("units si\ndimension 2\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
       "region box block -10 10 -10 10 -0.5 0.5\ncreate_box 1 box\n"
       "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0.9 0 0\n"
       "set group all diameter 1.0\nset group all density/disc 900\n"
       "pair_style floe_coulomb width 2.5\npair_coeff * * 1e5 0.3 0.3 0.0\nrun 0\n");
  EXPECT_NEAR(eval("fx[1]"), -2.5e5 * 0.1, 1e-6);
}

// ---------------------------------------------------------------- restart

TEST_F(FloeCoulomb, HistoryThroughRestart)
{
  const std::string setup =
      packing2d(8, "0.95+0.1*sin(7.3*id)") +
      "pair_style floe_coulomb heat yes\npair_coeff * * 1e5 0.3 0.5 0.1\nrun 300\n";
  deck(setup);
  // run 0 first: LAMMPS 29Sep2021's FixNeighHistory reads uninitialized partner counts when
  // write_restart follows a run directly (gran/hooke/history too; seen with valgrind)
  deck("run 0\nwrite_restart test_floe_coulomb.restart\nrun 200\n");
  auto x1 = gather("x", 3), w1 = gather("omega", 3);
  const auto q1 = gather("d_floe_heat_fric", 1);
  ASSERT_GT(q1[4], 0.0);

  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("read_restart test_floe_coulomb.restart\n"
       "neighbor 0.3 bin\n"    // not kept in restart files
       "fix nve all nve/sphere disc\nfix 2d all enforce2d\nrun 200\n");
  auto x2 = gather("x", 3), w2 = gather("omega", 3);
  for (size_t i = 0; i < x1.size(); i++) {
    EXPECT_NEAR(x1[i], x2[i], 1e-12) << i;
    EXPECT_NEAR(w1[i], w2[i], 1e-12) << i;
  }
  auto q2 = gather("d_floe_heat_fric", 1);
  for (size_t i = 0; i < q1.size(); i++) EXPECT_NEAR(q2[i], q1[i], 1e-9 * (1 + q1[i])) << i;
  remove("test_floe_coulomb.restart");
}

TEST_F(FloeCoulomb, RestartKeepsTheSimdSetting)
{
  for (const char *simd : {"no", "avx2"}) {
    if (std::string(simd) == "avx2" && !LAMMPS_NS::Seaice::have_avx2()) continue;
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(packing2d(4, "1.0+0*id") + "pair_style floe_coulomb simd " + simd +
         "\npair_coeff * * 1e5 0.3 0.5 0.1\nrun 0\nwrite_restart test_floe_coulomb_simd.restart\n");
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    EXPECT_THAT(screen_of("read_restart test_floe_coulomb_simd.restart\nneighbor 0.3 bin\nrun 0\n"),
                ::testing::HasSubstr(kernels_of(simd)));
    remove("test_floe_coulomb_simd.restart");
  }
}

TEST_F(FloeCoulomb, DissipationThroughRestart)
{
  // the global friction and damping energies [1], [2] continue after read_restart: a restarted
  // run ends with what the run that went on gives
  const std::string setup = packing2d(8, "0.95+0.1*sin(7.3*id)") +
                            "pair_style floe_coulomb\npair_coeff * * 1e5 0.3 0.5 0.1\n"
                            "compute pe all pair floe_coulomb\n"
                            "thermo_style custom step c_pe[1] c_pe[2]\nrun 300\n";
  deck(setup);
  deck("run 0\n");
  const double q1 = eval("c_pe[1]"), q2 = eval("c_pe[2]");
  ASSERT_GT(q1, 0.0);
  ASSERT_GT(q2, 0.0);
  deck("write_restart test_floe_coulomb_diss.restart\nrun 200\n");
  const double r1 = eval("c_pe[1]"), r2 = eval("c_pe[2]");
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("read_restart test_floe_coulomb_diss.restart\nneighbor 0.3 bin\n"
       "compute pe all pair floe_coulomb\nthermo_style custom step c_pe[1] c_pe[2]\nrun 0\n");
  EXPECT_DOUBLE_EQ(eval("c_pe[1]"), q1);
  EXPECT_DOUBLE_EQ(eval("c_pe[2]"), q2);
  deck("fix nve all nve/sphere disc\nfix 2d all enforce2d\nrun 200\n");
  EXPECT_NEAR(eval("c_pe[1]"), r1, 1e-9 * r1);
  EXPECT_NEAR(eval("c_pe[2]"), r2, 1e-9 * r2);
  remove("test_floe_coulomb_diss.restart");
}

TEST_F(FloeCoulomb, MPIDissipationThroughPeriodicRestart)
{
  // restart files written during a run on 2 ranks (restart N) carry the sums of all ranks
  deck(packing2d(8, "0.95+0.1*sin(7.3*id)") +
       "pair_style floe_coulomb\npair_coeff * * 1e5 0.3 0.5 0.1\n"
       "compute pe all pair floe_coulomb\nthermo_style custom step c_pe[1] c_pe[2]\n"
       "restart 300 test_floe_coulomb_mpi.*.restart\nrun 300\n");
  const double q1 = eval("c_pe[1]"), q2 = eval("c_pe[2]");
  ASSERT_GT(q1, 0.0);
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("read_restart test_floe_coulomb_mpi.300.restart\nneighbor 0.3 bin\n"
       "compute pe all pair floe_coulomb\nthermo_style custom step c_pe[1] c_pe[2]\nrun 0\n");
  EXPECT_NEAR(eval("c_pe[1]"), q1, 1e-12 * q1);
  EXPECT_NEAR(eval("c_pe[2]"), q2, 1e-12 * q2);
  remove_shared("test_floe_coulomb_mpi.300.restart");
}

TEST_F(FloeCoulomb, DataFileRoundTrip)
{
  // write_data keeps the coefficients; a pair style defined before read_data reads them back
  deck(packing2d(6, "0.95+0.1*sin(7.3*id)"));
  deck("pair_style floe_coulomb\npair_coeff 1 1 1e5 0.3 0.5 0.1\npair_coeff 2 2 2e5 0.25 0.3 0.2\n"
       "run 0\nwrite_data test_floe_coulomb.data pair ij\n");
  auto f1 = gather("f", 3);
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck("units si\ndimension 2\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
       "neighbor 0.3 bin\npair_style floe_coulomb\nread_data test_floe_coulomb.data\n"
       "fix 2d all enforce2d\nrun 0\n");
  auto f2 = gather("f", 3);
  ASSERT_EQ(f1.size(), f2.size());
  for (size_t i = 0; i < f1.size(); i++) EXPECT_NEAR(f1[i], f2[i], 1e-9 * (1 + std::fabs(f1[i])));
  remove("test_floe_coulomb.data");
}

// ---------------------------------------------------------------- bonded pairs

TEST_P(FloeCoulombKernel, BondedPairFeelsOnlyTheBond)
{
  // special_bonds lj 0: a bonded pair is not in the pair's neighbor list; once the bond is
  // deleted the two touch as a fresh contact (zero tangential history)
  deck("units si\ndimension 2\natom_style hybrid sphere bond\natom_modify map array\n"
       "comm_modify vel yes\nregion box block -10 10 -10 10 -0.5 0.5\n"
       "create_box 1 box bond/types 1 extra/bond/per/atom 1\n"
       "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0.9 0 0\n"
       "set group all diameter 1.0\nset group all density/disc 900\n"
       "create_bonds single/bond 1 1 2\n"
       "bond_style harmonic\nbond_coeff 1 1000.0 1.0\nspecial_bonds lj 0 1 1\n"
       "pair_style floe_coulomb\npair_coeff * * 1e5 0.3 0.3 0.0\n"
       "set atom 2 vy 0.2\nfix nve all nve/sphere disc\ntimestep 1e-4\nrun 0\n");
  // bond only: F = -2 k (r - r0) along x (LAMMPS's harmonic has no 1/2)
  EXPECT_NEAR(eval("fx[1]"), -2 * 1000.0 * 0.1, 1e-9);
  EXPECT_EQ(eval("fy[1]"), 0.0);
  deck("delete_bonds all bond 1 remove special\nrun 0\n");
  EXPECT_NEAR(eval("fx[1]"), -1e5 * 0.1, 1e-6);
  EXPECT_NEAR(eval("fy[1]"), 0.0, 1e-12);    // fresh contact: no tangential spring yet
}

// ---------------------------------------------------------------- errors

TEST_F(FloeCoulomb, Errors)
{
  deck(packing2d(2, "1.0+0*id"));
  EXPECT_LMP_ERROR("keyword 'colour'", deck("pair_style floe_coulomb colour 1"));
  EXPECT_LMP_ERROR("width -1: must be > 0", deck("pair_style floe_coulomb width -1"));
  EXPECT_LMP_ERROR("heat value 'maybe'", deck("pair_style floe_coulomb heat maybe"));
  EXPECT_LMP_ERROR("simd value 'fast': must be yes, no or avx2",
                   deck("pair_style floe_coulomb simd fast"));
  EXPECT_LMP_ERROR("simd needs yes, no or avx2", deck("pair_style floe_coulomb simd"));
  if (!LAMMPS_NS::Seaice::have_avx2()) {
    EXPECT_LMP_ERROR("pair_style floe_coulomb simd avx2: this processor .*has no AVX2",
                     deck("pair_style floe_coulomb simd avx2"));
  }
  EXPECT_LMP_ERROR("normal 'soft': must be hooke or hertz",
                   deck("pair_style floe_coulomb normal soft"));
  EXPECT_LMP_ERROR("heat yes needs dissipation yes",
                   deck("pair_style floe_coulomb heat yes dissipation no"));
  deck("pair_style floe_coulomb");
  EXPECT_LMP_ERROR("pair_coeff I J E nu mu zeta_n", deck("pair_coeff * * 1e5 0.3"));
  EXPECT_LMP_ERROR("Young's modulus E = -5 must be > 0", deck("pair_coeff * * -5 0.3 0.5 0"));
  EXPECT_LMP_ERROR("Poisson's ratio nu = 0.7", deck("pair_coeff * * 1e5 0.7 0.5 0"));
  EXPECT_LMP_ERROR("friction coefficient mu = -1", deck("pair_coeff * * 1e5 0.3 -1 0"));
  EXPECT_LMP_ERROR("damping ratios", deck("pair_coeff * * 1e5 0.3 0.5 -0.1"));
  EXPECT_LMP_ERROR("All pair coeffs are not set", deck("pair_coeff 1 1 1e5 0.3 0.5 0\nrun 0"));
  EXPECT_LMP_ERROR("comm_modify vel yes",
                   deck("comm_modify vel no\npair_coeff * * 1e5 0.3 0.5 0\nrun 0"));
}

TEST_F(FloeCoulomb, ErrorHertzIn2D)
{
  // its own instance: with exceptions the error tests above share theirs
  deck(packing2d(2, "1.0+0*id"));
  EXPECT_LMP_ERROR(
      "normal hertz is for 3d spheres",
      deck("pair_style floe_coulomb normal hertz\npair_coeff * * 1e5 0.3 0.5 0\nrun 0"));
}

TEST_F(FloeCoulomb, ErrorOnPointParticles)
{
  deck("units si\natom_style atomic\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n"
       "mass 1 1.0\npair_style floe_coulomb\npair_coeff * * 1e5 0.3 0.5 0\n");
  EXPECT_LMP_ERROR("requires an atom style with radius", deck("run 0"));
}

TEST_F(FloeCoulomb, ErrorUserFixesWithTheInternalIDs)
{
  // the contact history and the heat vectors: named, not LAMMPS's fix replacement errors
  const std::string base = packing2d(2, "1.0+0*id");
  deck(base + "pair_style floe_coulomb\npair_coeff * * 1e5 0.3 0.5 0\n"
              "fix NEIGH_HISTORY_FLOE_COULOMB all nve\n");
  EXPECT_LMP_ERROR("Pair floe_coulomb: fix ID NEIGH_HISTORY_FLOE_COULOMB is reserved for the "
                   "contact history.*style nve with that ID must be renamed",
                   deck("run 0"));
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(base + "fix SEAICE_FLOE_HEAT all nve\n");
  EXPECT_LMP_ERROR("Pair floe_coulomb heat yes: fix ID SEAICE_FLOE_HEAT is reserved for the "
                   "per-atom heat vectors.*style nve with that ID must be renamed",
                   deck("pair_style floe_coulomb heat yes\npair_coeff * * 1e5 0.3 0.5 0\nrun 0"));
}

// ---------------------------------------------------------------- stability checks

// two disks of radius 1 and mass m, centres d apart along x
std::string two_disks(double d, double m)
{
  return "units si\ndimension 2\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
         "boundary f f p\nregion box block -10 10 -10 10 -0.5 0.5\ncreate_box 1 box\n"
         "create_atoms 1 single 0 0 0\ncreate_atoms 1 single " +
         num(d) + " 0 0\nset group all diameter 2\nset group all mass " + num(m) +
         "\npair_style floe_coulomb\npair_coeff * * 1e8 0.3 0 0\n";
}

TEST_F(FloeCoulomb, WarnsAtSetupForTooLargeATimestepAndStartOverlaps)
{
  // k_n = E w = 1e8, m_eff = m/2, frictionless: dt_crit = 2/sqrt(k_n/m_eff)
  const double m = 50.0, dtc = 2.0 / std::sqrt(1e8 / (m / 2));
  deck(two_disks(1.99, m));
  std::string out = screen_of("timestep " + num(0.95 * dtc) + "\nrun 0\n");
  EXPECT_THAT(out, ::testing::Not(::testing::HasSubstr("critical timestep")));
  out = screen_of("timestep " + num(1.05 * dtc) + "\nrun 0\n");
  EXPECT_THAT(out, ::testing::HasSubstr("WARNING: Pair floe_coulomb: timestep"));
  EXPECT_THAT(out, ::testing::HasSubstr("stiffest contact (atoms 1 2)"));
  EXPECT_THAT(out, ::testing::Not(::testing::HasSubstr("overlap by")));
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(two_disks(0.8, m));
  out = screen_of("timestep 1e-9\nrun 0\nrun 0\n");
  EXPECT_THAT(out, ::testing::HasSubstr("Pair floe_coulomb: atoms 1 2 overlap by 1.2 times"));
  EXPECT_EQ(out.find("overlap by"), out.rfind("overlap by"));    // once
}

TEST_F(FloeCoulomb, ParticlesAtTheSamePositionAreAnError)
{
  deck(two_disks(0.0, 50.0));
  EXPECT_LMP_ERROR("Pair floe_coulomb: atoms 1 and 2 are at the same position on step 0",
                   deck("run 0"));
}

// ---------------------------------------------------------------- MPI: 1 vs 2 ranks

TEST_F(FloeCoulomb, ErrorOnAParticleOfRadiusZero)
{
  // a point particle among disks (its overlap warning said "inf times the smaller radius")
  deck(two_disks(1.99, 50.0) + "set atom 2 diameter 0.0\nset atom 2 mass 1.0\n");
  EXPECT_LMP_ERROR("Pair floe_coulomb: atom 2 has radius 0 and mass 1: a contact needs "
                   "particles of radius > 0 and mass > 0",
                   deck("run 0"));
}

TEST(FloeCoulombMPI, TwoRanksMatchOneRank)
{
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  const std::string d = packing2d(12, "0.95+0.1*sin(7.3*id)") +
                        "pair_style floe_coulomb heat yes\npair_coeff 1 1 1e5 0.3 0.5 0.1\n"
                        "pair_coeff 2 2 2e5 0.25 0.3 0.2\ncompute pe all pair floe_coulomb\n"
                        "thermo_style custom step c_pe[1] c_pe[2]\nrun 400\n";

  auto lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, d);
  auto x = gather(lmp, "x", 3), w = gather(lmp, "omega", 3);
  auto q = gather(lmp, "d_floe_heat_fric", 1);
  const double fric = eval(lmp, "c_pe[1]"), damp = eval(lmp, "c_pe[2]");
  delete lmp;

  if (me == 0) {
    auto ref = make_lammps(MPI_COMM_SELF);
    run_deck(ref, d);
    auto x1 = gather(ref, "x", 3), w1 = gather(ref, "omega", 3);
    auto q1 = gather(ref, "d_floe_heat_fric", 1);
    for (size_t i = 0; i < x.size(); i++) {
      EXPECT_NEAR(x[i], x1[i], 1e-10) << "x " << i;
      EXPECT_NEAR(w[i], w1[i], 1e-8) << "omega " << i;
    }
    for (size_t i = 0; i < q.size(); i++)
      EXPECT_NEAR(q[i], q1[i], 1e-8 * (1 + std::fabs(q1[i]))) << i;
    EXPECT_NEAR(fric, eval(ref, "c_pe[1]"), 1e-9 * fric);
    EXPECT_NEAR(damp, eval(ref, "c_pe[2]"), 1e-9 * damp);
    delete ref;
  }
}

}    // namespace
