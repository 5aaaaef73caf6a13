/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The frictional contact kernel of the package's pair styles: a linear spring-dashpot in the
// normal direction that never pulls, and a tangential spring with history, projected onto the
// tangent plane as the contact turns and capped by Coulomb's law (Luding's rescaling: when
// sliding, spring plus dashpot equal mu F_n).  The same arithmetic, in the same order, as
// LAMMPS's gran/hooke/history with limit_damping, so that the two agree to round-off.

#ifndef LMP_SEAICE_CONTACT_H
#define LMP_SEAICE_CONTACT_H

#include <cmath>

// the kernels sit in the innermost loops: have them inlined so that their inputs and outputs
// stay in registers
#if defined(__GNUC__)
#define SEAICE_INLINE inline __attribute__((always_inline))
#else
#define SEAICE_INLINE inline
#endif

// a loop over contacts without dependences from one to the next: have it vectorised
#if defined(__GNUC__) && !defined(__clang__)
#define SEAICE_SIMD _Pragma("GCC ivdep")
#else
#define SEAICE_SIMD
#endif

// x86-64 processors with AVX-512: the contact loops again, compiled for them and chosen at run
// time (Seaice::have_avx512()), so that a build for any x86-64 uses the vector units it finds
#if defined(__GNUC__) && defined(__x86_64__)
#define SEAICE_AVX512 1
#define SEAICE_AVX512_TARGET                                                                       \
  __attribute__((target("avx512f,avx512cd,avx512vl,avx512bw,avx512dq,avx2,fma,bmi,bmi2")))
// and for AVX2 (x86-64 processors since about 2013 without AVX-512: 4 doubles per register;
// no FMA, so that no build flag can fuse its products)
#define SEAICE_AVX2_TARGET __attribute__((target("avx2,bmi,bmi2")))
#endif

namespace LAMMPS_NS {
namespace Seaice {

  // this processor runs the AVX-512 kernels
  inline bool have_avx512()
  {
#ifdef SEAICE_AVX512
    static const bool yes =
        __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512cd") &&
        __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx2") &&
        __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
        __builtin_cpu_supports("bmi2");
    return yes;
#else
    return false;
#endif
  }

  // this processor runs the AVX2 kernels
  inline bool have_avx2()
  {
#ifdef SEAICE_AVX512
    static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi") &&
                            __builtin_cpu_supports("bmi2");
    return yes;
#else
    return false;
#endif
  }

  struct ContactLaw {
    double kn, kt;    // normal (secant: F_n = kn overlap) and tangential stiffness (N/m)
    double en;        // normal elastic energy 1/2 en overlap^2 (en = kn linear, 4/5 kn Hertz)
    double gn, gt;    // normal and tangential dashpots (N s/m)
    double mu;        // Coulomb friction coefficient
  };

  struct ContactForce {
    double ccel;      // normal force / r: the normal force on i is ccel * del
    double fs[3];     // tangential force on i (N)
    bool sliding;     // the Coulomb cap was reached
    double pdamp;     // work of the dashpots this step, >= 0 (J)
    double pfric;     // energy dissipated by sliding this step, >= 0 (J)
    double energy;    // elastic energy of both springs after the step (J)
  };

  // Pair geometry and motion, as the pair styles compute them anyway: del = x_i - x_j,
  // r = |del|, overlap = r_i + r_j - r > 0, vnnr = (v_i - v_j).del, vtr = tangential relative
  // velocity of the contact point (with rotation).
  struct ContactGeometry {
    double del[3];
    double r, rinv, rsqinv, overlap, vnnr;
    double vtr[3];
  };

  // r, 1/r, 1/r^2 and the overlap of a touching pair (0 < rsq < radsum^2), del already set
  SEAICE_INLINE void contact_distance(double rsq, double radsum, ContactGeometry &g)
  {
    g.r = std::sqrt(rsq);
    g.rinv = 1.0 / g.r;
    g.rsqinv = g.rinv * g.rinv;
    g.overlap = radsum - g.r;
  }

  // relative normal velocity (vnnr) and tangential velocity of the contact point with rotation
  // (LAMMPS's gran styles' arithmetic: lever arms r_i and r_j); needs del, rinv, rsqinv.
  // vi, vj, wi, wj: the velocities and angular velocities of the two atoms (3 values each)
  template <int DIM>
  SEAICE_INLINE void contact_geometry(const double *vi, const double *vj, const double *wi,
                                      const double *wj, double radi, double radj,
                                      ContactGeometry &g)
  {
    const double *del = g.del;
    double vr[3], vnnr = 0.0;
    for (int k = 0; k < DIM; k++) {
      vr[k] = vi[k] - vj[k];
      vnnr += vr[k] * del[k];
    }
    g.vnnr = vnnr;
    double vt[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < DIM; k++) vt[k] = vr[k] - del[k] * vnnr * g.rsqinv;
    const double wr3 = (radi * wi[2] + radj * wj[2]) * g.rinv;
    if (DIM == 2) {
      g.vtr[0] = vt[0] + del[1] * wr3;
      g.vtr[1] = vt[1] - del[0] * wr3;
      g.vtr[2] = 0.0;
    } else {
      const double wr1 = (radi * wi[0] + radj * wj[0]) * g.rinv;
      const double wr2 = (radi * wi[1] + radj * wj[1]) * g.rinv;
      g.vtr[0] = vt[0] - (del[2] * wr2 - del[1] * wr3);
      g.vtr[1] = vt[1] - (del[0] * wr3 - del[2] * wr1);
      g.vtr[2] = vt[2] - (del[1] * wr1 - del[0] * wr2);
    }
  }

  // single()'s "at the Coulomb limit": a tangential force ft within a relative 1e-10 of the
  // limit (N).  A sliding step leaves the stored spring at the limit; read back without the
  // next step's slip it gives the limit again only to round-off, either side of it.
  SEAICE_INLINE bool at_coulomb_limit(double ft, double limit)
  {
    return ft > 0.0 && ft >= (1.0 - 1e-10) * limit;
  }

  // One contact, DIM = 2 or 3 (in 2d the z components are zero and skipped).  shear = the
  // stored spring (m); update: advance it (false in a run's setup and in single());
  // tally: the dissipated works; energy: the elastic energy.  DAMP = 0: the law has no
  // dashpots (gn = gt = 0), FRIC = 0: no friction (mu = 0); their terms are then left out at
  // compile time, with the same results.  Written without branches on the contact's state
  // (selects instead), so that a loop over contacts can be vectorised.
  template <int DIM, int DAMP = 1, int FRIC = 1>
  SEAICE_INLINE void contact_force(const ContactLaw &c, const ContactGeometry &g, double *shear,
                                   bool update, double dt, bool tally, bool energy,
                                   ContactForce &out)
  {
    const double *del = g.del, *vtr = g.vtr;
    out.energy = out.pdamp = out.pfric = 0.0;

    // normal: spring and dashpot, never attractive
    double ccel = c.kn * g.overlap * g.rinv;
    if (DAMP) ccel -= c.gn * g.vnnr * g.rsqinv;
    ccel = (ccel < 0.0) ? 0.0 : ccel;
    out.ccel = ccel;

    // frictionless: no tangential spring, at no cost
    if (!FRIC) {
      shear[0] = shear[1] = shear[2] = 0.0;
      out.fs[0] = out.fs[1] = out.fs[2] = 0.0;
      out.sliding = false;
      out.energy = 0.5 * c.en * g.overlap * g.overlap;
      if (tally && DAMP) out.pdamp = -(ccel * g.r - c.kn * g.overlap) * g.vnnr * g.rinv * dt;
      return;
    }

    // tangential spring: advance, then project onto the current tangent plane
    const double step = update ? dt : 0.0, keep = update ? 1.0 : 0.0;
    for (int k = 0; k < DIM; k++) shear[k] += vtr[k] * step;
    double shr2 = 0.0, rsht = 0.0;
    for (int k = 0; k < DIM; k++) {
      shr2 += shear[k] * shear[k];
      rsht += shear[k] * del[k];
    }
    rsht *= g.rsqinv * keep;
    for (int k = 0; k < DIM; k++) shear[k] -= rsht * del[k];

    double fs[3] = {0.0, 0.0, 0.0}, fs2 = 0.0;
    for (int k = 0; k < DIM; k++) {
      fs[k] = DAMP ? -(c.kt * shear[k] + c.gt * vtr[k]) : -(c.kt * shear[k]);
      fs2 += fs[k] * fs[k];
    }

    // Coulomb: rescale spring and force to the limit mu F_n (sliding means fs2 > fn^2 >= 0, so
    // that the square root is not 0); a spring of zero length leaves no force
    const double fn = c.mu * std::fabs(ccel * g.r);
    double trial[3] = {shear[0], shear[1], shear[2]};
    const bool fric = (c.mu != 0.0);
    const bool sliding = fric & (fs2 > fn * fn);    // (& of masks, not a branch)
    const bool spring = sliding & (shr2 != 0.0);
    const double scale = sliding ? fn / std::sqrt(sliding ? fs2 : 1.0) : 1.0;
    if (DAMP) {
      const double gk = c.gt / c.kt;
      for (int k = 0; k < DIM; k++)
        shear[k] = spring ? scale * (shear[k] + gk * vtr[k]) - gk * vtr[k] : shear[k];
    } else
      for (int k = 0; k < DIM; k++) shear[k] = spring ? shear[k] * scale : shear[k];
    const double fscale = sliding ? (spring ? scale : 0.0) : 1.0;
    for (int k = 0; k < DIM; k++) {
      // mu = 0: no tangential spring
      shear[k] = fric ? shear[k] : 0.0;
      fs[k] = fric ? fs[k] * fscale : 0.0;
    }
    out.sliding = sliding;
    for (int k = 0; k < 3; k++) out.fs[k] = fs[k];

    if (energy || tally) {
      double new2 = 0.0;
      for (int k = 0; k < DIM; k++) new2 += shear[k] * shear[k];
      out.energy = 0.5 * (c.en * g.overlap * g.overlap + c.kt * new2);
      if (tally) {
        // dissipation: the dashpots' work and, when sliding, the work done on the spring by
        // this step's slip b = vtr dt at the new (capped) spring force, less the energy the
        // spring kept: k_t s.b - (k_t/2)(|s|^2 - |s_old|^2), s_old = trial - b.  Steady
        // sliding gives mu F_n |b|; a spring released as F_n vanishes gives its energy.
        double pdamp = DAMP ? -(ccel * g.r - c.kn * g.overlap) * g.vnnr * g.rinv * dt : 0.0;
        double v2 = 0.0, sb = 0.0, old2 = 0.0;
        for (int k = 0; k < DIM; k++) {
          const double bk = vtr[k] * dt;
          v2 += vtr[k] * vtr[k];
          sb += shear[k] * bk;
          old2 += (trial[k] - bk) * (trial[k] - bk);
        }
        const double dash = (DAMP && fric) ? c.gt * v2 * dt : 0.0;
        // (weights 1 and 0 instead of a select: the compiler would make the products
        // conditional, which it cannot vectorise)
        const double slid = sliding ? 1.0 : 0.0;
        out.pfric = slid * (dash + c.kt * sb - 0.5 * c.kt * (new2 - old2));
        out.pdamp = pdamp + (1.0 - slid) * dash;
      }
    }
  }

}    // namespace Seaice
}    // namespace LAMMPS_NS

#endif
