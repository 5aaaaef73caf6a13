/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   compute seaice/buckling: the buckling wavelength and amplitude of a
   floating sheet in the side view, from the real FFT (FFTW3) of its binned,
   detrended and zero-padded deflection profile; in 3d also per strip along y.
------------------------------------------------------------------------- */

#include "compute_seaice_buckling.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "seaice_cite.h"
#include "update.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeSeaiceBuckling::ComputeSeaiceBuckling(LAMMPS *lmp, int narg, char **arg)
    : Compute(lmp, narg, arg), nbin(0), pad(8), nfft(0), vert(domain->dimension == 2 ? 1 : 2),
      nstrip(0), xlo(0.0), xhi(0.0), dx(0.0), ylo(0.0), wy(0.0), spectrum(nullptr), in(nullptr),
      out(nullptr), plan(nullptr)
{
  if (narg < 6)
    error->all(FLERR, "Illegal compute seaice/buckling command: needs N xlo xhi "
                      "[pad P] [vertical y|z] [strips S]");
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
    if (key != "pad" && key != "vertical" && key != "strips")
      error->all(FLERR, "Illegal compute seaice/buckling keyword '" + key +
                            "': must be pad, vertical or strips");
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal compute seaice/buckling " + key + ": needs a value");
    const std::string val = arg[iarg + 1];
    if (key == "pad") {
      pad = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (pad < 1)
        error->all(FLERR, "Illegal compute seaice/buckling pad " + val + ": must be >= 1");
    } else if (key == "strips") {
      nstrip = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nstrip < 1)
        error->all(FLERR, "Illegal compute seaice/buckling strips " + val + ": must be >= 1");
    } else {
      vert = Seaice::vertical_axis(lmp, "compute seaice/buckling", val);
    }
    iarg += 2;
  }
  if (nstrip > 0 && (domain->dimension != 3 || vert != 2))
    error->all(FLERR, "Illegal compute seaice/buckling strips: only in 3d with the vertical z "
                      "(strips lie along y)");
  dx = (xhi - xlo) / nbin;
  nfft = pad * nbin;
  ylo = domain->boxlo[1];
  wy = domain->prd[1] / (nstrip ? nstrip : 1);

  vector_flag = 1;
  size_vector = nstrip ? 7 : 3;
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

  // the reference profiles: the group's mean vertical position per bin now, of the whole
  // and of each strip
  bin_means(reference);
  for (int k = 0; k <= nstrip; k++) {
    int filled = 0;
    for (int b = 0; b < nbin; b++) filled += std::isnan(reference[k * nbin + b]) ? 0 : 1;
    if (filled < 2)
      error->all(FLERR, "Compute seaice/buckling: fewer than 2 of the " + std::to_string(nbin) +
                            " bins between xlo and xhi hold atoms of group " + std::string(arg[1]) +
                            (k ? " in strip " + std::to_string(k) : std::string()) +
                            " when the compute is made");
  }
}

ComputeSeaiceBuckling::~ComputeSeaiceBuckling()
{
  if (plan) fftw_destroy_plan((fftw_plan)plan);
  fftw_free(in);
  fftw_free(out);
  memory->destroy(spectrum);
}

/* ----------------------------------------------------------------------
   mean vertical position of the group's atoms per bin (NaN where a bin is empty): nbin bins
   of the whole window, then nbin for each strip along y
------------------------------------------------------------------------- */

void ComputeSeaiceBuckling::bin_means(std::vector<double> &mean)
{
  double **x = atom->x;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int n = nbin * (nstrip + 1);
  std::vector<double> local(2 * n, 0.0), all(2 * n);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double s = (x[i][0] - xlo) / dx;
    if (!(s >= 0.0 && s < nbin)) continue;
    int b = static_cast<int>(s);
    local[2 * b] += 1.0;
    local[2 * b + 1] += x[i][vert];
    if (!nstrip) continue;
    b += nbin * (1 + std::min(nstrip - 1, std::max(0, int(std::floor((x[i][1] - ylo) / wy)))));
    local[2 * b] += 1.0;
    local[2 * b + 1] += x[i][vert];
  }
  MPI_Allreduce(local.data(), all.data(), 2 * n, MPI_DOUBLE, MPI_SUM, world);
  mean.resize(n);
  for (int b = 0; b < n; b++)
    mean[b] =
        (all[2 * b] > 0.0) ? all[2 * b + 1] / all[2 * b] : std::numeric_limits<double>::quiet_NaN();
}

/* ----------------------------------------------------------------------
   one profile (nbin bins from `now` and `ref`): deflection, detrended; padded FFT; its
   dominant wavelength, amplitude and rms into out[0..2], and the spectrum when asked
------------------------------------------------------------------------- */

void ComputeSeaiceBuckling::analyse(const double *now, const double *ref, double *result,
                                    bool keep_spectrum)
{
  // deflection where the bin holds atoms now and held them at the reference; the others
  // linearly between the nearest such bins (constant beyond the first and the last)
  std::vector<double> w(nbin);
  std::vector<int> known;
  for (int b = 0; b < nbin; b++) {
    w[b] = now[b] - ref[b];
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
  result[2] = sqrt(sum2 / nbin);

  for (int b = 0; b < nfft; b++) in[b] = (b < nbin) ? profile[b] : 0.0;
  fftw_execute((fftw_plan)plan);
  const fftw_complex *c = (const fftw_complex *)out;
  int peak = 1;
  double best = -1.0;
  for (int k = 1; k <= nfft / 2; k++) {
    const double amp = 2.0 * sqrt(c[k][0] * c[k][0] + c[k][1] * c[k][1]) / nbin;
    if (keep_spectrum) spectrum[k - 1][1] = amp;
    if (amp > best) {
      best = amp;
      peak = k;
    }
  }
  // a flat profile has no dominant wavelength: 0
  result[0] = (best > 0.0) ? nfft * dx / peak : 0.0;
  result[1] = best;
}

/* ----------------------------------------------------------------------
   the whole window's figures and spectrum; with strips, the mean and standard deviation over
   the strips of their dominant wavelengths and amplitudes
------------------------------------------------------------------------- */

void ComputeSeaiceBuckling::evaluate()
{
  std::vector<double> now;
  bin_means(now);
  analyse(now.data(), reference.data(), values, true);
  if (!nstrip) return;
  double sum[2] = {0.0, 0.0}, sum2[2] = {0.0, 0.0}, one[3];
  for (int k = 1; k <= nstrip; k++) {
    analyse(now.data() + k * nbin, reference.data() + k * nbin, one, false);
    for (int c = 0; c < 2; c++) {
      sum[c] += one[c];
      sum2[c] += one[c] * one[c];
    }
  }
  for (int c = 0; c < 2; c++) {
    const double mean = sum[c] / nstrip;
    values[3 + 2 * c] = mean;
    values[4 + 2 * c] = sqrt(std::max(0.0, sum2[c] / nstrip - mean * mean));
  }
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
  return (double)(2 * size_array_rows + 3 * nbin * (nstrip + 1) + nbin + 2 * nfft) * sizeof(double);
}
