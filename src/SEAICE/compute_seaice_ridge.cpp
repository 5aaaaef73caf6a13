/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   compute seaice/ridge: the sail height and keel depth of a side-view
   ridge (in 3d also per strip along the ridge line) and the number and
   sizes of the blocks it is built of (the pieces of the group connected
   through intact bonds).
------------------------------------------------------------------------- */

#include "compute_seaice_ridge.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "seaice_cite.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeSeaiceRidge::ComputeSeaiceRidge(LAMMPS *lmp, int narg, char **arg)
    : Compute(lmp, narg, arg), level(0.0), vert(domain->dimension == 2 ? 1 : 2), nstrip(0),
      strip(nullptr)
{
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key != "level" && key != "vertical" && key != "strips")
      error->all(FLERR, "Illegal compute seaice/ridge keyword '" + key +
                            "': must be level, vertical or strips");
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal compute seaice/ridge " + key + ": needs a value");
    const std::string val = arg[iarg + 1];
    if (key == "level") {
      level = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    } else if (key == "strips") {
      nstrip = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nstrip < 1)
        error->all(FLERR, "Illegal compute seaice/ridge strips " + val + ": must be >= 1");
    } else {
      vert = Seaice::vertical_axis(lmp, "compute seaice/ridge", val);
    }
    iarg += 2;
  }
  if (atom->molecular == Atom::TEMPLATE)
    error->all(FLERR, "Compute seaice/ridge does not support molecule templates "
                      "(atom_style template)");
  if (!atom->radius_flag)
    error->all(FLERR, "Compute seaice/ridge requires an atom style with a radius "
                      "(e.g. atom_style hybrid sphere bond)");
  if (nstrip > 0 && (domain->dimension != 3 || vert != 2))
    error->all(FLERR, "Illegal compute seaice/ridge strips: only in 3d with the vertical z "
                      "(strips lie along y)");
  vector_flag = 1;
  size_vector = nstrip ? 9 : 5;
  extvector = 0;
  vector = values;
  for (double &v : values) v = 0.0;
  if (nstrip) {
    array_flag = 1;
    size_array_rows = nstrip;
    size_array_cols = 3;
    extarray = 0;
    memory->create(strip, nstrip, 3, "seaice/ridge:strip");
    array = strip;
  }
}

ComputeSeaiceRidge::~ComputeSeaiceRidge()
{
  memory->destroy(strip);
}

/* ---------------------------------------------------------------------- */

void ComputeSeaiceRidge::compute_vector()
{
  invoked_vector = update->ntimestep;
  heights();
  blocks(&values[2]);
}

void ComputeSeaiceRidge::compute_array()
{
  invoked_array = update->ntimestep;
  heights();
}

/* ----------------------------------------------------------------------
   sail height and keel depth of the group, and with strips of each strip along y (the box's
   current y extent in nstrip equal parts) with their mean and standard deviation
------------------------------------------------------------------------- */

void ComputeSeaiceRidge::heights()
{
  double **x = atom->x;
  double *radius = atom->radius;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  // per strip (the whole group first): [0] highest top above, [1] deepest bottom below the
  // sea level (0 if none)
  std::vector<double> local(2 * (nstrip + 1), 0.0), all(2 * (nstrip + 1));
  const double ylo = domain->boxlo[1], wy = domain->prd[1] / (nstrip ? nstrip : 1);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double top = x[i][vert] + radius[i] - level, bottom = level - (x[i][vert] - radius[i]);
    local[0] = std::max(local[0], top);
    local[1] = std::max(local[1], bottom);
    if (!nstrip) continue;
    const int k = 1 + std::min(nstrip - 1, std::max(0, int(std::floor((x[i][1] - ylo) / wy))));
    local[2 * k] = std::max(local[2 * k], top);
    local[2 * k + 1] = std::max(local[2 * k + 1], bottom);
  }
  MPI_Allreduce(local.data(), all.data(), 2 * (nstrip + 1), MPI_DOUBLE, MPI_MAX, world);
  values[0] = all[0];
  values[1] = all[1];
  if (!nstrip) return;
  double sum[2] = {0.0, 0.0}, sum2[2] = {0.0, 0.0};
  for (int k = 0; k < nstrip; k++) {
    strip[k][0] = ylo + (k + 0.5) * wy;
    for (int c = 0; c < 2; c++) {
      strip[k][1 + c] = all[2 * (k + 1) + c];
      sum[c] += strip[k][1 + c];
      sum2[c] += strip[k][1 + c] * strip[k][1 + c];
    }
  }
  for (int c = 0; c < 2; c++) {
    const double mean = sum[c] / nstrip;
    values[5 + 2 * c] = mean;
    values[6 + 2 * c] = sqrt(std::max(0.0, sum2[c] / nstrip - mean * mean));
  }
}

/* ----------------------------------------------------------------------
   blocks: the group's atoms and its intact bonds (both atoms in the group) are gathered on
   rank 0 as tags and joined by union-find over the tags' ranks in the sorted list of tags
------------------------------------------------------------------------- */

void ComputeSeaiceRidge::blocks(double *out)
{
  int *mask = atom->mask;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  std::vector<tagint> mine, pairs;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    mine.push_back(tag[i]);
    if (atom->molecular != Atom::MOLECULAR || !atom->num_bond) continue;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      pairs.push_back(tag[i]);
      pairs.push_back(atom->bond_atom[i][m]);
    }
  }

  const int nprocs = comm->nprocs;
  auto gather = [&](const std::vector<tagint> &v, std::vector<tagint> &all) {
    int n = v.size();
    std::vector<int> counts(nprocs), displs(nprocs, 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
    if (comm->me == 0) {
      for (int p = 1; p < nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
      all.resize(displs[nprocs - 1] + counts[nprocs - 1]);
    }
    MPI_Gatherv(v.data(), n, MPI_LMP_TAGINT, all.data(), counts.data(), displs.data(),
                MPI_LMP_TAGINT, 0, world);
  };
  std::vector<tagint> tags, bonds;
  gather(mine, tags);
  gather(pairs, bonds);

  double result[3] = {0.0, 0.0, 0.0};
  if (comm->me == 0 && !tags.empty()) {
    std::sort(tags.begin(), tags.end());
    const int n = tags.size();
    std::vector<int> parent(n), size(n, 1);
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int a) {
      while (parent[a] != a) {
        parent[a] = parent[parent[a]];
        a = parent[a];
      }
      return a;
    };
    // tags to ranks: a table when the tags are dense (the usual case), else binary search
    const tagint t0 = tags.front(), span = tags.back() - t0 + 1;
    std::vector<int> table;
    if (span <= 4 * (tagint)n + 64) {
      table.assign(span, -1);
      for (int a = 0; a < n; a++) table[tags[a] - t0] = a;
    }
    auto index = [&](tagint t) {
      if (!table.empty()) return (t >= t0 && t - t0 < span) ? table[t - t0] : -1;
      auto it = std::lower_bound(tags.begin(), tags.end(), t);
      return (it != tags.end() && *it == t) ? int(it - tags.begin()) : -1;
    };
    for (size_t k = 0; 2 * k < bonds.size(); k++) {
      const int a = index(bonds[2 * k]), b = index(bonds[2 * k + 1]);
      if (a < 0 || b < 0) continue;    // the partner is outside the group
      int ra = find(a), rb = find(b);
      if (ra == rb) continue;
      if (size[ra] < size[rb]) std::swap(ra, rb);
      parent[rb] = ra;
      size[ra] += size[rb];
    }
    int nblocks = 0, largest = 0, multi = 0;
    for (int a = 0; a < n; a++)
      if (parent[a] == a) {
        nblocks++;
        largest = std::max(largest, size[a]);
        if (size[a] >= 2) multi++;
      }
    result[0] = nblocks;
    result[1] = largest;
    result[2] = multi;
  }
  MPI_Bcast(result, 3, MPI_DOUBLE, 0, world);
  for (int k = 0; k < 3; k++) out[k] = result[k];
}
