/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   pair_style floe_coulomb: elastic, frictional contacts between unbonded
   ice particles (2d disks or 3d spheres), stiffness from Young's modulus,
   tangential spring with history and a Coulomb limit, damping as a fraction
   of critical, and the energy dissipated by friction and damping.
------------------------------------------------------------------------- */

#include "pair_floe_coulomb.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "bond.h"
#include "fix.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "seaice_compat.h"
#include "seaice_pair_common.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using MathConst::MY_PI;

/* ---------------------------------------------------------------------- */

PairFloeCoulomb::PairFloeCoulomb(LAMMPS *lmp)
    : PairSeaiceContact(lmp, "floe_coulomb", "NEIGH_HISTORY_FLOE_COULOMB", 3, 7, 2,
                        "SEAICE_FLOE_HEAT", "floe_heat_fric", "floe_heat_damp"),
      width(1.0), dissipation(1), hertz(0), any_damped(true), any_friction(true),
      freeze_group_bit(0), bonds_broken_seen(0)
{
  coeff_arrays = {&youngs, &poisson, &friction, &zeta_n, &zeta_t};
  counters = {0, 1};    // the dissipated energies: friction, damping
}

/* ----------------------------------------------------------------------
   pair_style floe_coulomb [width w] [normal hooke|hertz] [heat yes|no] [dissipation yes|no]
------------------------------------------------------------------------- */

void PairFloeCoulomb::settings(int narg, char **arg)
{
  width = 1.0;
  heat = 0;
  dissipation = 1;
  hertz = 0;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "width") == 0) {
      if (iarg + 1 >= narg)
        error->all(FLERR, "Illegal pair_style floe_coulomb: width needs a value");
      width = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (width <= 0.0)
        error->all(FLERR, "Illegal pair_style floe_coulomb width " + std::string(arg[iarg + 1]) +
                              ": must be > 0");
      iarg += 2;
    } else if (strcmp(arg[iarg], "normal") == 0) {
      if (iarg + 1 >= narg)
        error->all(FLERR, "Illegal pair_style floe_coulomb: normal needs hooke or hertz");
      if (strcmp(arg[iarg + 1], "hooke") == 0)
        hertz = 0;
      else if (strcmp(arg[iarg + 1], "hertz") == 0)
        hertz = 1;
      else
        error->all(FLERR, "Illegal pair_style floe_coulomb normal '" + std::string(arg[iarg + 1]) +
                              "': must be hooke or hertz");
      iarg += 2;
    } else if (strcmp(arg[iarg], "heat") == 0 || strcmp(arg[iarg], "dissipation") == 0) {
      if (iarg + 1 >= narg)
        error->all(FLERR, std::string("Illegal pair_style floe_coulomb: ") + arg[iarg] +
                              " needs yes or no");
      int flag = -1;
      if (strcmp(arg[iarg + 1], "yes") == 0) flag = 1;
      if (strcmp(arg[iarg + 1], "no") == 0) flag = 0;
      if (flag < 0)
        error->all(FLERR, std::string("Illegal pair_style floe_coulomb ") + arg[iarg] + " value '" +
                              arg[iarg + 1] + "': must be yes or no");
      (strcmp(arg[iarg], "heat") == 0 ? heat : dissipation) = flag;
      iarg += 2;
    } else
      error->all(FLERR, "Illegal pair_style floe_coulomb keyword '" + std::string(arg[iarg]) + "'");
  }
  if (heat && !dissipation)
    error->all(FLERR, "Illegal pair_style floe_coulomb: heat yes needs dissipation yes");
  // per-atom heat in d_floe_heat_fric, d_floe_heat_damp: made now, so that computes and dumps
  // can name them before the first run
  if (heat && domain->box_exist) heat_tally.attach(lmp, "floe_coulomb");
}

/* ----------------------------------------------------------------------
   pair_coeff I J E nu mu zeta_n [zeta_t]
------------------------------------------------------------------------- */

void PairFloeCoulomb::coeff(int narg, char **arg)
{
  if (narg != 6 && narg != 7)
    error->all(FLERR, "Incorrect args for pair coefficients: pair_coeff I J E nu mu zeta_n "
                      "[zeta_t] for pair_style floe_coulomb");
  const double e = utils::numeric(FLERR, arg[2], false, lmp);
  const double nu = utils::numeric(FLERR, arg[3], false, lmp);
  const double mu = utils::numeric(FLERR, arg[4], false, lmp);
  const double zn = utils::numeric(FLERR, arg[5], false, lmp);
  const double zt = (narg == 7) ? utils::numeric(FLERR, arg[6], false, lmp) : zn;
  set_coeffs(arg, e, nu, mu, zn, zt);
}

/* ---------------------------------------------------------------------- */

void PairFloeCoulomb::init_style()
{
  if (hertz && domain->dimension != 3)
    error->all(FLERR, "Pair floe_coulomb normal hertz is for 3d spheres (a 2d disk contact is "
                      "linear): use normal hooke");
  PairSeaiceContact::init_style();

  int ifreeze = -1;
  for (int i = 0; i < modify->nfix; i++)
    if (utils::strmatch(modify->fix[i]->style, "^freeze")) ifreeze = i;
  freeze_group_bit = (ifreeze < 0) ? 0 : modify->fix[ifreeze]->groupbit;
  any_damped = any_friction = false;    // init_one() sets them
}

/* ----------------------------------------------------------------------
   unlike types: mixed by PairSeaiceContact::mix()
------------------------------------------------------------------------- */

double PairFloeCoulomb::init_one(int i, int j)
{
  mix(i, j);
  const double nu = poisson[i][j];
  TypeLaw l = {};
  if (hertz) {
    // E* = E / (2 (1 - nu^2)) and G* = G / (2 (2 - nu)) of two like particles
    const double estar = youngs[i][j] / (2.0 * (1.0 - nu * nu));
    const double gstar = youngs[i][j] / (2.0 * (1.0 + nu)) / (2.0 * (2.0 - nu));
    l.kfac = 4.0 / 3.0 * estar;
    l.ktfac = 8.0 * gstar;
    l.dampn = 2.0 * zeta_n[i][j];
    l.dampt = 2.0 * zeta_t[i][j];
  } else {
    l.kfac = (domain->dimension == 2) ? youngs[i][j] * width : 0.5 * MY_PI * youngs[i][j];
    l.ktfac = 2.0 * (1.0 - nu) / (2.0 - nu);
    l.dampn = 2.0 * zeta_n[i][j];
    l.dampt = 2.0 * zeta_t[i][j] * sqrt(l.ktfac);
  }
  l.mu = friction[i][j];
  laws[i * ntp1 + j] = laws[j * ntp1 + i] = l;
  any_damped = any_damped || zeta_n[i][j] > 0.0 || zeta_t[i][j] > 0.0;
  any_friction = any_friction || l.mu > 0.0;
  return maxrad[i] + maxrad[j];
}

/* ----------------------------------------------------------------------
   the contact law of one pair: k_n = E w (2d) or pi E R_ij / 2 (3d),
   k_t = k_n 2(1-nu)/(2-nu), dashpots 2 zeta sqrt(m_eff k); the parts that depend only on the
   types are in kfac, ktfac, dampn, dampt (init_one)
------------------------------------------------------------------------- */

template <int DIM, int HERTZ, int DAMP>
SEAICE_INLINE void PairFloeCoulomb::law(const TypeLaw &l, double radi, double radj, double meff,
                                        double overlap, Seaice::ContactLaw &c)
{
  c.mu = l.mu;
  if (DIM == 3 && HERTZ) {
    // Hertz: F_n = 4/3 E* sqrt(R* delta) delta, k_t = 8 G* sqrt(R* delta) (Mindlin); the
    // dampers from the tangent stiffness 2 E* sqrt(R* delta)
    const double a = sqrt(std::max(overlap, 0.0) * radi * radj / (radi + radj));
    c.kn = l.kfac * a;
    c.en = 0.8 * c.kn;
    c.kt = l.ktfac * a;
    if (DAMP) {
      c.gn = l.dampn * sqrt(meff * 1.5 * c.kn);
      c.gt = l.dampt * sqrt(meff * c.kt);
    } else
      c.gn = c.gt = 0.0;
    return;
  }
  c.kn = (DIM == 2) ? l.kfac : l.kfac * 2.0 * radi * radj / (radi + radj);
  c.en = c.kn;
  c.kt = c.kn * l.ktfac;
  if (DAMP) {
    const double s = sqrt(meff * c.kn);
    c.gn = l.dampn * s;
    c.gt = l.dampt * s;
  } else
    c.gn = c.gt = 0.0;
}

// the law of the pair's types, with its dampers when it has any (outside the kernel)
template <int DIM>
void PairFloeCoulomb::law(int itype, int jtype, double radi, double radj, double meff,
                          double overlap, Seaice::ContactLaw &c) const
{
  const TypeLaw &l = type_law(itype, jtype);
  if (DIM == 3 && hertz)
    law<3, 1, 1>(l, radi, radj, meff, overlap, c);
  else
    law<DIM, 0, 1>(l, radi, radj, meff, overlap, c);
}

/* ---------------------------------------------------------------------- */

template <int DIM, int HERTZ>
PairFloeCoulomb::Eval PairFloeCoulomb::kernel(int damp, int fric, int tally)
{
  static const Eval table[8] = {
      &PairFloeCoulomb::eval<DIM, HERTZ, 0, 0, 0>, &PairFloeCoulomb::eval<DIM, HERTZ, 0, 0, 1>,
      &PairFloeCoulomb::eval<DIM, HERTZ, 0, 1, 0>, &PairFloeCoulomb::eval<DIM, HERTZ, 0, 1, 1>,
      &PairFloeCoulomb::eval<DIM, HERTZ, 1, 0, 0>, &PairFloeCoulomb::eval<DIM, HERTZ, 1, 0, 1>,
      &PairFloeCoulomb::eval<DIM, HERTZ, 1, 1, 0>, &PairFloeCoulomb::eval<DIM, HERTZ, 1, 1, 1>};
  return table[4 * damp + 2 * fric + tally];
}

void PairFloeCoulomb::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  // the features of this scene and step: dampers, friction, the dissipation tally (not in a
  // run's setup, which does not advance the springs)
  const int damp = any_damped, fric = any_friction, tally = dissipation && !update->setupflag;
  Eval eval;
  if (domain->dimension == 2)
    eval = kernel<2, 0>(damp, fric, tally);
  else if (hertz)
    eval = kernel<3, 1>(damp, fric, tally);
  else
    eval = kernel<3, 0>(damp, fric, tally);
  (this->*eval)();
  // at a run's setup: the timestep against the stiffest contact, and start overlaps
  end_of_compute();
}

/* ----------------------------------------------------------------------
   the touching, unbonded pairs: normal stiffness k_n (tangent: 3/2 k_n for Hertz), k_t with
   friction; a frozen particle has no inverse mass
------------------------------------------------------------------------- */

void PairFloeCoulomb::scan(const std::function<void(const Touch &)> &visit)
{
  if (!list || !allocated) return;
  double **x = atom->x;
  double *radius = atom->radius, *rmass = atom->rmass;
  int *type = atom->type, *mask = atom->mask;
  const int dim = domain->dimension;
  const bool bonds = (atom->molecular == 1);
  const double inf = std::numeric_limits<double>::infinity();
  Seaice::ContactLaw c;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *jlist = list->firstneigh[i];
    const bool have_bonded = bonds && (int)bonded_first.size() > i;
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (have_bonded && bonded_first[i] + jj < (int)bonded.size() && bonded[bonded_first[i] + jj])
        continue;
      double rsq = 0.0;
      for (int k = 0; k < dim; k++) rsq += (x[i][k] - x[j][k]) * (x[i][k] - x[j][k]);
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) continue;
      const double ov = radsum - sqrt(rsq);
      if (dim == 2)
        law<2>(type[i], type[j], radius[i], radius[j], 1.0, ov, c);
      else
        law<3>(type[i], type[j], radius[i], radius[j], 1.0, ov, c);
      const double kn = (dim == 3 && hertz) ? 1.5 * c.kn : c.kn;
      const double kt = (c.mu > 0.0) ? c.kt : 0.0;
      const double mi = (mask[i] & freeze_group_bit) ? inf : rmass[i];
      const double mj = (mask[j] & freeze_group_bit) ? inf : rmass[j];
      visit({i, j, kn, kt, mi, mj, ov / std::min(radius[i], radius[j])});
    }
  }
}

// The kernel, in blocks of touching pairs: a first pass over the neighbor list finds the
// touching pairs (and ends the contacts that separated), a second computes their forces.  (A
// separate pass for the distances and laws, to overlap their square roots and divisions, cost
// more in stores and reloads than it saved.)  The per-atom arrays are read through their flat
// storage (x[0] etc., 3 values per atom).
template <int DIM, int HERTZ, int DAMP, int FRIC, int TALLY> void PairFloeCoulomb::eval()
{
  const bool update_history = !update->setupflag;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const bool tally_heat = TALLY && heat;
  const bool energy = evflag && eflag_either;

  if (tally_heat) heat_tally.begin(lmp);

  // bonded pairs: flagged at each neighbor list build, and again on the step after a beam
  // bond broke (bond_style seaice_beam counts them), so that the contact takes over at once
  const bool bonds = (atom->molecular == 1);
  if (bonds) {
    int dim;
    auto nbroken = force->bond ? (bigint *)force->bond->extract("seaice_nbroken", dim) : nullptr;
    if (neighbor->ago == 0 || (nbroken && *nbroken != bonds_broken_seen)) mark_bonded();
    if (nbroken) bonds_broken_seen = *nbroken;
  }

  const int inum = list->inum;
  double efric = 0.0, edamp = 0.0;
  double fsum = 0.0;    // of the contact forces: inf or NaN when a position or velocity is
  if (inum > 0) {
    const double *__restrict x = atom->x[0];
    const double *__restrict v = atom->v[0];
    const double *__restrict omega = atom->omega[0];
    double *__restrict f = atom->f[0];
    double *__restrict torque = atom->torque[0];
    const double *__restrict radius = atom->radius;
    const double *__restrict rmass = atom->rmass;
    const int *__restrict type = atom->type;
    const int *__restrict mask = atom->mask;
    const int freeze = freeze_group_bit;
    const int *ilist = list->ilist;
    const int *numneigh = list->numneigh;
    int **firstneigh = list->firstneigh;
    int **firsttouch = fix_history->firstflag;
    double **firstshear = fix_history->firstvalue;

    // a block of touching pairs
    constexpr int BLOCK = 64;
    int bi[BLOCK], bj[BLOCK];
    double *bshear[BLOCK];
    const TypeLaw *blaw[BLOCK];
    double brsq[BLOCK];
    Seaice::ContactGeometry bg[BLOCK];    // in 2d del[2] and vtr[2] stay 0
    int n = 0;

    auto flush = [&]() {
      Seaice::ContactForce out;
      Seaice::ContactLaw c;
      for (int k = 0; k < n; k++) {
        const int i = bi[k], j = bj[k];
        const double radi = radius[i], radj = radius[j];
        Seaice::ContactGeometry &g = bg[k];
        Seaice::contact_distance(brsq[k], radi + radj, g);
        double meff = 0.0;    // only the dampers need it
        if (DAMP) {
          const double mi = rmass[i], mj = rmass[j];
          meff = mi * mj / (mi + mj);
          if (mask[i] & freeze) meff = mj;
          if (mask[j] & freeze) meff = mi;
        }
        law<DIM, HERTZ, DAMP>(*blaw[k], radi, radj, meff, g.overlap, c);
        Seaice::contact_geometry<DIM>(&v[3 * i], &v[3 * j], &omega[3 * i], &omega[3 * j], radi,
                                      radj, g);
        Seaice::contact_force<DIM, DAMP, FRIC>(c, g, bshear[k], update_history, dt, TALLY, energy,
                                               out);

        double fij[3] = {0.0, 0.0, 0.0};
        for (int d = 0; d < DIM; d++) {
          fij[d] = g.del[d] * out.ccel + out.fs[d];
          f[3 * i + d] += fij[d];
        }
        fsum += fij[0] + fij[1] + fij[2];
        const bool jown = newton_pair || j < nlocal;
        if (jown)
          for (int d = 0; d < DIM; d++) f[3 * j + d] -= fij[d];
        if (FRIC) {
          double tor[3] = {0.0, 0.0, 0.0};
          tor[2] = g.rinv * (g.del[0] * out.fs[1] - g.del[1] * out.fs[0]);
          if (DIM == 3) {
            tor[0] = g.rinv * (g.del[1] * out.fs[2] - g.del[2] * out.fs[1]);
            tor[1] = g.rinv * (g.del[2] * out.fs[0] - g.del[0] * out.fs[2]);
          }
          constexpr int d0 = (DIM == 2) ? 2 : 0;    // in 2d only the z component
          for (int d = d0; d < 3; d++) torque[3 * i + d] -= radi * tor[d];
          if (jown)
            for (int d = d0; d < 3; d++) torque[3 * j + d] -= radj * tor[d];
        }

        // a pair with a ghost j and newton off is computed on both ranks: count half here
        if (TALLY) {
          const double share = jown ? 1.0 : 0.5;
          efric += share * out.pfric;
          edamp += share * out.pdamp;
          if (tally_heat) {
            heat_tally.add(i, j, 0, out.pfric);
            heat_tally.add(i, j, 1, out.pdamp);
          }
        }
        if (evflag)
          ev_tally_xyz(i, j, nlocal, newton_pair, out.energy, 0.0, fij[0], fij[1], fij[2], g.del[0],
                       g.del[1], g.del[2]);
      }
      n = 0;
    };

    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      const TypeLaw *lawrow = &laws[type[i] * ntp1];
      const double radi = radius[i];
      const double xi[3] = {x[3 * i], x[3 * i + 1], x[3 * i + 2]};
      int *__restrict touch = firsttouch[i];
      double *__restrict allshear = firstshear[i];
      const int *jlist = firstneigh[i];
      const int jnum = numneigh[i];
      const char *bonded_ij = bonds ? &bonded[bonded_first[i]] : nullptr;

      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        double *shear = &allshear[3 * jj];
        double del[3], rsq = 0.0;
        for (int d = 0; d < DIM; d++) {
          del[d] = xi[d] - x[3 * j + d];
          rsq += del[d] * del[d];
        }
        const double radj = radius[j];
        const double radsum = radi + radj;

        if (rsq >= radsum * radsum) {
          if (!touch[jj]) continue;    // not touching before either: its spring is already 0
          // a contact that just ended: the energy left in its tangential spring is dissipated
          if (TALLY) {
            const double s2 = shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2];
            if (s2 > 0.0) {
              Seaice::ContactLaw c;
              law<DIM, HERTZ, 0>(lawrow[type[j]], radi, radj, 1.0, 0.0, c);
              const double q = 0.5 * c.kt * s2, share = (newton_pair || j < nlocal) ? 1.0 : 0.5;
              efric += share * q;
              if (tally_heat) heat_tally.add(i, j, 0, q);
            }
          }
          touch[jj] = 0;
          shear[0] = shear[1] = shear[2] = 0.0;
          continue;
        }
        if (bonded_ij && bonded_ij[jj]) {    // bonded: the bond acts, not the contact
          touch[jj] = 0;
          shear[0] = shear[1] = shear[2] = 0.0;
          continue;
        }
        if (rsq == 0.0) Seaice::coincident_error(lmp, "floe_coulomb", i, j);
        touch[jj] = 1;
        bi[n] = i;
        bj[n] = j;
        bshear[n] = shear;
        blaw[n] = &lawrow[type[j]];
        for (int d = 0; d < 3; d++) bg[n].del[d] = (d < DIM) ? del[d] : 0.0;
        bg[n].vtr[2] = 0.0;
        brsq[n] = rsq;
        if (++n == BLOCK) flush();
      }
    }
    flush();
  }

  if (!std::isfinite(fsum)) Seaice::check_finite(lmp, "Pair floe_coulomb");
  pvector[0] += efric;
  pvector[1] += edamp;
  if (tally_heat) heat_tally.finish(lmp, this);
}

/* ----------------------------------------------------------------------
   flag the neighbor pairs that are bonded (1-2 special neighbors), once per neighbor
   list build: they interact through their bond only.  LAMMPS 29Sep2021 keeps bonded pairs
   in size (granular) lists whatever special_bonds says; later versions drop them when
   the 1-2 weight is 0, and keep them (to be flagged here) when it is not.
------------------------------------------------------------------------- */

void PairFloeCoulomb::mark_bonded()
{
  tagint *tag = atom->tag;
  tagint **special = atom->special;
  int **nspecial = atom->nspecial;
  bonded_first.assign(atom->nlocal + 1, 0);
  int total = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    bonded_first[i] = total;
    total += list->numneigh[i];
  }
  bonded.assign(total, 0);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int n12 = nspecial[i][0];
    if (n12 == 0) continue;
    int *jlist = list->firstneigh[i];
    char *flag = &bonded[bonded_first[i]];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const tagint tj = tag[jlist[jj] & NEIGHMASK];
      for (int k = 0; k < n12; k++)
        if (special[i][k] == tj) flag[jj] = 1;
    }
  }
}

/* ----------------------------------------------------------------------
   one pair, read-only: returns the elastic energy; fforce * del is the normal force;
   svector = F_n, |F_t|, F_t (x,y,z), overlap, sliding (0/1)
------------------------------------------------------------------------- */

double PairFloeCoulomb::single(int i, int j, int itype, int jtype, double rsq,
                               double /*factor_coul*/, double /*factor_lj*/, double &fforce)
{
  const double radi = atom->radius[i], radj = atom->radius[j], radsum = radi + radj;
  for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
  fforce = 0.0;
  if (rsq >= radsum * radsum) return 0.0;
  if (atom->molecular == 1) {
    for (int k = 0; k < atom->nspecial[i][0]; k++)
      if (atom->special[i][k] == atom->tag[j]) return 0.0;    // bonded
  }

  Seaice::ContactGeometry g;
  double **x = atom->x;
  for (int k = 0; k < 3; k++) g.del[k] = x[i][k] - x[j][k];
  Seaice::contact_distance(rsq, radsum, g);
  const double mi = atom->rmass[i], mj = atom->rmass[j];
  double meff = mi * mj / (mi + mj);
  if (atom->mask[i] & freeze_group_bit) meff = mj;
  if (atom->mask[j] & freeze_group_bit) meff = mi;

  double shear[3];
  Seaice::stored_history(lmp, list, fix_history, i, j, 3, shear);

  Seaice::ContactLaw c;
  Seaice::ContactForce out;
  if (domain->dimension == 2) {
    Seaice::contact_geometry<2>(atom->v[i], atom->v[j], atom->omega[i], atom->omega[j], radi, radj,
                                g);
    law<2>(itype, jtype, radi, radj, meff, g.overlap, c);
    Seaice::contact_force<2>(c, g, shear, false, dt, false, true, out);
  } else {
    Seaice::contact_geometry<3>(atom->v[i], atom->v[j], atom->omega[i], atom->omega[j], radi, radj,
                                g);
    law<3>(itype, jtype, radi, radj, meff, g.overlap, c);
    Seaice::contact_force<3>(c, g, shear, false, dt, false, true, out);
  }
  fforce = out.ccel;
  svector[0] = out.ccel * g.r;
  svector[1] = sqrt(out.fs[0] * out.fs[0] + out.fs[1] * out.fs[1] + out.fs[2] * out.fs[2]);
  svector[2] = out.fs[0];
  svector[3] = out.fs[1];
  svector[4] = out.fs[2];
  svector[5] = g.overlap;
  svector[6] = Seaice::at_coulomb_limit(svector[1], c.mu * std::fabs(svector[0])) ? 1.0 : 0.0;
  return out.energy;
}

/* ---------------------------------------------------------------------- */

void PairFloeCoulomb::write_restart_settings(FILE *fp)
{
  fwrite(&width, sizeof(double), 1, fp);
  fwrite(&heat, sizeof(int), 1, fp);
  fwrite(&dissipation, sizeof(int), 1, fp);
  fwrite(&hertz, sizeof(int), 1, fp);
}

void PairFloeCoulomb::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &width, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &heat, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &dissipation, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &hertz, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&width, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&heat, 1, MPI_INT, 0, world);
  MPI_Bcast(&dissipation, 1, MPI_INT, 0, world);
  MPI_Bcast(&hertz, 1, MPI_INT, 0, world);
}
