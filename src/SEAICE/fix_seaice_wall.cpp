/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   fix seaice/wall: a moving plane wall for plan-view floe fields.  The
   floe i of radius r_i and thickness h_i overlaps the wall by
   delta = r_i - s (x_i - x_w) (s = +1 for a wall closing the low side);
   the wall pushes it along s with k_n delta - gamma_n v_n, k_n = E h_i,
   never pulling.  With friction, the contact point's slip along the wall
   meets -min(mu F_n, gamma_t |slip|) (gamma_t = sqrt(k_n m_i)).  The wall
   moves at a constant velocity, or, pushed by a constant force, as a mass,
   or by a servo that holds a normal force: each step it corrects a fraction
   of the force error over the stiffness of its contacts.  Floes of a carry
   group are glued to it (moved with it; the ice's pair force on them is a
   force on the wall).
   For the energy ledger: the wall's work F v_w, the energy k_n delta^2 / 2
   in its springs, and what its dashpot and friction take out,
   (k_n delta - F_n) v_n + |F_t slip| per floe and step.
------------------------------------------------------------------------- */

#include "fix_seaice_wall.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "seaice_cite.h"
#include "seaice_thickness.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ----------------------------------------------------------------------
   fix ID group seaice/wall face position E keyword value ...
   face = xlo | xhi | ylo | yhi; keywords: vel v, slide v, zeta z, mu m, force F, mass M,
   servo F, gain a, vmax v, carry group, thickness name
------------------------------------------------------------------------- */

FixSeaiceWall::FixSeaiceWall(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), axis(0), side(1.0), pos(0.0), pos_step(0), vnormal(0.0), vslide(0.0),
      youngs(0.0), zeta(0.0), mu(0.0), push(0.0), wall_mass(0.0), servo(0.0), gain(0.05), vmax(0.0),
      vservo(0.0), carry(-1), carrybit(0), thickness_name("thickness"),
      ithickness(-1), local{0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, force_old{0.0, 0.0}, work(0.0),
      dissipated(0.0), all{0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, all_step(-1)
{
  Seaice::cite(lmp);
  Seaice::require_si(lmp, "Fix seaice/wall");
  if (domain->dimension != 2)
    error->all(FLERR, "Fix seaice/wall is a plan-view style: it requires dimension 2");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix seaice/wall requires an atom style with radius, rmass, omega and "
                      "torque (e.g. atom_style sphere)");
  if (narg < 6)
    error->all(FLERR, "Illegal fix seaice/wall: needs face (xlo, xhi, ylo or yhi), position and E");
  const std::string face = arg[3];
  if (face == "xlo" || face == "xhi")
    axis = 0;
  else if (face == "ylo" || face == "yhi")
    axis = 1;
  else
    error->all(FLERR, "Illegal fix seaice/wall face '" + face + "': must be xlo, xhi, ylo or yhi");
  side = (face[1] == 'l') ? 1.0 : -1.0;
  pos = utils::numeric(FLERR, arg[4], false, lmp);
  youngs = utils::numeric(FLERR, arg[5], false, lmp);
  if (!(youngs > 0.0))
    error->all(FLERR, "Illegal fix seaice/wall Young's modulus E = " + std::string(arg[5]) +
                          ": must be > 0 (Pa)");
  for (int iarg = 6; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) error->all(FLERR, "Illegal fix seaice/wall: " + key + " needs a value");
    if (key == "thickness") {
      thickness_name = Seaice::thickness_name(lmp, "Fix seaice/wall", arg[iarg + 1]);
      continue;
    }
    if (key == "carry") {
      carry = group->find(arg[iarg + 1]);
      if (carry < 0)
        error->all(FLERR, "Illegal fix seaice/wall carry " + std::string(arg[iarg + 1]) +
                              ": no such group");
      carrybit = group->bitmask[carry];
      continue;
    }
    const double v = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (key == "vel")
      vnormal = v;
    else if (key == "slide")
      vslide = v;
    else if (key == "zeta" || key == "mu") {
      if (v < 0.0)
        error->all(FLERR,
                   "Illegal fix seaice/wall " + key + " " + arg[iarg + 1] + ": must be >= 0");
      (key == "zeta" ? zeta : mu) = v;
    } else if (key == "force" || key == "mass" || key == "servo" || key == "vmax") {
      if (!(v > 0.0))
        error->all(FLERR, "Illegal fix seaice/wall " + key + " " + arg[iarg + 1] + ": must be > 0");
      (key == "force" ? push : key == "mass" ? wall_mass : key == "servo" ? servo : vmax) = v;
    } else if (key == "gain") {
      if (!(v > 0.0 && v <= 1.0))
        error->all(FLERR, "Illegal fix seaice/wall gain " + std::string(arg[iarg + 1]) +
                              ": must be > 0 and <= 1 (the servo's stability limit)");
      gain = v;
    } else
      error->all(FLERR, "Illegal fix seaice/wall keyword '" + key +
                            "': must be vel, slide, zeta, mu, force, mass, servo, gain, vmax, "
                            "carry or thickness");
  }
  if (push > 0.0 && servo > 0.0)
    error->all(FLERR, "Illegal fix seaice/wall: force and servo exclude each other");
  if (servo > 0.0 && !(vmax > 0.0))
    error->all(FLERR, "Illegal fix seaice/wall servo: needs vmax (the wall's top speed, m/s)");
  pos_step = update->ntimestep;
  vservo = side * vnormal;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 8;
  global_freq = 1;
  extscalar = 1;
  extvector = 0;
  restart_global = 1;
  dynamic_group_allow = 1;
}

int FixSeaiceWall::setmask()
{
  return POST_FORCE | INITIAL_INTEGRATE;
}

void FixSeaiceWall::init()
{
  ithickness = Seaice::find_thickness(lmp, "Fix seaice/wall", thickness_name);
  // a pushed wall without a mass weighs as much as the floes of its group (Granular.jl's)
  if ((push > 0.0 || servo > 0.0) && !(wall_mass > 0.0)) {
    wall_mass = group->mass(igroup);
    if (!(wall_mass > 0.0))
      error->all(FLERR, std::string("Fix seaice/wall ") + (push > 0.0 ? "force" : "servo") +
                            ": the group has no mass; give the wall a mass");
  }
}

void FixSeaiceWall::setup(int /*vflag*/)
{
  post_force(0);
}

/* ----------------------------------------------------------------------
   the carried floes move with the wall, by this step's displacement of it
------------------------------------------------------------------------- */

void FixSeaiceWall::initial_integrate(int /*vflag*/)
{
  if (carry < 0) return;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const int *mask = atom->mask;
  const int t = 1 - axis;
  const double dt = update->dt;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & carrybit)) continue;
    x[i][axis] += vnormal * dt;
    x[i][t] += vslide * dt;
    v[i][axis] = vnormal;
    v[i][t] = vslide;
    v[i][2] = 0.0;
    omega[i][0] = omega[i][1] = omega[i][2] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   the position at this step: moved by v dt per step since the last
------------------------------------------------------------------------- */

void FixSeaiceWall::advance()
{
  const bigint n = update->ntimestep - pos_step;
  pos += vnormal * update->dt * static_cast<double>(n);
  pos_step = update->ntimestep;
}

void FixSeaiceWall::post_force(int /*vflag*/)
{
  advance();
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega,
         **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass, *h = atom->dvector[ithickness];
  const int *mask = atom->mask;
  const int t = 1 - axis;    // the axis along the wall
  double fnsum = 0.0, ftsum = 0.0, count = 0.0, elastic = 0.0, loss = 0.0, stiff = 0.0;
  // the carried floes: the ice's force on them is on the wall (normal: against side)
  double fncarry = 0.0, ftcarry = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & carrybit)) continue;
    const double fn = -side * f[i][axis];
    fncarry += fn;
    ftcarry += f[i][t];
    if (fn > 0.0) stiff += youngs * h[i];
  }
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || (mask[i] & carrybit)) continue;
    const double delta = radius[i] - side * (x[i][axis] - pos);
    if (!(delta > 0.0)) continue;
    const double kn = youngs * h[i];
    const double vn = side * (v[i][axis] - vnormal);    // the floe's speed away from the wall
    double fn = kn * delta;
    if (zeta > 0.0) fn -= 2.0 * zeta * sqrt(kn * rmass[i]) * vn;
    if (!(fn > 0.0)) fn = 0.0;
    // the spring's energy; the dashpot's loss, also where the force is cut at 0 (then the
    // spring's energy goes as the floe leaves)
    elastic += 0.5 * kn * delta * delta;
    loss += (kn * delta - fn) * vn;
    f[i][axis] += side * fn;
    fnsum += fn;
    count += 1.0;
    // the force's response to the wall's next displacement: the spring and the dashpot
    stiff += kn + 2.0 * zeta * sqrt(kn * rmass[i]) / update->dt;
    if (mu > 0.0) {
      // the contact point lies at -side r along the axis; in the direction t = side e_other
      // (x: +y for xlo), its velocity is v_t - r omega_z, the wall's side * vslide
      const double tsign = (axis == 0) ? side : -side;
      const double slip = tsign * (v[i][t] - vslide) - radius[i] * omega[i][2];
      const double ft =
          -std::copysign(std::min(mu * fn, sqrt(kn * rmass[i]) * std::fabs(slip)), slip);
      f[i][t] += tsign * ft;
      torque[i][2] -= radius[i] * ft;
      ftsum += tsign * ft;
      loss -= ft * slip;
    }
  }
  // the ice on the wall: minus the forces on the floes; the wall's power is the floes' force
  // times the wall's velocity
  local[0] = fnsum + fncarry;
  local[1] = ftcarry - ftsum;
  local[2] = count;
  local[3] = elastic;
  local[4] = loss;
  local[5] = stiff;
  // the work over the step: the mean of the forces on the floes at its two ends times the
  // wall's displacement in it (vnormal is the velocity that moved the wall to this step's
  // position; a pushed wall's velocity changes below, after its force is known)
  if (!update->setupflag) {
    work += 0.5 * update->dt *
            ((force_old[0] + side * fnsum) * vnormal + (force_old[1] + ftsum) * vslide);
    dissipated += loss * update->dt;
  }
  force_old[0] = side * fnsum;
  force_old[1] = ftsum;
  all_step = -1;    // the sums of all ranks are made again when asked
  // a pushed wall: its velocity from the push less the ice's normal force (the position of
  // the next step then moves with it: symplectic Euler)
  if (push > 0.0 && !update->setupflag) {
    double fice;
    MPI_Allreduce(&local[0], &fice, 1, MPI_DOUBLE, MPI_SUM, world);
    vnormal += side * (push - fice) / wall_mass * update->dt;
  }
  // a servo: the next step's velocity inwards is the integral of the force error over the
  // wall's mass (vservo: the pushed wall's law, no error left on average) plus the fraction
  // gain of the error over the stiffness of the wall's contacts (the error of this step), at
  // most vmax (and vmax towards the field untouched)
  if (servo > 0.0 && !update->setupflag) {
    double mine[2] = {local[0], local[5]}, sum[2];
    MPI_Allreduce(mine, sum, 2, MPI_DOUBLE, MPI_SUM, world);
    const double err = servo - sum[0];
    double vin = vmax;
    if (sum[1] > 0.0) {
      vservo = std::max(-vmax, std::min(vmax, vservo + err / wall_mass * update->dt));
      vin = vservo + gain * err / (sum[1] * update->dt);
    }
    vnormal = side * std::max(-vmax, std::min(vmax, vin));
  }
}

double FixSeaiceWall::spring_energy(int i, double r, double h) const
{
  if (!(atom->mask[i] & groupbit) || (atom->mask[i] & carrybit)) return 0.0;
  const double now = pos + vnormal * update->dt * static_cast<double>(update->ntimestep - pos_step);
  const double delta = r - side * (atom->x[i][axis] - now);
  return (delta > 0.0) ? 0.5 * youngs * h * delta * delta : 0.0;
}

void FixSeaiceWall::reduce()
{
  if (all_step == update->ntimestep) return;
  double mine[6] = {local[0], local[1], local[2], work, local[3], dissipated};
  MPI_Allreduce(mine, all, 6, MPI_DOUBLE, MPI_SUM, world);
  all_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   scalar: the normal force of the ice on the wall (N); vector: (1) that force, (2) the
   tangential force of the ice on the wall along +x or +y (N), (3) the wall's position (m),
   (4) the floes touching it, (5) the work the wall has done on the ice (J), (6) the wall's
   velocity along its axis (m/s), (7) the elastic energy in its springs now (J), (8) the
   energy its dashpot and friction have taken out so far (J)
------------------------------------------------------------------------- */

double FixSeaiceWall::compute_scalar()
{
  reduce();
  return all[0];
}

double FixSeaiceWall::compute_vector(int n)
{
  reduce();
  if (n == 2) return pos;
  if (n == 3) return all[2];
  if (n == 4) return all[3];
  if (n == 5) return vnormal;
  if (n >= 6) return all[n - 2];
  return all[n];
}

/* ---------------------------------------------------------------------- */

void FixSeaiceWall::write_restart(FILE *fp)
{
  double mine[2] = {work, dissipated}, w[2];
  MPI_Allreduce(mine, w, 2, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    // the number of values first, so that another version's record is refused on read
    const double v[RESTART_VALUES + 1] = {
        RESTART_VALUES, pos, static_cast<double>(pos_step), w[0], vnormal, w[1], vservo};
    int size = sizeof(v);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(v, sizeof(double), RESTART_VALUES + 1, fp);
  }
}

void FixSeaiceWall::restart(char *buf)
{
  double n;
  memcpy(&n, buf, sizeof(double));
  if (n != RESTART_VALUES)
    error->all(FLERR,
               "Fix seaice/wall {}: the restart file holds a wall state of another "
               "version of the package; start from a data file instead",
               id);
  double v[RESTART_VALUES];
  memcpy(v, buf + sizeof(double), sizeof(v));
  pos = v[0];
  vnormal = v[3];
  vservo = v[5];
  pos_step = static_cast<bigint>(v[1]);
  // the sums of all ranks, counted once
  work = (comm->me == 0) ? v[2] : 0.0;
  dissipated = (comm->me == 0) ? v[4] : 0.0;
}
