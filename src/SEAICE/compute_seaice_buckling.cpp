/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   compute seaice/buckling: the buckling wavelength and amplitude of a
   floating sheet in the side view, from the real FFT (FFTW3) of its binned,
   detrended and zero-padded deflection profile.
------------------------------------------------------------------------- */

#include "compute_seaice_buckling.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "seaice_cite.h"
#include "update.h"

#include <fftw3.h>

#include <cmath>
#include <limits>
#include <string>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeSeaiceBuckling::ComputeSeaiceBuckling(LAMMPS *lmp, int narg, char **arg)
    : Compute(lmp, narg, arg), nbin(0), pad(8), nfft(0), vert(domain->dimension == 2 ? 1 : 2),
      xlo(0.0), xhi(0.0), dx(0.0), spectrum(nullptr), in(nullptr), out(nullptr), plan(nullptr)
{
  if (narg < 6)
    error->all(FLERR, "Illegal compute seaice/buckling command: needs N xlo xhi "
                      "[pad P] [vertical y|z]");
  nbin = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nbin < 4)
    error->all(FLERR, "Illegal compute seaice/buckling N = " + std::string(arg[3]) +
                          ": needs at least 4 bins");
  xlo = utils::numeric(FLERR, arg[4], false, lmp);
  xhi = utils::numeric(FLERR, arg[5], false, lmp);
  if (!(xhi > xlo))
    error->all(FLERR, "Illegal compute seaice/buckling xlo xhi = " + std::string(arg[4]) + " " +
                          arg[5] + ": needs xhi > xlo");
  int iarg = 6;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key != "pad" && key != "vertical")
      error->all(FLERR,
                 "Illegal compute seaice/buckling keyword '" + key + "': must be pad or vertical");
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal compute seaice/buckling " + key + ": needs a value");
    const std::string val = arg[iarg + 1];
    if (key == "pad") {
      pad = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (pad < 1)
        error->all(FLERR, "Illegal compute seaice/buckling pad " + val + ": must be >= 1");
    } else {
      vert = Seaice::vertical_axis(lmp, "compute seaice/buckling", val);
    }
    iarg += 2;
  }
  dx = (xhi - xlo) / nbin;
  nfft = pad * nbin;

  vector_flag = 1;
  size_vector = 3;
  extvector = 0;
  vector = values;
  array_flag = 1;
  size_array_rows = nfft / 2;
  size_array_cols = 2;
  extarray = 0;
  for (double &v : values) v = 0.0;
  memory->create(spectrum, size_array_rows, 2, "seaice/buckling:spectrum");
  array = spectrum;
  for (int k = 0; k < size_array_rows; k++) {
    spectrum[k][0] = nfft * dx / (k + 1);
    spectrum[k][1] = 0.0;
  }

  // one plan, made now; FFTW_ESTIMATE: the same algorithm on every rank and every run
  in = fftw_alloc_real(nfft);
  out = fftw_alloc_complex(nfft / 2 + 1);
  plan = fftw_plan_dft_r2c_1d(nfft, in, (fftw_complex *)out, FFTW_ESTIMATE);
  if (!in || !out || !plan) error->all(FLERR, "Compute seaice/buckling: FFTW plan failed");

  // the reference profile: the group's mean vertical position per bin now
  bin_means(reference);
  int filled = 0;
  for (double r : reference) filled += std::isnan(r) ? 0 : 1;
  if (filled < 2)
    error->all(FLERR, "Compute seaice/buckling: fewer than 2 of the " + std::to_string(nbin) +
                          " bins between xlo and xhi hold atoms of group " + std::string(arg[1]) +
                          " when the compute is made");
}

ComputeSeaiceBuckling::~ComputeSeaiceBuckling()
{
  if (plan) fftw_destroy_plan((fftw_plan)plan);
  fftw_free(in);
  fftw_free(out);
  memory->destroy(spectrum);
}

/* ----------------------------------------------------------------------
   mean vertical position of the group's atoms per bin (NaN where a bin is empty)
------------------------------------------------------------------------- */

void ComputeSeaiceBuckling::bin_means(std::vector<double> &mean)
{
  double **x = atom->x;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  std::vector<double> local(2 * nbin, 0.0), all(2 * nbin);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double s = (x[i][0] - xlo) / dx;
    if (!(s >= 0.0 && s < nbin)) continue;
    const int b = static_cast<int>(s);
    local[2 * b] += 1.0;
    local[2 * b + 1] += x[i][vert];
  }
  MPI_Allreduce(local.data(), all.data(), 2 * nbin, MPI_DOUBLE, MPI_SUM, world);
  mean.resize(nbin);
  for (int b = 0; b < nbin; b++)
    mean[b] =
        (all[2 * b] > 0.0) ? all[2 * b + 1] / all[2 * b] : std::numeric_limits<double>::quiet_NaN();
}

/* ----------------------------------------------------------------------
   deflection, detrended; padded FFT; peak and spectrum
------------------------------------------------------------------------- */

void ComputeSeaiceBuckling::evaluate()
{
  std::vector<double> now;
  bin_means(now);
  // deflection where the bin holds atoms now and held them at the reference; the others
  // linearly between the nearest such bins (constant beyond the first and the last)
  std::vector<double> w(nbin);
  std::vector<int> known;
  for (int b = 0; b < nbin; b++) {
    w[b] = now[b] - reference[b];
    if (!std::isnan(w[b])) known.push_back(b);
  }
  profile.assign(nbin, 0.0);
  if (!known.empty()) {
    for (int b = 0; b <= known.front(); b++) profile[b] = w[known.front()];
    for (int b = known.back(); b < nbin; b++) profile[b] = w[known.back()];
    for (size_t k = 0; k + 1 < known.size(); k++) {
      const int b0 = known[k], b1 = known[k + 1];
      for (int b = b0; b <= b1; b++)
        profile[b] = w[b0] + (w[b1] - w[b0]) * double(b - b0) / double(b1 - b0);
    }
  }

  // remove the mean and the linear trend (least squares over the bin centres)
  const double cmid = 0.5 * (nbin - 1);
  double mean = 0.0, sxy = 0.0, sxx = 0.0;
  for (int b = 0; b < nbin; b++) mean += profile[b];
  mean /= nbin;
  for (int b = 0; b < nbin; b++) {
    sxy += (b - cmid) * (profile[b] - mean);
    sxx += (b - cmid) * (b - cmid);
  }
  const double slope = sxy / sxx;
  double sum2 = 0.0;
  for (int b = 0; b < nbin; b++) {
    profile[b] -= mean + slope * (b - cmid);
    sum2 += profile[b] * profile[b];
  }
  values[2] = sqrt(sum2 / nbin);

  for (int b = 0; b < nfft; b++) in[b] = (b < nbin) ? profile[b] : 0.0;
  fftw_execute((fftw_plan)plan);
  const fftw_complex *c = (const fftw_complex *)out;
  int peak = 1;
  double best = -1.0;
  for (int k = 1; k <= nfft / 2; k++) {
    const double amp = 2.0 * sqrt(c[k][0] * c[k][0] + c[k][1] * c[k][1]) / nbin;
    spectrum[k - 1][1] = amp;
    if (amp > best) {
      best = amp;
      peak = k;
    }
  }
  // a flat profile has no dominant wavelength: 0
  values[0] = (best > 0.0) ? nfft * dx / peak : 0.0;
  values[1] = best;
}

void ComputeSeaiceBuckling::compute_vector()
{
  invoked_vector = update->ntimestep;
  evaluate();
}

void ComputeSeaiceBuckling::compute_array()
{
  invoked_array = update->ntimestep;
  evaluate();
}

double ComputeSeaiceBuckling::memory_usage()
{
  return (double)(2 * size_array_rows + 4 * nbin + 2 * nfft) * sizeof(double);
}
