/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: tests of bond_style seaice_beam against beam theory.
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include "bond.h"
#include "fix.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "seaice_contact.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

using namespace SeaiceTest;

namespace {

const double PI = 3.14159265358979323846;
const double E = 1e9, NU = 0.3, G = E / (2 * (1 + NU));

class Beam : public Fixture {
 protected:
  std::vector<double> f, t;
  void forces()
  {
    f = gather("f", 3);
    t = gather("torque", 3);
  }
};

// ---------------------------------------------------------------- stiffness of one bond

TEST_F(Beam, AxialStiffnessIsEAOverL)
{
  for (int dim : {2, 3}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(beam_chain(dim, 2, "1e9 0.3 1.0 0.0 never"));
    deck("run 0\nset atom 2 x 1.001\nrun 0\n");
    forces();
    const Section s = section(dim, 0.5);
    EXPECT_NEAR(f[3] / (E * s.A / 1.0 * 0.001), -1.0, 1e-12) << "dim " << dim;
    EXPECT_NEAR(f[0], -f[3], 1e-9);
    EXPECT_NEAR(eval("ebond") / (0.5 * E * s.A * 1e-6), 1.0, 1e-9);
  }
}

TEST_F(Beam, TransverseOffsetGivesTimoshenkoShearAndMoments)
{
  // ends held (no rotation), relative offset v: V = 12 EI v / (L^3 (1+phi)),
  // M = 6 EI v / (L^2 (1+phi)) at both ends
  for (int dim : {2, 3}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(beam_chain(dim, 2, "1e9 0.3 1.0 0.0 never"));
    const double v = 1e-6;
    deck("run 0\nset atom 2 y " + num(v) + "\nrun 0\n");
    forces();
    const Section s = section(dim, 0.5);
    const double phi = 12 * E * s.I / (s.kappa * G * s.A);
    const double shear = 12 * E * s.I * v / (1 + phi), moment = 6 * E * s.I * v / (1 + phi);
    EXPECT_NEAR(f[4] / -shear, 1.0, 1e-5) << "dim " << dim;
    EXPECT_NEAR(t[2] / moment, 1.0, 1e-5);
    EXPECT_NEAR(t[5] / moment, 1.0, 1e-5);
  }
}

TEST_F(Beam, EndRotationGivesTheBeamElementMoments)
{
  // particle 2 turned by theta about z: M_2 = (4+phi) EI theta / (L(1+phi)),
  // M_1 = (2-phi) EI theta / (L(1+phi)), V = 6 EI theta / (L^2 (1+phi))
  for (int dim : {2, 3}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(beam_chain(dim, 2, "1e9 0.3 1.0 0.0 never"));
    const double theta = 1e-6;
    deck("run 0\nset atom 2 omega 0 0 " + num(theta / 1e-5) + "\nrun 1\n");
    forces();
    const Section s = section(dim, 0.5);
    const double phi = 12 * E * s.I / (s.kappa * G * s.A), k = E * s.I / (1 + phi) * theta;
    EXPECT_NEAR(t[5] / (-(4 + phi) * k), 1.0, 1e-5) << "dim " << dim;
    EXPECT_NEAR(t[2] / (-(2 - phi) * k), 1.0, 1e-5);
    EXPECT_NEAR(std::fabs(f[4]) / (6 * k), 1.0, 1e-5);
  }
}

TEST_F(Beam, TwistIsGJOverL)
{
  deck(beam_chain(3, 2, "1e9 0.3 1.0 0.0 never"));
  const double theta = 1e-6;
  deck("run 0\nset atom 2 omega " + num(theta / 1e-5) + " 0 0\nrun 1\n");
  forces();
  const Section s = section(3, 0.5);
  EXPECT_NEAR(t[3] / (-G * s.J * theta), 1.0, 1e-5);
  EXPECT_NEAR(t[0] / (G * s.J * theta), 1.0, 1e-5);
  EXPECT_NEAR(f[3], 0.0, 1e-9);
}

// ---------------------------------------------------------------- cantilever

double cantilever_tip(LAMMPS_NS::LAMMPS *lmp, int dim, int n, double load)
{
  run_deck(lmp, beam_chain(dim, n, "1e9 0.3 1.0 0.3 never"));
  run_deck(lmp, "group clamp id 1\ngroup free subtract all clamp\ngroup tip id " +
                    std::to_string(n) +
                    "\n"
                    "fix nve free nve/sphere" +
                    std::string(dim == 2 ? " disc" : "") +
                    "\n"
                    "fix visc free viscous 3000\nfix load tip addforce 0 " +
                    num(-load) + " 0\n" + (dim == 2 ? "fix 2d all enforce2d\n" : "") +
                    "timestep 5e-5\nrun 200000\n");
  return eval(lmp, "y[" + std::to_string(n) + "]");
}

TEST_F(Beam, CantileverTipDeflection2D)
{
  // slender: L = 20, h = 1: Euler-Bernoulli within 2%, Timoshenko to round-off
  const double p = 100, l = 20;
  const Section s = section(2, 0.5);
  const double eb = p * l * l * l / (3 * E * s.I), timo = eb + p * l / (s.kappa * G * s.A);
  const double tip = -cantilever_tip(lmp, 2, 21, p);
  EXPECT_NEAR(tip / eb, 1.0, 0.02);
  EXPECT_NEAR(tip / timo, 1.0, 1e-6);
}

TEST_F(Beam, CantileverTipDeflection3D)
{
  const double p = 100, l = 20;
  const Section s = section(3, 0.5);
  const double eb = p * l * l * l / (3 * E * s.I), timo = eb + p * l / (s.kappa * G * s.A);
  const double tip = -cantilever_tip(lmp, 3, 21, p);
  EXPECT_NEAR(tip / eb, 1.0, 0.02);
  EXPECT_NEAR(tip / timo, 1.0, 1e-6);
}

TEST_F(Beam, ShortCantileverNeedsTimoshenko)
{
  // L = 3, h = 1: shear adds ~10%: Euler-Bernoulli is off, Timoshenko is not
  const double p = 1000, l = 3;
  const Section s = section(2, 0.5);
  const double eb = p * l * l * l / (3 * E * s.I), timo = eb + p * l / (s.kappa * G * s.A);
  const double tip = -cantilever_tip(lmp, 2, 4, p);
  EXPECT_GT(std::fabs(tip / eb - 1.0), 0.05);
  EXPECT_NEAR(tip / timo, 1.0, 1e-6);
}

// ---------------------------------------------------------------- breaking

// one bond: reference at run 0, then one step with particle 2 moved to (x, y) and turned by
// theta (about z); returns whether the bond broke
bool breaks_under(LAMMPS_NS::LAMMPS *lmp, int dim, const std::string &coeff, double x, double y,
                  double theta, double twist = 0.0)
{
  run_deck(lmp, beam_chain(dim, 2, coeff));
  run_deck(lmp, "run 0\nset atom 2 x " + num(x) + "\nset atom 2 y " + num(y) + "\n" +
                    "set atom 2 omega " + num(twist / 1e-5) + " 0 " + num(theta / 1e-5) +
                    "\nrun 1\n");
  return eval(lmp, "v_nbroken") > 0.5;
}

TEST_F(Beam, BreaksInTensionAtSigmaT)
{
  // N/A = sigma_t: strain sigma_t / E
  const double st = 1e6;
  for (int dim : {2, 3})
    for (double factor : {0.999, 1.001}) {
      delete lmp;
      lmp = make_lammps(MPI_COMM_WORLD);
      const bool broke =
          breaks_under(lmp, dim, "1e9 0.3 1.0 0.0 elastic 1e6 1e12", 1.0 + factor * st / E, 0, 0);
      EXPECT_EQ(broke, factor > 1.0) << "dim " << dim << " factor " << factor;
    }
}

TEST_F(Beam, BreaksInBendingAtTheFirstFibre)
{
  // end rotation theta: M = (4+phi) EI theta / (L(1+phi)), sigma = M c / I
  const double st = 1e6;
  for (int dim : {2, 3}) {
    const Section s = section(dim, 0.5);
    const double phi = 12 * E * s.I / (s.kappa * G * s.A);
    const double theta1 = st * s.I / 0.5 / ((4 + phi) * E * s.I / (1 + phi));
    for (double factor : {0.99, 1.01}) {
      delete lmp;
      lmp = make_lammps(MPI_COMM_WORLD);
      EXPECT_EQ(breaks_under(lmp, dim, "1e9 0.3 1.0 0.0 elastic 1e6 1e12", 1.0, 0, factor * theta1),
                factor > 1.0)
          << "dim " << dim << " factor " << factor;
    }
  }
}

TEST_F(Beam, BreaksInShearAtTauC)
{
  // offset v: V = 12 EI v / (L^3(1+phi)); bending strength set out of reach
  const double tc = 1e5;
  for (int dim : {2, 3}) {
    const Section s = section(dim, 0.5);
    const double phi = 12 * E * s.I / (s.kappa * G * s.A);
    const double v1 = tc * s.A * (1 + phi) / (12 * E * s.I);
    for (double factor : {0.99, 1.01}) {
      delete lmp;
      lmp = make_lammps(MPI_COMM_WORLD);
      EXPECT_EQ(breaks_under(lmp, dim, "1e9 0.3 1.0 0.0 elastic 1e12 1e5", 1.0, factor * v1, 0),
                factor > 1.0)
          << "dim " << dim << " factor " << factor;
    }
  }
}

TEST_F(Beam, PlasticInteractionOfTensionAndBending)
{
  // N = N_p / 2 and the moment that completes the interaction: rectangle M/Mp = 1 - n^2,
  // circle M/Mp = cos^3 phi with n = (2/pi)(phi + sin phi cos phi)
  const double st = 1e6, r = 0.5;
  for (int dim : {2, 3}) {
    const Section s = section(dim, r);
    const double phi_t = 12 * E * s.I / (s.kappa * G * s.A);
    const double n = 0.5, mp = (dim == 2) ? st * r * r : 4.0 / 3.0 * st * r * r * r;
    double mcrit;
    if (dim == 2) {
      mcrit = (1 - n * n) * mp;
    } else {
      double lo = 0, hi = PI / 2;
      for (int it = 0; it < 100; it++) {
        const double mid = 0.5 * (lo + hi);
        ((2 / PI) * (mid + std::sin(mid) * std::cos(mid)) < n ? lo : hi) = mid;
      }
      mcrit = std::pow(std::cos(lo), 3) * mp;
    }
    const double strain = n * st / E;    // N = E A strain = n sigma_t A
    const double theta1 = mcrit / ((4 + phi_t) * E * s.I / (1 + phi_t));
    for (double factor : {0.99, 1.01}) {
      delete lmp;
      lmp = make_lammps(MPI_COMM_WORLD);
      EXPECT_EQ(breaks_under(lmp, dim, "1e9 0.3 1.0 0.0 plastic 1e6 1e12", 1.0 + strain, 0,
                             factor * theta1),
                factor > 1.0)
          << "dim " << dim << " factor " << factor;
    }
  }
}

TEST_F(Beam, CompressiveStrengthAndNever)
{
  const double sc = 2e6;
  for (double factor : {0.999, 1.001}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    EXPECT_EQ(
        breaks_under(lmp, 2, "1e9 0.3 1.0 0.0 elastic 1e6 1e12 2e6", 1.0 - factor * sc / E, 0, 0),
        factor > 1.0);
  }
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  EXPECT_FALSE(breaks_under(lmp, 2, "1e9 0.3 1.0 0.0 never", 1.1, 0.1, 0.1));
}

// ---------------------------------------------------------------- consistency

TEST_F(Beam, RigidRotationLeavesAClusterUnstressed)
{
  for (int dim : {2, 3}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    // a triangle (2d) or a tetrahedron (3d) of bonded particles, turned by 90 degrees in one
    // step: positions by displace_atoms, orientations by omega dt
    std::string d = beam_chain(dim, 2, "1e9 0.3 1.0 0.0 never");
    d += "create_atoms 1 single 0.5 " + num(std::sqrt(0.75)) + " 0\n";
    if (dim == 3)
      d += "create_atoms 1 single 0.5 " + num(std::sqrt(0.75) / 3) + " " +
           num(std::sqrt(2.0 / 3.0)) + "\n";
    d += "set group all diameter 1.0\nset group all density 900\n"
         "create_bonds many all all 1 0.99 1.01\nrun 0\n";
    deck(d);
    ASSERT_EQ(lmp->atom->nbonds, dim == 2 ? 3 : 6);
    const double w = 0.5 * PI / 1e-5;
    if (dim == 2)
      deck("displace_atoms all rotate 0.5 0.3 0 0 0 1 90\nset group all omega 0 0 " + num(w) +
           "\nrun 1\n");
    else
      deck("displace_atoms all rotate 0.5 0.3 0.2 0 1 0 90\nset group all omega 0 " + num(w) +
           " 0\nrun 1\n");
    forces();
    for (size_t k = 0; k < f.size(); k++) {
      EXPECT_NEAR(f[k], 0.0, 1e-6) << "dim " << dim << " f " << k;    // vs ~1e9 per metre
      EXPECT_NEAR(t[k], 0.0, 1e-6) << "dim " << dim << " torque " << k;
    }
    EXPECT_NEAR(eval("ebond"), 0.0, 1e-12);
  }
}

TEST_F(Beam, ForceIsMinusTheGradientOfTheEnergy)
{
  for (int dim : {2, 3}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(beam_chain(dim, 3, "1e9 0.3 1.0 0.0 never"));
    deck("run 0\nset atom 1 omega 0.1 0.2 3.0\nset atom 2 omega -0.4 0.3 -2.0\n"
         "set atom 3 omega 0.2 -0.1 1.0\nrun 1\nset group all omega 0 0 0\n"
         "set atom 2 x 1.002\nset atom 2 y 0.003\nset atom 3 y -0.002\n");
    if (dim == 3) deck("set atom 2 z 0.001\n");
    deck("run 0\n");
    forces();
    const double h = 1e-7;
    for (int atom = 1; atom <= 3; atom++)
      for (int k = 0; k < dim; k++) {
        const char *c[3] = {"x", "y", "z"};
        const std::string id = std::to_string(atom);
        const double x0 = eval(std::string(c[k]) + "[" + id + "]");
        deck("set atom " + id + " " + c[k] + " " + num(x0 + h) + "\nrun 0\n");
        const double up = eval("ebond");
        deck("set atom " + id + " " + c[k] + " " + num(x0 - h) + "\nrun 0\n");
        const double down = eval("ebond");
        deck("set atom " + id + " " + c[k] + " " + num(x0) + "\n");
        const double numeric = -(up - down) / (2 * h), analytic = f[3 * (atom - 1) + k];
        EXPECT_NEAR(analytic, numeric, 1e-5 * std::max(1.0, std::fabs(analytic)) + 1e-2)
            << "dim " << dim << " atom " << atom << " " << c[k];
      }
  }
}

TEST_F(Beam, NewtonAndAngularMomentum)
{
  // the elastic forces and torques conserve linear and angular momentum exactly (the dampers
  // conserve linear momentum, and angular momentum to second order in the deformation)
  for (int dim : {2, 3}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(beam_chain(dim, 4, "1e9 0.3 1.0 0.0 never"));
    deck("run 0\nset atom 2 omega 0.1 0.2 30.0\nset atom 3 vy 0.3\nset atom 4 omega 5 -2 1\n"
         "set atom 2 y 0.01\nset atom 4 z 0.005\nrun 1\n");
    forces();
    auto x = gather("x", 3);
    double fs[3] = {0, 0, 0}, ls[3] = {0, 0, 0}, scale = 0;
    for (int i = 0; i < 4; i++) {
      const double *xi = &x[3 * i], *fi = &f[3 * i];
      for (int k = 0; k < 3; k++) {
        fs[k] += fi[k];
        scale = std::max(scale, std::fabs(fi[k]));
      }
      ls[0] += t[3 * i] + xi[1] * fi[2] - xi[2] * fi[1];
      ls[1] += t[3 * i + 1] + xi[2] * fi[0] - xi[0] * fi[2];
      ls[2] += t[3 * i + 2] + xi[0] * fi[1] - xi[1] * fi[0];
    }
    for (int k = 0; k < 3; k++) {
      EXPECT_NEAR(fs[k], 0.0, 1e-12 * scale) << "dim " << dim;
      EXPECT_NEAR(ls[k], 0.0, 1e-10 * scale) << "dim " << dim;
    }
  }
}

TEST_F(Beam, SingleEqualsCompute)
{
  deck(beam_chain(2, 3, "1e9 0.3 1.0 0.0 never"));
  deck("run 0\nset atom 2 x 1.001\nset atom 3 y 0.002\nrun 0\n");
  auto bond = lmp->force->bond;
  double fforce, esum = 0;
  const int i1 = lmp->atom->map(1), i2 = lmp->atom->map(2), i3 = lmp->atom->map(3);
  esum += bond->single(1, 0.0, i1, i2, fforce);
  const Section s = section(2, 0.5);
  EXPECT_NEAR(fforce * -1.001, E * s.A * 0.001, 1e-3);    // stretched: pulls 1 towards 2
  esum += bond->single(1, 0.0, i3, i2, fforce);
  EXPECT_NEAR(esum, eval("ebond"), 1e-12 * esum);
}

TEST_F(Beam, UndampedVibrationConservesEnergy)
{
  // a free-free beam of 8 particles set vibrating: KE (translation + rotation) + bond energy
  deck(beam_chain(2, 8, "1e9 0.3 1.0 0.0 never"));
  deck("variable vy atom 0.01*sin(0.9*id)\nvelocity all set 0 v_vy 0\n"
       "fix nve all nve/sphere disc\nfix 2d all enforce2d\n"
       "compute ke all ke\ncompute p all property/atom radius omegaz\n"
       "variable er atom 0.25*mass*c_p[1]^2*c_p[2]^2\ncompute er all reduce sum v_er\n"
       "variable e equal c_ke+c_er+ebond\nthermo_style custom step ebond v_e\n"
       "timestep 2e-5\nrun 0\n");
  const double e0 = eval("v_e");
  double emax = 0, bmax = 0;
  for (int k = 0; k < 20; k++) {
    deck("run 500\n");
    emax = std::max(emax, std::fabs(eval("v_e") - e0));
    bmax = std::max(bmax, eval("ebond"));
  }
  EXPECT_GT(bmax, 0.1 * e0);    // it really vibrated
  EXPECT_LT(emax, 1e-4 * e0) << "energy drift " << emax << " of " << e0;
}

// ---------------------------------------------------------------- hand-over to the contact

TEST_F(Beam, BrokenBondHandsOverToTheContact)
{
  // two particles pressed together (overlap 0.01): the bond alone pushes back; it breaks in
  // compression (sigma_c) and on the next step floe_coulomb's contact acts
  for (const char *special : {"0 1 1", "1 1 1"}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(beam_chain(2, 2, "1e9 0.3 1.0 0.0 elastic 1e9 1e12 1e6", special));
    const Section s = section(2, 0.5);
    deck("run 0\nset atom 2 x 0.999\nrun 0\n");
    EXPECT_NEAR(eval("fx[2]") / (E * s.A * 0.001), 1.0, 1e-9);    // bond only: compression
    deck("set atom 2 x 0.99\nrun 1\n");                           // sigma = 1e7 > sigma_c
    EXPECT_EQ(eval("v_nbroken"), 1.0);
    EXPECT_EQ(lmp->atom->nbonds, 0);
    deck("run 1\n");
    EXPECT_NEAR(eval("fx[2]"), 1e9 * 0.01, 1e-3) << "special " << special;    // the contact
  }
}

TEST_F(Beam, BrokenBondHandsOverWithoutANeighborListBuild)
{
  // special_bonds coul 1 for 1-2 pairs (BPM's setting) keeps bonded pairs in the neighbor
  // lists: the pair broken on step 1 is a contact on step 2 without a neighbor list build
  // (pair styles that skip bonded pairs by their weight, like LAMMPS's granular styles since
  // 2022, see the pair with its weight cleared)
  std::vector<std::string> pairs = {""};
#if SEAICE_LAMMPS_MODERN
  pairs.push_back("pair_style gran/hooke/history 1e9 NULL 0 NULL 0 0\npair_coeff * *\n");
#endif
  for (const auto &pair : pairs) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(beam_chain(2, 2, "1e9 0.3 1.0 0.0 elastic 1e9 1e12 1e6", "0 1 1 coul 1 1 1") + pair);
    deck("run 0\nset atom 2 x 0.99\nrun 2\n");
    EXPECT_EQ(eval("v_nbroken"), 1.0) << pair;
    EXPECT_EQ(lmp->neighbor->ncalls, 0) << pair;    // no build after the run's setup
    EXPECT_NEAR(eval("fx[2]"), 1e9 * 0.01, 1e-3) << pair;
  }
}

// ---------------------------------------------------------------- bonds made during a run

TEST_F(Beam, BondsMadeDuringARunTakeTheirStateThen)
{
  // fix bond/create joins two touching particles: the new bond is unstressed when made,
  // though they overlap, and resists from then on
  deck(beam_chain(2, 2, "1e9 0.3 1.0 0.0 never"));
  deck("delete_bonds all bond 1 remove special\nset atom 2 x 0.98\nrun 0\n");
  EXPECT_EQ(lmp->atom->nbonds, 0);
  EXPECT_NEAR(eval("fx[2]"), 1e9 * 0.02, 1e-3);    // the contact pushes
  deck("fix join all bond/create 1 1 1 1.0 1 prob 1.0 1234\nrun 1\nunfix join\nrun 0\n");
  EXPECT_EQ(lmp->atom->nbonds, 1);
  EXPECT_NEAR(eval("fx[2]"), 0.0, 1e-6);    // the bond alone, at its reference
  const Section s = section(2, 0.5);
  deck("set atom 2 x 0.981\nrun 0\n");
  EXPECT_NEAR(eval("fx[2]") / (-E * s.A * 0.001 / 0.98), 1.0, 1e-6);
}

// ---------------------------------------------------------------- bonds and the cutoff

// four particles in a row, bonds 1-2, 3-4 (length 1) and 2-3 (length 3, across the middle of
// the box, where 2 ranks meet); communication cutoff 3.1
std::string long_bond(const std::string &coeff)
{
  return "units si\ndimension 2\natom_style hybrid sphere bond\natom_modify map array\n"
         "comm_modify vel yes cutoff 3.1\nneighbor 0.2 bin\nboundary f f p\n"
         "region box block -10 10 -3 3 -0.5 0.5\n"
         "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 8\n"
         "create_atoms 1 single -2.5 0 0\ncreate_atoms 1 single -1.5 0 0\n"
         "create_atoms 1 single 1.5 0 0\ncreate_atoms 1 single 2.5 0 0\n"
         "set group all diameter 1.0\nset group all density/disc 900\n"
         "special_bonds lj 0 1 1\npair_style floe_coulomb\npair_coeff * * 1e9 0.3 0.5 0.1\n"
         "bond_style seaice_beam\nbond_coeff 1 " +
         coeff +
         "\ncreate_bonds single/bond 1 1 2\ncreate_bonds single/bond 1 3 4\n"
         "create_bonds single/bond 1 2 3\ntimestep 1e-3\n";
}

// the warnings come from the bonds, whatever the number of ranks: at setup from the longest
// bond at its breaking stretch (on 2 ranks the far partner was not looked up: no warning), and
// during a run when a 'never' bond has been stretched beyond the cutoff
class LongBond : public Beam {
 protected:
  void check()
  {
    const std::string setup = screen_of(long_bond("1e9 0.3 1.0 0.0 elastic 1e8 1e12") + "run 0\n");
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    const std::string run = screen_of(long_bond("1e5 0.3 1.0 0.0 never") +
                                      "group right id 3 4\nfix m right move linear 1 0 0\n"
                                      "run 300\n");
    int me;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    if (me != 0) return;    // the screen is rank 0's
    EXPECT_THAT(setup, ::testing::HasSubstr("communication cutoff 3.100000 is shorter than the "
                                            "longest bond at its breaking stretch, 3.300000"));
    EXPECT_THAT(run, ::testing::Not(::testing::HasSubstr("breaking stretch")));
    EXPECT_THAT(run, ::testing::HasSubstr("a bond is 3.2"));
    EXPECT_THAT(run, ::testing::HasSubstr("longer than the communication cutoff 3.100000"));
    EXPECT_EQ(run.find("a bond is"), run.rfind("a bond is"));    // once
  }
};

TEST_F(LongBond, WarningsFromTheBonds)
{
  check();
}

TEST_F(LongBond, MPIWarningsFromTheBondsOnTwoRanks)
{
  check();
}

// ---------------------------------------------------------------- the simd setting

// the loop that a simd setting runs here, as the log names it
std::string kernels_of(const std::string &simd)
{
  return SeaiceTest::kernels_of("Bond seaice_beam", simd);
}

// a deck with every bond_style seaice_beam line given the simd keyword
std::string with_simd(const std::string &text, const std::string &simd)
{
  return SeaiceTest::with_simd(text, "bond_style seaice_beam", simd);
}

// a block of bonded particles 1 m apart (10 x 6 disks, 2d; 6 x 5 x 4 spheres, 3d: 104 and 286
// bonds, so that the 3d loop has bonds left over after its groups of lanes), shaken by
// velocities from their IDs: the bonds stretch, shear, bend, twist and, with strengths, break
std::string shaken_block(int dim, const std::string &coeff)
{
  const int nx = (dim == 2) ? 10 : 6, ny = (dim == 2) ? 6 : 5, nz = (dim == 2) ? 1 : 4;
  std::string d = "units si\n";
  d += (dim == 2) ? "dimension 2\nboundary f f p\n" : "";
  d += "atom_style hybrid sphere bond\natom_modify map array\ncomm_modify vel yes cutoff 3.0\n"
       "neighbor 0.2 bin\nregion box block -3 " +
       num(nx + 2) + " -3 " + num(ny + 2) +
       ((dim == 2) ? " -0.5 0.5\n" : " -3 " + num(nz + 2) + "\n");
  d += "create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 30\n";
  for (int i = 0; i < nx; i++)
    for (int j = 0; j < ny; j++)
      for (int k = 0; k < nz; k++)
        d += "create_atoms 1 single " + num(i) + " " + num(j) + " " + num(k) + "\n";
  d += "set group all diameter 1.0\n";
  d += (dim == 2) ? "set group all density/disc 900\n" : "set group all density 900\n";
  d += "special_bonds lj 0 1 1\npair_style floe_coulomb\npair_coeff * * 1e9 0.3 0.5 0.1\n"
       "bond_style seaice_beam\nbond_coeff 1 " +
       coeff +
       "\ncreate_bonds many all all 1 0.99 1.01\n"
       "variable vx atom 2*sin(3.1*id)\nvariable vy atom 2*cos(2.3*id)\n"
       "variable vz atom 2*sin(1.3*id)\n";
  d += (dim == 2) ? "velocity all set v_vx v_vy 0\nfix nve all nve/sphere disc\n"
                    "fix 2d all enforce2d\n"
                  : "velocity all set v_vx v_vy v_vz\nfix nve all nve/sphere\n";
  return d + "timestep 2e-5\n";
}

// what the simd settings must agree on to the bit: every 50 steps of a run of steps, the
// atoms' forces, torques, positions, velocities and spins, the bond energy, the count of broken
// bonds and the bonds themselves (this rank's, with each atom's count of intact bonds), and
// the thermo keywords asked for in thermo (a thermo step is one that computes the energy)
std::vector<std::vector<double>> simd_run(LAMMPS_NS::LAMMPS *&lmp, const std::string &deck,
                                          const std::string &thermo, const std::string &simd,
                                          int steps)
{
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  const std::string log =
      screen_of(lmp, with_simd(deck, simd) + "thermo 25\n" + "thermo_style custom step ebond " +
                         thermo + "\nrun 0\n");
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) {
    EXPECT_THAT(log, ::testing::HasSubstr(kernels_of(simd)));
  }

  std::vector<std::vector<double>> seen;
  auto atom = lmp->atom;
  for (int s = 0; s <= steps; s += 50) {
    if (s > 0) run_deck(lmp, "run 50 post no\n");
    for (const char *name : {"f", "torque", "x", "v", "omega"})
      seen.push_back(gather(lmp, name, 3));
    std::vector<double> values = {eval(lmp, "ebond"), eval(lmp, "f_SEAICE_BEAM_STATE"),
                                  (double)atom->nbonds};
    std::istringstream words(thermo);
    for (std::string w; words >> w;) values.push_back(eval(lmp, w));
    seen.push_back(values);
    auto fix = lmp->modify->fix[lmp->modify->find_fix("SEAICE_BEAM_STATE")];
    std::vector<double> bonds;
    for (int i = 0; i < atom->nlocal; i++) {
      bonds.insert(bonds.end(), {(double)atom->tag[i], fix->vector_atom[i]});
      std::vector<double> partners;
      for (int m = 0; m < atom->num_bond[i]; m++)
        partners.push_back(atom->bond_type[i][m] > 0 ? (double)atom->bond_atom[i][m] : 0.0);
      std::sort(partners.begin(), partners.end());
      bonds.insert(bonds.end(), partners.begin(), partners.end());
      bonds.push_back(-1.0);
    }
    seen.push_back(bonds);
  }
  return seen;
}

// the settings that this processor can run: avx2 and yes against no
const char *const vector_settings[] = {"avx2", "yes"};

class BeamSimd : public Beam, public ::testing::WithParamInterface<const char *> {
 protected:
  void SetUp() override
  {
    if (std::string(GetParam()) == "avx2" && !LAMMPS_NS::Seaice::have_avx2())
      GTEST_SKIP() << "this processor has no AVX2";
    Beam::SetUp();
  }
  // the scenes of a dimension: damped and breaking with the energy ledger's tallies every
  // step; undamped and breaking (plastic); damped, unbreakable; neither (the first nscenes)
  void check(int dim, const std::string &prefix, int nscenes)
  {
    struct Scene {
      const char *coeff, *thermo;
    } scenes[] = {{"1e9 0.3 1.0 0.1 elastic 1.5e6 1.5e6", "c_led[1] c_led[13] c_led[14]"},
                  {"1e9 0.3 1.0 0.0 plastic 1e6 1.5e6", ""},
                  {"1e9 0.3 1.0 0.1 never", ""},
                  {"1e9 0.3 1.0 0.0 never", ""}};
    for (int n = 0; n < nscenes; n++) {
      const Scene &sc = scenes[n];
      std::string d = prefix + shaken_block(dim, sc.coeff);
      if (*sc.thermo) d += "compute led all seaice/energy\n";
      const auto ours = simd_run(lmp, d, sc.thermo, GetParam(), 400);
      const auto plain = simd_run(lmp, d, sc.thermo, "no", 400);
      ASSERT_EQ(ours.size(), plain.size());
      for (size_t k = 0; k < ours.size(); k++) {
        ASSERT_EQ(ours[k].size(), plain[k].size()) << dim << "d " << sc.coeff << ": " << k;
        for (size_t i = 0; i < ours[k].size(); i++)
          ASSERT_EQ(ours[k][i], plain[k][i])
              << dim << "d " << sc.coeff << ", simd " << GetParam() << ": checkpoint " << k / 7
              << ", value " << k % 7 << " [" << i << "]";
      }
      if (std::string(sc.coeff).find("never") == std::string::npos) {
        EXPECT_GT(plain.end()[-2][1], 0.0) << dim << "d " << sc.coeff << ": nothing broke";
      }
    }
  }
};
INSTANTIATE_TEST_SUITE_P(Settings, BeamSimd, ::testing::ValuesIn(vector_settings));

// simd avx2 and yes (AVX-512 where the processor has it) give the forces, torques, motion,
// energies and broken bonds of simd no to the bit (the same operations in the same order)
TEST_P(BeamSimd, SameBitsAsTheLoopForAnyProcessor)
{
  for (int dim : {2, 3}) check(dim, "", 4);
}

// the same on 2 ranks (bonds across the ranks' boundary, ghost atoms), damped and breaking
TEST_P(BeamSimd, MPISameBitsOnTwoRanks)
{
  int nprocs;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  for (int dim : {2, 3}) check(dim, "processors 2 1 1\n", 1);
}

TEST_F(Beam, RestartKeepsTheSimdSetting)
{
  for (const char *simd : {"no", "avx2"}) {
    if (std::string(simd) == "avx2" && !LAMMPS_NS::Seaice::have_avx2()) continue;
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(with_simd(beam_chain(3, 4, "1e9 0.3 1.0 0.1 never"), simd) +
         "run 0\nwrite_restart test_beam_simd.restart\n");
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    EXPECT_THAT(screen_of("read_restart test_beam_simd.restart\nneighbor 0.2 bin\nrun 0\n"),
                ::testing::HasSubstr(kernels_of(simd)));
    remove("test_beam_simd.restart");
  }
}

// ---------------------------------------------------------------- errors

TEST_F(Beam, Errors)
{
  deck(beam_chain(2, 2, "1e9 0.3 1.0 0.0 never"));
  EXPECT_LMP_ERROR("keyword 'colour'", deck("bond_style seaice_beam colour 1"));
  // an unknown keyword at the end is unknown, not one that needs a value
  EXPECT_LMP_ERROR("keyword 'colour': must be width, store/local or simd",
                   deck("bond_style seaice_beam colour"));
  EXPECT_LMP_ERROR("bond_style seaice_beam simd value 'fast': must be yes, no or avx2",
                   deck("bond_style seaice_beam simd fast"));
  EXPECT_LMP_ERROR("simd needs a value", deck("bond_style seaice_beam simd"));
  if (!LAMMPS_NS::Seaice::have_avx2()) {
    EXPECT_LMP_ERROR("bond_style seaice_beam simd avx2: this processor .*has no AVX2",
                     deck("bond_style seaice_beam simd avx2"));
  }
  EXPECT_LMP_ERROR("store/local needs a value", deck("bond_style seaice_beam store/local"));
  EXPECT_LMP_ERROR("width -1: must be > 0", deck("bond_style seaice_beam width -1"));
  EXPECT_LMP_ERROR("criterion 'soft'", deck("bond_coeff 1 1e9 0.3 1.0 0.0 soft"));
  EXPECT_LMP_ERROR("needs sigma_t and tau_c", deck("bond_coeff 1 1e9 0.3 1.0 0.0 elastic 1e6"));
  EXPECT_LMP_ERROR("lambda = 1.5", deck("bond_coeff 1 1e9 0.3 1.5 0.0 never"));
  EXPECT_LMP_ERROR("Young's modulus E = -1", deck("bond_coeff 1 -1 0.3 1.0 0.0 never"));
  EXPECT_LMP_ERROR("strengths sigma_t, tau_c must be > 0",
                   deck("bond_coeff 1 1e9 0.3 1.0 0.0 plastic -1 1e6"));
  EXPECT_LMP_ERROR("comm_modify vel yes", deck("comm_modify vel no\nrun 0"));
}

TEST_F(Beam, ErrorOnABondedParticleOfRadiusZero)
{
  // a point particle in a bond (its section, 0, divides): an error naming it, not NaN
  deck(beam_chain(2, 3, "1e9 0.3 1.0 0.1 never"));
  deck("set atom 2 diameter 0.0\nset atom 2 mass 1.0\nfix nve all nve\n");
  // (pair floe_coulomb's setup check, before the bond's, names it the same way)
  EXPECT_LMP_ERROR("(Bond seaice_beam|Pair floe_coulomb): atom 2 (of bond [12]-[23] )?has radius "
                   "0 and mass 1: a (beam bond|contact) needs particles of radius > 0",
                   deck("run 10"));
}

TEST_F(Beam, ErrorWithoutNewtonBond)
{
  EXPECT_LMP_ERROR("requires newton_bond on",
                   deck("newton on off\n" + beam_chain(2, 2, "1e9 0.3 1.0 0.0 never")));
}

// ---------------------------------------------------------------- against BPM

#if SEAICE_LAMMPS_MODERN
// the same small 3d deformations with bpm/rotational (k_r = EA/L, k_s = kappa GA/L,
// k_t = GJ/L, k_b = EI/L): stretch, pure bending (ends turned by -theta/2 and +theta/2) and
// twist; heavy particles, so that nothing moves in the one step
std::vector<double> one_step(bool bpm, double x2, const double *w1, const double *w2)
{
  const Section s = section(3, 0.5);
  auto lmp = make_lammps(MPI_COMM_WORLD);
  std::string d =
      std::string("units si\natom_style ") + (bpm ? "bpm/sphere" : "hybrid sphere bond") +
      "\natom_modify map array\ncomm_modify vel yes cutoff 3.0\nregion box block -3 4 -3 3 -3 3\n"
      "create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4\n"
      "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1 0 0\n"
      "set group all diameter 1.0\nset group all density 9e12\n";
  if (bpm)
    d += "special_bonds lj 0 1 1 coul 1 1 1\npair_style zero 1.0\npair_coeff * *\n"
         "bond_style bpm/rotational break no smooth no\nbond_coeff 1 " +
         num(E * s.A) + " " + num(s.kappa * G * s.A) + " " + num(G * s.J) + " " + num(E * s.I) +
         " 1 1 1 1 0 0 0 0\n"
         "fix nve all nve/bpm/sphere\n";
  else
    d += "special_bonds lj 0 1 1\npair_style floe_coulomb\npair_coeff * * 1e9 0.3 0.5 0.0\n"
         "bond_style seaice_beam\nbond_coeff 1 1e9 0.3 1.0 0.0 never\nfix nve all nve/sphere\n";
  d += "create_bonds single/bond 1 1 2\ntimestep 1e-5\nrun 0 post no\nset atom 2 x " + num(x2) +
       "\nset atom 1 omega " + num(w1[0]) + " " + num(w1[1]) + " " + num(w1[2]) +
       "\nset atom 2 omega " + num(w2[0]) + " " + num(w2[1]) + " " + num(w2[2]) +
       "\nrun 1 post no\n";
  run_deck(lmp, d);
  auto f = gather(lmp, "f", 3), t = gather(lmp, "torque", 3);
  delete lmp;
  f.insert(f.end(), t.begin(), t.end());
  return f;
}

TEST(BeamVsBPM, SmallStrainForcesAndTorquesAgree)
{
  const double w = 1e-6 / 1e-5, zero[3] = {0, 0, 0};
  const double bend1[3] = {0, 0, -0.5 * w}, bend2[3] = {0, 0, 0.5 * w}, twist[3] = {w, 0, 0};
  struct Case {
    const char *name;
    double x2;
    const double *w1, *w2;
    double tol;
  } cases[] = {{"stretch", 1.001, zero, zero, 1e-6},
               {"bending", 1.0, bend1, bend2, 5e-3},
               {"twist", 1.0, zero, twist, 5e-3}};
  for (const auto &c : cases) {
    auto ours = one_step(false, c.x2, c.w1, c.w2), bpm = one_step(true, c.x2, c.w1, c.w2);
    double scale = 0;
    for (double v : ours) scale = std::max(scale, std::fabs(v));
    ASSERT_GT(scale, 0.0);
    for (size_t k = 0; k < ours.size(); k++)
      EXPECT_NEAR(ours[k], bpm[k], c.tol * scale) << c.name << " component " << k;
  }
}
#endif

// ---------------------------------------------------------------- MPI: 1 vs 2 ranks

TEST(BeamMPI, HandOverAcrossRanks)
{
  // the two particles of the bond sit on different ranks: the break is seen by both and the
  // contact acts on the next step, for both special_bonds settings
  int nprocs;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  for (const char *special : {"0 1 1", "1 1 1"}) {
    auto lmp = make_lammps(MPI_COMM_WORLD);
    run_deck(lmp, "processors 2 1 1\n" +
                      beam_chain(2, 2, "1e9 0.3 1.0 0.0 elastic 1e9 1e12 1e6", special) +
                      "run 0\nset atom 1 x 0.01\nrun 1\n");    // 1 on rank 0, 2 on rank 1
    EXPECT_EQ(eval(lmp, "v_nbroken"), 1.0);
    EXPECT_EQ(lmp->atom->nbonds, 0);
    run_deck(lmp, "run 1\n");
    EXPECT_NEAR(eval(lmp, "fx[2]"), 1e9 * 0.01, 1e-3) << "special " << special;
    delete lmp;
  }
}

TEST(BeamMPI, TwoRanksBreakTheSameBonds)
{
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  // a bonded bar of 30 x 3 particles, clamped at the left, pulled down at the right end
  std::string d = "units si\ndimension 2\natom_style hybrid sphere bond\natom_modify map array\n"
                  "comm_modify vel yes cutoff 3.0\nboundary f f p\nneighbor 0.2 bin\n"
                  "region box block -2 32 -10 5 -0.5 0.5\n"
                  "create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 30\n";
  for (int i = 0; i < 30; i++)
    for (int j = 0; j < 3; j++)
      d += "create_atoms 1 single " + num(i + 0.5 * (j % 2)) + " " + num(std::sqrt(0.75) * j) +
           " 0\n";
  d += "set group all diameter 1.0\nset group all density/disc 900\nspecial_bonds lj 0 1 1\n"
       "pair_style floe_coulomb\npair_coeff * * 1e9 0.3 0.5 0.2\n"
       "bond_style seaice_beam store/local 100\n"
       "bond_coeff 1 1e9 0.3 1.0 0.1 elastic 4e5 4e5\n"
       "create_bonds many all all 1 0.99 1.01\n"
       "variable left atom x<0.1\ngroup clamp variable left\ngroup free subtract all clamp\n"
       "variable right atom x>28.9\ngroup tip variable right\n"
       "fix nve free nve/sphere disc\nfix load tip addforce 0 -30000 0\nfix 2d all enforce2d\n"
       "thermo_style custom step ebond f_SEAICE_BEAM_STATE\ntimestep 2e-5\nrun 5000\n";

  auto lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, d);
  auto x = gather(lmp, "x", 3);
  const double nb = eval(lmp, "f_SEAICE_BEAM_STATE");
  const LAMMPS_NS::bigint nbonds = lmp->atom->nbonds;
  delete lmp;
  if (me == 0) {
    auto ref = make_lammps(MPI_COMM_SELF);
    run_deck(ref, d);
    EXPECT_GT(eval(ref, "f_SEAICE_BEAM_STATE"), 0.0) << "nothing broke";
    EXPECT_EQ(nb, eval(ref, "f_SEAICE_BEAM_STATE"));
    EXPECT_EQ(nbonds, ref->atom->nbonds);
    auto x1 = gather(ref, "x", 3);
    for (size_t i = 0; i < x.size(); i++) EXPECT_NEAR(x[i], x1[i], 1e-9) << i;
    delete ref;
  }
}

}    // namespace
