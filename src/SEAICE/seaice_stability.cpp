/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "seaice_stability.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "lammps.h"
#include "update.h"

#include <cmath>
#include <cstdio>
#include <string>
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

void SetupWarnings::check(LAMMPS *lmp, const char *style, const StepLimit &limit,
                          const StepLimit &overlap)
{
  const StepLimit w = reduce_max(lmp, limit), o = reduce_max(lmp, overlap);
  const double dt = lmp->update->dt, dtc = critical_dt(w.omega2);
  const bool me0 = (lmp->comm->me == 0);
  if (dt > dtc && dt != warned_dt) {
    warned_dt = dt;
    if (me0)
      lmp->error->warning(
          FLERR, std::string("Pair ") + style + ": timestep " + gnum(dt) +
                     " s exceeds the critical timestep 2/omega = " + gnum(dtc) +
                     " s of its stiffest contact (atoms " + std::to_string(w.id[0]) + " " +
                     std::to_string(w.id[1]) + "): the run is unstable; use a timestep below " +
                     gnum(0.5 * dtc) + " s (fix seaice/timestep checks all mechanisms)");
  }
  if (o.omega2 > 1.0 && !warned_overlap) {
    warned_overlap = true;
    if (me0)
      lmp->error->warning(
          FLERR, std::string("Pair ") + style + ": atoms " + std::to_string(o.id[0]) + " " +
                     std::to_string(o.id[1]) + " overlap by " + gnum(o.omega2) +
                     " times the smaller radius at the start of the run: such contacts eject "
                     "the particles");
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

void Seaice::coincident_error(LAMMPS *lmp, const char *style, int i, int j)
{
  lmp->error->one(
      FLERR, std::string("Pair ") + style + ": atoms " + std::to_string(lmp->atom->tag[i]) +
                 " and " + std::to_string(lmp->atom->tag[j]) +
                 " are at the same position on step " + std::to_string(lmp->update->ntimestep) +
                 ": their contact has no direction (remove or move one of them)");
}
