/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "fix_seaice_work.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "modify.h"
#include "seaice_cite.h"
#include "seaice_stability.h"
#include "update.h"

#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixSeaiceWork::FixSeaiceWork(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), icoef(Seaice::default_inertia(domain->dimension)), wsum(0.0), power(0.0),
      ke_base(0.0), started(false)
{
  Seaice::cite(lmp);
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix seaice/work requires an atom style with radius, rmass, omega and "
                      "torque (e.g. atom_style sphere)");
  for (int iarg = 3; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (key != "inertia")
      error->all(FLERR, "Illegal fix seaice/work keyword '" + key + "': must be inertia");
    if (iarg + 1 >= narg) error->all(FLERR, "Illegal fix seaice/work inertia: needs a value");
    icoef = Seaice::inertia_coef(lmp, "fix seaice/work", arg[iarg + 1]);
  }
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  restart_global = 1;
  nevery = 1;
}

int FixSeaiceWork::setmask()
{
  return POST_FORCE | END_OF_STEP;
}

/* ----------------------------------------------------------------------
   the forces on the group are taken when this fix's post_force() runs, in the order the
   fixes were defined: the fixes whose forces the ledger counts (gravity, buoyancy/drag,
   addforce) must come before it, those that reset forces (freeze, setforce, ...) after it
------------------------------------------------------------------------- */

void FixSeaiceWork::init()
{
  // (setforce and aveforce may leave every component alone, NULL, as the two-floe deck's
  // measuring fixes do: they are the user's to order, as the doc says)
  const char *resetting[] = {"freeze", "lineforce", "planeforce"};
  const char *adding[] = {"gravity", "buoyancy/drag", "addforce"};
  int *mask = atom->mask;
  const int mine = modify->find_fix(id);
  for (int ifix = 0; ifix < modify->nfix; ifix++) {
    const Fix *other = modify->fix[ifix];
    bool resets = false, adds = false;
    for (const char *style : resetting) resets = resets || strcmp(other->style, style) == 0;
    for (const char *style : adding) adds = adds || strcmp(other->style, style) == 0;
    if (!(resets && ifix < mine) && !(adds && ifix > mine)) continue;
    int overlap = 0, any = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((mask[i] & groupbit) && (mask[i] & other->groupbit)) overlap = 1;
    MPI_Allreduce(&overlap, &any, 1, MPI_INT, MPI_MAX, world);
    if (!any) continue;
    if (resets)
      error->all(FLERR,
                 "Fix seaice/work {}: fix {} ({}) resets the forces on atoms of group {} before "
                 "this fix takes them: define fix seaice/work before it",
                 id, other->id, other->style, group->names[igroup]);
    error->all(FLERR,
               "Fix seaice/work {}: fix {} ({}) adds its forces on atoms of group {} after this "
               "fix takes them: define fix seaice/work after it",
               id, other->id, other->style, group->names[igroup]);
  }
}

void FixSeaiceWork::setup(int vflag)
{
  // a new run: the forces are evaluated afresh for the same state (no work between runs)
  post_force(vflag);
  power = stored_power();
  if (!started) {
    ke_base = kinetic();
    started = true;
  }
}

void FixSeaiceWork::post_force(int /*vflag*/)
{
  double **f = atom->f, **torque = atom->torque;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  stored.resize(6 * (size_t)nlocal);
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit)
      for (int k = 0; k < 3; k++) {
        stored[6 * i + k] = f[i][k];
        stored[6 * i + 3 + k] = torque[i][k];
      }
}

void FixSeaiceWork::end_of_step()
{
  const double now = stored_power();
  wsum -= 0.5 * update->dt * (power + now);
  power = now;
}

/* ----------------------------------------------------------------------
   sum(f.v + tau.omega) over the group's local atoms, with the forces taken by post_force()
   and the velocities now (no atom changes rank between the two)
------------------------------------------------------------------------- */

double FixSeaiceWork::stored_power() const
{
  double **v = atom->v, **omega = atom->omega;
  int *mask = atom->mask;
  double p = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      for (int k = 0; k < 3; k++)
        p += stored[6 * i + k] * v[i][k] + stored[6 * i + 3 + k] * omega[i][k];
  return p;
}

double FixSeaiceWork::kinetic() const
{
  double local[2], all[2];
  Seaice::kinetic_energy(lmp, groupbit, icoef, local[0], local[1]);
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);
  return all[0] + all[1];
}

// 1 = the work done on the scene so far (the scalar), 2 = the power against the scene's
// forces now, -sum(f.v + tau.omega) over the group
double FixSeaiceWork::compute_scalar()
{
  double all;
  MPI_Allreduce(&wsum, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all + (started ? kinetic() - ke_base : 0.0);
}

double FixSeaiceWork::compute_vector(int n)
{
  if (n == 0) return compute_scalar();
  double all;
  MPI_Allreduce(&power, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return -all;
}

/* ---------------------------------------------------------------------- */

void FixSeaiceWork::write_restart(FILE *fp)
{
  double all;
  MPI_Allreduce(&wsum, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    const double v[2] = {all, started ? ke_base : 0.0};
    int size = sizeof(v);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(v, sizeof(double), 2, fp);
  }
}

void FixSeaiceWork::restart(char *buf)
{
  double v[2];
  memcpy(v, buf, sizeof(v));
  wsum = (comm->me == 0) ? v[0] : 0.0;    // the sum of all ranks, counted once
  ke_base = v[1];
  started = true;
}
