/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The physics of bond_style seaice_beam, without LAMMPS's plumbing: the beam's section and
// stiffness (section()), the energy form of its bending (bending_c1/c2), the kernel of its
// forces, torques, loads and energy (beam_kernel, beam3), and the utilisation of its breaking
// criteria (utilisation()).  The bond style, compute seaice/beam/local and fix seaice/timestep
// use them.

#ifndef LMP_SEAICE_BEAM_H
#define LMP_SEAICE_BEAM_H

#include "math_const.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace LAMMPS_NS {
namespace SeaiceBeam {

  // the breaking criterion of a bond type
  enum Criterion { NEVER, ELASTIC, PLASTIC };

  // the strengths of a bond type (Pa; sigma_c = 0: no compressive failure)
  struct Strength {
    int mode;    // NEVER, ELASTIC, PLASTIC
    double sigma_t, tau_c, sigma_c;
  };

  // the beam of one bond: section, stiffness and internal forces
  struct Beam {
    double rbar, area, inertia, polar, kappa;    // section (m, m^2, m^4, m^4)
    double ka, kb, phi, ktw;                     // EA/L, EI/(L(1+phi)), 12EI/(kappa G A L^2), GJ/L
    double fa[3], ta[3], tb[3];                  // force on a, torques on a and b
    double energy, axial, moment, shear, twist;    // elastic energy; N, max |M|, |V|, |T|
  };

  // section and stiffness (in bm) of a bond of length l0 between particles of radii ra, rb,
  // of Young's modulus e_mod, Poisson's ratio nu, bond radius lambda min(ra, rb) and, in 2d,
  // out-of-plane width
  inline void section(double ra, double rb, double e_mod, double nu, double lambda, double width,
                      bool dim2, double l0, Beam &bm)
  {
    using MathConst::MY_PI;
    const double g_mod = e_mod / (2.0 * (1.0 + nu));
    // a rectangle 2 rbar x width (2d) or a circle of radius rbar (3d)
    bm.rbar = lambda * std::min(ra, rb);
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
  }

  // the energy form of the bending in one plane: with psi_a, psi_b the end rotations relative
  // to the chord, U = 1/2 [c1 (psi_a^2 + psi_b^2) + 2 c2 psi_a psi_b], c1 = kb (4+phi),
  // c2 = kb (2-phi) (the Timoshenko element's stiffness)
  inline double bending_c1(const Beam &bm)
  {
    return bm.kb * (4.0 + bm.phi);
  }
  inline double bending_c2(const Beam &bm)
  {
    return bm.kb * (2.0 - bm.phi);
  }

#if defined(__GNUC__)
#define SEAICE_INLINE inline __attribute__((always_inline))
#define SEAICE_LAMBDA_INLINE __attribute__((always_inline))
#else
#define SEAICE_INLINE inline
#define SEAICE_LAMBDA_INLINE
#endif

  // the vector operations on double, or on several bonds at once (V, GCC vector extensions);
  // always inlined, so that a kernel compiled for wider vector units gets them in its own code
  template <class T> SEAICE_INLINE void cross(const T *a, const T *b, T *c)
  {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
  }
  template <class T> SEAICE_INLINE T dot(const T *a, const T *b)
  {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }
  template <class T> SEAICE_INLINE void rotate(const T *r, const T *v, T *out)    // out = R v
  {
    for (int k = 0; k < 3; k++)
      out[k] = r[3 * k] * v[0] + r[3 * k + 1] * v[1] + r[3 * k + 2] * v[2];
  }
  inline void rotate_t(const double *r, const double *v, double *out)    // out = R^T v
  {
    for (int k = 0; k < 3; k++) out[k] = r[k] * v[0] + r[3 + k] * v[1] + r[6 + k] * v[2];
  }
  inline double vmax(double a, double b)
  {
    return std::max(a, b);
  }
  inline double vabs(double a)
  {
    return std::fabs(a);
  }
  inline double lane(double a, int)    // lane j of a vector (of one: a double)
  {
    return a;
  }
#if defined(__GNUC__)
  // lanes of 2 (SSE2, any x86-64), 4 (AVX2) and 8 (AVX-512) bonds
  typedef double v2d __attribute__((vector_size(16)));
  typedef double v4d __attribute__((vector_size(32)));
  typedef double v8d __attribute__((vector_size(64)));
  template <class V> SEAICE_INLINE V vmax(V a, V b)
  {
    return (a < b) ? b : a;
  }
  template <class V> SEAICE_INLINE V vabs(V a)
  {
    return (a < 0.0) ? -a : a;
  }
  template <class V> SEAICE_INLINE double lane(V a, int j)
  {
    return a[j];
  }
  // L rows of L values, p[j][c .. c + L - 1] for the lanes j, transposed into L vectors:
  // out[k][j] = p[j][c + k] (each row loaded whole, instead of L^2 values one by one)
  SEAICE_INLINE void transpose(const double *const *p, int c, v2d *out)
  {
    typedef long long v2di __attribute__((vector_size(16)));
    v2d r0, r1;
    memcpy(&r0, p[0] + c, sizeof(v2d));
    memcpy(&r1, p[1] + c, sizeof(v2d));
    out[0] = __builtin_shuffle(r0, r1, v2di{0, 2});
    out[1] = __builtin_shuffle(r0, r1, v2di{1, 3});
  }
  SEAICE_INLINE void transpose(const double *const *p, int c, v4d *out)
  {
    typedef long long v4di __attribute__((vector_size(32)));
    v4d r[4];
    for (int j = 0; j < 4; j++) memcpy(&r[j], p[j] + c, sizeof(v4d));
    const v4d t0 = __builtin_shuffle(r[0], r[1], v4di{0, 4, 2, 6});    // r0[0] r1[0] r0[2] r1[2]
    const v4d t1 = __builtin_shuffle(r[0], r[1], v4di{1, 5, 3, 7});
    const v4d t2 = __builtin_shuffle(r[2], r[3], v4di{0, 4, 2, 6});
    const v4d t3 = __builtin_shuffle(r[2], r[3], v4di{1, 5, 3, 7});
    out[0] = __builtin_shuffle(t0, t2, v4di{0, 1, 4, 5});
    out[1] = __builtin_shuffle(t1, t3, v4di{0, 1, 4, 5});
    out[2] = __builtin_shuffle(t0, t2, v4di{2, 3, 6, 7});
    out[3] = __builtin_shuffle(t1, t3, v4di{2, 3, 6, 7});
  }
#endif

  /* ----------------------------------------------------------------------
     forces of the beam from a to b: elastic from the total deformation, plus the dampers
     when damped.  U = 1/2 ka (L-L0)^2 + kb [(4+phi)/2 (|psi_a|^2 + |psi_b|^2)
     + (2-phi) psi_a.psi_b] + 1/2 ktw tau^2 with psi = e x t (end rotations relative to the
     chord e) and tau = e.(s_a x s_b) (twist); forces and torques are its exact gradients.
     One kernel for compute() and single(), specialised for 2d or 3d, with or without the
     dampers, the loads for the breaking criteria and the energy; the constants of the bond
     (c1 = kb (4+phi), c2 = kb (2-phi), dampers 2 zeta sqrt(m k)) come from section() and
  bending_c1/c2. 2d: the orientations are turns about z, (cos, sin); dir = t_a, t_b in the body
  frames (x, y).  3d: rotation matrices; dir = t_a, s_a, t_b, s_b.
  ------------------------------------------------------------------------- */

  template <class T> struct OutT {
    T fa[3], ta[3], tb[3];
    T energy, axial, moment2, shear2, twist;    // moment2 = |M|^2, shear2 = |V|^2
    T dissip;    // ENERGY and DAMP: the power of the dampers (W), sum of c rate^2 over channels
  };
  using Out = OutT<double>;

  // the 3d beam: d = x_b - x_a, vr = v_b - v_a; T = double, or v2d, v4d, v8d for 2, 4 or 8
  // bonds at once
  template <class T, int DAMP, int LOADS, int ENERGY, class K>
  SEAICE_INLINE void beam3(const K &k, const T *li, const T *dir, const T *d, const T *ra,
                           const T *rb, const T *vr, const T *wa, const T *wb, OutT<T> &o)
  {
    const T len = li[0], il = li[1];
    const T e[3] = {d[0] * il, d[1] * il, d[2] * il};
    T ta[3], tb[3], sa[3], sb[3];
    rotate(ra, dir, ta);
    rotate(ra, dir + 3, sa);
    rotate(rb, dir + 6, tb);
    rotate(rb, dir + 9, sb);
    T psia[3], psib[3], sab[3];
    cross(e, ta, psia);
    cross(e, tb, psib);
    cross(sa, sb, sab);
    const T tau = dot(e, sab);
    T ga[3], gb[3];
    for (int c = 0; c < 3; c++) {
      ga[c] = k.c1 * psia[c] + k.c2 * psib[c];
      gb[c] = k.c1 * psib[c] + k.c2 * psia[c];
    }
    const T stretch = len - k.l0;
    T axial = k.ka * stretch, twist = k.ktw * tau;
    if (ENERGY)
      o.energy = 0.5 * k.ka * stretch * stretch +
                 0.5 * (k.c1 * (dot(psia, psia) + dot(psib, psib)) + 2.0 * k.c2 * dot(psia, psib)) +
                 0.5 * k.ktw * tau * tau;
    if (LOADS) {
      o.axial = axial;
      o.moment2 = vmax(dot(ga, ga), dot(gb, gb));
      o.twist = vabs(twist);
    }
    // twist gradients s_a x (s_b x e) and s_b x (e x s_a), expanded (a x (b x c) = b a.c - c a.b)
    const T sae = dot(sa, e), sbe = dot(sb, e), sasb = dot(sa, sb);
    T ua[3], ub[3], w1[3];
    for (int c = 0; c < 3; c++) {
      ua[c] = sb[c] * sae - e[c] * sasb;
      ub[c] = e[c] * sasb - sa[c] * sbe;
    }
    const T tae = dot(ta, e), tbe = dot(tb, e);
    if (DAMP) {
      const T ldot = dot(vr, e);
      T edot[3];
      for (int c = 0; c < 3; c++) edot[c] = (vr[c] - ldot * e[c]) * il;
      // rates of psi: edot x t + e x (omega x t) = edot x t + omega e.t - t e.omega
      T w3[3], dpsia[3], dpsib[3];
      const T wae = dot(wa, e), wbe = dot(wb, e);
      cross(edot, ta, dpsia);
      cross(edot, tb, dpsib);
      for (int c = 0; c < 3; c++) {
        dpsia[c] += wa[c] * tae - ta[c] * wae;
        dpsib[c] += wb[c] * tbe - tb[c] * wbe;
      }
      T rate_a[3], rate_b[3];    // the rates of psi themselves, for the dampers' power
      if (ENERGY)
        for (int c = 0; c < 3; c++) {
          rate_a[c] = dpsia[c];
          rate_b[c] = dpsib[c];
        }
      // objective rates: less the rigid rotation of the chord (e x edot, and the mean spin
      // about e), so that a rigidly turning beam is not damped
      T spin[3];
      cross(e, edot, spin);
      const T about = 0.5 * (wae + wbe);
      for (int c = 0; c < 3; c++) spin[c] += about * e[c];
      cross(spin, psia, w3);
      for (int c = 0; c < 3; c++) dpsia[c] -= w3[c];
      cross(spin, psib, w3);
      for (int c = 0; c < 3; c++) dpsib[c] -= w3[c];
      for (int c = 0; c < 3; c++) {
        ga[c] += k.cbx * dpsia[c];
        gb[c] += k.cbx * dpsib[c];
      }
      axial += k.cax * ldot;
      const T taudot = dot(edot, sab) + dot(wa, ua) + dot(wb, ub);
      twist += k.ctx * taudot;
      // the dampers' generalised forces (c times the objective rates) times the rates of the
      // deformations they act on: the power they take out of the particles
      if (ENERGY)
        o.dissip = k.cax * ldot * ldot + k.ctx * taudot * taudot +
                   k.cbx * (dot(dpsia, rate_a) + dot(dpsib, rate_b));
    }

    // gradient: dU/dd = (I - e e^T) G / L + N e, G = t_a x g_a + t_b x g_b + T (s_a x s_b)
    T ge[3];
    cross(ta, ga, ge);
    cross(tb, gb, w1);
    for (int c = 0; c < 3; c++) ge[c] += w1[c] + twist * sab[c];
    const T gee = dot(ge, e);
    T shear2 = {};
    for (int c = 0; c < 3; c++) {
      const T perp = (ge[c] - gee * e[c]) * il;
      shear2 += perp * perp;
      o.fa[c] = perp + axial * e[c];    // force on a is +dU/dd, on b -dU/dd
    }
    if (LOADS) o.shear2 = shear2;

    // torques: -t x (g x e) = e t.g - g t.e, and the twist
    const T tga = dot(ta, ga), tgb = dot(tb, gb);
    for (int c = 0; c < 3; c++) {
      o.ta[c] = e[c] * tga - ga[c] * tae - twist * ua[c];
      o.tb[c] = e[c] * tgb - gb[c] * tbe - twist * ub[c];
    }
  }

  // the chord length L and 1/L (3d: all of x; 2d: x and y)
  template <int DIM> SEAICE_INLINE void chord(const double *xa, const double *xb, double *li)
  {
    const double dx = xb[0] - xa[0], dy = xb[1] - xa[1], dz = (DIM == 3) ? xb[2] - xa[2] : 0.0;
    li[0] = sqrt(dx * dx + dy * dy + dz * dz);
    li[1] = 1.0 / li[0];
  }

  // li = chord<DIM>(xa, xb)
  template <int DIM, int DAMP, int LOADS, int ENERGY, class K>
  SEAICE_INLINE void beam_kernel(const K &k, const double *li, const double *dir, const double *xa,
                                 const double *xb, const double *ra, const double *rb,
                                 const double *va, const double *vb, const double *wa,
                                 const double *wb, Out &o)
  {
    if (DIM == 2) {
      const double dx = xb[0] - xa[0], dy = xb[1] - xa[1];
      const double len = li[0], il = li[1];
      const double ex = dx * il, ey = dy * il;
      const double tax = ra[0] * dir[0] - ra[1] * dir[1], tay = ra[1] * dir[0] + ra[0] * dir[1];
      const double tbx = rb[0] * dir[2] - rb[1] * dir[3], tby = rb[1] * dir[2] + rb[0] * dir[3];
      const double psia = ex * tay - ey * tax, psib = ex * tby - ey * tbx;    // (e x t).z
      double ga = k.c1 * psia + k.c2 * psib, gb = k.c1 * psib + k.c2 * psia;
      const double stretch = len - k.l0;
      double axial = k.ka * stretch;
      if (ENERGY)
        o.energy = 0.5 * k.ka * stretch * stretch +
                   0.5 * (k.c1 * (psia * psia + psib * psib) + 2.0 * k.c2 * psia * psib);
      if (LOADS) {
        o.axial = axial;
        o.moment2 = std::max(ga * ga, gb * gb);
        o.twist = 0.0;
      }
      if (DAMP) {
        // rates of psi: edot x t + e x (omega x t); the chord's own turn (about z, like psi)
        // drops out of the objective rate in 2d
        const double vrx = vb[0] - va[0], vry = vb[1] - va[1];
        const double ldot = vrx * ex + vry * ey;
        const double edx = (vrx - ldot * ex) * il, edy = (vry - ldot * ey) * il;
        const double dpsia = edx * tay - edy * tax + wa[2] * (ex * tax + ey * tay);
        const double dpsib = edx * tby - edy * tbx + wb[2] * (ex * tbx + ey * tby);
        ga += k.cbx * dpsia;
        gb += k.cbx * dpsib;
        axial += k.cax * ldot;
        if (ENERGY) o.dissip = k.cax * ldot * ldot + k.cbx * (dpsia * dpsia + dpsib * dpsib);
      }
      // gradient: (I - e e^T) G / L + N e with G = t_a x g_a + t_b x g_b (g along z)
      const double gex = tay * ga + tby * gb, gey = -(tax * ga + tbx * gb);
      const double gee = gex * ex + gey * ey;
      const double px = (gex - gee * ex) * il, py = (gey - gee * ey) * il;
      if (LOADS) o.shear2 = px * px + py * py;
      o.fa[0] = px + axial * ex;
      o.fa[1] = py + axial * ey;
      o.fa[2] = 0.0;
      // torques -t x (g x e): about z, -g (t.e)
      o.ta[0] = o.ta[1] = o.tb[0] = o.tb[1] = 0.0;
      o.ta[2] = -ga * (tax * ex + tay * ey);
      o.tb[2] = -gb * (tbx * ex + tby * ey);
      return;
    }

    const double d[3] = {xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
    const double vr[3] = {vb[0] - va[0], vb[1] - va[1], vb[2] - va[2]};
    beam3<double, DAMP, LOADS, ENERGY>(k, li, dir, d, ra, rb, vr, wa, wb, o);
  }

  // the rotation matrix of a turn about z by (cos, sin)
  inline void planar_rot(const double *cs, double *r)
  {
    r[0] = cs[0];
    r[1] = -cs[1];
    r[3] = cs[1];
    r[4] = cs[0];
    r[2] = r[5] = r[6] = r[7] = 0.0;
    r[8] = 1.0;
  }

  /* ----------------------------------------------------------------------
   breaking criteria (N > 0 in tension, c = rbar the outer fibre) as a utilisation: the
   largest of the applicable criteria's ratios of load to strength, 1 at failure.  A bond
   breaks when its utilisation with decide = true is >= 1; decide only skips the 3d plastic
   bisection where the interaction curve (above m + n = 1) shows the ratio is below 1 (fmax:
   a NaN criterion is passed over, as the comparisons of the criteria one by one do)
  ------------------------------------------------------------------------- */

  inline double utilisation(const Strength &s, const Beam &bm, bool dim2, double width, bool decide)
  {
    if (s.mode == NEVER) return 0.0;
    const double c = bm.rbar, n = bm.axial, m = bm.moment;

    // shear: |V|/A (+ |T| c / J in 3d)
    double tau = bm.shear / bm.area;
    if (!dim2) tau += bm.twist * c / bm.polar;
    double util = tau / s.tau_c;
    if (decide && util >= 1.0) return util;

    if (s.mode == ELASTIC) {
      // the first fibre yields in tension, or (with sigma_c) in compression
      util = std::fmax(util, (n / bm.area + m * c / bm.inertia) / s.sigma_t);
      if (s.sigma_c > 0.0) util = std::fmax(util, (-n / bm.area + m * c / bm.inertia) / s.sigma_c);
      return util;
    }

    // fully plastic section: axial force - bending moment interaction
    const double sy = (n >= 0.0 || s.sigma_c <= 0.0) ? s.sigma_t : s.sigma_c;
    const double np = sy * bm.area;
    const double mp = dim2 ? sy * width * c * c : 4.0 / 3.0 * sy * c * c * c;
    const double nn = (n >= 0.0 || s.sigma_c > 0.0) ? std::fabs(n) / np : 0.0;
    const double mm = m / mp;
    util = std::fmax(util, std::fmax(nn, mm));
    if (nn >= 1.0 || (decide && mm >= 1.0)) return util;
    if (dim2) return std::fmax(util, mm + nn * nn);    // rectangle: M/Mp + (N/Np)^2 = 1
    // circle: n = (2/pi)(phi + sin phi cos phi), m = cos^3 phi; the curve lies above m + n = 1
    if (decide && mm + nn < 1.0) return util;
    using MathConst::MY_PI;
    double lo = 0.0, hi = 0.5 * MY_PI;
    for (int it = 0; it < 60; it++) {
      const double mid = 0.5 * (lo + hi);
      ((2.0 / MY_PI) * (mid + sin(mid) * cos(mid)) < nn ? lo : hi) = mid;
    }
    const double cphi = cos(0.5 * (lo + hi));
    return std::fmax(util, mm / (cphi * cphi * cphi));
  }

}    // namespace SeaiceBeam
}    // namespace LAMMPS_NS

#endif
