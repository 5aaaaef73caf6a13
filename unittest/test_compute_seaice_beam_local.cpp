/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: tests of compute seaice/beam/local against beam theory and
   against the breaking of bond_style seaice_beam.
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include "compute.h"
#include "modify.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace SeaiceTest;

namespace {

const double PI = 3.14159265358979323846;
const double E = 1e9, NU = 0.3, G = E / (2 * (1 + NU));

// beam_chain with the compute bl of every value
std::string chain(int dim, int n, const std::string &coeff)
{
  return beam_chain(dim, n, coeff) +
         "compute bl all seaice/beam/local id1 id2 type l0 length strain axial moment shear "
         "twist util\n";
}

enum { ID1, ID2, TYPE, L0, LENGTH, STRAIN, AXIAL, MOMENT, SHEAR, TWIST, UTIL, NCOL };

// the rows of compute id on this rank, now
std::vector<std::vector<double>> rows(LAMMPS_NS::LAMMPS *lmp, const char *id = "bl")
{
  auto c = lmp->modify->compute[lmp->modify->find_compute(id)];
  c->compute_local();
  std::vector<std::vector<double>> out;
  for (int r = 0; r < c->size_local_rows; r++)
    out.emplace_back(c->array_local[r], c->array_local[r] + c->size_local_cols);
  return out;
}

class BeamLocal : public Fixture {};

// ---------------------------------------------------------------- closed forms

TEST_F(BeamLocal, AxialStretchGivesEAOverLAndItsUtilisation)
{
  const double st = 1e6, strain = 4e-4;
  for (int dim : {2, 3}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(chain(dim, 2, "1e9 0.3 1.0 0.0 elastic 1e6 1e12"));
    deck("run 0\nset atom 2 x " + num(1.0 + strain) + "\nrun 0\n");
    auto r = rows(lmp);
    ASSERT_EQ(r.size(), 1u);
    const Section s = section(dim, 0.5);
    const double n = E * s.A / 1.0 * strain;
    EXPECT_EQ(r[0][ID1], 1.0);
    EXPECT_EQ(r[0][ID2], 2.0);
    EXPECT_EQ(r[0][TYPE], 1.0);
    EXPECT_DOUBLE_EQ(r[0][L0], 1.0);
    EXPECT_DOUBLE_EQ(r[0][LENGTH], 1.0 + strain);
    EXPECT_NEAR(r[0][STRAIN], strain, 1e-15);
    EXPECT_NEAR(r[0][AXIAL] / n, 1.0, 1e-10) << "dim " << dim;
    EXPECT_NEAR(r[0][MOMENT], 0.0, 1e-6 * n);
    EXPECT_NEAR(r[0][SHEAR], 0.0, 1e-6 * n);
    EXPECT_EQ(r[0][TWIST], 0.0);
    EXPECT_NEAR(r[0][UTIL], n / (s.A * st), 1e-10) << "dim " << dim;
  }
}

TEST_F(BeamLocal, CompressionAgainstSigmaC)
{
  // elastic with sigma_c: -N/A / sigma_c
  deck(chain(2, 2, "1e9 0.3 1.0 0.0 elastic 1e6 1e12 2e6"));
  deck("run 0\nset atom 2 x 0.999\nrun 0\n");
  auto r = rows(lmp);
  ASSERT_EQ(r.size(), 1u);
  const Section s = section(2, 0.5);
  EXPECT_NEAR(r[0][AXIAL] / (-E * s.A * 1e-3), 1.0, 1e-9);
  EXPECT_NEAR(r[0][UTIL], 1e6 / 2e6, 1e-9);
}

TEST_F(BeamLocal, HeldEndsOffsetGiveTheCantileverMomentAndShear)
{
  // ends held (no rotation), offset v: M = 6 EI v / (L^2(1+phi)) at both ends,
  // V = 12 EI v / (L^3(1+phi)); elastic utilisation M c / I / sigma_t
  const double v = 1e-5, st = 1e5;
  for (int dim : {2, 3}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(chain(dim, 2, "1e9 0.3 1.0 0.0 elastic 1e5 1e12"));
    deck("run 0\nset atom 2 y " + num(v) + "\nrun 0\n");
    auto r = rows(lmp);
    ASSERT_EQ(r.size(), 1u);
    const Section s = section(dim, 0.5);
    const double phi = 12 * E * s.I / (s.kappa * G * s.A);
    const double m = 6 * E * s.I * v / (1 + phi), shear = 12 * E * s.I * v / (1 + phi);
    EXPECT_NEAR(r[0][MOMENT] / m, 1.0, 1e-5) << "dim " << dim;
    EXPECT_NEAR(r[0][SHEAR] / shear, 1.0, 1e-5) << "dim " << dim;
    EXPECT_NEAR(r[0][UTIL] / (m * 0.5 / s.I / st), 1.0, 1e-5) << "dim " << dim;
  }
}

TEST_F(BeamLocal, TwistAndShearUtilisation3D)
{
  // particle 2 turned by theta about the bond: T = GJ theta / L; shear criterion T c / J / tau_c
  const double theta = 1e-6, tc = 1e3;
  deck(chain(3, 2, "1e9 0.3 1.0 0.0 elastic 1e12 1e3"));
  deck("run 0\nset atom 2 omega " + num(theta / 1e-5) + " 0 0\nrun 1\n");
  auto r = rows(lmp);
  ASSERT_EQ(r.size(), 1u);
  const Section s = section(3, 0.5);
  const double t = G * s.J * theta;
  EXPECT_NEAR(r[0][TWIST] / t, 1.0, 1e-5);
  EXPECT_NEAR(r[0][UTIL] / (t * 0.5 / s.J / tc), 1.0, 1e-5);
}

TEST_F(BeamLocal, PlasticUtilisation)
{
  // 2d rectangle, pure tension N = Np/2: util = N/Np = 0.5; 3d circle, pure bending by an end
  // rotation: util = M/Mp (cos^3 0 = 1), Mp = 4/3 sigma_t r^3
  const double st = 1e6;
  {
    deck(chain(2, 2, "1e9 0.3 1.0 0.0 plastic 1e6 1e12"));
    deck("run 0\nset atom 2 x " + num(1.0 + 0.5 * st / E) + "\nrun 0\n");
    auto r = rows(lmp);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_NEAR(r[0][UTIL], 0.5, 1e-9);
  }
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(chain(3, 2, "1e9 0.3 1.0 0.0 plastic 1e6 1e12"));
  const double theta = 1e-4;
  deck("run 0\nset atom 2 omega 0 0 " + num(theta / 1e-5) + "\nrun 1\n");
  auto r = rows(lmp);
  ASSERT_EQ(r.size(), 1u);
  const Section s = section(3, 0.5);
  const double phi = 12 * E * s.I / (s.kappa * G * s.A);
  const double m = (4 + phi) * E * s.I * theta / (1 + phi), mp = 4.0 / 3.0 * st * 0.125;
  EXPECT_NEAR(r[0][MOMENT] / m, 1.0, 1e-4);
  EXPECT_NEAR(r[0][UTIL] / (m / mp), 1.0, 1e-4);
}

TEST_F(BeamLocal, NeverBondsHaveZeroUtilisationAndGroupsSelect)
{
  deck(chain(2, 4, "1e9 0.3 1.0 0.0 never"));
  deck("group left id 1 2 3\ncompute bl2 left seaice/beam/local util\n"
       "run 0\nset atom 4 x 3.01\nrun 0\n");
  auto r = rows(lmp);
  ASSERT_EQ(r.size(), 3u);
  for (auto &row : r) EXPECT_EQ(row[UTIL], 0.0);
  auto c = lmp->modify->compute[lmp->modify->find_compute("bl2")];
  c->compute_local();
  EXPECT_EQ(c->size_local_rows, 2);    // bonds 1-2 and 2-3 only
  EXPECT_EQ(c->size_local_cols, 0);    // one value: a vector
  EXPECT_EQ(c->vector_local[0], 0.0);
}

// ---------------------------------------------------------------- utilisation vs breaking

// a mix of tension (N/A = 0.4 f sigma_t) and bending by a held-ends offset (M c / I =
// 0.6 f sigma_t) that scales with f, set on particle 2 of a one-bond chain
std::string load(int dim, double f)
{
  const double st = 1e6, c = 0.5;
  const Section s = section(dim, c);
  const double phi = 12 * E * s.I / (s.kappa * G * s.A);
  const double strain = 0.4 * f * st / E, v = 0.6 * f * st * (1 + phi) / (6 * E * c);
  return "set atom 2 x " + num(1.0 + strain) + "\nset atom 2 y " + num(v) + "\n";
}

TEST_F(BeamLocal, BondBreaksOnTheStepItsUtilisationFirstReachesOne)
{
  // the load raised level by level: at each level the compute (run 0: no breaking in setup)
  // gives util, and the next step breaks the bond exactly when util >= 1
  for (const char *mode : {"elastic", "plastic"})
    for (int dim : {2, 3}) {
      delete lmp;
      lmp = make_lammps(MPI_COMM_WORLD);
      deck(chain(dim, 2, std::string("1e9 0.3 1.0 0.0 ") + mode + " 1e6 1e12"));
      deck("run 0\n");
      bool broke = false;
      int below = 0;
      double last = 0;
      for (double f = 0.5; f < 4.0 && !broke; f += 0.02) {
        deck(load(dim, f) + "run 0\n");
        auto r = rows(lmp);
        ASSERT_EQ(r.size(), 1u);
        const double util = r[0][UTIL];
        EXPECT_GT(util, last);    // grows with the load
        last = util;
        deck("run 1\n");
        broke = eval("v_nbroken") > 0.5;
        EXPECT_EQ(broke, util >= 1.0) << mode << " dim " << dim << " util " << util;
        if (!broke) below++;
      }
      EXPECT_TRUE(broke) << mode << " dim " << dim;
      EXPECT_GT(below, 2) << mode << " dim " << dim;
      EXPECT_TRUE(rows(lmp).empty());    // a broken bond has no row
    }
}

TEST_F(BeamLocal, UtilisationAndBreakingAgreeAtTheThreshold)
{
  // bisection on the load down to round-off: on every trial the bond breaks iff util >= 1,
  // and the last loads on both sides give util within 1e-12 of 1
  for (const char *mode : {"elastic", "plastic"})
    for (int dim : {2, 3}) {
      double lo = 0.5, hi = 4.0, ulo = 0, uhi = 0;
      for (int it = 0; it < 45; it++) {
        const double f = 0.5 * (lo + hi);
        delete lmp;
        lmp = make_lammps(MPI_COMM_WORLD);
        deck(chain(dim, 2, std::string("1e9 0.3 1.0 0.0 ") + mode + " 1e6 1e12"));
        deck("run 0\n" + load(dim, f) + "run 0\n");
        const double util = rows(lmp).at(0)[UTIL];
        deck("run 1\n");
        const bool broke = eval("v_nbroken") > 0.5;
        ASSERT_EQ(broke, util >= 1.0) << mode << " dim " << dim << " f " << num(f);
        (broke ? hi : lo) = f;
        (broke ? uhi : ulo) = util;
      }
      EXPECT_NEAR(ulo, 1.0, 1e-12) << mode << " dim " << dim;
      EXPECT_NEAR(uhi, 1.0, 1e-12) << mode << " dim " << dim;
    }
}

// ---------------------------------------------------------------- errors

TEST_F(BeamLocal, Errors)
{
  deck(chain(2, 2, "1e9 0.3 1.0 0.0 never"));
  EXPECT_LMP_ERROR("value 'energy'", deck("compute b2 all seaice/beam/local id1 energy"));
  EXPECT_LMP_ERROR("needs at least one value", deck("compute b3 all seaice/beam/local"));
}

TEST_F(BeamLocal, ErrorOtherBondStyle)
{
  deck("units si\natom_style hybrid sphere bond\nregion box block 0 4 0 4 0 4\n"
       "create_box 1 box bond/types 1 extra/bond/per/atom 2\ncreate_atoms 1 single 1 1 1\n"
       "create_atoms 1 single 2 1 1\nmass 1 1.0\nbond_style harmonic\nbond_coeff 1 1.0 1.0\n"
       "pair_style zero 2.0\npair_coeff * *\ncompute bl all seaice/beam/local util\n");
  EXPECT_LMP_ERROR("requires bond_style seaice_beam, not harmonic", deck("run 0"));
}

TEST_F(BeamLocal, ErrorNoBonds)
{
  deck("units si\natom_style sphere\nregion box block 0 4 0 4 0 4\ncreate_box 1 box\n");
  EXPECT_LMP_ERROR("needs an atom style with bonds", deck("compute bl all seaice/beam/local util"));
}

// ---------------------------------------------------------------- MPI: 1 vs 2 ranks

// a bonded bar of 20 x 3 particles, bent and turned (no dynamics), split across 2 ranks in x
std::string bar()
{
  std::string d = "units si\ndimension 2\natom_style hybrid sphere bond\natom_modify map array\n"
                  "comm_modify vel yes cutoff 3.0\nboundary f f p\nneighbor 0.2 bin\n"
                  "region box block -2 22 -10 5 -0.5 0.5\n"
                  "create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 30\n";
  for (int i = 0; i < 20; i++)
    for (int j = 0; j < 3; j++)
      d += "create_atoms 1 single " + num(i + 0.5 * (j % 2)) + " " + num(std::sqrt(0.75) * j) +
           " 0\n";
  d += "set group all diameter 1.0\nset group all density/disc 900\nspecial_bonds lj 0 1 1\n"
       "pair_style floe_coulomb\npair_coeff * * 1e9 0.3 0.5 0.2\n"
       "bond_style seaice_beam\nbond_coeff 1 1e9 0.3 1.0 0.1 elastic 1e8 1e8\n"
       "create_bonds many all all 1 0.99 1.01\ntimestep 1e-5\nrun 0\n"
       "variable dy atom 1e-4*sin(0.3*x)\nvariable dx atom 2e-5*cos(0.7*y+x)\n"
       "displace_atoms all move v_dx v_dy 0\n"
       "variable w atom 0.5*sin(0.5*x)\nset group all omega 0 0 v_w\nrun 1\n"
       "compute bl all seaice/beam/local id1 id2 type l0 length strain axial moment shear "
       "twist util\n";
  return d;
}

TEST(BeamLocalMPI, TwoRanksGiveTheSameRows)
{
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";

  auto lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, "processors 2 1 1\n" + bar());
  auto mine = rows(lmp);
  std::vector<double> flat;
  for (auto &r : mine) flat.insert(flat.end(), r.begin(), r.end());
  int n = flat.size();
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  for (int p = 1; p < nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<double> all(me == 0 ? displs[nprocs - 1] + counts[nprocs - 1] : 0);
  MPI_Gatherv(flat.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0,
              MPI_COMM_WORLD);
  const int n0 = mine.size();
  int nmin = 0;
  MPI_Allreduce(&n0, &nmin, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  delete lmp;
  if (me != 0) return;
  EXPECT_GT(nmin, 0) << "a rank holds no bond: the split is not tested";

  auto ref = make_lammps(MPI_COMM_SELF);
  run_deck(ref, bar());
  auto one = rows(ref);
  delete ref;
  std::vector<std::vector<double>> two;
  for (size_t k = 0; k < all.size(); k += NCOL) two.emplace_back(&all[k], &all[k] + NCOL);
  auto by_ids = [](const std::vector<double> &a, const std::vector<double> &b) {
    return a[ID1] < b[ID1] || (a[ID1] == b[ID1] && a[ID2] < b[ID2]);
  };
  std::sort(one.begin(), one.end(), by_ids);
  std::sort(two.begin(), two.end(), by_ids);
  ASSERT_EQ(one.size(), two.size());
  ASSERT_GT(one.size(), 100u);
  double umax = 0;
  for (size_t r = 0; r < one.size(); r++) {
    umax = std::max(umax, one[r][UTIL]);
    for (int k = 0; k < NCOL; k++)
      EXPECT_NEAR(one[r][k], two[r][k], 1e-12 * std::max(1.0, std::fabs(one[r][k])))
          << "bond " << one[r][ID1] << "-" << one[r][ID2] << " column " << k;
  }
  EXPECT_GT(umax, 1e-6);    // loaded
}

}    // namespace
