/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   fix seaice/timestep: the stable timestep of velocity Verlet, 2/omega_max,
   of every mechanism present: beam bonds from the exact eigenvalues of each
   bond's element (Eigen), contacts of floe_coulomb and ridge from each
   current pair, both with each atom's mass shared among its elements (an
   upper bound of the assembled system's omega_max), buoyancy from the
   water-line spring.  Drag is implicit and sets no limit.
------------------------------------------------------------------------- */

#include "fix_seaice_timestep.h"

#include "atom.h"
#include "bond.h"
#include "bond_seaice_beam.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_buoyancy_drag.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "seaice_compat.h"
#include "seaice_contact_pair.h"
#include "update.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char *const MECHANISM[] = {"none", "seaice_beam bonds", "floe_coulomb contacts",
                                        "ridge contacts", "buoyancy"};

/* ----------------------------------------------------------------------
   fix ID group seaice/timestep N [safety f] [action warn|error|none] [inertia disc|sphere]
------------------------------------------------------------------------- */

FixSeaiceTimestep::FixSeaiceTimestep(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), safety(0.5), action(WARN),
      icoef(Seaice::default_inertia(domain->dimension)), warned(false), checked(-1), nmax(0),
      nelem(nullptr)
{
  if (narg < 4)
    error->all(FLERR, "Illegal fix seaice/timestep command: expected N (check every N steps, 0 "
                      "= at setup only) after the style name");
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery < 0)
    error->all(FLERR, "Illegal fix seaice/timestep N = " + std::string(arg[3]) + ": must be >= 0");
  int iarg = 4;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key != "safety" && key != "action" && key != "inertia")
      error->all(FLERR, "Illegal fix seaice/timestep keyword '" + key +
                            "': must be safety, action or inertia");
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal fix seaice/timestep " + key + ": needs a value");
    const std::string val = arg[iarg + 1];
    if (key == "safety") {
      safety = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(safety > 0.0) || safety > 1.0)
        error->all(FLERR, "Illegal fix seaice/timestep safety " + val + ": must lie in (0, 1]");
    } else if (key == "action") {
      if (val == "warn")
        action = WARN;
      else if (val == "error")
        action = ERROR;
      else if (val == "none")
        action = QUIET;
      else
        error->all(FLERR,
                   "Illegal fix seaice/timestep action '" + val + "': must be warn, error or none");
    } else {
      icoef = Seaice::inertia_coef(lmp, "fix seaice/timestep", val);
    }
    iarg += 2;
  }
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Fix seaice/timestep requires an atom style with radius and rmass "
                      "(e.g. atom_style sphere)");
  vector_flag = 1;
  size_vector = 9;
  global_freq = 1;    // the values are recomputed when asked for on another step
  extvector = 0;
  comm_forward = comm_reverse = 1;    // the element counts
  for (double &v : values) v = 0.0;
}

FixSeaiceTimestep::~FixSeaiceTimestep()
{
  memory->destroy(nelem);
}

int FixSeaiceTimestep::setmask()
{
  return nevery > 0 ? END_OF_STEP : 0;
}

void FixSeaiceTimestep::init()
{
  checked = -1;
}

void FixSeaiceTimestep::setup(int)
{
  warned = false;
  check(true);
}

void FixSeaiceTimestep::end_of_step()
{
  check(true);
}

double FixSeaiceTimestep::compute_vector(int n)
{
  if (checked != update->ntimestep) check(false);
  return values[n];
}

int FixSeaiceTimestep::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                         int * /*pbc*/)
{
  for (int k = 0; k < n; k++) buf[k] = nelem[list[k]];
  return n;
}

void FixSeaiceTimestep::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) nelem[first + k] = buf[k];
}

int FixSeaiceTimestep::pack_reverse_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) buf[k] = nelem[first + k];
  return n;
}

void FixSeaiceTimestep::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int k = 0; k < n; k++) nelem[list[k]] += buf[k];
}

/* ----------------------------------------------------------------------
   the contact style of a mechanism (FLOE_COULOMB, RIDGE), if present
------------------------------------------------------------------------- */

PairSeaiceContact *FixSeaiceTimestep::contacts(int mechanism)
{
  return dynamic_cast<PairSeaiceContact *>(
      force->pair_match(mechanism == RIDGE ? "ridge" : "floe_coulomb", 1));
}

/* ----------------------------------------------------------------------
   nelem: the elements of each atom, its intact bonds and current contacts (at least 1),
   on its owner and its ghosts: contacts tallied where the pair is held, ghosts' tallies
   summed onto their owners, the totals sent to the ghosts
------------------------------------------------------------------------- */

void FixSeaiceTimestep::count_elements()
{
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(nelem);
    memory->create(nelem, nmax, "seaice/timestep:nelem");
  }
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) nelem[i] = 0.0;
  for (int m : {FLOE_COULOMB, RIDGE})
    if (auto p = contacts(m)) p->count_contacts(nelem);
  SeaiceCompat::reverse_comm(comm, this);
  auto bond = dynamic_cast<BondSeaiceBeam *>(force->bond_match("seaice_beam"));
  for (int i = 0; i < nlocal; i++)
    nelem[i] = std::fmax(1.0, nelem[i] + (bond ? bond->bonds_at(i) : 0.0));
  SeaiceCompat::forward_comm(comm, this);
}

/* ---------------------------------------------------------------------- */

double FixSeaiceTimestep::beam_omega2(const SeaiceBeam::Beam &bm, double len, double ma, double mb,
                                      double ia, double ib, bool dim3)
{
  // axial: two masses on a spring
  double w2 = bm.ka * (1.0 / ma + 1.0 / mb);
  // twist: two rotors on a torsion spring
  if (dim3) w2 = std::fmax(w2, bm.ktw * (1.0 / ia + 1.0 / ib));
  // bending in one plane (3d: two like planes), q = (v_a, theta_a, v_b, theta_b): the end
  // rotations relative to the chord psi = theta - (v_b - v_a)/L = B q, and
  // U = 1/2 psi^T C psi with C = [[c1, c2], [c2, c1]], the bond's energy form
  Eigen::Matrix<double, 2, 4> bmat;
  bmat << 1.0 / len, 1.0, -1.0 / len, 0.0, 1.0 / len, 0.0, -1.0 / len, 1.0;
  const double c1 = SeaiceBeam::bending_c1(bm), c2 = SeaiceBeam::bending_c2(bm);
  Eigen::Matrix2d cmat;
  cmat << c1, c2, c2, c1;
  const Eigen::Matrix4d kmat = bmat.transpose() * cmat * bmat;
  // K v = w^2 M v with M = diag(ma, ia, mb, ib): the symmetric M^-1/2 K M^-1/2
  const Eigen::Vector4d s(1.0 / std::sqrt(ma), 1.0 / std::sqrt(ia), 1.0 / std::sqrt(mb),
                          1.0 / std::sqrt(ib));
  const Eigen::Matrix4d a = s.asDiagonal() * kmat * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(a, Eigen::EigenvaluesOnly);
  return std::fmax(w2, eig.eigenvalues().maxCoeff());
}

/* ----------------------------------------------------------------------
   values: [1] dt_crit (s), [2] dt / dt_crit, [3] the binding mechanism (0 none, 1 bonds,
   2 floe_coulomb, 3 ridge, 4 buoyancy), [4], [5] the atoms that set it, [6]-[9] dt_crit of
   bonds, floe_coulomb, ridge, buoyancy (inf when absent)
------------------------------------------------------------------------- */

void FixSeaiceTimestep::check(bool report)
{
  count_elements();
  Seaice::StepLimit local[NMECH];
  auto bond = dynamic_cast<BondSeaiceBeam *>(force->bond_match("seaice_beam"));
  if (bond) local[BOND] = bond->stable_step(groupbit, icoef, nelem);
  for (int m : {FLOE_COULOMB, RIDGE})
    if (auto p = contacts(m)) local[m] = p->stable_step(groupbit, icoef, nelem);
  for (int n = 0; n < modify->nfix; n++) {
    if (strcmp(modify->fix[n]->style, "buoyancy/drag") != 0) continue;
    auto f = dynamic_cast<FixBuoyancyDrag *>(modify->fix[n]);
    if (!f) continue;
    const Seaice::StepLimit b = f->stable_step(groupbit, icoef);
    local[BUOYANCY].consider(b.omega2, b.id[0], b.id[1]);
  }

  // the binding mechanism: the largest omega^2.  The two-atom elements (bonds, contacts)
  // bound the omega^2 of the system without buoyancy; its springs to the sea level, on the
  // same masses, add at most their largest omega^2 (Rayleigh quotients add)
  int which = NONE;
  Seaice::StepLimit all[NMECH];
  double w2max = 0.0, elements = 0.0;
  for (int m = BOND; m < NMECH; m++) {
    all[m] = Seaice::reduce_max(lmp, local[m]);
    values[5 + m - BOND] = Seaice::critical_dt(all[m].omega2);
    if (m != BUOYANCY) elements = std::fmax(elements, all[m].omega2);
    if (all[m].omega2 > w2max) {
      w2max = all[m].omega2;
      which = m;
    }
  }
  const double dtc = Seaice::critical_dt(elements + all[BUOYANCY].omega2);
  const double dt = update->dt;
  values[0] = dtc;
  values[1] = (which == NONE) ? 0.0 : dt / dtc;
  values[2] = which;
  values[3] = (which == NONE) ? 0.0 : (double)all[which].id[0];
  values[4] = (which == NONE) ? 0.0 : (double)all[which].id[1];
  checked = update->ntimestep;

  if (!report || action == QUIET || which == NONE) return;
  if (!(dt > safety * dtc)) {
    warned = false;
    return;
  }
  const tagint *id = all[which].id;
  const std::string what = std::string(MECHANISM[which]) + " (" +
                           (id[1] ? "atoms " + std::to_string(id[0]) + " " + std::to_string(id[1])
                                  : "atom " + std::to_string(id[0])) +
                           ")";
  const std::string msg = "Fix seaice/timestep: on step " + std::to_string(update->ntimestep) +
                          " the timestep " + Seaice::gnum(dt) + " s is " + Seaice::gnum(dt / dtc) +
                          " times the critical timestep " + Seaice::gnum(dtc) + " s of " + what +
                          ", above the safety fraction " + Seaice::gnum(safety) +
                          ": use a timestep <= " + Seaice::gnum(safety * dtc) + " s";
  if (action == ERROR) error->all(FLERR, msg);
  if (!warned && comm->me == 0) error->warning(FLERR, msg);
  warned = true;
}
