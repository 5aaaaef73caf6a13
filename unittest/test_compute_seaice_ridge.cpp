/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: tests of compute seaice/ridge on hand-built scenes.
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

// two bonded chains along x (ids 1-5 at x = 0..4 and ids 6-8 at x = 10..12, y = 0) and a lone
// particle (id 9 at x = 20, y = 2), all of radius 0.5; dim 2 (vertical y) or 3 (vertical z:
// the same scene with y and z swapped)
std::string scene(int dim)
{
  std::string d = "units si\n";
  d += (dim == 2) ? "dimension 2\nboundary f f p\nregion box block -2 24 -10 10 -0.5 0.5\n"
                  : "boundary f f f\nregion box block -2 24 -3 3 -10 10\n";
  d += "atom_style hybrid sphere bond\natom_modify map array\ncomm_modify vel yes cutoff 3.0\n"
       "neighbor 0.2 bin\n"
       "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 8\n";
  auto at = [&](double x, double v) {
    return "create_atoms 1 single " + num(x) +
           (dim == 2 ? " " + num(v) + " 0\n" : " 0 " + num(v) + "\n");
  };
  for (int i = 0; i < 5; i++) d += at(i, 0);
  for (int i = 0; i < 3; i++) d += at(10 + i, 0);
  d += at(20, 2);
  d += "set group all diameter 1.0\n";
  d += (dim == 2) ? "set group all density/disc 900\n" : "set group all density 900\n";
  d += "special_bonds lj 0 1 1\npair_style floe_coulomb\npair_coeff * * 1e9 0.3 0.5 0.1\n"
       "bond_style seaice_beam\nbond_coeff 1 1e9 0.3 1.0 0.0 elastic 1e6 1e12\n"
       "create_bonds many all all 1 0.99 1.01\ntimestep 1e-5\n"
       "variable nbroken equal f_SEAICE_BEAM_STATE\n";
  return d;
}

std::vector<double> ridge(LAMMPS_NS::LAMMPS *lmp, const char *id = "r")
{
  auto c = lmp->modify->compute[lmp->modify->find_compute(id)];
  c->compute_vector();
  return std::vector<double>(c->vector, c->vector + 5);
}

class Ridge : public Fixture {};

TEST_F(Ridge, TwoChainsAndALoneParticleAreThreeBlocks)
{
  for (int dim : {2, 3}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(scene(dim) + "compute r all seaice/ridge\nrun 0\n");
    ASSERT_EQ(lmp->atom->nbonds, 6);
    auto v = ridge(lmp);
    EXPECT_EQ(v[2], 3.0) << "dim " << dim;    // blocks
    EXPECT_EQ(v[3], 5.0);                     // atoms in the largest
    EXPECT_EQ(v[4], 2.0);                     // blocks of 2 atoms or more
  }
}

TEST_F(Ridge, SailAndKeelOfPlacedParticles)
{
  // the lone particle's top is at 2.5; one chain particle moved down to -3 (bottom -3.5)
  for (int dim : {2, 3}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    const char *v = (dim == 2) ? "y" : "z";
    deck(scene(dim) + "set atom 3 " + v + " -3.0\nset atom 7 diameter 1.6\n" +
         "compute r all seaice/ridge\ncompute r1 all seaice/ridge level 1.0 vertical " + v +
         "\ngroup low id 1:8\ncompute r2 low seaice/ridge level -5\n");
    auto r = ridge(lmp);
    EXPECT_DOUBLE_EQ(r[0], 2.5) << "dim " << dim;
    EXPECT_DOUBLE_EQ(r[1], 3.5);
    auto r1 = ridge(lmp, "r1");
    EXPECT_DOUBLE_EQ(r1[0], 1.5);
    EXPECT_DOUBLE_EQ(r1[1], 4.5);
    // below the water line everywhere: no keel below -5, the sail is the highest top, 0.8
    auto r2 = ridge(lmp, "r2");
    EXPECT_DOUBLE_EQ(r2[0], 5.8);
    EXPECT_DOUBLE_EQ(r2[1], 0.0);
    EXPECT_EQ(r2[2], 2.0);    // the lone particle is not in the group
  }
}

TEST_F(Ridge, StripsAlongTheRidgeLine)
{
  // 3d, y in [-3, 3] in 3 strips of 2 m: atom 6 moved to y = -2, z = -1 (strip 0: no top
  // above sea level, bottom 1.5 below), the chains' others at y = 0 (strip 1: 0.5 and 0.5), the
  // lone particle at y = 2.5, z = 2 (strip 2: top 2.5, no bottom below)
  deck(scene(3) + "set atom 6 y -2.0\nset atom 6 z -1.0\nset atom 9 y 2.5\n"
                  "compute r all seaice/ridge strips 3\n");
  auto c = lmp->modify->compute[lmp->modify->find_compute("r")];
  ASSERT_EQ(c->size_vector, 9);
  ASSERT_EQ(c->size_array_rows, 3);
  c->compute_array();
  const double ys[3] = {-2, 0, 2}, sail[3] = {0, 0.5, 2.5}, keel[3] = {1.5, 0.5, 0};
  for (int k = 0; k < 3; k++) {
    EXPECT_DOUBLE_EQ(c->array[k][0], ys[k]) << k;
    EXPECT_DOUBLE_EQ(c->array[k][1], sail[k]) << k;
    EXPECT_DOUBLE_EQ(c->array[k][2], keel[k]) << k;
  }
  c->compute_vector();
  EXPECT_DOUBLE_EQ(c->vector[0], 2.5);    // the whole: highest top, deepest bottom
  EXPECT_DOUBLE_EQ(c->vector[1], 1.5);
  EXPECT_EQ(c->vector[2], 3.0);             // the blocks as without strips
  EXPECT_NEAR(c->vector[5], 1.0, 1e-15);    // mean and standard deviation over the strips
  EXPECT_NEAR(c->vector[6], std::sqrt((1.0 + 0.25 + 2.25) / 3), 1e-15);
  EXPECT_NEAR(c->vector[7], 2.0 / 3, 1e-15);
  EXPECT_NEAR(c->vector[8], std::sqrt((25.0 + 1.0 + 16.0) / 36 / 3), 1e-15);
  // a particle on the box's upper face belongs to the last strip
  deck("set atom 9 y 3.0\ncompute r1 all seaice/ridge strips 3\n");
  auto c1 = lmp->modify->compute[lmp->modify->find_compute("r1")];
  c1->compute_array();
  EXPECT_DOUBLE_EQ(c1->array[2][1], 2.5);
}

TEST_F(Ridge, BreakingABondSplitsABlock)
{
  // the last bond of the first chain stretched past sigma_t breaks: 4 blocks, the largest 4
  deck(scene(2) + "compute r all seaice/ridge\nrun 0\nset atom 5 x 4.01\nrun 1\n");
  EXPECT_EQ(eval("v_nbroken"), 1.0);
  auto v = ridge(lmp);
  EXPECT_EQ(v[2], 4.0);
  EXPECT_EQ(v[3], 4.0);
  EXPECT_EQ(v[4], 2.0);
  // bonds turned off by delete_bonds (type < 0) and removed ones are not intact either
  deck("group b id 6 7\ndelete_bonds b bond 1\n");
  v = ridge(lmp);
  EXPECT_EQ(v[2], 5.0);
  EXPECT_EQ(v[3], 4.0);
  EXPECT_EQ(v[4], 2.0);    // 1-4 and 7-8
  deck("group a id 1 2\ndelete_bonds a bond 1 remove\n");
  v = ridge(lmp);
  EXPECT_EQ(v[2], 6.0);
  EXPECT_EQ(v[3], 3.0);
  EXPECT_EQ(v[4], 2.0);    // 2-4 and 7-8
}

TEST_F(Ridge, OnlyBondsInsideTheGroupJoin)
{
  deck(scene(2) + "group cut id 1 2 4 5 6 7 8 9\ncompute r cut seaice/ridge\n");
  auto v = ridge(lmp);
  EXPECT_EQ(v[2], 4.0);    // 1-2, 4-5, 6-7-8, 9
  EXPECT_EQ(v[3], 3.0);
  EXPECT_EQ(v[4], 3.0);
}

TEST_F(Ridge, SparseTagsAreCompressed)
{
  // 300 more particles; the group holds the chains and tag 309 only: its tags span far more
  // than its size (binary search instead of the table)
  deck(scene(2) +
       "region far block -1 23 -9 -8 -0.1 0.1\ncreate_atoms 1 random 300 4 far\n"
       "set group all diameter 1.0\ngroup sparse id 1:8 309\ncompute r sparse seaice/ridge\n");
  ASSERT_EQ(lmp->atom->natoms, 309);
  auto v = ridge(lmp);
  EXPECT_EQ(v[2], 3.0);
  EXPECT_EQ(v[3], 5.0);
  EXPECT_EQ(v[4], 2.0);
}

TEST_F(Ridge, NoBondsEveryParticleIsABlock)
{
  deck("units si\ndimension 2\natom_style sphere\nboundary f f p\n"
       "region box block 0 10 -5 5 -0.5 0.5\ncreate_box 1 box\n"
       "create_atoms 1 single 1 0 0\ncreate_atoms 1 single 2 0 0\ncreate_atoms 1 single 3 1 0\n"
       "set group all diameter 1.0\ncompute r all seaice/ridge\n");
  auto v = ridge(lmp);
  EXPECT_DOUBLE_EQ(v[0], 1.5);
  EXPECT_DOUBLE_EQ(v[1], 0.5);
  EXPECT_EQ(v[2], 3.0);
  EXPECT_EQ(v[3], 1.0);
  EXPECT_EQ(v[4], 0.0);
}

TEST_F(Ridge, Errors)
{
  deck(scene(2));
  EXPECT_LMP_ERROR("keyword 'height'", deck("compute r all seaice/ridge height 1"));
  EXPECT_LMP_ERROR("level: needs a value", deck("compute r all seaice/ridge level"));
  EXPECT_LMP_ERROR("vertical 'x': must be y or z", deck("compute r all seaice/ridge vertical x"));
  EXPECT_LMP_ERROR("vertical z: a 2d run is vertical in y",
                   deck("compute r all seaice/ridge vertical z"));
  EXPECT_LMP_ERROR("Expected floating point", deck("compute r all seaice/ridge level sea"));
  EXPECT_LMP_ERROR("strips: only in 3d", deck("compute r all seaice/ridge strips 4"));
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(scene(3));
  EXPECT_LMP_ERROR("strips 0: must be >= 1", deck("compute r all seaice/ridge strips 0"));
  EXPECT_LMP_ERROR("strips: only in 3d with the vertical z",
                   deck("compute r all seaice/ridge strips 2 vertical y"));
}

TEST_F(Ridge, ErrorWithoutRadius)
{
  deck("units si\natom_style atomic\nregion box block 0 4 0 4 0 4\ncreate_box 1 box\n");
  EXPECT_LMP_ERROR("requires an atom style with a radius", deck("compute r all seaice/ridge"));
}

TEST_F(Ridge, ErrorWithMoleculeTemplates)
{
  FILE *fp = fopen("ridge_test.mol", "w");
  ASSERT_NE(fp, nullptr);
  fputs("# two atoms\n\n2 atoms\n\nCoords\n\n1 0 0 0\n2 1 0 0\n\nTypes\n\n1 1\n2 1\n", fp);
  fclose(fp);
  deck("units si\nmolecule m ridge_test.mol\natom_style template m\n"
       "region box block 0 4 0 4 0 4\ncreate_box 1 box\n");
  remove("ridge_test.mol");
  EXPECT_LMP_ERROR("does not support molecule templates", deck("compute r all seaice/ridge"));
}

// ---------------------------------------------------------------- MPI: 1 vs 2 ranks

TEST(RidgeMPI, TwoRanksGiveTheSameBlocks)
{
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  // a bar of 30 x 3 bonded particles across both ranks, cut into pieces by removing the bonds
  // of a few columns, with some particles raised and lowered
  std::string d = "units si\ndimension 2\natom_style hybrid sphere bond\natom_modify map array\n"
                  "comm_modify vel yes cutoff 3.0\nboundary f f p\nneighbor 0.2 bin\n"
                  "region box block -2 32 -10 10 -0.5 0.5\n"
                  "create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 30\n";
  for (int i = 0; i < 30; i++)
    for (int j = 0; j < 3; j++)
      d += "create_atoms 1 single " + num(i + 0.5 * (j % 2)) + " " + num(std::sqrt(0.75) * j) +
           " 0\n";
  d += "set group all diameter 1.0\nset group all density/disc 900\nspecial_bonds lj 0 1 1\n"
       "pair_style floe_coulomb\npair_coeff * * 1e9 0.3 0.5 0.2\n"
       "bond_style seaice_beam\nbond_coeff 1 1e9 0.3 1.0 0.1 elastic 4e5 4e5\n"
       "create_bonds many all all 1 0.99 1.01\n"
       "region c1 block 6.8 7.8 INF INF INF INF\nregion c2 block 14.8 15.9 INF INF INF INF\n"
       "region c3 block 21.8 22.9 INF INF INF INF\nregion cuts union 3 c1 c2 c3\n"
       "group cuts region cuts\ndelete_atoms group cuts bond yes\n"
       "set atom 40 y 3.1\nset atom 77 y -2.3\n"
       "group some id 1:80\ncompute r some seaice/ridge level 0.2\n";
  auto lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, "processors 2 1 1\n" + d + "run 0\n");
  auto two = ridge(lmp);
  delete lmp;
  if (me != 0) return;
  auto ref = make_lammps(MPI_COMM_SELF);
  run_deck(ref, d + "run 0\n");
  auto one = ridge(ref);
  delete ref;
  EXPECT_EQ(one[2], 4.0);
  EXPECT_EQ(one[4], 4.0);
  for (int k = 0; k < 5; k++) EXPECT_EQ(one[k], two[k]) << k;
}

}    // namespace
