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
#include "bond.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "seaice_compat.h"
#include "seaice_contact_pair.h"
#include "seaice_scan.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#ifdef SEAICE_AVX512
#include <immintrin.h>
#endif

using namespace LAMMPS_NS;
using MathConst::MY_PI;

/* ---------------------------------------------------------------------- */

PairFloeCoulomb::PairFloeCoulomb(LAMMPS *lmp)
    : PairSeaiceContact(lmp, "floe_coulomb", "NEIGH_HISTORY_FLOE_COULOMB", 3, 7, 2,
                        "SEAICE_FLOE_HEAT", "floe_heat_fric", "floe_heat_damp"),
      width(1.0), dissipation(1), hertz(0), any_damped(true), any_friction(true), simd(1),
      kernels(0), freeze_group_bit(0), pairs_made(false), bonds_broken_seen(0)
{
  coeff_arrays = {&youngs, &poisson, &friction, &zeta_n, &zeta_t};
  counters = {0, 1};    // the dissipated energies: friction, damping
  overlap_note = "such contacts eject the particles";
}

/* ----------------------------------------------------------------------
   pair_style floe_coulomb [width w] [normal hooke|hertz] [heat yes|no] [dissipation yes|no]
                           [simd yes|no]
------------------------------------------------------------------------- */

void PairFloeCoulomb::settings(int narg, char **arg)
{
  width = 1.0;
  heat = 0;
  dissipation = 1;
  hertz = 0;
  simd = 1;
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
    } else if (strcmp(arg[iarg], "simd") == 0) {
      if (iarg + 1 >= narg)
        error->all(FLERR, "Illegal pair_style floe_coulomb: simd needs yes, no or avx2");
      simd = Seaice::simd_setting(lmp, "pair_style floe_coulomb", arg[iarg + 1]);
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
      if (strcmp(arg[iarg], "heat") == 0)
        heat = flag;
      else
        dissipation = flag;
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
  kernels = Seaice::simd_kernels(lmp, "Pair floe_coulomb", simd);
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
    l.ktfac = kt_over_kn(nu);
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

template <int DIM, int HERTZ, int DAMP, int FRIC, int TALLY> void PairFloeCoulomb::eval_generic()
{
  eval<0, DIM, HERTZ, DAMP, FRIC, TALLY>();
}

#ifdef SEAICE_AVX512
template <int DIM, int HERTZ, int DAMP, int FRIC, int TALLY>
SEAICE_AVX512_TARGET void PairFloeCoulomb::eval_avx512()
{
  eval<1, DIM, HERTZ, DAMP, FRIC, TALLY>();
}

template <int DIM, int HERTZ, int DAMP, int FRIC, int TALLY>
SEAICE_AVX2_TARGET void PairFloeCoulomb::eval_avx2()
{
  eval<2, DIM, HERTZ, DAMP, FRIC, TALLY>();
}
#endif

template <int DIM, int HERTZ>
PairFloeCoulomb::Eval PairFloeCoulomb::kernel(int damp, int fric, int tally, int kernels)
{
#define SEAICE_KERNELS(name)                                                                       \
  {                                                                                                \
    &PairFloeCoulomb::name<DIM, HERTZ, 0, 0, 0>, &PairFloeCoulomb::name<DIM, HERTZ, 0, 0, 1>,      \
        &PairFloeCoulomb::name<DIM, HERTZ, 0, 1, 0>, &PairFloeCoulomb::name<DIM, HERTZ, 0, 1, 1>,  \
        &PairFloeCoulomb::name<DIM, HERTZ, 1, 0, 0>, &PairFloeCoulomb::name<DIM, HERTZ, 1, 0, 1>,  \
        &PairFloeCoulomb::name<DIM, HERTZ, 1, 1, 0>, &PairFloeCoulomb::name<DIM, HERTZ, 1, 1, 1>   \
  }
  static const Eval generic[8] = SEAICE_KERNELS(eval_generic);
#ifdef SEAICE_AVX512
  static const Eval avx512[8] = SEAICE_KERNELS(eval_avx512);
  static const Eval avx2[8] = SEAICE_KERNELS(eval_avx2);
  if (kernels == 1) return avx512[4 * damp + 2 * fric + tally];
  if (kernels == 2) return avx2[4 * damp + 2 * fric + tally];
#endif
#undef SEAICE_KERNELS
  (void)kernels;
  return generic[4 * damp + 2 * fric + tally];
}

void PairFloeCoulomb::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  // the features of this scene and step: dampers, friction, the dissipation tally (not in a
  // run's setup, which does not advance the springs)
  const int damp = any_damped, fric = any_friction, tally = dissipation && !update->setupflag;
  Eval eval;
  if (domain->dimension == 2)
    eval = kernel<2, 0>(damp, fric, tally, kernels);
  else if (hertz)
    eval = kernel<3, 1>(damp, fric, tally, kernels);
  else
    eval = kernel<3, 0>(damp, fric, tally, kernels);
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
  if (!list || !allocated || !fix_history) return;
  flatten_pairs();
  double **x = atom->x;
  double *radius = atom->radius, *rmass = atom->rmass;
  int *type = atom->type, *mask = atom->mask;
  const int dim = domain->dimension;
  const double inf = std::numeric_limits<double>::infinity();
  Seaice::ContactLaw c;
  for (size_t p = 0; p < pair_i.size(); p++) {
    const int i = pair_i[p], j = pair_j[p];
    if (pair_state[p] & 2) continue;    // bonded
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

// the size that a new contact's stiffness grows with: the radius
double PairFloeCoulomb::size_of(int i) const
{
  return atom->radius[i];
}

// a new contact of a and b, linear (Hertz's stiffness grows from 0 with the overlap)
bool PairFloeCoulomb::new_contact(const Stand &a, const Stand &b, double &kn, double &kt) const
{
  if (domain->dimension == 3 && hertz) return false;
  Seaice::ContactLaw c;
  if (domain->dimension == 2)
    law<2>(a.type, b.type, a.r, b.r, 1.0, 0.0, c);
  else
    law<3>(a.type, b.type, a.r, b.r, 1.0, 0.0, c);
  kn = c.kn;
  kt = (c.mu > 0.0) ? c.kt : 0.0;
  return true;
}

// The neighbor pairs as flat arrays (atoms i, j and the touch flag of fix neigh/history's slot,
// mirrored), made again with the neighbor list (and in a run's setup, when anything may have
// changed), with the bonded pairs flagged (again after a beam bond broke, so that the contact
// takes over at once).
void PairFloeCoulomb::flatten_pairs()
{
  if (!pairs_made || update->setupflag || neighbor->ago == 0) {
    pairs_made = true;
    int np = 0;
    for (int ii = 0; ii < list->inum; ii++) np += list->numneigh[list->ilist[ii]];
    pair_i.resize(np);
    pair_j.resize(np);
    pair_state.resize(np);
    pair_first.assign(atom->nlocal, 0);
    int p = 0;
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      const int *jlist = list->firstneigh[i];
      const int *touch = fix_history->firstflag[i];
      pair_first[i] = p;
      for (int jj = 0; jj < list->numneigh[i]; jj++, p++) {
        pair_i[p] = i;
        pair_j[p] = jlist[jj] & NEIGHMASK;
        pair_state[p] = touch[jj] ? 1 : 0;
      }
    }
    mark_bonded();
  } else if (atom->molecular == 1 && force->bond) {
    int dim;
    auto nbroken = (bigint *)force->bond->extract("seaice_nbroken", dim);
    if (nbroken && *nbroken != bonds_broken_seen) mark_bonded();
  }
}

namespace {

using Seaice::append_code;
using Seaice::pair_code;

#ifdef SEAICE_AVX512
// (GCC 12 warns of the undefined vectors its own AVX-512 intrinsics start from)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

// a chunk's touching pairs (bit 0 of their code) and contacts that begin or end (code 1 or
// 2), as lists of their places q in the chunk, 16 places at a time (compressed); the lists
// need room for m + 16 entries
SEAICE_AVX512_TARGET void touching_pairs_avx512(const int *code, int m, int *touching, int &n,
                                                int *changed, int &nchange)
{
  n = nchange = 0;
  const __m512i one = _mm512_set1_epi32(1), two = _mm512_set1_epi32(2);
  const __m512i sixteen = _mm512_set1_epi32(16);
  __m512i q = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  int q0 = 0;
  for (; q0 + 16 <= m; q0 += 16) {
    const __m512i c = _mm512_loadu_si512(code + q0);
    const __mmask16 now = _mm512_test_epi32_mask(c, one);
    const __mmask16 change = _mm512_cmpeq_epi32_mask(c, one) | _mm512_cmpeq_epi32_mask(c, two);
    // (compressed into a register, then stored: a compressing store is slow on some processors)
    _mm512_storeu_si512(touching + n, _mm512_maskz_compress_epi32(now, q));
    n += __builtin_popcount(now);
    _mm512_storeu_si512(changed + nchange, _mm512_maskz_compress_epi32(change, q));
    nchange += __builtin_popcount(change);
    q = _mm512_add_epi32(q, sixteen);
  }
  for (; q0 < m; q0++) append_code(code[q0], q0, touching, n, changed, nchange);
}

// the packed records {x, y, z, r} of 8 atoms as x, y, z, r vectors, lane k for atoms[k]
SEAICE_AVX512_TARGET inline __attribute__((always_inline)) void
load_packed(const double *xr, const int *atoms, __m512d &vx, __m512d &vy, __m512d &vz, __m512d &vr)
{
  // t[k]: atoms k and k + 4; u0 = x0 x1 z0 z1 x4 x5 z4 z5, u1 the same of y and r, u2 and
  // u3 of atoms 2, 3, 6, 7
  __m512d t[4];
  for (int k = 0; k < 4; k++)
    t[k] = _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(xr + 4 * atoms[k])),
                              _mm256_loadu_pd(xr + 4 * atoms[k + 4]), 1);
  const __m512d u0 = _mm512_unpacklo_pd(t[0], t[1]), u1 = _mm512_unpackhi_pd(t[0], t[1]);
  const __m512d u2 = _mm512_unpacklo_pd(t[2], t[3]), u3 = _mm512_unpackhi_pd(t[2], t[3]);
  const __m512i even = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i odd = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  vx = _mm512_permutex2var_pd(u0, even, u2);
  vy = _mm512_permutex2var_pd(u1, even, u3);
  vz = _mm512_permutex2var_pd(u0, odd, u2);
  vr = _mm512_permutex2var_pd(u1, odd, u3);
}

// the codes of a chunk's pairs (as pair_code() makes them), 8 pairs at a time
// from the packed atoms xr = {x, y, z, r}: two 32-byte loads per pair, transposed, instead of
// eight gathered values (the same operations in the same order, so the same bits)
template <int DIM>
SEAICE_AVX512_TARGET void pair_codes_avx512(const double *xr, const int *pi, const int *pj,
                                            const int *state, int m, int *code)
{
  int q = 0;
  for (; q + 8 <= m; q += 8) {
    __m512d xi, yi, zi, ri, xj, yj, zj, rj;
    load_packed(xr, pi + q, xi, yi, zi, ri);
    load_packed(xr, pj + q, xj, yj, zj, rj);
    const __m512d dx = _mm512_sub_pd(xi, xj), dy = _mm512_sub_pd(yi, yj);
    __m512d rsq = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
    if (DIM == 3) {
      const __m512d dz = _mm512_sub_pd(zi, zj);
      rsq = _mm512_add_pd(rsq, _mm512_mul_pd(dz, dz));
    }
    const __m512d radsum = _mm512_add_pd(ri, rj);
    // touching: not rsq >= radsum^2 (so NaN touches), and not bonded
    const __mmask8 apart = _mm512_cmp_pd_mask(rsq, _mm512_mul_pd(radsum, radsum), _CMP_GE_OQ);
    const __m256i st = _mm256_loadu_si256((const __m256i *)(state + q));
    const __mmask8 bonded = _mm256_test_epi32_mask(st, _mm256_set1_epi32(2));
    const __mmask8 now = (__mmask8)(~apart & ~bonded);
    const __m256i before = _mm256_slli_epi32(_mm256_and_si256(st, _mm256_set1_epi32(1)), 1);
    const __m256i c = _mm256_mask_or_epi32(before, now, before, _mm256_set1_epi32(1));
    _mm256_storeu_si256((__m256i *)(code + q), c);
  }
  for (; q < m; q++) {
    const int i = pi[q], j = pj[q];
    double rsq = 0.0;
    for (int d = 0; d < DIM; d++) {
      const double dd = xr[4 * i + d] - xr[4 * j + d];
      rsq += dd * dd;
    }
    code[q] = pair_code(rsq, xr[4 * i + 3] + xr[4 * j + 3], state[q]);
  }
}
#pragma GCC diagnostic pop

// the packed records {x, y, z, r} of 4 atoms as x, y, z, r vectors (AVX2), lane k for atoms[k]
SEAICE_AVX2_TARGET inline __attribute__((always_inline)) void
load_packed4(const double *xr, const int *atoms, __m256d &vx, __m256d &vy, __m256d &vz, __m256d &vr)
{
  const __m256d t0 = _mm256_loadu_pd(xr + 4 * atoms[0]), t1 = _mm256_loadu_pd(xr + 4 * atoms[1]);
  const __m256d t2 = _mm256_loadu_pd(xr + 4 * atoms[2]), t3 = _mm256_loadu_pd(xr + 4 * atoms[3]);
  // u0 = x0 x1 z0 z1, u1 = y0 y1 r0 r1, u2 and u3 the same of atoms 2 and 3
  const __m256d u0 = _mm256_unpacklo_pd(t0, t1), u1 = _mm256_unpackhi_pd(t0, t1);
  const __m256d u2 = _mm256_unpacklo_pd(t2, t3), u3 = _mm256_unpackhi_pd(t2, t3);
  vx = _mm256_permute2f128_pd(u0, u2, 0x20);
  vz = _mm256_permute2f128_pd(u0, u2, 0x31);
  vy = _mm256_permute2f128_pd(u1, u3, 0x20);
  vr = _mm256_permute2f128_pd(u1, u3, 0x31);
}

// 4 pairs' "apart" (rsq >= radsum^2, false for NaN) as bits 0-3 (AVX2)
template <int DIM>
SEAICE_AVX2_TARGET inline __attribute__((always_inline)) int apart4(const double *xr, const int *pi,
                                                                    const int *pj)
{
  __m256d xi, yi, zi, ri, xj, yj, zj, rj;
  load_packed4(xr, pi, xi, yi, zi, ri);
  load_packed4(xr, pj, xj, yj, zj, rj);
  const __m256d dx = _mm256_sub_pd(xi, xj), dy = _mm256_sub_pd(yi, yj);
  __m256d rsq = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
  if (DIM == 3) {
    const __m256d dz = _mm256_sub_pd(zi, zj);
    rsq = _mm256_add_pd(rsq, _mm256_mul_pd(dz, dz));
  }
  const __m256d radsum = _mm256_add_pd(ri, rj);
  return _mm256_movemask_pd(_mm256_cmp_pd(rsq, _mm256_mul_pd(radsum, radsum), _CMP_GE_OQ));
}

// for each set of 8 bits, the places of its set bits in order (a list compressed by lookup)
struct Compress8 {
  alignas(32) int lanes[256][8];
  constexpr Compress8() : lanes()
  {
    for (int bits = 0; bits < 256; bits++)
      for (int k = 0, n = 0; k < 8; k++)
        if (bits & (1 << k)) lanes[bits][n++] = k;
  }
};
constexpr Compress8 compress8;

// appends q + (the places of bits' set bits) to list (room for 8 more entries)
SEAICE_AVX2_TARGET inline __attribute__((always_inline)) void append8(unsigned bits, int q,
                                                                      int *list, int &n)
{
  const __m256i k = _mm256_load_si256((const __m256i *)compress8.lanes[bits]);
  _mm256_storeu_si256((__m256i *)(list + n), _mm256_add_epi32(k, _mm256_set1_epi32(q)));
  n += __builtin_popcount(bits);
}

// the codes of a chunk's pairs (as pair_code() makes them), 8 pairs at a time, from the packed
// atoms (the same operations in the same order as pair_code(), so the same bits); and the
// lists of the touching pairs and of the contacts that begin or end, as
// touching_pairs_avx512() makes them
template <int DIM>
SEAICE_AVX2_TARGET void pair_codes_avx2(const double *xr, const int *pi, const int *pj,
                                        const int *state, int m, int *code, int *touching, int &n,
                                        int *changed, int &nchange)
{
  n = nchange = 0;
  const __m256i lanebit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const __m256i one = _mm256_set1_epi32(1), two = _mm256_set1_epi32(2);
  int q = 0;
  for (; q + 8 <= m; q += 8) {
    const int apart =
        apart4<DIM>(xr, pi + q, pj + q) | (apart4<DIM>(xr, pi + q + 4, pj + q + 4) << 4);
    const __m256i ap =
        _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(apart), lanebit), lanebit);
    const __m256i st = _mm256_loadu_si256((const __m256i *)(state + q));
    const __m256i bonded = _mm256_cmpeq_epi32(_mm256_and_si256(st, two), two);
    const __m256i now = _mm256_andnot_si256(_mm256_or_si256(ap, bonded), one);
    const __m256i c = _mm256_or_si256(_mm256_slli_epi32(_mm256_and_si256(st, one), 1), now);
    _mm256_storeu_si256((__m256i *)(code + q), c);
    // touching: bit 0; begin or end: code 1 or 2
    const __m256i ch = _mm256_or_si256(_mm256_cmpeq_epi32(c, one), _mm256_cmpeq_epi32(c, two));
    append8((unsigned)_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(now, one))), q,
            touching, n);
    append8((unsigned)_mm256_movemask_ps(_mm256_castsi256_ps(ch)), q, changed, nchange);
  }
  for (; q < m; q++) {
    const int i = pi[q], j = pj[q];
    double rsq = 0.0;
    for (int d = 0; d < DIM; d++) {
      const double dd = xr[4 * i + d] - xr[4 * j + d];
      rsq += dd * dd;
    }
    code[q] = pair_code(rsq, xr[4 * i + 3] + xr[4 * j + 3], state[q]);
    append_code(code[q], q, touching, n, changed, nchange);
  }
}
#endif

}    // namespace

// The kernel, over chunks of the flat neighbor pairs: a first loop tests their distances, a
// second gathers the touching ones (and begins or ends contacts), a third computes the
// touching pairs' forces into arrays, a fourth adds them to the atoms.  The first and third
// have no branches and no dependences from pair to pair, so that the compiler vectorises them
// (with gathers of the atoms' values); the adds stay in order, so that the sums are those of a
// plain loop.  The per-atom arrays are read through their flat storage (x[0] etc., 3 values
// per atom).
template <int VEC, int DIM, int HERTZ, int DAMP, int FRIC, int TALLY>
SEAICE_INLINE void PairFloeCoulomb::eval()
{
  const bool update_history = !update->setupflag;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const bool tally_heat = TALLY && heat;

  if (tally_heat) heat_tally.begin(lmp);
  flatten_pairs();

  const int np = (int)pair_i.size();
  double efric = 0.0, edamp = 0.0;
  double fsum = 0.0;    // of the contact forces: inf or NaN after a blow-up
  // (a rank that never held atoms has no arrays)
  const double *__restrict x = atom->x ? atom->x[0] : nullptr;
  const double *__restrict v = atom->v ? atom->v[0] : nullptr;
  const double *__restrict omega = atom->omega ? atom->omega[0] : nullptr;
  double *__restrict f = atom->f ? atom->f[0] : nullptr;
  double *__restrict torque = atom->torque ? atom->torque[0] : nullptr;
  const double *__restrict radius = atom->radius;
  const double *__restrict rmass = atom->rmass;
  const int *__restrict type = atom->type;
  const int *__restrict mask = atom->mask;
  const int *__restrict pi = pair_i.data();
  const int *__restrict pj = pair_j.data();
  const int *__restrict first = pair_first.data();
  int *__restrict state = pair_state.data();
  const TypeLaw *__restrict lawtab = laws.data();
  const int freeze = freeze_group_bit, ntab = ntp1;
  int **firsttouch = fix_history->firstflag;
  double **firstshear = fix_history->firstvalue;
  const double step = dt;
  // the atoms packed as {x, y, z, r} (the AVX2 and AVX-512 kernels: x86-64 only)
  [[maybe_unused]] const double *xr = nullptr;
  if (VEC) {
    const int nall = atom->nlocal + atom->nghost;
    packed.resize(4 * (size_t)nall);
    for (int a = 0; a < nall; a++) {
      for (int d = 0; d < 3; d++) packed[4 * a + d] = x[3 * a + d];
      packed[4 * a + 3] = radius[a];
    }
    xr = packed.data();
  }

  constexpr int CHUNK = 256;
  int code[CHUNK];
  int touching[CHUNK + 16];           // a chunk's touching pairs (their places in the chunk)
  int changed[CHUNK + 16];            // its contacts that begin or end
  constexpr int PAD = CHUNK + 16;     // (room for a block padded to whole vectors)
  double *springs[PAD];               // the touching pairs' springs in the history fix
  double sh[3][PAD];                  // the springs, before and after the step
  double fij[3][PAD], tor[3][PAD];    // force on i, torque / r_i on i (by lever arm r_i)
  double dl[3][PAD], brsq[PAD];       // del = x_i - x_j, |del|^2
  double ben[PAD], bfric[PAD], bdamp[PAD];

  for (int p0 = 0; p0 < np; p0 += CHUNK) {
    const int m = std::min(CHUNK, np - p0);
    // each pair's code (pair_code()), and the lists of the touching pairs and of the contacts
    // that begin (code 1) or end (2: separated or bonded)
    int n = 0, nchange = 0;
#ifdef SEAICE_AVX512
    if constexpr (VEC == 1) {
      pair_codes_avx512<DIM>(xr, pi + p0, pj + p0, state + p0, m, code);
      touching_pairs_avx512(code, m, touching, n, changed, nchange);
    } else if constexpr (VEC == 2)
      pair_codes_avx2<DIM>(xr, pi + p0, pj + p0, state + p0, m, code, touching, n, changed,
                           nchange);
    else
#endif
      Seaice::pair_codes<DIM>(x, radius, pi + p0, pj + p0, state + p0, m, code, touching, n,
                              changed, nchange);
    // a contact that begins or ends sets the history fix's flag; one that ends releases its
    // spring (dissipated)
    for (int k = 0; k < nchange; k++) {
      const int q = changed[k], c = code[q], p = p0 + q;
      const int i = pi[p], j = pj[p], jj = p - first[i];
      state[p] = (state[p] & 2) | (c == 1);
      firsttouch[i][jj] = (c == 1);
      if (c == 1) continue;
      double *shear = &firstshear[i][3 * jj];
      if (TALLY && !(state[p] & 2)) {
        const double s2 = shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2];
        if (s2 > 0.0) {
          Seaice::ContactLaw law0;
          law<DIM, HERTZ, 0>(lawtab[type[i] * ntab + type[j]], radius[i], radius[j], 1.0, 0.0,
                             law0);
          const double e0 = 0.5 * law0.kt * s2, share = (newton_pair || j < nlocal) ? 1.0 : 0.5;
          efric += share * e0;
          if (tally_heat) heat_tally.add(i, j, 0, e0);
        }
      }
      shear[0] = shear[1] = shear[2] = 0.0;
    }
    if (n == 0) continue;
    // AVX-512, AVX2: the block padded to whole vectors with copies of its last pair (computed and
    // not used), so that no pair goes through a scalar remainder of the vector loop
    const int npad = (VEC == 1) ? (n + 7) & ~7 : (VEC == 2) ? (n + 3) & ~3 : n;
    for (int k = n; k < npad; k++) touching[k] = touching[n - 1];

    for (int k = 0; k < npad; k++) {
      const int p = p0 + touching[k], i = pi[p];
      springs[k] = &firstshear[i][3 * (p - first[i])];
      for (int d = 0; d < DIM; d++) sh[d][k] = FRIC ? springs[k][d] : 0.0;
    }

    // the forces of the touching pairs
    SEAICE_SIMD
    for (int k = 0; k < npad; k++) {
      const int p = p0 + touching[k], i = pi[p], j = pj[p];
      Seaice::ContactGeometry g;
      double rsq = 0.0;
      for (int d = 0; d < 3; d++) {
        g.del[d] = (d < DIM) ? x[3 * i + d] - x[3 * j + d] : 0.0;
        rsq += g.del[d] * g.del[d];
      }
      const double radi = radius[i], radj = radius[j];
      Seaice::contact_distance(rsq, radi + radj, g);
      double meff = 0.0;    // only the dampers need it
      if (DAMP) {
        const double mi = rmass[i], mj = rmass[j];
        meff = mi * mj / (mi + mj);
        meff = (mask[i] & freeze) ? mj : meff;
        meff = (mask[j] & freeze) ? mi : meff;
      }
      Seaice::ContactLaw c;
      law<DIM, HERTZ, DAMP>(lawtab[type[i] * ntab + type[j]], radi, radj, meff, g.overlap, c);
      g.vtr[2] = 0.0;
      double vi[3], vj[3], wi[3], wj[3];    // (indexed loads: the compiler gathers them)
      for (int d = 0; d < 3; d++) {
        vi[d] = (d < DIM) ? v[3 * i + d] : 0.0;
        vj[d] = (d < DIM) ? v[3 * j + d] : 0.0;
        wi[d] = (FRIC && (DIM == 3 || d == 2)) ? omega[3 * i + d] : 0.0;
        wj[d] = (FRIC && (DIM == 3 || d == 2)) ? omega[3 * j + d] : 0.0;
      }
      Seaice::contact_geometry<DIM>(vi, vj, wi, wj, radi, radj, g);
      double s[3] = {sh[0][k], sh[1][k], (DIM == 3) ? sh[2][k] : 0.0};
      Seaice::ContactForce out;
      // (the energy always: a branch on the step's eflag would stop the vectorisation)
      Seaice::contact_force<DIM, DAMP, FRIC>(c, g, s, update_history, step, TALLY, true, out);
      for (int d = 0; d < DIM; d++) {
        sh[d][k] = s[d];
        fij[d][k] = g.del[d] * out.ccel + out.fs[d];
        dl[d][k] = g.del[d];
      }
      brsq[k] = rsq;
      if (FRIC) {
        tor[2][k] = g.rinv * (g.del[0] * out.fs[1] - g.del[1] * out.fs[0]);
        if (DIM == 3) {
          tor[0][k] = g.rinv * (g.del[1] * out.fs[2] - g.del[2] * out.fs[1]);
          tor[1][k] = g.rinv * (g.del[2] * out.fs[0] - g.del[0] * out.fs[2]);
        }
      }
      ben[k] = out.energy;
      bfric[k] = out.pfric;
      bdamp[k] = out.pdamp;
    }

    // onto the atoms, in order
    for (int k = 0; k < n; k++) {
      const int p = p0 + touching[k], i = pi[p], j = pj[p];
      if (brsq[k] == 0.0) Seaice::coincident_error(lmp, "floe_coulomb", i, j);
      for (int d = 0; d < DIM; d++) springs[k][d] = sh[d][k];
      const double fx = fij[0][k], fy = fij[1][k], fz = (DIM == 3) ? fij[2][k] : 0.0;
      f[3 * i] += fx;
      f[3 * i + 1] += fy;
      if (DIM == 3) f[3 * i + 2] += fz;
      fsum += fx + fy + fz;
      const bool jown = newton_pair || j < nlocal;
      if (jown) {
        f[3 * j] -= fx;
        f[3 * j + 1] -= fy;
        if (DIM == 3) f[3 * j + 2] -= fz;
      }
      if (FRIC) {
        constexpr int d0 = (DIM == 2) ? 2 : 0;    // in 2d only the z component
        const double radi = radius[i], radj = radius[j];
        for (int d = d0; d < 3; d++) torque[3 * i + d] -= radi * tor[d][k];
        if (jown)
          for (int d = d0; d < 3; d++) torque[3 * j + d] -= radj * tor[d][k];
      }
      // a pair with a ghost j and newton off is computed on both ranks: count half here
      if (TALLY) {
        const double share = jown ? 1.0 : 0.5;
        efric += share * bfric[k];
        edamp += share * bdamp[k];
        if (tally_heat) {
          heat_tally.add(i, j, 0, bfric[k]);
          heat_tally.add(i, j, 1, bdamp[k]);
        }
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, ben[k], 0.0, fx, fy, fz, dl[0][k], dl[1][k],
                     (DIM == 3) ? dl[2][k] : 0.0);
    }
  }

  if (!std::isfinite(fsum)) Seaice::check_finite(lmp, "Pair floe_coulomb");
  pvector[0] += efric;
  pvector[1] += edamp;
  if (tally_heat) heat_tally.finish(lmp, this);
}

/* ----------------------------------------------------------------------
   flag the neighbor pairs that are bonded (1-2 special neighbors): they interact through
   their bond only.  LAMMPS 29Sep2021 keeps bonded pairs in size (granular) lists whatever
   special_bonds says; later versions drop them when the 1-2 weight is 0, and keep them (to
   be flagged here) when it is not.
------------------------------------------------------------------------- */

void PairFloeCoulomb::mark_bonded()
{
  for (int &st : pair_state) st &= 1;
  if (atom->molecular != 1) return;
  int dim;
  auto nbroken = force->bond ? (bigint *)force->bond->extract("seaice_nbroken", dim) : nullptr;
  if (nbroken) bonds_broken_seen = *nbroken;
  tagint *tag = atom->tag;
  tagint **special = atom->special;
  int **nspecial = atom->nspecial;
  for (size_t p = 0; p < pair_i.size(); p++) {
    const int i = pair_i[p], n12 = nspecial[i][0];
    const tagint tj = tag[pair_j[p]];
    for (int k = 0; k < n12; k++)
      if (special[i][k] == tj) pair_state[p] |= 2;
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

/* ----------------------------------------------------------------------
   the flat pairs (12 bytes per neighbor pair, 4 per local atom) and the packed atoms
------------------------------------------------------------------------- */

double PairFloeCoulomb::memory_usage()
{
  return PairSeaiceContact::memory_usage() +
         sizeof(int) * (double)(pair_i.capacity() + pair_j.capacity() + pair_state.capacity() +
                                pair_first.capacity()) +
         sizeof(double) * (double)packed.capacity();
}

/* ---------------------------------------------------------------------- */

void PairFloeCoulomb::write_restart_settings(FILE *fp)
{
  fwrite(&width, sizeof(double), 1, fp);
  fwrite(&heat, sizeof(int), 1, fp);
  fwrite(&dissipation, sizeof(int), 1, fp);
  fwrite(&hertz, sizeof(int), 1, fp);
  fwrite(&simd, sizeof(int), 1, fp);
}

void PairFloeCoulomb::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &width, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &heat, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &dissipation, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &hertz, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &simd, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&width, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&heat, 1, MPI_INT, 0, world);
  MPI_Bcast(&dissipation, 1, MPI_INT, 0, world);
  MPI_Bcast(&hertz, 1, MPI_INT, 0, world);
  MPI_Bcast(&simd, 1, MPI_INT, 0, world);
}
