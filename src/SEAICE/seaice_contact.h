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

namespace LAMMPS_NS {
namespace Seaice {

  struct ContactLaw {
    double kn, kt;    // normal and tangential stiffness (N/m)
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

  // del = x_i - x_j, rsq = |del|^2, r = sqrt(rsq), overlap = r_i + r_j - r > 0, vr = v_i - v_j,
  // vtr = tangential relative velocity at the contact (with rotation), shear = history (m),
  // update: advance the history (false at setup and for single()), tally: the works above
  inline void contact_force(const ContactLaw &c, const double *del, double rsq, double r,
                            double overlap, const double *vr, const double *vtr, double *shear,
                            bool update, double dt, bool tally, ContactForce &out)
  {
    const double rinv = 1.0 / r, rsqinv = 1.0 / rsq;
    const double vnnr = vr[0] * del[0] + vr[1] * del[1] + vr[2] * del[2];

    // normal: spring and dashpot, never attractive
    double ccel = c.kn * overlap * rinv - c.gn * vnnr * rsqinv;
    if (ccel < 0.0) ccel = 0.0;

    // tangential spring: advance, then project onto the current tangent plane
    if (update) {
      shear[0] += vtr[0] * dt;
      shear[1] += vtr[1] * dt;
      shear[2] += vtr[2] * dt;
    }
    const double shrmag =
        std::sqrt(shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2]);
    const double rsht = (shear[0] * del[0] + shear[1] * del[1] + shear[2] * del[2]) * rsqinv;
    if (update) {
      shear[0] -= rsht * del[0];
      shear[1] -= rsht * del[1];
      shear[2] -= rsht * del[2];
    }

    double fs1 = -(c.kt * shear[0] + c.gt * vtr[0]);
    double fs2 = -(c.kt * shear[1] + c.gt * vtr[1]);
    double fs3 = -(c.kt * shear[2] + c.gt * vtr[2]);

    // Coulomb: rescale spring and force to the limit mu F_n
    const double trial[3] = {shear[0], shear[1], shear[2]};
    const double fs = std::sqrt(fs1 * fs1 + fs2 * fs2 + fs3 * fs3);
    const double fn = c.mu * std::fabs(ccel * r);
    out.sliding = (fs > fn);
    if (out.sliding) {
      if (shrmag != 0.0) {
        const double scale = fn / fs, g = c.gt / c.kt;
        shear[0] = scale * (shear[0] + g * vtr[0]) - g * vtr[0];
        shear[1] = scale * (shear[1] + g * vtr[1]) - g * vtr[1];
        shear[2] = scale * (shear[2] + g * vtr[2]) - g * vtr[2];
        fs1 *= scale;
        fs2 *= scale;
        fs3 *= scale;
      } else
        fs1 = fs2 = fs3 = 0.0;
    }
    out.ccel = ccel;
    out.fs[0] = fs1;
    out.fs[1] = fs2;
    out.fs[2] = fs3;

    const double new2 = shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2];
    out.energy = 0.5 * (c.kn * overlap * overlap + c.kt * new2);
    out.pdamp = out.pfric = 0.0;
    if (tally) {
      // dissipation: the dashpots' work and, when sliding, the work done on the spring by
      // this step's slip b = vtr dt at the new (capped) spring force, less the energy the
      // spring kept: k_t s.b - (k_t/2)(|s|^2 - |s_old|^2), s_old = trial - b.  Steady
      // sliding gives mu F_n |b|; a spring released as F_n vanishes gives its energy.
      out.pdamp = -(ccel * r - c.kn * overlap) * vnnr * rinv * dt;
      const double dash = c.gt * (vtr[0] * vtr[0] + vtr[1] * vtr[1] + vtr[2] * vtr[2]) * dt;
      if (out.sliding) {
        double sb = 0.0, old2 = 0.0;
        for (int k = 0; k < 3; k++) {
          const double bk = vtr[k] * dt;
          sb += shear[k] * bk;
          old2 += (trial[k] - bk) * (trial[k] - bk);
        }
        out.pfric = dash + c.kt * sb - 0.5 * c.kt * (new2 - old2);
      } else
        out.pdamp += dash;
    }
  }

}    // namespace Seaice
}    // namespace LAMMPS_NS

#endif
