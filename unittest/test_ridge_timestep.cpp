/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: the timestep rule of pair_style ridge (doc/Howto_seaice.rst)
   against fix seaice/timestep and against the energy of a packed field run above and below it.
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include <algorithm>
#include <cmath>
#include <string>

using namespace SeaiceTest;

namespace {

const double PI = 3.14159265358979323846;
const double E = 2.0e7, NU = 0.185, RHO = 916.0, A = 40.0;
// diameters 40.08 (1 +- 0.005) m on a 40 m triangular lattice: every neighbour pair overlaps
const double DMIN = 40.08 * 0.995;

// the Howto's rule for one pair: dt_pair = 2 / omega with omega^2 = 3 k_t (2 / m) for two of
// the smallest floes, k_t = E h 2(1-nu)/(2-nu), m = rho pi r^2 h (h cancels)
double rule_dt()
{
  const double ct = 2 * (1 - NU) / (2 - NU), r = 0.5 * DMIN;
  return 2.0 / std::sqrt(6 * ct * E / (RHO * PI * r * r));
}

// the frictionless pair limit of two of the smallest floes, 2 / sqrt(k_n (2/m)), k_n = E h
double pair_dt_frictionless()
{
  const double r = 0.5 * DMIN;
  return 2.0 / std::sqrt(2 * E / (RHO * PI * r * r));
}

// a periodic, packed field of 64 floes (1 m thick, 6 contacts each) with friction mu (0.4),
// no damping and no failure, set moving by small velocities; v_etot its kinetic (translation
// and disk rotation) plus contact elastic energy
std::string packed_field(double mu = 0.4)
{
  return "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
         "comm_modify vel yes\nboundary p p p\nneighbor 4.0 bin\nlattice hex " +
         num(A) +
         "\nregion box block 0 8 0 4 -0.5 0.5 units lattice\ncreate_box 1 box\n"
         "fix th all property/atom d_thickness\ncreate_atoms 1 box\n"
         "variable d atom 40.08*(1+0.005*sin(7.3*id))\nset group all diameter v_d\n"
         "set group all d_thickness 1.0\nvariable m atom " +
         num(RHO) +
         "*PI*(0.5*v_d)^2\nset group all mass v_m\n"
         "pair_style ridge\npair_coeff * * " +
         num(E) + " " + num(NU) + " " + num(mu) +
         " 0 0\n"
         "variable vx atom 0.01*sin(13.1*id)\nvariable vy atom 0.01*cos(5.7*id)\n"
         "velocity all set v_vx v_vy 0 units box\n"
         "fix nve all nve/sphere disc\nfix 2d all enforce2d\nfix ts all seaice/timestep 0\n"
         "compute p all property/atom radius omegaz\n"
         "variable er atom 0.25*mass*c_p[1]^2*c_p[2]^2\ncompute er all reduce sum v_er\n"
         "compute ke all ke\ncompute pe all pe\nvariable etot equal c_ke+c_er+c_pe\n"
         "thermo_style custom step v_etot f_ts[8]\n";
}

class RidgeTimestep : public Fixture {
 protected:
  void fresh()
  {
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
  }
  // the largest v_etot at the ends of n runs of the given steps
  double max_energy(int n, int steps)
  {
    double emax = 0.0;
    for (int k = 0; k < n; k++) {
      deck("run " + std::to_string(steps) + "\n");
      emax = std::max(emax, eval("v_etot"));
    }
    return emax;
  }
};

TEST_F(RidgeTimestep, RuleIsTheFixsLimitOfThePackedField)
{
  deck(packed_field() + "timestep 0.01\nrun 0\n");
  // the fix shares each floe's mass among its 6 contacts: the rule of two of the smallest
  // floes over sqrt(6), reached within the size spread of the field (r from 19.94 to 20.14 m)
  const double fix = eval("f_ts[8]"), rule = rule_dt() / std::sqrt(6.0);
  EXPECT_GE(fix, rule);
  EXPECT_LT(fix, 1.01 * rule);
  EXPECT_EQ(eval("f_ts[3]"), 3.0);    // ridge contacts bind
}

TEST_F(RidgeTimestep, FrictionlessPackedFieldIsBoundedAtHalfTheLimit)
{
  // without friction nothing dissipates: the energy stays within 2% over 10000 steps at 0.5
  // of the fix's limit (measured: 0.9%), which is 1/sqrt(6) of the pair limit
  deck(packed_field(0.0) + "timestep 0.01\nrun 0\n");
  const double limit = eval("f_ts[8]");
  EXPECT_GE(limit, pair_dt_frictionless() / std::sqrt(6.0));
  EXPECT_LT(limit, 1.01 * pair_dt_frictionless() / std::sqrt(6.0));
  deck("timestep " + num(0.5 * limit) + "\nthermo 100\nrun 0\n");
  const double e0 = eval("v_etot");
  EXPECT_LT(max_energy(20, 500), 1.02 * e0);
  // at 0.42 of the pair limit (1.03 of the fix's), where the field blew up with the safety
  // fraction 0.5 of that pair limit (a warning only from 0.5), the energy grows 1.5x in 2000
  // steps
  fresh();
  deck(packed_field(0.0) + "timestep " + num(0.42 * pair_dt_frictionless()) +
       "\nthermo 100\nrun 0\n");
  const double e1 = eval("v_etot");
  deck("run 2000\n");
  EXPECT_GT(eval("v_etot"), 1.5 * e1);
}

TEST_F(RidgeTimestep, EnergyStaysBoundedAtHalfTheRuleAndGrowsAtTwice)
{
  // at 0.5 dt_rule (1.2 of the fix's limit) the energy never rises (friction only takes)
  deck(packed_field() + "timestep " + num(0.5 * rule_dt()) + "\nthermo 100\nrun 0\n");
  const double e0 = eval("v_etot");
  EXPECT_LT(max_energy(10, 200), 1.01 * e0);
  // at 2 dt_rule it grows by orders of magnitude within a few steps, until a floe moves half
  // its radius in a step and the pair style's guard stops the run (with the neighbor list
  // built every step, as LAMMPS's default since 2022 does here), naming the ratio
  fresh();
  deck(packed_field() + "neigh_modify delay 0 every 1 check no\ntimestep " + num(2.0 * rule_dt()) +
       "\nthermo 1\nrun 0\n");
  const double e1 = eval("v_etot");
  deck("run 2\n");
  EXPECT_GT(eval("v_etot"), 100.0 * e1);
  EXPECT_LMP_ERROR("Pair ridge: atom [0-9]+ moves .* times its radius in one step .* the "
                   "timestep [0-9.]+ s is 2 times the critical timestep",
                   deck("run 20\n"));
}

}    // namespace
