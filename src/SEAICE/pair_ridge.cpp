/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   pair_style ridge: the fracture-toughness ridging parameterization of
   Damsgaard, Sergienko & Adcroft for plan-view models with one disk per
   floe.  Elastic-frictional contacts until the contact force reaches
   K_Ic h_min^(3/2); then, irreversibly while the contact lasts, Coulomb
   sliding on the horizontal overlap area of the two disks under the normal
   stress (rho_w - rho_i) g (h_i + h_j).
------------------------------------------------------------------------- */

#include "pair_ridge.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_neigh_history.h"
#include "fix_seaice_wall.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "seaice_cite.h"
#include "seaice_compat.h"
#include "seaice_contact_pair.h"
#include "seaice_thickness.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using MathConst::MY_PI;

// history per contact: spring or slip (x, y, z) and the failed flag (+-1: the default
// transfer of FixNeighHistory negates all values for the partner's copy)
static constexpr int NHISTORY = 4;

struct PairRidge::Pairwise {
  double f[3];              // force on i (N)
  double tor;               // torque on i is -r_i tor, on j -r_j tor (z component)
  double energy;            // elastic energy (J)
  double qintact;           // dissipated before failure: friction and damping (J)
  double qfailed;           // dissipated by post-failure sliding and released at failure (J)
  double released;          // of qfailed, the elastic energy released at failure (J)
  double area;              // horizontal overlap area A_h (m^2), after failure
  double ft, limit;         // the force that the Coulomb limit caps and that limit (N)
  double gain_i, gain_j;    // redistribute: the overlap area i and j give up this step (m^2)
  bool failed, just_failed, sliding;
};

/* ---------------------------------------------------------------------- */

PairRidge::PairRidge(LAMMPS *lmp)
    : PairSeaiceContact(lmp, "ridge", "NEIGH_HISTORY_RIDGE", NHISTORY, 8, 8, "SEAICE_RIDGE_HEAT",
                        "ridge_heat_intact", "ridge_heat_failed"),
      thickness_name("thickness"), ithickness(-1), rho_w(1000.0), gravity(9.81), persist(0),
      toughness(nullptr), nmax(0), hall(nullptr), redistribute(0), gained(nullptr), rold(nullptr),
      hold(nullptr), reverse_area(false)
{
  Seaice::require_si(lmp, "Pair ridge");
  comm_forward = 2;    // the thickness (and the radius, with redistribute)
  coeff_arrays = {&youngs, &poisson, &friction, &toughness, &zeta_n, &zeta_t};
  // the dissipated and released energies, the failures so far, the area redistributed and the
  // energy its radius changes released
  counters = {0, 1, 4, 5, 6, 7};
  overlap_note = "an intact contact this deep fails at once where K_Ic > 0 (its force is "
                 "capped) and slides; with K_Ic = 0 it ejects the particles";
}

PairRidge::~PairRidge()
{
  memory->destroy(hall);
  memory->destroy(gained);
  memory->destroy(rold);
  memory->destroy(hold);
}

/* ----------------------------------------------------------------------
   pair_style ridge [thickness name] [rho_water v] [g v] [persist yes|no] [heat yes|no]
                    [redistribute yes|no]
------------------------------------------------------------------------- */

void PairRidge::settings(int narg, char **arg)
{
  auto yesno = [&](int iarg) {
    if (iarg + 1 >= narg)
      error->all(FLERR, std::string("Illegal pair_style ridge: ") + arg[iarg] + " needs yes or no");
    if (strcmp(arg[iarg + 1], "yes") == 0) return 1;
    if (strcmp(arg[iarg + 1], "no") == 0) return 0;
    error->all(FLERR, std::string("Illegal pair_style ridge ") + arg[iarg] + " value '" +
                          arg[iarg + 1] + "': must be yes or no");
    return 0;
  };
  auto value = [&](int iarg) {
    if (iarg + 1 >= narg)
      error->all(FLERR, std::string("Illegal pair_style ridge: ") + arg[iarg] + " needs a value");
    const double v = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (v <= 0.0)
      error->all(FLERR, std::string("Illegal pair_style ridge ") + arg[iarg] + " " + arg[iarg + 1] +
                            ": must be > 0");
    return v;
  };
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "thickness") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "Illegal pair_style ridge: thickness needs a name");
      thickness_name = Seaice::thickness_name(lmp, "Pair ridge", arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "rho_water") == 0) {
      rho_w = value(iarg);
    } else if (strcmp(arg[iarg], "g") == 0) {
      gravity = value(iarg);
    } else if (strcmp(arg[iarg], "persist") == 0) {
      persist = yesno(iarg);
    } else if (strcmp(arg[iarg], "heat") == 0) {
      heat = yesno(iarg);
    } else if (strcmp(arg[iarg], "redistribute") == 0) {
      redistribute = yesno(iarg);
    } else
      error->all(FLERR, "Illegal pair_style ridge keyword '" + std::string(arg[iarg]) + "'");
    iarg += 2;
  }
  // a failed pair that persists apart keeps its history only if the neighbor build keeps
  // history for pairs beyond contact
  beyond_contact = persist;
  if (heat && domain->box_exist) heat_tally.attach(lmp, "ridge");
}

/* ----------------------------------------------------------------------
   pair_coeff I J E nu mu K_Ic [zeta_n [zeta_t]]
------------------------------------------------------------------------- */

void PairRidge::coeff(int narg, char **arg)
{
  if (narg < 6 || narg > 8)
    error->all(FLERR, "Incorrect args for pair coefficients: pair_coeff I J E nu mu K_Ic "
                      "[zeta_n [zeta_t]] for pair_style ridge");
  const double e = utils::numeric(FLERR, arg[2], false, lmp);
  const double nu = utils::numeric(FLERR, arg[3], false, lmp);
  const double mu = utils::numeric(FLERR, arg[4], false, lmp);
  const double kic = utils::numeric(FLERR, arg[5], false, lmp);
  const double zn = (narg > 6) ? utils::numeric(FLERR, arg[6], false, lmp) : 0.0;
  const double zt = (narg > 7) ? utils::numeric(FLERR, arg[7], false, lmp) : zn;
  if (kic < 0.0)
    error->all(FLERR, "Pair ridge: fracture toughness K_Ic = " + std::string(arg[5]) +
                          " must be >= 0 (Pa m^1/2; 0 disables failure)");
  if (!allocated) allocate();
  set_coeffs(arg, e, nu, mu, zn, zt, {{toughness, kic}});
}

/* ---------------------------------------------------------------------- */

void PairRidge::init_style()
{
  if (domain->dimension != 2)
    error->all(FLERR, "Pair ridge is a plan-view style: it requires dimension 2");
  ithickness = Seaice::find_thickness(lmp, "Pair ridge", thickness_name);
  int bad = 0;
  double *h = atom->dvector[ithickness];
  for (int i = 0; i < atom->nlocal; i++)
    if (!(h[i] > 0.0)) bad++;
  int allbad;
  MPI_Allreduce(&bad, &allbad, 1, MPI_INT, MPI_SUM, world);
  if (allbad)
    error->all(FLERR, "Pair ridge: " + std::to_string(allbad) + " floes have a thickness d_" +
                          thickness_name + " <= 0");

  // redistribute: the plane walls whose springs a floe's new radius and thickness change
  walls.clear();
  for (int n = 0; n < modify->nfix; n++)
    if (auto w = dynamic_cast<FixSeaiceWall *>(modify->fix[n])) walls.push_back(w);

  PairSeaiceContact::init_style();
}

/* ----------------------------------------------------------------------
   unlike types: mixed by PairSeaiceContact::mix() (K_Ic the smaller)
------------------------------------------------------------------------- */

double PairRidge::init_one(int i, int j)
{
  mix(i, j);
  const double nu = poisson[i][j];
  TypeLaw l;
  l.kfac = youngs[i][j];    // k_n = E h_min
  l.ktfac = kt_over_kn(nu);
  l.dampn = 2.0 * zeta_n[i][j];
  l.dampt = 2.0 * zeta_t[i][j] * sqrt(l.ktfac);
  l.mu = friction[i][j];
  l.kic = toughness[i][j];
  laws[i * ntp1 + j] = laws[j * ntp1 + i] = l;
  return maxrad[i] + maxrad[j];
}

/* ----------------------------------------------------------------------
   A_h: the lens where two disks overlap; the small disk when it lies inside the large.
   The lens is the two circular segments beyond the common chord (half-length h, at a_k from
   centre k; h^2 from the product of the four differences, without cancellation).  The minor
   segment of a disk of radius r, of half-angle alpha with sin(alpha) = s = h/r, is
   r^2 alpha - |a| h: for s <= 0.1, where the two terms cancel, its series
   2 h^3/r sum_n c_n s^2n / (2n+3), c_n = (2n choose n)/4^n (eight terms reach round-off);
   alpha from asin(s) below 45 degrees, acos(|a|/r) above.  A centre inside the other disk
   (a_k < 0) has the major segment, pi r^2 less the minor one.
------------------------------------------------------------------------- */

double PairRidge::overlap_area(double ri, double rj, double d)
{
  if (d >= ri + rj) return 0.0;
  const double rmin = std::min(ri, rj), rmax = std::max(ri, rj);
  if (d <= rmax - rmin) return MY_PI * rmin * rmin;
  const double h2 = (ri + rj - d) * (d + ri - rj) * (d - ri + rj) * (d + ri + rj) / (4.0 * d * d);
  const double h = sqrt(h2);
  auto segment = [&](double r, double a) {
    const double s2 = h2 / (r * r), b = std::fabs(a);
    double minor;
    if (s2 <= 0.01) {
      static constexpr double g[8] = {1.0 / 3,     1.0 / 10,    3.0 / 56,      5.0 / 144,
                                      35.0 / 1408, 63.0 / 3328, 231.0 / 15360, 429.0 / 34816};
      double sum = g[7];
      for (int n = 6; n >= 0; n--) sum = sum * s2 + g[n];
      minor = 2.0 * h2 * h / r * sum;
    } else
      minor = r * r * (s2 <= 0.5 ? asin(h / r) : acos(std::min(b / r, 1.0))) - b * h;
    return (a >= 0.0) ? minor : MY_PI * r * r - minor;
  };
  const double ai = 0.5 * (d * d + ri * ri - rj * rj) / d;
  return segment(ri, ai) + segment(rj, d - ai);
}

/* ----------------------------------------------------------------------
   the force of one touching pair; g: its del, r, rinv, rsqinv and overlap (contact_distance);
   shear = its history (4 values), advanced when update; tally: the dissipated energies
------------------------------------------------------------------------- */

SEAICE_INLINE void PairRidge::interact(int i, int j, const TypeLaw &l, Seaice::ContactGeometry &g,
                                       double *shear, bool update, bool tally, Pairwise &p)
{
  const double radi = atom->radius[i], radj = atom->radius[j];
  const double hi = hall[i], hj = hall[j], hmin = std::min(hi, hj);
  const double mu = l.mu;
  Seaice::contact_geometry<2>(atom->v[i], atom->v[j], atom->omega[i], atom->omega[j], radi, radj,
                              g);

  Seaice::ContactLaw c;
  law(l, hi, hj, c.kn, c.kt);
  c.en = c.kn;
  c.mu = mu;
  const double mi = atom->rmass[i], mj = atom->rmass[j];
  if (l.dampn > 0.0 || l.dampt > 0.0) {
    const double s = sqrt(mi * mj / (mi + mj) * c.kn);
    c.gn = l.dampn * s;
    c.gt = l.dampt * s;
  } else
    c.gn = c.gt = 0.0;

  p.failed = std::fabs(shear[3]) > 0.5;
  p.just_failed = false;
  p.qintact = p.qfailed = p.released = 0.0;
  p.area = p.gain_i = p.gain_j = 0.0;

  // interface normal stress of two overriding floes: (rho_w - rho_i) g (h_i + h_j), with the
  // pair's mean ice density from the floes' masses and volumes
  auto residual_strength = [&]() {
    p.area = overlap_area(radi, radj, g.r);
    const double rho_i = (mi + mj) / (MY_PI * (radi * radi * hi + radj * radj * hj));
    return mu * std::fabs((rho_w - rho_i) * gravity * (hi + hj)) * p.area;
  };
  // redistribute: the lens area A_h that the floes' approach added since the last step (the
  // lens at the last step's distance, kept in shear[2], with the radii of now; on the failure
  // step and when a persisting pair touches again, the whole lens), given up by the thinner
  // floe, half by each when they are equally thick.  Call after residual_strength().
  auto gain = [&]() {
    if (!redistribute || !update) return;
    const double dprev = std::fabs(shear[2]);
    const double da = p.area - (dprev > 0.0 ? overlap_area(radi, radj, dprev) : 0.0);
    shear[2] = g.r;
    if (!(da > 0.0)) return;
    const double wi = (hi < hj) ? 1.0 : (hi > hj ? 0.0 : 0.5);
    p.gain_i = wi * da;
    p.gain_j = da - p.gain_i;
  };

  if (!p.failed) {
    Seaice::ContactForce out;
    Seaice::contact_force<2>(c, g, shear, update, dt, tally, true, out);
    p.f[0] = g.del[0] * out.ccel + out.fs[0];
    p.f[1] = g.del[1] * out.ccel + out.fs[1];
    p.f[2] = 0.0;
    p.energy = out.energy;
    p.qintact = out.pfric + out.pdamp;
    p.sliding = out.sliding;
    p.ft = std::hypot(out.fs[0], out.fs[1]);
    p.limit = mu * std::fabs(out.ccel * g.r);

    // failure when the contact force reaches K_Ic h_min^(3/2).  Without update (a run's
    // setup, single()) the contact is not marked, but its force is the one it fails to on the
    // first step: a pair that overlaps beyond the cap at the start is never evaluated uncapped
    const double kic = l.kic;
    const double f2 = p.f[0] * p.f[0] + p.f[1] * p.f[1];
    if (kic > 0.0 && f2 >= kic * kic * hmin * hmin * hmin) {    // |f| >= K_Ic h_min^(3/2)
      const double fmag = sqrt(f2);
      p.failed = true;
      p.just_failed = update;
      // the force keeps its direction and drops to the Coulomb limit of the overlap area;
      // the elastic energy of the contact is released
      const double cap = residual_strength(), scale = cap / fmag;
      for (int k = 0; k < 2; k++) p.f[k] *= scale;
      const double e2 = 0.5 * (p.f[0] * p.f[0] + p.f[1] * p.f[1]) / c.kt;
      if (update) {
        shear[3] = 1.0;
        for (int k = 0; k < 2; k++) shear[k] = -p.f[k] / c.kt;
        shear[2] = 0.0;
      }
      gain();
      if (tally) p.qfailed = p.released = out.energy - e2;
      p.energy = e2;
      p.sliding = true;
      p.ft = p.limit = cap;
    }
  } else {
    // post-failure: Coulomb sliding of the overlap; the slip follows the relative velocity of
    // the contact point, in full (Granular.jl adds its tangential part twice)
    const double cap = residual_strength();
    gain();
    const double u[2] = {g.vtr[0] + g.del[0] * g.vnnr * g.rsqinv,
                         g.vtr[1] + g.del[1] * g.vnnr * g.rsqinv};
    const double old2 = shear[0] * shear[0] + shear[1] * shear[1];
    if (update)
      for (int k = 0; k < 2; k++) shear[k] += u[k] * dt;
    double ft[2] = {-c.kt * shear[0], -c.kt * shear[1]};
    const double f2 = ft[0] * ft[0] + ft[1] * ft[1];
    p.sliding = f2 > cap * cap;
    p.ft = sqrt(f2);
    p.limit = cap;
    if (p.sliding) {
      const double scale = cap / p.ft;
      for (int k = 0; k < 2; k++) {
        ft[k] *= scale;
        if (update) shear[k] *= scale;
      }
      p.ft = cap;
    }
    p.f[0] = ft[0];
    p.f[1] = ft[1];
    p.f[2] = 0.0;
    const double new2 = shear[0] * shear[0] + shear[1] * shear[1];
    p.energy = 0.5 * c.kt * new2;
    if (tally && p.sliding) {
      const double sb = (shear[0] * u[0] + shear[1] * u[1]) * dt;
      p.qfailed = c.kt * sb - 0.5 * c.kt * (new2 - old2);
    }
  }
  // torque from the part of the force across the line of centres, with lever arms r_i, r_j
  p.tor = g.rinv * (g.del[0] * p.f[1] - g.del[1] * p.f[0]);
}

/* ----------------------------------------------------------------------
   thickness of ghost floes: refreshed whenever the ghosts are (at reneighboring)
------------------------------------------------------------------------- */

void PairRidge::refresh_thickness()
{
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(hall);
    memory->create(hall, nmax, "pair:hall");
    memory->destroy(gained);
    memory->destroy(rold);
    memory->destroy(hold);
  }
  if (redistribute && !gained) {
    memory->create(gained, nmax, "pair:gained");
    memory->create(rold, nmax, "pair:rold");
    memory->create(hold, nmax, "pair:hold");
  }
  double *h = atom->dvector[ithickness];
  for (int i = 0; i < atom->nlocal; i++) hall[i] = h[i];
  SeaiceCompat::forward_comm(comm, this);
}

/* ---------------------------------------------------------------------- */

void PairRidge::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (evflag)
    eval<1>();
  else
    eval<0>();
  end_of_compute();
}

/* ----------------------------------------------------------------------
   the touching pairs: intact, k_n and k_t with friction; failed, the slip spring k_t alone
------------------------------------------------------------------------- */

void PairRidge::scan(const std::function<void(const Touch &)> &visit)
{
  if (!list || !allocated || !hall || !fix_history) return;
  double **x = atom->x;
  double *radius = atom->radius, *rmass = atom->rmass;
  int *type = atom->type;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *jlist = list->firstneigh[i];
    const double *allhist = fix_history->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1];
      const double rsq = dx * dx + dy * dy, radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) continue;
      const TypeLaw &l = type_law(type[i], type[j]);
      double kn, kt;
      law(l, hall[i], hall[j], kn, kt);
      const bool failed = std::fabs(allhist[NHISTORY * jj + 3]) > 0.5;
      visit({i, j, failed ? 0.0 : kn, (l.mu > 0.0) ? kt : 0.0, rmass[i], rmass[j],
             (radsum - sqrt(rsq)) / std::min(radius[i], radius[j])});
    }
  }
}

// a new, intact contact of a and b
bool PairRidge::new_contact(const Stand &a, const Stand &b, double &kn, double &kt) const
{
  const TypeLaw &l = type_law(a.type, b.type);
  law(l, a.size, b.size, kn, kt);
  if (!(l.mu > 0.0)) kt = 0.0;
  return true;
}

template <int EVFLAG> void PairRidge::eval()
{
  const bool update_history = !update->setupflag;
  if (neighbor->ago == 0 || !hall) refresh_thickness();

  double **f = atom->f;
  double **torque = atom->torque;
  double *radius = atom->radius;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const bool tally_heat = heat && update_history;
  if (tally_heat) heat_tally.begin(lmp);
  const bool redistribute_now = redistribute && update_history;
  if (redistribute_now) std::fill(gained, gained + nlocal + atom->nghost, 0.0);

  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firsthist = fix_history->firstvalue;
  double qi = 0.0, qf = 0.0, qr = 0.0, nfailed = 0.0, ncontact = 0.0, nevents = 0.0;
  double fsum = 0.0;    // of the contact forces: inf or NaN when a position or velocity is
  double **x = atom->x;

  // in blocks of touching pairs, as pair floe_coulomb: find them (and end the contacts that
  // separated), then their distances (square roots and divisions, independent from pair to
  // pair), then their forces
  constexpr int BLOCK = 64;
  int bi[BLOCK], bj[BLOCK];
  double *bhist[BLOCK];
  Seaice::ContactGeometry bg[BLOCK];
  int n = 0;
  auto flush = [&]() {
    for (int k = 0; k < n; k++) {
      Seaice::ContactGeometry &g = bg[k];
      const double rsq = g.del[0] * g.del[0] + g.del[1] * g.del[1];
      Seaice::contact_distance(rsq, radius[bi[k]] + radius[bj[k]], g);
    }
    Pairwise p;
    for (int k = 0; k < n; k++) {
      const int i = bi[k], j = bj[k];
      const bool jown = newton_pair || j < nlocal;
      const double share = jown ? 1.0 : 0.5;
      interact(i, j, type_law(type[i], type[j]), bg[k], bhist[k], update_history, update_history,
               p);
      f[i][0] += p.f[0];
      f[i][1] += p.f[1];
      fsum += p.f[0] + p.f[1];
      torque[i][2] -= radius[i] * p.tor;
      if (jown) {
        f[j][0] -= p.f[0];
        f[j][1] -= p.f[1];
        torque[j][2] -= radius[j] * p.tor;
      }
      qi += share * p.qintact;
      qf += share * p.qfailed;
      qr += share * p.released;
      ncontact += share;
      if (p.failed) nfailed += share;
      if (p.just_failed) nevents += share;
      if (tally_heat) {
        heat_tally.add(i, j, 0, p.qintact);
        heat_tally.add(i, j, 1, p.qfailed);
      }
      if (redistribute_now) {
        gained[i] += p.gain_i;
        if (jown) gained[j] += p.gain_j;
      }
      if (EVFLAG)
        ev_tally_xyz(i, j, nlocal, newton_pair, p.energy, 0.0, p.f[0], p.f[1], 0.0, bg[k].del[0],
                     bg[k].del[1], 0.0);
    }
    n = 0;
  };

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double radi = radius[i];
    int *touch = firsttouch[i];
    double *allhist = firsthist[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double *hist = &allhist[NHISTORY * jj];
      const double delx = x[i][0] - x[j][0], dely = x[i][1] - x[j][1];
      const double rsq = delx * delx + dely * dely;
      const double radsum = radi + radius[j];

      if (rsq >= radsum * radsum) {
        if (!touch[jj]) continue;
        // separated: the energy left in the spring is dissipated; the state resets, unless
        // persist keeps a failed pair failed while it stays in the neighbor list
        const bool failed = std::fabs(hist[3]) > 0.5;
        if (update_history) {
          const double s2 = hist[0] * hist[0] + hist[1] * hist[1];
          if (s2 > 0.0) {
            double kn, kt;
            law(type_law(itype, type[j]), hall[i], hall[j], kn, kt);
            const double q = 0.5 * kt * s2, share = (newton_pair || j < nlocal) ? 1.0 : 0.5;
            (failed ? qf : qi) += share * q;
            if (tally_heat) heat_tally.add(i, j, failed ? 1 : 0, q);
          }
        }
        hist[0] = hist[1] = hist[2] = 0.0;
        if (persist && failed) continue;    // touch stays set: FixNeighHistory keeps the flag
        touch[jj] = 0;
        hist[3] = 0.0;
        continue;
      }
      if (rsq == 0.0) Seaice::coincident_error(lmp, "ridge", i, j);

      touch[jj] = 1;
      bi[n] = i;
      bj[n] = j;
      bhist[n] = hist;
      bg[n].del[0] = delx;
      bg[n].del[1] = dely;
      bg[n].del[2] = 0.0;
      if (++n == BLOCK) flush();
    }
  }
  flush();
  if (!std::isfinite(fsum)) Seaice::check_finite(lmp, "Pair ridge");

  pvector[0] += qi;
  pvector[1] += qf;
  pvector[2] = nfailed;
  pvector[3] = ncontact;
  pvector[4] += nevents;
  pvector[5] += qr;
  if (tally_heat) heat_tally.finish(lmp, this);
  if (redistribute_now) redistribute_areas();
}

/* ----------------------------------------------------------------------
   redistribute: each floe gives up the area it gained (the ghosts' shares to their owners)
   for thickness at constant volume, r^2 h, so that the sum of pi r^2 h is kept to round-off
   (h from the rounded new radius); the mass stays, the moment of inertia m r^2 / 2 follows the
   radius.  At most half a floe's area goes in one step (a larger gain is cut there and
   counted as it went).  Then the new radii and thicknesses to the ghosts, and the energy the
   change released (released_energy()).
------------------------------------------------------------------------- */

void PairRidge::redistribute_areas()
{
  if (force->newton_pair) {
    reverse_area = true;
    SeaiceCompat::reverse_comm(comm, this);
    reverse_area = false;
  }
  double *radius = atom->radius, *h = atom->dvector[ithickness];
  const int nall = atom->nlocal + atom->nghost;
  std::copy(radius, radius + nall, rold);
  std::copy(hall, hall + nall, hold);
  double area = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(gained[i] > 0.0)) continue;
    const double r2 = radius[i] * radius[i];
    const double a = std::min(gained[i], 0.5 * MY_PI * r2);
    const double rnew = sqrt(r2 - a / MY_PI);
    h[i] *= r2 / (rnew * rnew);
    hall[i] = h[i];
    radius[i] = rnew;
    area += a;
  }
  pvector[6] += area;
  SeaiceCompat::forward_comm(comm, this);
  pvector[7] += released_energy();
}

/* ----------------------------------------------------------------------
   redistribute: the energy that the step's new radii and thicknesses took out of the scene at
   the positions of now, old (rold, hold) less new (radius, hall): the springs of the touching
   pairs with a changed floe (the normal one of an intact contact, k_n = E h_min on the
   overlap; the tangential or slip spring, k_t on the stored spring), the rotation of each
   changed floe (m r^2 / 4 omega^2 at its omega) and the springs of the plane walls it
   touches.  On an energy step the pairs' share also leaves the pair energy, which is then that
   of the springs after the step.
------------------------------------------------------------------------- */

double PairRidge::released_energy()
{
  double *radius = atom->radius, *rmass = atom->rmass, **omega = atom->omega, **x = atom->x;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  double floes = 0.0, springs = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (radius[i] == rold[i]) continue;
    floes +=
        0.25 * rmass[i] * (rold[i] * rold[i] - radius[i] * radius[i]) * omega[i][2] * omega[i][2];
    for (FixSeaiceWall *w : walls)
      floes += w->spring_energy(i, rold[i], hold[i]) - w->spring_energy(i, radius[i], hall[i]);
  }
  auto energy = [&](const TypeLaw &l, double ri, double rj, double hi, double hj, double r,
                    const double *hist) {
    double kn, kt;
    law(l, hi, hj, kn, kt);
    const double overlap = ri + rj - r;
    double e = 0.5 * kt * (hist[0] * hist[0] + hist[1] * hist[1]);
    if (std::fabs(hist[3]) < 0.5 && overlap > 0.0) e += 0.5 * kn * overlap * overlap;
    return e;
  };
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *jlist = list->firstneigh[i];
    int *touch = fix_history->firstflag[i];
    double *allhist = fix_history->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!touch[jj] || (radius[i] == rold[i] && radius[j] == rold[j])) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1];
      const double r = sqrt(dx * dx + dy * dy);
      if (r >= rold[i] + rold[j]) continue;    // apart (a persisting failed pair)
      const TypeLaw &l = type_law(type[i], type[j]);
      const double *hist = &allhist[NHISTORY * jj];
      const double share = (force->newton_pair || j < nlocal) ? 1.0 : 0.5;
      springs += share * (energy(l, rold[i], rold[j], hold[i], hold[j], r, hist) -
                          energy(l, radius[i], radius[j], hall[i], hall[j], r, hist));
    }
  }
  if (eflag_global) eng_vdwl -= springs;
  return floes + springs;
}

/* ----------------------------------------------------------------------
   one pair, read-only: returns the elastic energy, fforce * del is the force along the line
   of centres; svector = F_n, |F_t|, F_x, F_y, overlap, failed (0/1), A_h, sliding (0/1)
------------------------------------------------------------------------- */

double PairRidge::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                         double /*factor_lj*/, double &fforce)
{
  const double radsum = atom->radius[i] + atom->radius[j];
  for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
  fforce = 0.0;
  if (rsq >= radsum * radsum || !hall) return 0.0;
  if (rsq == 0.0) Seaice::coincident_error(lmp, "ridge", i, j);

  double hist[NHISTORY];
  Seaice::stored_history(lmp, list, fix_history, i, j, NHISTORY, hist);

  double **x = atom->x;
  const double del[2] = {x[i][0] - x[j][0], x[i][1] - x[j][1]};
  Seaice::ContactGeometry g = {};
  g.del[0] = del[0];
  g.del[1] = del[1];
  Seaice::contact_distance(rsq, radsum, g);
  Pairwise p;
  interact(i, j, type_law(itype, jtype), g, hist, false, false, p);
  const double r = g.r;
  const double fn = (p.f[0] * del[0] + p.f[1] * del[1]) / r;
  fforce = fn / r;
  svector[0] = fn;
  svector[1] = std::fabs(p.f[0] * del[1] - p.f[1] * del[0]) / r;
  svector[2] = p.f[0];
  svector[3] = p.f[1];
  svector[4] = radsum - r;
  svector[5] = p.failed ? 1.0 : 0.0;
  svector[6] = p.failed ? overlap_area(atom->radius[i], atom->radius[j], r) : 0.0;
  svector[7] = Seaice::at_coulomb_limit(p.ft, p.limit) ? 1.0 : 0.0;
  return p.energy;
}

/* ---------------------------------------------------------------------- */

int PairRidge::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  if (!redistribute) {
    for (int k = 0; k < n; k++) buf[k] = hall[list_[k]];
    return n;
  }
  for (int k = 0; k < n; k++) {
    buf[2 * k] = hall[list_[k]];
    buf[2 * k + 1] = atom->radius[list_[k]];
  }
  return 2 * n;
}

void PairRidge::unpack_forward_comm(int n, int first, double *buf)
{
  if (!redistribute) {
    for (int k = 0; k < n; k++) hall[first + k] = buf[k];
    return;
  }
  for (int k = 0; k < n; k++) {
    hall[first + k] = buf[2 * k];
    atom->radius[first + k] = buf[2 * k + 1];
  }
}

int PairRidge::pack_reverse_comm(int n, int first, double *buf)
{
  if (!reverse_area) return PairSeaiceContact::pack_reverse_comm(n, first, buf);
  for (int k = 0; k < n; k++) buf[k] = gained[first + k];
  return n;
}

void PairRidge::unpack_reverse_comm(int n, int *list_, double *buf)
{
  if (!reverse_area) {
    PairSeaiceContact::unpack_reverse_comm(n, list_, buf);
    return;
  }
  for (int k = 0; k < n; k++) gained[list_[k]] += buf[k];
}

/* ---------------------------------------------------------------------- */

void PairRidge::write_restart_settings(FILE *fp)
{
  const int n = thickness_name.size();
  fwrite(&n, sizeof(int), 1, fp);
  fwrite(thickness_name.c_str(), sizeof(char), n, fp);
  fwrite(&rho_w, sizeof(double), 1, fp);
  fwrite(&gravity, sizeof(double), 1, fp);
  fwrite(&persist, sizeof(int), 1, fp);
  fwrite(&heat, sizeof(int), 1, fp);
  fwrite(&redistribute, sizeof(int), 1, fp);
}

void PairRidge::read_restart_settings(FILE *fp)
{
  int n = 0;
  if (comm->me == 0) utils::sfread(FLERR, &n, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  std::vector<char> name(n + 1, '\0');
  if (comm->me == 0) {
    utils::sfread(FLERR, name.data(), sizeof(char), n, fp, nullptr, error);
    utils::sfread(FLERR, &rho_w, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &gravity, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &persist, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &heat, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &redistribute, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(name.data(), n, MPI_CHAR, 0, world);
  MPI_Bcast(&rho_w, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&gravity, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&persist, 1, MPI_INT, 0, world);
  MPI_Bcast(&heat, 1, MPI_INT, 0, world);
  MPI_Bcast(&redistribute, 1, MPI_INT, 0, world);
  thickness_name = name.data();
  beyond_contact = persist;
}

double PairRidge::memory_usage()
{
  return PairSeaiceContact::memory_usage() + (redistribute ? 4 : 1) * nmax * sizeof(double);
}
