/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: the scan of floe_coulomb's neighbor pairs for any
   processor (seaice_scan.h, 4 pairs at a time in 16-byte vectors) against the
   loop for one pair, on random pairs: the same codes and the same lists.
   No LAMMPS: it also runs cross-compiled for AArch64 under QEMU (cross_scan.sh).
------------------------------------------------------------------------- */

#include "seaice_scan.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

using namespace LAMMPS_NS::Seaice;

namespace {

constexpr int CHUNK = 256;

struct Scene {
  std::vector<double> x, radius;    // 3 values per atom; radii
  std::vector<int> pi, pj, state;
};

// natoms atoms in a box, and pairs of them: far apart, overlapping, at a distance within a few
// ulps of the radius sum (where the order of the sums decides), exactly touching (3-4-5
// triangles, rsq == radsum^2: apart), with NaN or infinite coordinates, in every state (bit 0
// touching before, bit 1 bonded)
Scene make_scene(std::mt19937_64 &rng, int dim, int natoms, int npairs)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scene s;
  s.x.resize(3 * natoms);
  s.radius.resize(natoms);
  for (int a = 0; a < natoms; a++) {
    for (int d = 0; d < 3; d++) s.x[3 * a + d] = (d < dim) ? 10.0 * u(rng) : 0.0;
    s.radius[a] = 0.2 + 0.8 * u(rng);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int p = 0; p < npairs; p++) {
    const int i = (int)(rng() % natoms);
    int j = (int)(rng() % natoms);
    if (j == i) j = (j + 1) % natoms;
    const int kind = (int)(rng() % 8);
    double *xi = &s.x[3 * i], *xj = &s.x[3 * j];
    if (kind == 1 || kind == 2) {
      // j at the radius sum from i, in a random direction, nudged by a few ulps
      double dir[3] = {u(rng) - 0.5, u(rng) - 0.5, dim == 3 ? u(rng) - 0.5 : 0.0};
      const double len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
      double dist = s.radius[i] + s.radius[j];
      for (int k = (int)(rng() % 7); k > 0; k--)
        dist = std::nextafter(dist, (rng() & 1) ? 0.0 : 100.0);
      for (int d = 0; d < dim; d++) xj[d] = xi[d] + dist * dir[d] / len;
    } else if (kind == 3) {
      // exactly touching: (3, 4) apart in x, y, radii 2 and 3
      s.radius[i] = 2.0;
      s.radius[j] = 3.0;
      xj[0] = xi[0] + 3.0;
      xj[1] = xi[1] + 4.0;
      xj[2] = xi[2];
    } else if (kind == 4) {
      const int d = (int)(rng() % dim);
      ((rng() & 1) ? xi : xj)[d] = (rng() % 3 == 0) ? inf : nan;
    } else if (kind == 5) {
      for (int d = 0; d < dim; d++) xj[d] = xi[d] + 0.5 * (u(rng) - 0.5);    // overlapping
    }
    s.pi.push_back(i);
    s.pj.push_back(j);
    s.state.push_back((int)(rng() % 4));
  }
  return s;
}

// the scan against the loop for one pair, chunk by chunk (of random lengths, most not a
// multiple of 4); returns the number of differences and counts the pairs touching and changed
template <int DIM> int compare(const Scene &s, std::mt19937_64 &rng, long &ntouch, long &nchanged)
{
  int bad = 0;
  const int np = (int)s.pi.size();
  for (int p0 = 0; p0 < np;) {
    const int m = std::min(np - p0, (int)(rng() % (CHUNK + 1)));
    int code[CHUNK], touching[CHUNK + 4], changed[CHUNK + 4];
    int code1[CHUNK], touching1[CHUNK + 4], changed1[CHUNK + 4];
    int n = -1, nchange = -1, n1 = 0, nchange1 = 0;
    pair_codes<DIM>(s.x.data(), s.radius.data(), &s.pi[p0], &s.pj[p0], &s.state[p0], m, code,
                    touching, n, changed, nchange);
    pair_codes_one<DIM>(s.x.data(), s.radius.data(), &s.pi[p0], &s.pj[p0], &s.state[p0], 0, m,
                        code1, touching1, n1, changed1, nchange1);
    if (n != n1 || nchange != nchange1) {
      if (bad < 5)
        std::printf("%dd chunk at %d (%d pairs): %d and %d touching, %d and %d changed\n", DIM, p0,
                    m, n, n1, nchange, nchange1);
      bad++;
    } else {
      for (int q = 0; q < m; q++)
        if (code[q] != code1[q]) {
          if (bad < 5)
            std::printf("%dd pair %d: code %d, one pair at a time %d\n", DIM, p0 + q, code[q],
                        code1[q]);
          bad++;
        }
      for (int k = 0; k < n; k++) bad += touching[k] != touching1[k];
      for (int k = 0; k < nchange; k++) bad += changed[k] != changed1[k];
    }
    ntouch += n1;
    nchanged += nchange1;
    p0 += m;
    if (m == 0 && p0 == np) break;
  }
  return bad;
}

}    // namespace

int main()
{
  std::mt19937_64 rng(20261224);
  int bad = 0;
  for (int dim = 2; dim <= 3; dim++) {
    long npairs = 0, ntouch = 0, nchanged = 0;
    for (int scene = 0; scene < 40; scene++) {
      const int natoms = 50 + (int)(rng() % 400);
      const int npairs_scene = 1000 + (int)(rng() % 3000);
      const Scene s = make_scene(rng, dim, natoms, npairs_scene);
      npairs += (long)s.pi.size();
      bad +=
          (dim == 2) ? compare<2>(s, rng, ntouch, nchanged) : compare<3>(s, rng, ntouch, nchanged);
    }
    std::printf("%dd: %ld pairs, %ld touching, %ld beginning or ending\n", dim, npairs, ntouch,
                nchanged);
  }
#ifdef SEAICE_SCAN_VECTOR
  std::printf("the scan in 16-byte vectors against one pair at a time: %d differences\n", bad);
#else
  std::printf("no 16-byte vectors on this processor: the scan is the loop for one pair\n");
#endif
  return bad ? 1 : 0;
}
