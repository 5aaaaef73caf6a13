/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: the extreme-case matrix.  Stiff and soft bonds (E = 1e6 to
   1e10 Pa) at 0.5x to 2x the critical timestep of fix seaice/timestep, contacts at 1e-6 to
   10 m/s, overlaps at the start from 0 to more than a radius, particles fully under water,
   radius ratios of 100 (floe_coulomb and ridge): each case must either run with a bounded
   energy (compute seaice/energy: its total may not grow, nothing is NaN) or stop with a clear
   message of the package, and the timestep and overlap warnings must fire exactly where they
   should.  Each case runs in a child process (a death test), so that a case that stops does
   not end the others, on both LAMMPS targets alike.  The breaking cases also run on 2 ranks
   (the *MPI* test).
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <unistd.h>
#include <vector>

using namespace SeaiceTest;

namespace {

const double PI = 3.14159265358979323846;

enum Warn { SILENT, WARNS };    // the timestep warning (fix seaice/timestep, pair styles)
// runs with bounded energy; runs after its warning (finite, the energy may grow); or stops
// with the package's error (fix seaice/timestep action error)
enum Result { BOUNDED, WARNED, STOPS };

struct Case {
  std::string name;
  std::string scene;    // up to the integrator; the harness adds the ledger and the checks
  double factor;        // dt = factor * the critical timestep (0: dt as given)
  double dt;            // with factor 0
  int steps;            // or, with time > 0, time / dt within [200, 5000]
  double time;
  Warn warn;
  bool overlap_warning;    // the start-overlap warning must fire (else must not)
  Result result;
};

// 2d box of atom_style hybrid sphere bond with room for bonds
std::string box2d(double half, bool bonds)
{
  std::string s = "units si\ndimension 2\natom_modify map array\n"
                  "comm_modify vel yes cutoff 1.0\nboundary f f p\nneighbor 0.05 bin\n";
  s += bonds ? "atom_style hybrid sphere bond\n" : "atom_style sphere\n";
  s += "region box block " + num(-half) + " " + num(half) + " " + num(-half) + " " + num(half) +
       " " + num(-half) + " " + num(half) + "\n";    // z: 2d bins want it >= the cutoff
  s += bonds ? "create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 40\n"
             : "create_box 1 box\n";
  return s;
}

// two disks of radius r (0.125 m) bonded side by side, stretched and spun a little
std::string bonded_pair(double e, const std::string &crit)
{
  return box2d(5, true) +
         "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0.25 0 0\n"
         "set group all diameter 0.25\nset group all density/disc 917\n"
         "special_bonds lj 0 1 1\npair_style floe_coulomb\npair_coeff * * " +
         num(e) + " 0.3 0.4 0.1\nbond_style seaice_beam\nbond_coeff 1 " + num(e) + " 0.3 1.0 0.0 " +
         crit + "\ncreate_bonds many all all 1 0.24 0.26\nspecial_bonds lj 0 1 1 coul 1 1 1\n" +
         "velocity all set 0 0.01 0 units box\nset atom 1 vx 0.01\nset atom 2 omega 0 0 0.5\n";
}

// two disks of radii r1, r2 whose surfaces overlap by ov (m), the first moving at v towards
// the second; floe_coulomb (E = 1e8) or ridge (plan view, h = 1 m)
std::string contact_pair(double r1, double r2, double ov, double v, bool ridge)
{
  const double half = 10 * (r1 + r2) + 20;    // room for what an overlap ejects
  std::string s = box2d(half, false);
  if (ridge) s += "fix th all property/atom d_thickness\n";
  s += "create_atoms 1 single " + num(-r1 + ov / 2) + " 0 0\ncreate_atoms 1 single " +
       num(r2 - ov / 2) + " 0 0\nset atom 1 diameter " + num(2 * r1) + "\nset atom 2 diameter " +
       num(2 * r2) + "\n";
  s += ridge ? "set group all d_thickness 1.0\nset atom 1 mass " + num(916 * PI * r1 * r1) +
                   "\nset atom 2 mass " + num(916 * PI * r2 * r2) +
                   "\npair_style ridge\npair_coeff * * 2e7 0.185 0.4 1285e3\n"
             : std::string("set group all density/disc 917\npair_style floe_coulomb\n"
                           "pair_coeff * * 1e8 0.3 0.4 0.1\n");
  s += "set atom 1 vx " + num(v) + "\n";
  return s;
}

// a 3 x 3 bonded block of disks, or one disk, held under water (its top 1 m deep), released
std::string submerged(bool block)
{
  std::string s = box2d(5, true);
  if (block)
    s += "lattice hex 0.25\nregion b block -0.3 0.3 -1.8 -1.2 -0.1 0.1 units box\n"
         "create_atoms 1 region b\n";
  else
    s += "create_atoms 1 single 0 -1.2 0\n";
  s += "set group all diameter 0.2498\nset group all density/disc 917\n"
       "special_bonds lj 0 1 1\npair_style floe_coulomb\npair_coeff * * 1e8 0.3 0.4 0.1\n"
       "bond_style seaice_beam\nbond_coeff 1 1e8 0.3 1.0 0.1 never\n"
       "create_bonds many all all 1 0.2475 0.2525\nspecial_bonds lj 0 1 1 coul 1 1 1\n"
       "fix g all gravity 9.81 vector 0 -1 0\n"
       "fix water all buoyancy/drag side rho_water 1025 drag 1.0 lin_drag 20 rot_drag 0.1\n";
  return s;
}

// two bonded floes (2 rows of 0.25 m disks, 0.25 m apart) colliding at 4 m/s; strengths
// scale with E
std::string breaking_floes(double e)
{
  return box2d(20, true) +
         "lattice hex 0.25\nregion f1 block -2.4 -0.1 -0.3 0.0 -0.1 0.1 units box\n"
         "region f2 block 0.2 2.4 -0.3 0.0 -0.1 0.1 units box\n"
         "create_atoms 1 region f1\ncreate_atoms 1 region f2\n"
         "group f1 region f1\ngroup f2 region f2\n"
         "set group all diameter 0.2498\nset group all density/disc 917\n"
         "special_bonds lj 0 1 1\npair_style floe_coulomb\npair_coeff * * " +
         num(e) + " 0.3 0.4 0.2\nbond_style seaice_beam\nbond_coeff 1 " + num(e) +
         " 0.3 1.0 0.1 elastic " + num(2e-4 * e) + " " + num(4e-4 * e) +
         "\ncreate_bonds many all all 1 0.2475 0.2525\nspecial_bonds lj 0 1 1 coul 1 1 1\n"
         "velocity f1 set 3.0 0 0 units box\nvelocity f2 set -1.0 0 0 units box\n";
}

std::vector<Case> matrix()
{
  std::vector<Case> c;
  // bonds from soft to stiff, at half, one and two critical timesteps (safety 0.5: the
  // warning fires above 0.5 dt_crit; at 1x velocity Verlet is at its limit and the energy
  // grows: warned; at 2x, with action error, the run stops at its setup)
  for (double e : {1e6, 1e8, 1e10}) {
    const std::string tag = "E" + std::to_string((int)std::lround(std::log10(e)));
    c.push_back({tag + "_dt0.5", bonded_pair(e, "never"), 0.5, 0, 2000, 0, SILENT, false, BOUNDED});
    c.push_back({tag + "_dt1", bonded_pair(e, "never"), 1.0, 0, 200, 0, WARNS, false, WARNED});
    c.push_back({tag + "_dt2", bonded_pair(e, "never"), 2.0, 0, 2000, 0, WARNS, false, STOPS});
    // breaking floes at 0.3 dt_crit of their bonds (binding at the start): once the floes
    // touch, their contacts and bonds share the atoms' masses and the contacts bind (0.5 and
    // 0.4 dt_crit at the start reached 0.56 to 0.60 and up to 0.52 of their limit: warned)
    c.push_back(
        {tag + "_breaking_dt0.3", breaking_floes(e), 0.3, 0, 0, 0.2, SILENT, false, BOUNDED});
  }
  // contacts from creeping to fast, at half the critical timestep of the touching pair
  for (double v : {1e-6, 1.0, 10.0})
    c.push_back({"contact_v" + num(v), contact_pair(0.125, 0.125, 1e-9, v, false), 0.5, 0, 2000, 0,
                 SILENT, false, BOUNDED});
  // overlaps at the start: none, half a radius, more than a radius (warned)
  for (double f : {0.0, 0.5, 1.2})
    c.push_back({"overlap" + num(f), contact_pair(0.125, 0.125, f * 0.125 + 1e-9, 0, false), 0.5, 0,
                 200, 0, SILENT, f > 1.0, BOUNDED});
  // fully submerged: a disk and a damped bonded block (zeta = 0.1) rise from 1 m under water
  // and float, the block at half its critical timestep (with the masses shared among the
  // bonds and the dampers' factor: half the full-mass estimate made it blow up)
  c.push_back({"submerged_disk", submerged(false), 0.0, 1e-4, 20000, 0, SILENT, false, BOUNDED});
  c.push_back({"submerged_block", submerged(true), 0.5, 0, 10000, 0, SILENT, false, BOUNDED});
  // radius ratio 100: floe_coulomb (1 cm and 1 m disks) and ridge (1 m and 100 m floes) at
  // half the critical timestep; floe_coulomb at 2x stops; ridge at the compression example's
  // dt = 0.02 s is warned
  c.push_back({"ratio100_floe", contact_pair(0.01, 1.0, 1e-9, 0.1, false), 0.5, 0, 2000, 0, SILENT,
               false, BOUNDED});
  c.push_back({"ratio100_floe_dt2", contact_pair(0.01, 1.0, 1e-9, 0.1, false), 2.0, 0, 2000, 0,
               WARNS, false, STOPS});
  c.push_back({"ratio100_ridge", contact_pair(1.0, 100.0, 1e-6, 1.0, true), 0.5, 0, 2000, 0, SILENT,
               false, BOUNDED});
  c.push_back({"ratio100_ridge_dt0.02", contact_pair(1.0, 100.0, 1e-6, 1.0, true), 0.0, 0.02, 200,
               0, WARNS, false, WARNED});
  return c;
}

// the deck of a case: the scene, the integrator, fix seaice/timestep (checking every 10
// steps), the ledger sampled 20 times; the timestep from the critical one at setup
std::string case_deck(const Case &c, LAMMPS_NS::LAMMPS *lmp, double &dt, int &steps)
{
  const bool stop = (c.result == STOPS);
  run_deck(lmp, c.scene +
                    "fix nve all nve/sphere disc\nfix 2d all enforce2d\n"
                    "fix dtc all seaice/timestep 10" +
                    (stop ? " action error" : "") +
                    "\ncompute led all seaice/energy\n"
                    "thermo_style custom step c_led[1] f_dtc[1] f_dtc[2]\ntimestep 1e-12\n"
                    "run 0\n");
  dt = c.factor > 0 ? c.factor * eval(lmp, "f_dtc[1]") : c.dt;
  steps = c.time > 0 ? std::min(5000, std::max(200, (int)(c.time / dt))) : c.steps;
  const int every = std::max(1, steps / 20);
  return "timestep " + num(dt) + "\nfix v all vector " + std::to_string(every) +
         " c_led[1]\nthermo " + std::to_string(steps) + "\nrun " + std::to_string(steps) + "\n";
}

// in a child process: run the case, print its verdict ("VERDICT ok" when it ran as expected)
// and exit; an error of LAMMPS ends the child with the error's message on stderr
[[noreturn]] void run_case(const Case &c)
{
  auto lmp = make_lammps(MPI_COMM_WORLD);
  FILE *scr = tmpfile();
  lmp->screen = scr;        // read back for the warnings
  lmp->logfile = stderr;    // errors and warnings also go here, for the parent's match
  std::string why;
  double e0 = 0, emax = 0;
#if SEAICE_HAVE_EXCEPTIONS
  try {
#endif
    double dt;
    int steps;
    const std::string rest = case_deck(c, lmp, dt, steps);
    e0 = eval(lmp, "c_led[1]");
    run_deck(lmp, rest);
    emax = e0;
    const int every = std::max(1, steps / 20);
    for (int k = 1; k <= steps / every; k++) {
      const double e = eval(lmp, "f_v[" + std::to_string(k) + "]");
      if (!std::isfinite(e)) why += " total is not finite at sample " + std::to_string(k) + ";";
      emax = std::max(emax, e);
    }
    for (double x : gather(lmp, "x", 3))
      if (!std::isfinite(x)) {
        why += " a position is not finite;";
        break;
      }
#if SEAICE_HAVE_EXCEPTIONS
  } catch (LAMMPS_NS::LAMMPSException &e) {
    fprintf(stderr, "ERROR: %s\n", e.what());
    fflush(stderr);
    _exit(1);
  }
#endif
  fflush(scr);
  rewind(scr);
  std::string text;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), scr)) > 0) text.append(buf, n);
  // fix seaice/timestep's warning, or a style's own at setup
  const bool warned = text.find("above the safety fraction") != std::string::npos ||
                      text.find("times the critical timestep 2/omega") != std::string::npos;
  const bool overlap = text.find("times the smaller radius") != std::string::npos;
  if (c.result == STOPS) why += " ran on although it should have stopped;";
  if (warned != (c.warn == WARNS))
    why += warned ? " a timestep warning fired;" : " no timestep warning;";
  if (overlap != c.overlap_warning)
    why += overlap ? " an overlap warning fired;" : " no overlap warning;";
  // bounded: the total never rises above 1.5 times its start (velocity Verlet's energy
  // swings by up to a third at half the critical timestep; a blow-up is orders above)
  if (c.result == BOUNDED && !(emax <= e0 + 0.5 * std::fabs(e0) + 1e-12))
    why += " the total rose from " + num(e0) + " to " + num(emax) + ";";
  fprintf(stderr, "VERDICT %s\n", why.empty() ? "ok" : ("bad:" + why).c_str());
  fflush(stderr);
  _exit(0);
}

bool exited(int status)
{
  return WIFEXITED(status);
}

// a blow-up in a scene without fix buoyancy/drag: the bond and contact styles stop the run
// on the step a force they compute goes to inf or NaN, naming the first atom with a
// non-finite value (here a NaN velocity of atom 2 put in by hand: the contacts turn it into a
// NaN force on atom 1 at once, the bond once the first step has moved atom 2 to NaN)
class NonFinite : public Fixture {};

TEST_F(NonFinite, BondAndContactStylesStopTheRun)
{
  const std::string nan = "variable nan atom exp(1000)-exp(1000)\nset atom 2 vx v_nan\n"
                          "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 1e-5\n";
  deck(bonded_pair(1e9, "never") + nan);
  EXPECT_LMP_ERROR("Bond seaice_beam: atom 1 has a non-finite force on step 1: the run has "
                   "blown up",
                   deck("run 2"));
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(contact_pair(1.0, 1.0, 0.01, 0.0, false) + nan);
  EXPECT_LMP_ERROR("Pair floe_coulomb: atom 1 has a non-finite force on step 0", deck("run 2"));
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(contact_pair(1.0, 1.0, 0.01, 0.0, true) + nan);
  EXPECT_LMP_ERROR("Pair ridge: atom 1 has a non-finite force on step 0", deck("run 2"));
}

// ---------------------------------------------------------------- the styles' own checks

// without fix seaice/timestep: each style warns at setup from its own estimate of the stiffest
// element it can meet, and stops a blow-up that stays finite with an error that names the
// ratio of the timestep to that estimate (fix seaice/timestep gives the exact limits here)
// a number as the package's messages print it (%.6g)
std::string g6(double x)
{
  char buf[32];
  snprintf(buf, sizeof(buf), "%.6g", x);
  return buf;
}

class DefaultChecks : public Fixture {
 protected:
  // the deck's critical timestep as fix seaice/timestep has it (then unfixed)
  double dt_crit()
  {
    deck("fix dtc all seaice/timestep 0 action none\ntimestep 1e-12\nrun 0\n");
    const double dtc = eval("f_dtc[1]");
    deck("unfix dtc\n");
    return dtc;
  }
  const std::string integrate = "fix nve all nve/sphere disc\nfix 2d all enforce2d\n";
};

TEST_F(DefaultChecks, BondAtItsCriticalTimestepWarns)
{
  // a single bond: the style's estimate is the exact one
  deck(bonded_pair(1e8, "never") + integrate);
  const double dtc = dt_crit();
  // (the pair style warns of the contact the two could make if the bond broke)
  std::string out = screen_of("timestep " + num(0.9 * dtc) + "\nrun 0\n");
  EXPECT_THAT(out, ::testing::Not(::testing::HasSubstr("Bond seaice_beam: timestep")));
  out = screen_of("timestep " + num(dtc) + "\nrun 0\n");
  EXPECT_THAT(out, ::testing::ContainsRegex("WARNING: Bond seaice_beam: timestep [0-9.e-]+ s is 1 "
                                            "times the critical timestep"));
  EXPECT_THAT(out, ::testing::HasSubstr("stiffest bond (atoms 1 2)"));
  EXPECT_THAT(out, ::testing::HasSubstr("use a timestep below " + g6(0.5 * dtc)));
}

TEST_F(DefaultChecks, BondBlowUpStopsNamingTheRatio)
{
  // above the limit the bond's oscillation grows until an atom moves more than half its
  // radius in a step (or the bond doubles its length): the package's error, not Lost atoms
  for (double f : {1.1, 2.0}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(bonded_pair(1e8, "never") + integrate);
    const double dtc = dt_crit();
    deck("timestep " + num(f * dtc) + "\n");
    EXPECT_LMP_ERROR("(Bond seaice_beam|Pair floe_coulomb): .* on step [0-9]+: the run has blown "
                     "up; the timestep .* " +
                         g6(f) +
                         " times the critical timestep [0-9.e-]+ s of the stiffest bond of "
                         "Bond seaice_beam \\(atoms 1 2\\)",
                     deck("run 100000\n"));
  }
}

TEST_F(DefaultChecks, NegativeTimestepIsAnError)
{
  deck(bonded_pair(1e8, "never") + integrate);
  EXPECT_LMP_ERROR("(Pair floe_coulomb|Bond seaice_beam): the timestep -1e-05 s is negative",
                   deck("timestep -1e-5\nrun 10\n"));
}

TEST_F(DefaultChecks, ContactsNotTouchingAtSetupWarn)
{
  // two disks 0.1 m apart, approaching head-on at 1 m/s: the contact they will make is
  // estimated from their types, sizes and masses (k_n = E w, k_t / k_n = 2(1-nu)/(2-nu),
  // tangential mode 3 k_t (2/m) for disks)
  const double r = 0.125, m = 917 * PI * r * r, kn = 1e8, kt = kn * 2 * 0.7 / 1.7;
  const double dtc = 2.0 / std::sqrt(std::max(kn, 3 * kt) * 2 / m);
  for (double f : {0.5, 1.001, 2.0}) {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    deck(contact_pair(r, r, -0.1, 1.0, false) + integrate);
    const std::string out = screen_of("timestep " + num(f * dtc) + "\nrun 0\n");
    if (f < 1)
      EXPECT_THAT(out, ::testing::Not(::testing::HasSubstr("critical timestep")));
    else
      EXPECT_THAT(out, ::testing::HasSubstr("WARNING: Pair floe_coulomb: timestep " + g6(f * dtc) +
                                            " s is " + g6(f) + " times the critical timestep"));
  }
}

TEST_F(DefaultChecks, RidgeOfRadiusRatio100Warns)
{
  // the compression example's dt = 0.02 s against 1 m and 100 m floes (1 m thick) a
  // micrometre apart: k_n = E h = 2e7 N/m on the small floe's mass
  deck(contact_pair(1.0, 100.0, -1e-6, 1.0, true) + integrate);
  const std::string out = screen_of("timestep 0.02\nrun 0\n");
  EXPECT_THAT(out, ::testing::HasSubstr("WARNING: Pair ridge: timestep 0.02 s is"));
}

TEST_F(DefaultChecks, BuoyancyWithoutDragStopsNamingTheRatio)
{
  // a disk floating without drag at dt = 1 s: the water-line spring 2 r rho_w g on its mass
  deck(box2d(50, false) +
       "create_atoms 1 single 0 0 0\nset group all diameter 0.25\n"
       "set group all density/disc 917\nfix g all gravity 9.81 vector 0 -1 0\n"
       "fix water all buoyancy/drag side rho_water 1025\n" +
       integrate);
  const double m = 917 * PI * 0.125 * 0.125, dtc = 2.0 / std::sqrt(2 * 0.125 * 1025 * 9.81 / m);
  const std::string out = screen_of("timestep " + num(0.9 * dtc) + "\nrun 0\n");
  EXPECT_THAT(out, ::testing::Not(::testing::HasSubstr("critical timestep")));
  EXPECT_LMP_ERROR("Fix buoyancy/drag: atom 1 moves .* on step [0-9]+: the run has blown up; the "
                   "timestep 1 s is " +
                       g6(1.0 / dtc) + " times the critical timestep",
                   deck("timestep 1\nrun 100000\n"));
}

class Extreme : public ::testing::TestWithParam<Case> {};

TEST_P(Extreme, RunsBoundedOrStopsClearly)
{
  const Case &c = GetParam();
  // a stop must be the package's own message (naming its style), not LAMMPS's Lost atoms
  const std::string expect = c.result == STOPS ? "ERROR: Fix seaice/timestep" : "VERDICT ok";
  EXPECT_EXIT(run_case(c), exited, expect);
}

INSTANTIATE_TEST_SUITE_P(Matrix, Extreme, ::testing::ValuesIn(matrix()),
                         [](const ::testing::TestParamInfo<Case> &info) {
                           std::string n = info.param.name;
                           for (char &ch : n)
                             if (!isalnum((unsigned char)ch)) ch = '_';
                           return n;
                         });

// the breaking cases on 2 ranks (in-process: no case here is expected to stop): bounded,
// finite, and the bonds broken as on 1 rank
TEST(ExtremeMPI, MPIBreakingCasesOnTwoRanks)
{
  for (double e : {1e6, 1e8, 1e10}) {
    const Case c = {"", breaking_floes(e), 0.5, 0, 0, 0.2, SILENT, false, BOUNDED};
    auto lmp = make_lammps(MPI_COMM_WORLD);
    double dt;
    int steps;
    const std::string rest = case_deck(c, lmp, dt, steps);
    const double e0 = eval(lmp, "c_led[1]");
    run_deck(lmp, rest);
    double emax = e0;
    for (int k = 1; k <= steps / std::max(1, steps / 20); k++)
      emax = std::max(emax, eval(lmp, "f_v[" + std::to_string(k) + "]"));
    EXPECT_LE(emax, 1.5 * e0) << "E = " << e;
    for (double x : gather(lmp, "x", 3)) ASSERT_TRUE(std::isfinite(x)) << "E = " << e;
    const double broken = eval(lmp, "f_SEAICE_BEAM_STATE");
    EXPECT_GT(broken, 0.0) << "E = " << e;
    delete lmp;
  }
}

}    // namespace
