/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   bond_style seaice_beam: a beam between two finite-size particles (2d disks
   or 3d spheres) in a total, co-rotational form: axial stretch, bending and
   shear of both ends relative to the chord (Timoshenko beam element) and, in
   3d, twist, from the particles' orientations.  Elastic (first fibre) or
   fully plastic breaking criteria from beam theory.
------------------------------------------------------------------------- */

#include "bond_seaice_beam.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "seaice_beam_state.h"
#include "seaice_cite.h"
#include "seaice_compat.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using MathConst::MY_PI;
using Ref = FixSeaiceBeamState;

static const char STATE_ID[] = "SEAICE_BEAM_STATE";

namespace {
inline void cross(const double *a, const double *b, double *c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
inline double dot(const double *a, const double *b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline void rotate(const double *r, const double *v, double *out)    // out = R v
{
  for (int k = 0; k < 3; k++) out[k] = r[3 * k] * v[0] + r[3 * k + 1] * v[1] + r[3 * k + 2] * v[2];
}
inline void rotate_t(const double *r, const double *v, double *out)    // out = R^T v
{
  for (int k = 0; k < 3; k++) out[k] = r[k] * v[0] + r[3 + k] * v[1] + r[6 + k] * v[2];
}
}    // namespace

/* ---------------------------------------------------------------------- */

BondSeaiceBeam::BondSeaiceBeam(LAMMPS *lmp)
    : Bond(lmp), width(1.0), window(0), youngs(nullptr), poisson(nullptr), lambda(nullptr),
      zeta(nullptr), sigma_t(nullptr), tau_c(nullptr), sigma_c(nullptr), mode(nullptr),
      maxlength(nullptr), state(nullptr)
{
  Seaice::cite(lmp);
#if SEAICE_LAMMPS_MODERN
  // extra values of single() for compute bond/local: L0, strain, N, |M|, |V|, |T|
  single_extra = 6;
  svector = new double[single_extra];
#endif
}

BondSeaiceBeam::~BondSeaiceBeam()
{
  if (copymode) return;
#if SEAICE_LAMMPS_MODERN
  delete[] svector;
#endif
  if (allocated) {
    memory->destroy(setflag);
    for (double *a : {youngs, poisson, lambda, zeta, sigma_t, tau_c, sigma_c, maxlength})
      memory->destroy(a);
    memory->destroy(mode);
  }
}

void BondSeaiceBeam::allocate()
{
  allocated = 1;
  const int n = atom->nbondtypes + 1;
  memory->create(setflag, n, "bond:setflag");
  for (double **a : {&youngs, &poisson, &lambda, &zeta, &sigma_t, &tau_c, &sigma_c, &maxlength})
    memory->create(*a, n, "bond:seaice_beam");
  memory->create(mode, n, "bond:mode");
  for (int i = 0; i < n; i++) {
    setflag[i] = 0;
    maxlength[i] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   bond_style seaice_beam [width w] [store/local N]
------------------------------------------------------------------------- */

void BondSeaiceBeam::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    if (iarg + 1 >= narg)
      error->all(FLERR,
                 std::string("Illegal bond_style seaice_beam: ") + arg[iarg] + " needs a value");
    if (strcmp(arg[iarg], "width") == 0) {
      width = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (width <= 0.0)
        error->all(FLERR, "Illegal bond_style seaice_beam width " + std::string(arg[iarg + 1]) +
                              ": must be > 0");
    } else if (strcmp(arg[iarg], "store/local") == 0) {
      window = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (window <= 0)
        error->all(FLERR, "Illegal bond_style seaice_beam store/local " +
                              std::string(arg[iarg + 1]) + ": must be a number of steps > 0");
    } else
      error->all(FLERR, "Illegal bond_style seaice_beam keyword '" + std::string(arg[iarg]) + "'");
    iarg += 2;
  }
}

/* ----------------------------------------------------------------------
   bond_coeff T E nu lambda zeta never
   bond_coeff T E nu lambda zeta elastic|plastic sigma_t tau_c [sigma_c]
------------------------------------------------------------------------- */

void BondSeaiceBeam::coeff(int narg, char **arg)
{
  const char *usage = "bond_coeff T E nu lambda zeta never|elastic|plastic [sigma_t tau_c "
                      "[sigma_c]] for bond_style seaice_beam";
  if (narg < 6) error->all(FLERR, std::string("Incorrect args: ") + usage);
  if (!allocated) allocate();
  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);
  const double e = utils::numeric(FLERR, arg[1], false, lmp);
  const double nu = utils::numeric(FLERR, arg[2], false, lmp);
  const double lam = utils::numeric(FLERR, arg[3], false, lmp);
  const double z = utils::numeric(FLERR, arg[4], false, lmp);
  int m;
  if (strcmp(arg[5], "never") == 0)
    m = NEVER;
  else if (strcmp(arg[5], "elastic") == 0)
    m = ELASTIC;
  else if (strcmp(arg[5], "plastic") == 0)
    m = PLASTIC;
  else
    error->all(FLERR, "Bond seaice_beam: breaking criterion '" + std::string(arg[5]) +
                          "' must be never, elastic or plastic");
  if (m == NEVER && narg != 6) error->all(FLERR, "Bond seaice_beam: 'never' takes no strengths");
  if (m != NEVER && narg != 8 && narg != 9)
    error->all(FLERR, std::string("Bond seaice_beam: '") + arg[5] +
                          "' needs sigma_t and tau_c (and optionally sigma_c)");
  const double st = (m != NEVER) ? utils::numeric(FLERR, arg[6], false, lmp) : 0.0;
  const double tc = (m != NEVER) ? utils::numeric(FLERR, arg[7], false, lmp) : 0.0;
  const double sc = (narg == 9) ? utils::numeric(FLERR, arg[8], false, lmp) : 0.0;
  if (e <= 0.0)
    error->all(FLERR, "Bond seaice_beam: Young's modulus E = " + std::string(arg[1]) +
                          " must be > 0 (Pa)");
  if (nu <= -1.0 || nu >= 0.5)
    error->all(FLERR, "Bond seaice_beam: Poisson's ratio nu = " + std::string(arg[2]) +
                          " must lie in (-1, 0.5)");
  if (lam <= 0.0 || lam > 1.0)
    error->all(FLERR, "Bond seaice_beam: lambda = " + std::string(arg[3]) +
                          " (bond radius / smaller particle radius) must lie in (0, 1]");
  if (z < 0.0) error->all(FLERR, "Bond seaice_beam: damping ratio zeta must be >= 0");
  if (m != NEVER && (st <= 0.0 || tc <= 0.0 || sc < 0.0))
    error->all(FLERR, "Bond seaice_beam: strengths sigma_t, tau_c must be > 0 and sigma_c >= 0 "
                      "(Pa; sigma_c = 0 or omitted: no compressive failure)");

  for (int i = ilo; i <= ihi; i++) {
    youngs[i] = e;
    poisson[i] = nu;
    lambda[i] = lam;
    zeta[i] = z;
    mode[i] = m;
    sigma_t[i] = st;
    tau_c[i] = tc;
    sigma_c[i] = sc;
    setflag[i] = 1;
  }
}

/* ---------------------------------------------------------------------- */

void BondSeaiceBeam::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Bond seaice_beam requires an atom style with radius, rmass, omega and "
                      "torque and bonds (e.g. atom_style hybrid sphere bond)");
  if (!force->newton_bond)
    error->all(FLERR, "Bond seaice_beam requires newton_bond on (the default 'newton on')");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Bond seaice_beam requires ghost atoms to store velocities: use "
                      "'comm_modify vel yes'");
  if (comm->me == 0 && force->pair && !utils::strmatch(force->pair_style, "^floe_coulomb"))
    error->warning(FLERR, "Bond seaice_beam: pair style " + std::string(force->pair_style) +
                              " also acts on bonded pairs; pair_style floe_coulomb does not");

  const int ifix = modify->find_fix(STATE_ID);
  if (ifix < 0)
    state = (FixSeaiceBeamState *)modify->add_fix(std::string(STATE_ID) + " all " + STATE_ID);
  else
    state = (FixSeaiceBeamState *)modify->fix[ifix];
  state->window = window;

  // longest bond of each type (the reference length, or the current one): for the
  // communication cutoff that LAMMPS derives from equilibrium_distance()
  std::vector<double> local(atom->nbondtypes + 1, 0.0);
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int type = atom->bond_type[i][m];
      if (type <= 0) continue;
      const double *ref = &state->ref[i][Ref::NREF * m];
      double len = (ref[Ref::TAG] != 0.0) ? ref[Ref::LENGTH] : 0.0;
      const int j = atom->map(atom->bond_atom[i][m]);
      if (j >= 0) {
        double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
        domain->minimum_image(del);
        len = std::max(len, sqrt(dot(del, del)));
      }
      local[type] = std::max(local[type], len);
    }
  MPI_Allreduce(local.data(), maxlength, atom->nbondtypes + 1, MPI_DOUBLE, MPI_MAX, world);

  // ghosts must reach the far end of the longest bond until it breaks (elastic: at the
  // stretch sigma_t / E)
  double reach = 0.0;
  for (int t = 1; t <= atom->nbondtypes; t++)
    reach =
        std::max(reach, maxlength[t] * (1.0 + (mode[t] == NEVER ? 0.0 : sigma_t[t] / youngs[t])));
  const double cutoff =
      std::max(comm->cutghostuser, force->pair ? force->pair->cutforce + neighbor->skin : 0.0);
  if (comm->me == 0 && reach > cutoff)
    error->warning(FLERR, "Bond seaice_beam: the communication cutoff " + std::to_string(cutoff) +
                              " is shorter than the longest bond at its breaking stretch, " +
                              std::to_string(reach) + ": set comm_modify cutoff");
}

double BondSeaiceBeam::equilibrium_distance(int type)
{
  return maxlength ? maxlength[type] : 0.0;
}

/* ----------------------------------------------------------------------
   the reference state of a new bond: its length, and the chord and a perpendicular in the
   body frames of both particles (a = lower tag)
------------------------------------------------------------------------- */

void BondSeaiceBeam::make_reference(int a, int b, double *ref)
{
  double **x = atom->x;
  double d[3] = {x[b][0] - x[a][0], x[b][1] - x[a][1], x[b][2] - x[a][2]};
  const double len = sqrt(dot(d, d));
  double e[3] = {d[0] / len, d[1] / len, d[2] / len}, p[3];
  if (domain->dimension == 2) {
    p[0] = -e[1];
    p[1] = e[0];
    p[2] = 0.0;
  } else {
    // any unit vector across the chord
    const double axis[3] = {std::fabs(e[0]) < 0.9 ? 1.0 : 0.0, std::fabs(e[0]) < 0.9 ? 0.0 : 1.0,
                            0.0};
    cross(e, axis, p);
    const double n = sqrt(dot(p, p));
    for (double &c : p) c /= n;
  }
  ref[Ref::LENGTH] = len;
  rotate_t(state->rot[a], e, &ref[Ref::TA]);
  rotate_t(state->rot[a], p, &ref[Ref::SA]);
  rotate_t(state->rot[b], e, &ref[Ref::TB]);
  rotate_t(state->rot[b], p, &ref[Ref::SB]);
}

/* ----------------------------------------------------------------------
   forces of the beam from a to b: elastic from the total deformation, plus the dampers
   when damped.  U = 1/2 ka (L-L0)^2 + kb [(4+phi)/2 (|psi_a|^2 + |psi_b|^2)
   + (2-phi) psi_a.psi_b] + 1/2 ktw tau^2 with psi = e x t (end rotations relative to the
   chord e) and tau = e.(s_a x s_b) (twist); forces and torques are its exact gradients
------------------------------------------------------------------------- */

void BondSeaiceBeam::beam(int a, int b, int type, const double *ref, bool damped, Beam &bm)
{
  double **x = atom->x;
  const double ra = atom->radius[a], rb = atom->radius[b];
  const double e_mod = youngs[type], g_mod = e_mod / (2.0 * (1.0 + poisson[type]));
  const double l0 = ref[Ref::LENGTH];
  const bool dim2 = (domain->dimension == 2);

  // section: a rectangle 2 rbar x width (2d) or a circle of radius rbar (3d)
  bm.rbar = lambda[type] * std::min(ra, rb);
  if (dim2) {
    bm.area = 2.0 * bm.rbar * width;
    bm.inertia = 2.0 / 3.0 * width * bm.rbar * bm.rbar * bm.rbar;
    bm.polar = 0.0;
    bm.kappa = 5.0 / 6.0;
  } else {
    bm.area = MY_PI * bm.rbar * bm.rbar;
    bm.inertia = 0.25 * MY_PI * bm.rbar * bm.rbar * bm.rbar * bm.rbar;
    bm.polar = 2.0 * bm.inertia;
    bm.kappa = 0.9;
  }
  bm.ka = e_mod * bm.area / l0;
  bm.phi = 12.0 * e_mod * bm.inertia / (bm.kappa * g_mod * bm.area * l0 * l0);
  bm.kb = e_mod * bm.inertia / (l0 * (1.0 + bm.phi));
  bm.ktw = g_mod * bm.polar / l0;

  double d[3] = {x[b][0] - x[a][0], x[b][1] - x[a][1], x[b][2] - x[a][2]};
  const double len = sqrt(dot(d, d));
  const double e[3] = {d[0] / len, d[1] / len, d[2] / len};
  double ta[3], tb[3], sa[3], sb[3];
  rotate(state->rot[a], &ref[Ref::TA], ta);
  rotate(state->rot[b], &ref[Ref::TB], tb);
  double psia[3], psib[3];
  cross(e, ta, psia);
  cross(e, tb, psib);
  double tau = 0.0, sab[3] = {0.0, 0.0, 0.0};
  if (!dim2) {
    rotate(state->rot[a], &ref[Ref::SA], sa);
    rotate(state->rot[b], &ref[Ref::SB], sb);
    cross(sa, sb, sab);
    tau = dot(e, sab);
  }

  const double c1 = bm.kb * (4.0 + bm.phi), c2 = bm.kb * (2.0 - bm.phi);
  double ga[3], gb[3];
  for (int k = 0; k < 3; k++) {
    ga[k] = c1 * psia[k] + c2 * psib[k];
    gb[k] = c1 * psib[k] + c2 * psia[k];
  }
  double axial = bm.ka * (len - l0), twist = bm.ktw * tau;
  bm.energy = 0.5 * bm.ka * (len - l0) * (len - l0) +
              0.5 * (c1 * (dot(psia, psia) + dot(psib, psib)) + 2.0 * c2 * dot(psia, psib)) +
              0.5 * bm.ktw * tau * tau;
  bm.axial = axial;
  bm.moment = sqrt(std::max(dot(ga, ga), dot(gb, gb)));
  bm.twist = std::fabs(twist);

  if (damped && zeta[type] > 0.0) {
    // dampers on the rates of the same deformations, 2 zeta sqrt(m k) per channel
    double **v = atom->v, **omega = atom->omega;
    const double ma = atom->rmass[a], mb = atom->rmass[b];
    const double icoef = dim2 ? 0.5 : 0.4;
    const double ia = icoef * ma * ra * ra, ib = icoef * mb * rb * rb;
    const double meff = ma * mb / (ma + mb), ieff = ia * ib / (ia + ib), z2 = 2.0 * zeta[type];
    double vr[3] = {v[b][0] - v[a][0], v[b][1] - v[a][1], v[b][2] - v[a][2]};
    const double ldot = dot(vr, e);
    double edot[3];
    for (int k = 0; k < 3; k++) edot[k] = (vr[k] - ldot * e[k]) / len;
    double w1[3], w2[3], dpsia[3], dpsib[3];
    cross(edot, ta, dpsia);
    cross(omega[a], ta, w1);
    cross(e, w1, w2);
    for (int k = 0; k < 3; k++) dpsia[k] += w2[k];
    cross(edot, tb, dpsib);
    cross(omega[b], tb, w1);
    cross(e, w1, w2);
    for (int k = 0; k < 3; k++) dpsib[k] += w2[k];
    // objective rates: less the rigid rotation of the chord (e x edot, and the mean spin
    // about e), so that a rigidly turning beam is not damped
    double spin[3], w3[3];
    cross(e, edot, spin);
    const double about = 0.5 * (dot(omega[a], e) + dot(omega[b], e));
    for (int k = 0; k < 3; k++) spin[k] += about * e[k];
    cross(spin, psia, w3);
    for (int k = 0; k < 3; k++) dpsia[k] -= w3[k];
    cross(spin, psib, w3);
    for (int k = 0; k < 3; k++) dpsib[k] -= w3[k];
    const double cb = z2 * sqrt(ieff * c1);
    for (int k = 0; k < 3; k++) {
      ga[k] += cb * dpsia[k];
      gb[k] += cb * dpsib[k];
    }
    axial += z2 * sqrt(meff * bm.ka) * ldot;
    if (!dim2) {
      double u1[3], u2[3];
      cross(sb, e, u1);
      cross(sa, u1, u2);    // s_a x (s_b x e)
      double tdot = dot(edot, sab) + dot(omega[a], u2);
      cross(e, sa, u1);
      cross(sb, u1, u2);    // s_b x (e x s_a)
      tdot += dot(omega[b], u2);
      twist += z2 * sqrt(ieff * bm.ktw) * tdot;
    }
  }

  // gradient: dU/dd = (I - e e^T) G / L + N e, G = t_a x g_a + t_b x g_b + T (s_a x s_b)
  double ge[3], w1[3];
  cross(ta, ga, ge);
  cross(tb, gb, w1);
  for (int k = 0; k < 3; k++) ge[k] += w1[k] + twist * sab[k];
  const double gee = dot(ge, e);
  double shear2 = 0.0;
  for (int k = 0; k < 3; k++) {
    const double perp = (ge[k] - gee * e[k]) / len;
    shear2 += perp * perp;
    bm.fa[k] = perp + axial * e[k];    // force on a is +dU/dd, on b -dU/dd
  }
  bm.shear = sqrt(shear2);

  // torques: -t x (g x e), and the twist
  double w2[3];
  cross(ga, e, w1);
  cross(ta, w1, bm.ta);
  cross(gb, e, w1);
  cross(tb, w1, bm.tb);
  for (int k = 0; k < 3; k++) {
    bm.ta[k] = -bm.ta[k];
    bm.tb[k] = -bm.tb[k];
  }
  if (!dim2) {
    cross(sb, e, w1);
    cross(sa, w1, w2);
    for (int k = 0; k < 3; k++) bm.ta[k] -= twist * w2[k];
    cross(e, sa, w1);
    cross(sb, w1, w2);
    for (int k = 0; k < 3; k++) bm.tb[k] -= twist * w2[k];
  }
}

/* ----------------------------------------------------------------------
   breaking criteria (N > 0 in tension, c = rbar the outer fibre) as a utilisation: the
   largest of the applicable criteria's ratios of load to strength, 1 at failure.  breaks()
   is utilisation >= 1; it passes decide = true, which only skips the 3d plastic bisection
   where the interaction curve (above m + n = 1) shows the ratio is below 1 (fmax: a NaN
   criterion is passed over, as the comparisons of the criteria one by one do)
------------------------------------------------------------------------- */

double BondSeaiceBeam::utilisation(int type, const Beam &bm) const
{
  return utilisation(type, bm, false);
}

bool BondSeaiceBeam::breaks(int type, const Beam &bm) const
{
  return utilisation(type, bm, true) >= 1.0;
}

double BondSeaiceBeam::utilisation(int type, const Beam &bm, bool decide) const
{
  if (mode[type] == NEVER) return 0.0;
  const double c = bm.rbar, n = bm.axial, m = bm.moment;
  const bool dim2 = (domain->dimension == 2);

  // shear: |V|/A (+ |T| c / J in 3d)
  double tau = bm.shear / bm.area;
  if (!dim2) tau += bm.twist * c / bm.polar;
  double util = tau / tau_c[type];
  if (decide && util >= 1.0) return util;

  if (mode[type] == ELASTIC) {
    // the first fibre yields in tension, or (with sigma_c) in compression
    util = std::fmax(util, (n / bm.area + m * c / bm.inertia) / sigma_t[type]);
    if (sigma_c[type] > 0.0)
      util = std::fmax(util, (-n / bm.area + m * c / bm.inertia) / sigma_c[type]);
    return util;
  }

  // fully plastic section: axial force - bending moment interaction
  const double sy = (n >= 0.0 || sigma_c[type] <= 0.0) ? sigma_t[type] : sigma_c[type];
  const double np = sy * bm.area;
  const double mp = dim2 ? sy * width * c * c : 4.0 / 3.0 * sy * c * c * c;
  const double nn = (n >= 0.0 || sigma_c[type] > 0.0) ? std::fabs(n) / np : 0.0;
  const double mm = m / mp;
  util = std::fmax(util, std::fmax(nn, mm));
  if (nn >= 1.0 || (decide && mm >= 1.0)) return util;
  if (dim2) return std::fmax(util, mm + nn * nn);    // rectangle: M/Mp + (N/Np)^2 = 1
  // circle: n = (2/pi)(phi + sin phi cos phi), m = cos^3 phi; the curve lies above m + n = 1
  if (decide && mm + nn < 1.0) return util;
  double lo = 0.0, hi = 0.5 * MY_PI;
  for (int it = 0; it < 60; it++) {
    const double mid = 0.5 * (lo + hi);
    ((2.0 / MY_PI) * (mid + sin(mid) * cos(mid)) < nn ? lo : hi) = mid;
  }
  const double cphi = cos(0.5 * (lo + hi));
  return std::fmax(util, mm / (cphi * cphi * cphi));
}

/* ----------------------------------------------------------------------
   the elastic loads of bond slot m of local atom i, as single() gives them
------------------------------------------------------------------------- */

bool BondSeaiceBeam::loads(int i, int m, Beam &bm, double &util)
{
  util = 0.0;
  if (!state || !state->ref || i < 0 || i >= atom->nlocal || m < 0 || m >= atom->num_bond[i])
    return false;
  const int type = atom->bond_type[i][m];
  const tagint jtag = atom->bond_atom[i][m];
  const double *ref = &state->ref[i][Ref::NREF * m];
  if (type <= 0 || ref[Ref::TAG] != (double)jtag) return false;
  int j = atom->map(jtag);
  if (j < 0) return false;
  j = domain->closest_image(i, j);
  const bool swap = atom->tag[i] > jtag;
  beam(swap ? j : i, swap ? i : j, type, ref, false, bm);
  util = utilisation(type, bm);
  return true;
}

/* ---------------------------------------------------------------------- */

void BondSeaiceBeam::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  state->update_orientations();

  double **x = atom->x;
  double **f = atom->f;
  double **torque = atom->torque;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const bool running = !update->setupflag;
  std::vector<tagint> broken;
  std::vector<double> where;
  Beam bm;
  state->clear_counts();

  for (int n = 0; n < nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type <= 0) continue;
    const int owner = bondlist[n][0], partner = bondlist[n][1];
    double *ref = state->reference(owner, tag[partner]);
    if (!ref) continue;
    const bool swap = tag[owner] > tag[partner];
    const int a = swap ? partner : owner, b = swap ? owner : partner;
    if (ref[Ref::TAG] != (double)tag[partner]) {    // a new bond: its state now
      make_reference(a, b, ref);
      ref[Ref::TAG] = (double)tag[partner];
    }

    beam(a, b, type, ref, true, bm);
    if (running && breaks(type, bm)) {
      broken.push_back(tag[a]);
      broken.push_back(tag[b]);
      for (int k = 0; k < 3; k++) where.push_back(0.5 * (x[a][k] + x[b][k]));
      for (int m = 0; m < atom->num_bond[owner]; m++)
        if (atom->bond_atom[owner][m] == tag[partner]) {
          state->remove_bond(owner, m);
          break;
        }
      bondlist[n][2] = 0;
      continue;
    }

    state->count(a);
    state->count(b);
    for (int k = 0; k < 3; k++) {
      f[a][k] += bm.fa[k];
      f[b][k] -= bm.fa[k];
      torque[a][k] += bm.ta[k];
      torque[b][k] += bm.tb[k];
    }
    if (evflag) {
      // newton_bond is on: every bond once; virial of the force on a at x_a - x_b
      const double del[3] = {x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]};
      if (eflag_global) energy += bm.energy;
      if (eflag_atom) {
        if (a < nlocal) eatom[a] += 0.5 * bm.energy;
        if (b < nlocal) eatom[b] += 0.5 * bm.energy;
      }
      if (vflag_either) {
        const double vv[6] = {del[0] * bm.fa[0], del[1] * bm.fa[1], del[2] * bm.fa[2],
                              del[0] * bm.fa[1], del[0] * bm.fa[2], del[1] * bm.fa[2]};
        for (int k = 0; k < 6; k++) {
          if (vflag_global) virial[k] += vv[k];
          if (vflag_atom) {
            if (a < nlocal) vatom[a][k] += 0.5 * vv[k];
            if (b < nlocal) vatom[b][k] += 0.5 * vv[k];
          }
        }
      }
    }
  }

  state->finish_counts();

  // broken bonds: every rank learns them now, drops them from the special lists of its atoms
  // and counts them once
  int nlocal_broken = broken.size() / 2, nall_broken = 0;
  MPI_Allreduce(&nlocal_broken, &nall_broken, 1, MPI_INT, MPI_SUM, world);
  if (nall_broken == 0) return;
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  const int mine = broken.size();
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<tagint> all(2 * nall_broken);
  MPI_Allgatherv(broken.data(), mine, MPI_LMP_TAGINT, all.data(), counts.data(), displs.data(),
                 MPI_LMP_TAGINT, world);
  tagint **special = atom->special;
  int **nspecial = atom->nspecial;
  for (int k = 0; k < nall_broken; k++)
    for (int side = 0; side < 2; side++) {
      const int i = atom->map(all[2 * k + side]);
      const tagint other = all[2 * k + 1 - side];
      if (i < 0 || i >= nlocal) continue;
      for (int s = 0; s < nspecial[i][0]; s++)
        if (special[i][s] == other) {
          for (int t = s; t < nspecial[i][2] - 1; t++) special[i][t] = special[i][t + 1];
          nspecial[i][0]--;
          nspecial[i][1]--;
          nspecial[i][2]--;
          break;
        }
    }
  atom->nbonds -= nall_broken;
  state->nbroken += nall_broken;
  // with special_bonds lj 0 for 1-2 the neighbor lists left the bonded pairs out: rebuild them
  // on the next step, so that the broken pairs touch as contacts from then on
  if (force->special_lj[1] == 0.0) state->next_reneighbor = update->ntimestep + 1;
  state->record_broken(broken, where);
}

/* ---------------------------------------------------------------------- */

double BondSeaiceBeam::single(int type, double /*rsq*/, int i, int j, double &fforce)
{
  fforce = 0.0;
  if (!state || type <= 0) return 0.0;
  tagint *tag = atom->tag;
  double *ref = state->reference(i, tag[j]);
  if (!ref) ref = state->reference(j, tag[i]);
  if (!ref || ref[Ref::TAG] == 0.0) return 0.0;
  const bool swap = tag[i] > tag[j];
  Beam bm;
  beam(swap ? j : i, swap ? i : j, type, ref, false, bm);
  double **x = atom->x;
  const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  const double r = sqrt(dot(del, del));
  fforce = -bm.axial / r;    // the axial force along del = x_i - x_j
#if SEAICE_LAMMPS_MODERN
  const double vals[6] = {
      ref[Ref::LENGTH], r / ref[Ref::LENGTH] - 1.0, bm.axial, bm.moment, bm.shear, bm.twist};
  for (int k = 0; k < 6; k++) svector[k] = vals[k];
#endif
  return bm.energy;
}

void *BondSeaiceBeam::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "seaice_nbroken") == 0 && state) return (void *)&state->nbroken;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

void BondSeaiceBeam::write_restart(FILE *fp)
{
  fwrite(&width, sizeof(double), 1, fp);
  fwrite(&window, sizeof(int), 1, fp);
  const int n = atom->nbondtypes;
  for (double *a : {youngs, poisson, lambda, zeta, sigma_t, tau_c, sigma_c})
    fwrite(&a[1], sizeof(double), n, fp);
  fwrite(&mode[1], sizeof(int), n, fp);
}

void BondSeaiceBeam::read_restart(FILE *fp)
{
  allocate();
  const int n = atom->nbondtypes;
  if (comm->me == 0) {
    utils::sfread(FLERR, &width, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &window, sizeof(int), 1, fp, nullptr, error);
    for (double *a : {youngs, poisson, lambda, zeta, sigma_t, tau_c, sigma_c})
      utils::sfread(FLERR, &a[1], sizeof(double), n, fp, nullptr, error);
    utils::sfread(FLERR, &mode[1], sizeof(int), n, fp, nullptr, error);
  }
  MPI_Bcast(&width, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&window, 1, MPI_INT, 0, world);
  for (double *a : {youngs, poisson, lambda, zeta, sigma_t, tau_c, sigma_c})
    MPI_Bcast(&a[1], n, MPI_DOUBLE, 0, world);
  MPI_Bcast(&mode[1], n, MPI_INT, 0, world);
  for (int i = 1; i <= n; i++) setflag[i] = 1;
}

void BondSeaiceBeam::write_data(FILE *fp)
{
  const char *names[] = {"never", "elastic", "plastic"};
  for (int i = 1; i <= atom->nbondtypes; i++) {
    fprintf(fp, "%d %.15g %.15g %.15g %.15g %s", i, youngs[i], poisson[i], lambda[i], zeta[i],
            names[mode[i]]);
    if (mode[i] != NEVER) fprintf(fp, " %.15g %.15g %.15g", sigma_t[i], tau_c[i], sigma_c[i]);
    fprintf(fp, "\n");
  }
}
