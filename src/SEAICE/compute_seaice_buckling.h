/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(seaice/buckling,ComputeSeaiceBuckling);
// clang-format on
#else

#ifndef LMP_COMPUTE_SEAICE_BUCKLING_H
#define LMP_COMPUTE_SEAICE_BUCKLING_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

// the buckling of a floating sheet: deflection profile along x (binned, relative to the
// profile when the compute was made), its spectrum (FFTW), dominant wavelength and amplitude
class ComputeSeaiceBuckling : public Compute {
 public:
  ComputeSeaiceBuckling(class LAMMPS *, int, char **);
  ~ComputeSeaiceBuckling() override;
  void init() override {}
  void compute_vector() override;
  void compute_array() override;
  double memory_usage() override;

 private:
  int nbin, pad, nfft, vert;
  int nstrip;    // strips along y (3d), 0: none
  double xlo, xhi, dx;
  double ylo, wy;                   // the strips: the box's y extent when made, in nstrip parts
  std::vector<double> reference;    // mean vertical position per bin when made (NaN: empty):
                                    // the whole window's nbin bins, then each strip's
  std::vector<double> profile;      // detrended deflection per bin
  double values[7];
  double **spectrum;    // nfft/2 rows: wavelength, amplitude
  double *in;           // FFTW buffers and plan
  void *out, *plan;

  void bin_means(std::vector<double> &);
  void analyse(const double *, const double *, double *, bool);
  void evaluate();
};

}    // namespace LAMMPS_NS

#endif
#endif
