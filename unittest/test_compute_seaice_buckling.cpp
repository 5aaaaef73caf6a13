/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: tests of compute seaice/buckling on sinusoidal deflections.
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include "compute.h"
#include "modify.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace SeaiceTest;

namespace {

const double PI = 3.14159265358979323846;

// a flat sheet of n particles (radius 0.25) at x = 0.5, 1.5, ... (one per bin of 1 m) and
// height y0 (2d) or z0 (3d), and compute b over 0..n with the given options
std::string sheet(int dim, int n, const std::string &options = "", double y0 = 0.0)
{
  std::string d = "units si\natom_style sphere\natom_modify map array\n";
  d += (dim == 2)
           ? "dimension 2\nboundary f f p\nregion box block -1 " + num(n + 1) + " -10 10 -0.5 0.5\n"
           : "boundary f f f\nregion box block -1 " + num(n + 1) + " -2 2 -10 10\n";
  d += "create_box 1 box\n";
  for (int i = 0; i < n; i++)
    d += "create_atoms 1 single " + num(i + 0.5) +
         (dim == 2 ? " " + num(y0) + " 0\n" : " 0 " + num(y0) + "\n");
  d += "set group all diameter 0.5\n";
  d += "compute b all seaice/buckling " + std::to_string(n) + " 0 " + num(n) + " " + options + "\n";
  return d;
}

// displace the sheet vertically by A sin(2 pi x / lambda + phase)
std::string wave(int dim, double a, double lambda, double phase = 0.0)
{
  const std::string dv =
      "variable dv atom " + num(a) + "*sin(2*PI*x/" + num(lambda) + "+" + num(phase) + ")\n";
  return dv +
         (dim == 2 ? "displace_atoms all move 0 v_dv 0\n" : "displace_atoms all move 0 0 v_dv\n");
}

struct Result {
  double wavelength, amplitude, rms;
  std::vector<double> lambda, amp;
};
Result buckling(LAMMPS_NS::LAMMPS *lmp, const char *id = "b")
{
  auto c = lmp->modify->compute[lmp->modify->find_compute(id)];
  c->compute_vector();
  c->compute_array();
  Result r{c->vector[0], c->vector[1], c->vector[2], {}, {}};
  for (int k = 0; k < c->size_array_rows; k++) {
    r.lambda.push_back(c->array[k][0]);
    r.amp.push_back(c->array[k][1]);
  }
  return r;
}

class Buckling : public Fixture {};

TEST_F(Buckling, SinusoidGivesItsWavelengthAndAmplitude)
{
  // 100 bins of 1 m, at least 6 wavelengths in the window: wavelength within 1% (the padded
  // grid's resolution), amplitude within 2%; rms within 2% of A / sqrt 2
  const double a = 0.1;
  for (int dim : {2, 3})
    for (double lambda : {5.0, 8.0, 10.0, 12.5, 15.0})
      for (double phase : {0.0, 1.0}) {
        delete lmp;
        lmp = make_lammps(MPI_COMM_WORLD);
        deck(sheet(dim, 100) + wave(dim, a, lambda, phase));
        auto r = buckling(lmp);
        EXPECT_NEAR(r.wavelength / lambda, 1.0, 0.01)
            << "dim " << dim << " lambda " << lambda << " phase " << phase;
        EXPECT_NEAR(r.amplitude / a, 1.0, 0.02)
            << "dim " << dim << " lambda " << lambda << " phase " << phase;
        EXPECT_NEAR(r.rms / (a / std::sqrt(2.0)), 1.0, 0.02);
      }
}

TEST_F(Buckling, WholeNumberOfWavelengthsIsExact)
{
  // a cosine over whole periods is orthogonal to the mean and the trend: the padded FFT's
  // coefficient k = P m is N A / 2 exactly
  deck(sheet(2, 64, "pad 4") + wave(2, 0.05, 8.0, 0.5 * PI));
  auto r = buckling(lmp);
  EXPECT_DOUBLE_EQ(r.wavelength, 8.0);
  EXPECT_NEAR(r.amplitude, 0.05, 1e-12);
  EXPECT_NEAR(r.rms, 0.05 / std::sqrt(2.0), 1e-12);
  // the spectrum: P N / 2 rows, wavelength P N dx / k
  ASSERT_EQ(r.lambda.size(), 128u);
  EXPECT_DOUBLE_EQ(r.lambda[0], 256.0);
  EXPECT_DOUBLE_EQ(r.lambda[127], 2.0);
  EXPECT_NEAR(r.amp[31], 0.05, 1e-12);    // k = 32: 8 m
  EXPECT_NEAR(r.amp[63], 0.0, 1e-12);     // k = 64, another whole number of periods
}

TEST_F(Buckling, DeflectionIsRelativeToTheProfileWhenMade)
{
  // a tilted, raised sheet at creation; the same wave on top of it: the same answer
  const double a = 0.1, lambda = 10.0;
  std::string d = sheet(2, 100, "", 0.0);
  d.insert(d.find("compute b"), "variable tilt atom 0.3+0.01*x+0.2*cos(x)\n"
                                "set group all y v_tilt\n");
  deck(d + wave(2, a, lambda));
  auto r = buckling(lmp);
  EXPECT_NEAR(r.wavelength / lambda, 1.0, 0.01);
  EXPECT_NEAR(r.amplitude / a, 1.0, 0.02);
  // moving the whole sheet up and tilting it changes nothing
  deck("displace_atoms all move 0 0.7 0\nvariable t2 atom 0.05*x\ndisplace_atoms all move 0 v_t2 "
       "0\n");
  auto r2 = buckling(lmp);
  EXPECT_NEAR(r2.amplitude, r.amplitude, 1e-10);
  EXPECT_EQ(r2.wavelength, r.wavelength);
}

TEST_F(Buckling, ZeroDeflectionGivesZeroAmplitude)
{
  deck(sheet(2, 50));
  auto r = buckling(lmp);
  EXPECT_EQ(r.amplitude, 0.0);    // exactly flat: no wavelength either
  EXPECT_EQ(r.wavelength, 0.0);
  EXPECT_EQ(r.rms, 0.0);
  deck("displace_atoms all move 0 0.4 0\n");    // lifted as a whole
  r = buckling(lmp);
  EXPECT_NEAR(r.amplitude, 0.0, 1e-14);
  EXPECT_NEAR(r.rms, 0.0, 1e-14);
}

TEST_F(Buckling, EmptyBinsAreInterpolated)
{
  // particles of every 4th bin removed after the reference: the wave is still found
  deck(sheet(2, 100) + wave(2, 0.1, 12.5) +
       "variable gone atom (floor(x)%4)==1\n"
       "group gone variable gone\ndelete_atoms group gone\n");
  ASSERT_EQ(lmp->atom->natoms, 75);
  auto r = buckling(lmp);
  EXPECT_NEAR(r.wavelength / 12.5, 1.0, 0.01);
  EXPECT_NEAR(r.amplitude / 0.1, 1.0, 0.05);
  EXPECT_GT(r.amplitude / 0.1, 0.9);
}

TEST_F(Buckling, StripsAlongYHaveTheirOwnWaves)
{
  // 3d, y in [-2, 2] in 2 strips: a row of 100 particles at y = -1 bent with wavelength 8 m
  // and amplitude 0.1 m, one at y = +1 with 12.5 m and 0.05 m; the strips' mean and standard
  // deviation of wavelength and amplitude (each strip's within 1% and 2%, as one sheet's)
  std::string d = "units si\natom_style sphere\natom_modify map array\nboundary f p f\n"
                  "region box block -1 101 -2 2 -10 10\ncreate_box 1 box\n";
  for (int i = 0; i < 100; i++)
    for (double y : {-1.0, 1.0})
      d += "create_atoms 1 single " + num(i + 0.5) + " " + num(y) + " 0\n";
  d += "set group all diameter 0.5\ncompute b all seaice/buckling 100 0 100 strips 2\n"
       "variable dv atom (y<0)*0.1*sin(2*PI*x/8)+(y>0)*0.05*sin(2*PI*x/12.5)\n"
       "displace_atoms all move 0 0 v_dv\n";
  deck(d);
  auto c = lmp->modify->compute[lmp->modify->find_compute("b")];
  ASSERT_EQ(c->size_vector, 7);
  c->compute_vector();
  EXPECT_NEAR(c->vector[3] / 10.25, 1.0, 0.01);    // mean wavelength (m)
  EXPECT_NEAR(c->vector[4], 2.25, 0.1);            // its spread over the strips
  EXPECT_NEAR(c->vector[5] / 0.075, 1.0, 0.02);    // mean amplitude (m)
  EXPECT_NEAR(c->vector[6] / 0.025, 1.0, 0.05);
  // the whole window averages both rows: amplitude 0.1 / 2 at 8 m dominates
  EXPECT_NEAR(c->vector[0] / 8.0, 1.0, 0.01);
  EXPECT_NEAR(c->vector[1] / 0.05, 1.0, 0.02);
}

TEST_F(Buckling, Errors)
{
  deck(sheet(2, 10));
  EXPECT_LMP_ERROR("N = 3: needs at least 4 bins", deck("compute c all seaice/buckling 3 0 10"));
  EXPECT_LMP_ERROR("xlo xhi = 5 5: needs xhi > xlo", deck("compute c all seaice/buckling 8 5 5"));
  EXPECT_LMP_ERROR("keyword 'zero': must be pad, vertical or strips",
                   deck("compute c all seaice/buckling 8 0 10 zero 2"));
  EXPECT_LMP_ERROR("pad 0: must be >= 1", deck("compute c all seaice/buckling 8 0 10 pad 0"));
  EXPECT_LMP_ERROR("vertical 'x': must be y or z",
                   deck("compute c all seaice/buckling 8 0 10 vertical x"));
  EXPECT_LMP_ERROR("vertical z: a 2d run is vertical in y",
                   deck("compute c all seaice/buckling 8 0 10 vertical z"));
  EXPECT_LMP_ERROR("pad: needs a value", deck("compute c all seaice/buckling 8 0 10 pad"));
  EXPECT_LMP_ERROR("needs N xlo xhi", deck("compute c all seaice/buckling 8 0"));
  EXPECT_LMP_ERROR("fewer than 2 of the 8 bins", deck("compute c all seaice/buckling 8 50 60"));
  EXPECT_LMP_ERROR("strips: only in 3d", deck("compute c all seaice/buckling 8 0 10 strips 2"));
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(sheet(3, 10));
  EXPECT_LMP_ERROR("strips 0: must be >= 1", deck("compute c all seaice/buckling 8 0 10 strips 0"));
  EXPECT_LMP_ERROR("strips: only in 3d with the vertical z",
                   deck("compute c all seaice/buckling 8 0 10 vertical y strips 2"));
  // the sheet lies at y = 0: with 2 strips of [-2, 2] the first holds no atom
  EXPECT_LMP_ERROR("fewer than 2 of the 8 bins between xlo and xhi hold atoms of group all in "
                   "strip 1",
                   deck("compute c all seaice/buckling 8 0 10 strips 2"));
}

// ---------------------------------------------------------------- MPI: 1 vs 2 ranks

TEST(BucklingMPI, TwoRanksGiveTheSameSpectrum)
{
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  // two particles per bin, a wave plus noise-like detail
  std::string d = "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
                  "boundary f f p\nregion box block 0 80 -10 10 -0.5 0.5\ncreate_box 1 box\n"
                  "lattice sq 0.5\nregion line block 0 80 0 0.1 -0.1 0.1 units box\n"
                  "create_atoms 1 region line\nset group all diameter 0.4\n"
                  "compute b all seaice/buckling 80 0 80 pad 4\n"
                  "variable dv atom 0.2*sin(2*PI*x/9.0)+0.01*sin(13.7*x*x)\n"
                  "displace_atoms all move 0 v_dv 0\n";
  auto lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, "processors 2 1 1\n" + d);
  auto two = buckling(lmp);
  const int nlocal = lmp->atom->nlocal;
  delete lmp;
  if (me != 0) return;
  EXPECT_GT(nlocal, 0);
  EXPECT_LT(nlocal, 160);
  auto ref = make_lammps(MPI_COMM_SELF);
  run_deck(ref, d);
  auto one = buckling(ref);
  delete ref;
  EXPECT_NEAR(one.wavelength / 9.0, 1.0, 0.02);
  EXPECT_EQ(one.wavelength, two.wavelength);
  EXPECT_NEAR(one.amplitude, two.amplitude, 1e-12 * one.amplitude);
  EXPECT_NEAR(one.rms, two.rms, 1e-12 * one.rms);
  ASSERT_EQ(one.amp.size(), two.amp.size());
  for (size_t k = 0; k < one.amp.size(); k++)
    EXPECT_NEAR(one.amp[k], two.amp[k], 1e-12 * one.amplitude) << k;
}

}    // namespace
