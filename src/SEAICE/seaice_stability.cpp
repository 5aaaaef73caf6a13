/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "seaice_stability.h"

#include "atom.h"
#include "bond_seaice_beam.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_buoyancy_drag.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "seaice_contact.h"
#include "seaice_contact_pair.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::Seaice;

std::string Seaice::gnum(double x)
{
  char buf[32];
  snprintf(buf, sizeof(buf), "%.6g", x);
  return buf;
}

StepLimit Seaice::reduce_max(LAMMPS *lmp, const StepLimit &local)
{
  struct {
    double value;
    int rank;
  } in = {local.omega2, lmp->comm->me}, out;
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, lmp->world);
  StepLimit all;
  all.omega2 = out.value;
  all.id[0] = local.id[0];
  all.id[1] = local.id[1];
  MPI_Bcast(all.id, 2, MPI_LMP_TAGINT, out.rank, lmp->world);
  return all;
}

double Seaice::inertia_coef(LAMMPS *lmp, const std::string &style, const std::string &value)
{
  if (value == "disc") return 0.5;
  if (value == "sphere") return 0.4;
  lmp->error->all(FLERR, "Illegal " + style + " inertia '" + value + "': must be disc or sphere");
  return 0.0;
}

int Seaice::simd_setting(LAMMPS *lmp, const std::string &style, const std::string &value)
{
  if (value == "yes") return 1;
  if (value == "no") return 0;
  if (value != "avx2")
    lmp->error->all(FLERR,
                    "Illegal " + style + " simd value '" + value + "': must be yes, no or avx2");
  if (!have_avx2())
    lmp->error->all(FLERR, "Illegal " + style +
                               " simd avx2: this processor (or this build) has no AVX2 kernels; "
                               "use simd yes or no");
  return 2;
}

int Seaice::simd_kernels(LAMMPS *lmp, const std::string &style, int setting)
{
  const int kernels = (setting == 1 && have_avx512()) ? 1 : (setting && have_avx2()) ? 2 : 0;
  const char *names[] = {"any processor", "AVX-512", "AVX2"}, *words[] = {"no", "yes", "avx2"};
  if (lmp->comm->me == 0)
    utils::logmesg(lmp, "{}: simd {}, the kernels compiled for {}\n", style, words[setting],
                   names[kernels]);
  return kernels;
}

void StepCheck::setup(LAMMPS *lmp, const StepLimit &limit)
{
  const StepLimit w = reduce_max(lmp, limit);
  const double dt = lmp->update->dt;
  if (dt < 0.0)
    lmp->error->all(FLERR, style + ": the timestep " + gnum(dt) +
                               " s is negative: its dampers and integrators would run backwards "
                               "and feed energy in; use a timestep > 0");
  dtc = critical_dt(w.omega2);
  id[0] = w.id[0];
  id[1] = w.id[1];
  if (dt >= dtc && dt != warned_dt) {
    warned_dt = dt;
    if (lmp->comm->me == 0)
      lmp->error->warning(FLERR, style + ": timestep " + gnum(dt) + " s is " + gnum(dt / dtc) +
                                     " times the critical timestep 2/omega = " + gnum(dtc) +
                                     " s of its stiffest " + element + " (" + atoms() +
                                     "): at 1 and above the run may blow up; use a timestep "
                                     "below " +
                                     gnum(0.5 * dtc) +
                                     " s (fix seaice/timestep checks all mechanisms together)");
  }
}

std::string StepCheck::atoms() const
{
  if (id[1] == id[0]) return "atom " + std::to_string(id[0]) + " and another of its type";
  return id[1] ? "atoms " + std::to_string(id[0]) + " " + std::to_string(id[1])
               : "atom " + std::to_string(id[0]);
}

// the timestep checks of the package's styles in this instance
static std::vector<const StepCheck *> all_checks(LAMMPS *lmp)
{
  std::vector<const StepCheck *> checks;
  if (auto b = dynamic_cast<BondSeaiceBeam *>(lmp->force->bond_match("seaice_beam")))
    checks.push_back(&b->timestep_check());
  for (const char *style : {"floe_coulomb", "ridge"})
    if (auto p = dynamic_cast<PairSeaiceContact *>(lmp->force->pair_match(style, 1)))
      checks.push_back(&p->timestep_check());
  for (int n = 0; n < lmp->modify->nfix; n++)
    if (auto f = dynamic_cast<FixBuoyancyDrag *>(lmp->modify->fix[n]))
      checks.push_back(&f->timestep_check());
  return checks;
}

std::string StepCheck::diagnosis(LAMMPS *lmp, const StepCheck *self)
{
  // every check's ratio of dt to its critical timestep at setup, the largest first: those
  // above 0.5 (all that can be the cause), or else the largest
  const double dt = lmp->update->dt;
  std::vector<const StepCheck *> checks = all_checks(lmp);
  if (self && std::find(checks.begin(), checks.end(), self) == checks.end()) checks.push_back(self);
  std::vector<const StepCheck *> known;
  for (const StepCheck *c : checks)
    if (std::isfinite(c->dtc)) known.push_back(c);
  if (known.empty()) return "";
  std::stable_sort(known.begin(), known.end(),
                   [](const StepCheck *a, const StepCheck *b) { return a->dtc < b->dtc; });
  std::string why;
  double smallest = known[0]->dtc;
  for (const StepCheck *c : known) {
    if (c != known[0] && dt / c->dtc <= 0.5) break;
    why += std::string(why.empty() ? "the timestep " + gnum(dt) + " s is " : "; ") +
           gnum(dt / c->dtc) + " times the critical timestep " + gnum(c->dtc) +
           " s of the stiffest " + c->element + " of " + c->style + " (" + c->atoms() + ")";
  }
  why += " at the run's setup";
  return why + (dt / smallest > 0.5
                    ? ": use a timestep below " + gnum(0.5 * smallest) + " s"
                    : ", well below it: a force, a current or a prescribed motion too large? "
                      "(fix seaice/timestep checks the assembled system)");
}

void StepCheck::blown_up(LAMMPS *lmp, const std::string &cause) const
{
  const std::string why = diagnosis(lmp, this);
  lmp->error->one(FLERR, style + ": " + cause + " on step " +
                             std::to_string(lmp->update->ntimestep) + ": the run has blown up" +
                             (why.empty() ? "" : "; " + why));
}

void StepCheck::guard_motion(LAMMPS *lmp, int groupbit, int axis) const
{
  Atom *atom = lmp->atom;
  double **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const double dt = lmp->update->dt, dt2 = dt * dt;
  // the squared displacement along the axis, or in all directions
  auto moved2 = [&](int i) {
    if (axis >= 0) return v[i][axis] * v[i][axis] * dt2;
    return (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]) * dt2;
  };
  // the squared turn, none counted along an axis
  auto turned2 = [&](int i) {
    if (axis >= 0) return 0.0;
    return (omega[i][0] * omega[i][0] + omega[i][1] * omega[i][1] + omega[i][2] * omega[i][2]) *
           dt2;
  };
  // squared: d^2 > r^2 / 4, turn^2 > 1/4
  int bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    bad +=
        (mask[i] & groupbit) && (4.0 * moved2(i) > radius[i] * radius[i] || 4.0 * turned2(i) > 1.0);
  if (!bad) return;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double d = sqrt(moved2(i)), turn = sqrt(turned2(i));
    if (2.0 * d > radius[i])
      blown_up(lmp, "atom " + std::to_string(atom->tag[i]) + " moves " + gnum(d / radius[i]) +
                        " times its radius" + (axis >= 0 ? " vertically" : "") +
                        " in one step (speed " + gnum(d / dt) + " m/s)");
    if (2.0 * turn > 1.0)
      blown_up(lmp, "atom " + std::to_string(atom->tag[i]) + " turns by " + gnum(turn) +
                        " rad in one step");
  }
}

void Seaice::kinetic_energy(LAMMPS *lmp, int groupbit, double icoef, double &trans, double &rot)
{
  Atom *atom = lmp->atom;
  double **v = atom->v, **omega = atom->omega;
  const double *rmass = atom->rmass, *radius = atom->radius;
  trans = rot = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    trans += rmass[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    rot += icoef * rmass[i] * radius[i] * radius[i] *
           (omega[i][0] * omega[i][0] + omega[i][1] * omega[i][1] + omega[i][2] * omega[i][2]);
  }
  trans *= 0.5 * lmp->force->mvv2e;
  rot *= 0.5 * lmp->force->mvv2e;
}

void Seaice::check_finite(LAMMPS *lmp, const char *style, int groupbit)
{
  // local atoms, then the ghosts (the copies of other ranks' atoms that this rank's bonds
  // and contacts read: their forces here are partial, not checked)
  Atom *atom = lmp->atom;
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal + atom->nghost; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const bool xok = std::isfinite(x[i][0] + x[i][1] + x[i][2]);
    const bool vok = std::isfinite(v[i][0] + v[i][1] + v[i][2]);
    if (xok && vok && (i >= nlocal || std::isfinite(f[i][0] + f[i][1] + f[i][2]))) continue;
    lmp->error->one(FLERR, std::string(style) + ": atom " + std::to_string(atom->tag[i]) +
                               (i >= nlocal ? " (a ghost here)" : "") + " has a non-finite " +
                               (!xok   ? "position"
                                : !vok ? "velocity"
                                       : "force") +
                               " on step " + std::to_string(lmp->update->ntimestep) +
                               ": the run has blown up (the timestep too large for the stiffest "
                               "bond or contact? fix seaice/timestep reports it; or a force, "
                               "current or wind of inf)");
  }
}

// the speed of atom i (a local or ghost index: the contact styles need comm_modify vel yes)
static double speed(LAMMPS *lmp, int i)
{
  const double *v = lmp->atom->v[i];
  return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

// the fastest atom this rank sees (local or ghost) that a fix move drives, or "" if none
static std::string fastest_prescribed(LAMMPS *lmp)
{
  Atom *atom = lmp->atom;
  const Fix *by = nullptr;
  int fastest = -1;
  for (int n = 0; n < lmp->modify->nfix; n++) {
    const Fix *f = lmp->modify->fix[n];
    if (strcmp(f->style, "move") != 0) continue;
    for (int i = 0; i < atom->nlocal + atom->nghost; i++)
      if ((atom->mask[i] & f->groupbit) && (fastest < 0 || speed(lmp, i) > speed(lmp, fastest))) {
        fastest = i;
        by = f;
      }
  }
  if (!by) return "";
  return "; the fastest prescribed motion here: fix " + std::string(by->id) +
         " (move) moves atom " + std::to_string(atom->tag[fastest]) + " at " +
         gnum(speed(lmp, fastest)) + " m/s";
}

void Seaice::coincident_error(LAMMPS *lmp, const char *style, int i, int j)
{
  const std::string why = StepCheck::diagnosis(lmp, nullptr);
  lmp->error->one(
      FLERR, std::string("Pair ") + style + ": atoms " + std::to_string(lmp->atom->tag[i]) +
                 " and " + std::to_string(lmp->atom->tag[j]) +
                 " are at the same position on step " + std::to_string(lmp->update->ntimestep) +
                 " (at " + gnum(speed(lmp, i)) + " and " + gnum(speed(lmp, j)) +
                 " m/s): their contact has no direction.  Placed there: remove or move "
                 "one of them; brought there by the run: it has blown up, or a "
                 "prescribed motion is too fast (fix move without 'units box' moves "
                 "in lattice units)" +
                 fastest_prescribed(lmp) + (why.empty() ? "" : "; " + why));
}
