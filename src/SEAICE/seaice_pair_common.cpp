/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "seaice_pair_common.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "output.h"
#include "pair.h"
#include "seaice_compat.h"
#include "update.h"

#include <algorithm>
#include <vector>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::Seaice;

HeatTally::HeatTally(const char *fix_id, const char *name0, const char *name1)
    : id(fix_id), names{name0, name1}, index{-1, -1}, nmax(0), buf(nullptr), owner(nullptr)
{
}

HeatTally::~HeatTally()
{
  if (owner) owner->memory->destroy(buf);
}

void HeatTally::attach(LAMMPS *lmp, const char *style)
{
  owner = lmp;
  int flag, cols;
  if (lmp->atom->find_custom(names[0].c_str(), flag, cols) < 0)
    lmp->modify->add_fix(id + " all property/atom d_" + names[0] + " d_" + names[1] + " ghost no");
  for (int k = 0; k < 2; k++) {
    index[k] = lmp->atom->find_custom(names[k].c_str(), flag, cols);
    if (index[k] < 0 || flag != 1 || cols != 0)
      lmp->error->all(FLERR, std::string("Pair ") + style + " heat yes: per-atom vectors d_" +
                                 names[0] + " and d_" + names[1] + " are missing or incomplete");
  }
}

void HeatTally::begin(LAMMPS *lmp)
{
  if (lmp->atom->nmax > nmax) {
    nmax = lmp->atom->nmax;
    lmp->memory->destroy(buf);
    lmp->memory->create(buf, nmax, 2, "pair:heat");
  }
  const int nall = lmp->atom->nlocal + lmp->atom->nghost;
  for (int i = 0; i < nall; i++) buf[i][0] = buf[i][1] = 0.0;
}

int HeatTally::pack_reverse(int n, int first, double *out) const
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    out[m++] = buf[i][0];
    out[m++] = buf[i][1];
  }
  return m;
}

void HeatTally::unpack_reverse(int n, int *list, const double *in)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    buf[list[k]][0] += in[m++];
    buf[list[k]][1] += in[m++];
  }
}

void HeatTally::finish(LAMMPS *lmp, Pair *pair)
{
  if (lmp->force->newton_pair) SeaiceCompat::reverse_comm(lmp->comm, pair);
  double *q0 = lmp->atom->dvector[index[0]], *q1 = lmp->atom->dvector[index[1]];
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    q0[i] += buf[i][0];
    q1[i] += buf[i][1];
  }
}

/* ---------------------------------------------------------------------- */

void Seaice::reserve_history_fix(LAMMPS *lmp, const std::string &id)
{
  // fixes need a box: a pair style defined before read_data (to read its Pair Coeffs) gets
  // its history fix at the end of the list instead, in the first init_style()
  if (lmp->domain->box_exist) lmp->modify->add_fix(id + "_DUMMY all DUMMY");
}

FixNeighHistory *Seaice::make_history_fix(LAMMPS *lmp, Pair *pair, const std::string &id,
                                          int nvalues)
{
  const std::string args = id + " all NEIGH_HISTORY " + std::to_string(nvalues);
  Fix *fix;
  if (lmp->modify->find_fix(id + "_DUMMY") >= 0)
    fix = lmp->modify->replace_fix(id + "_DUMMY", args, 1);
  else
    fix = lmp->modify->add_fix(args);
  auto history = (FixNeighHistory *)fix;
  history->pair = pair;
  return history;
}

void Seaice::delete_history_fix(LAMMPS *lmp, FixNeighHistory *fix, const std::string &id)
{
  if (!lmp->modify->nfix) return;
  const std::string name = fix ? id : id + "_DUMMY";
  if (lmp->modify->find_fix(name) >= 0) lmp->modify->delete_fix(name);
}

void Seaice::stored_history(LAMMPS *lmp, NeighList *list, FixNeighHistory *fix, int i, int j, int n,
                            double *out)
{
  for (int k = 0; k < n; k++) out[k] = 0.0;
  auto find = [&](int a, int b, double sign) {
    if (a >= lmp->atom->nlocal || !list) return false;
    int *jl = list->firstneigh[a];
    for (int jj = 0; jj < list->numneigh[a]; jj++)
      if ((jl[jj] & NEIGHMASK) == b) {
        const double *s = &fix->firstvalue[a][n * jj];
        for (int k = 0; k < n; k++) out[k] = sign * s[k];
        return true;
      }
    return false;
  };
  if (!find(i, j, 1.0)) find(j, i, -1.0);
}

void Seaice::gather_counters(LAMMPS *lmp, double *pvector, Counters which)
{
  std::vector<double> local, all(which.size());
  for (int k : which) local.push_back(pvector[k]);
  MPI_Allreduce(local.data(), all.data(), (int)local.size(), MPI_DOUBLE, MPI_SUM, lmp->world);
  int n = 0;
  for (int k : which) pvector[k] = (lmp->comm->me == 0) ? all[n++] : 0.0;
}

bool Seaice::restart_step(LAMMPS *lmp)
{
  return lmp->output->next_restart == lmp->update->ntimestep && !lmp->update->setupflag;
}

void Seaice::write_counters(FILE *fp, const double *pvector, Counters which)
{
  for (int k : which) fwrite(&pvector[k], sizeof(double), 1, fp);
}

void Seaice::read_counters(LAMMPS *lmp, FILE *fp, double *pvector, Counters which)
{
  for (int k : which) {
    double v = 0.0;
    if (lmp->comm->me == 0) utils::sfread(FLERR, &v, sizeof(double), 1, fp, nullptr, lmp->error);
    pvector[k] = v;    // rank 0 holds the sums, the other ranks start from 0
  }
}

void Seaice::max_radius_per_type(LAMMPS *lmp, double *maxrad)
{
  const int ntypes = lmp->atom->ntypes;
  std::vector<double> local(ntypes + 1, 0.0);
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    const int t = lmp->atom->type[i];
    local[t] = std::max(local[t], lmp->atom->radius[i]);
  }
  MPI_Allreduce(local.data(), maxrad, ntypes + 1, MPI_DOUBLE, MPI_MAX, lmp->world);
}

/* ---------------------------------------------------------------------- */

void Seaice::write_coeffs(LAMMPS *lmp, FILE *fp, int **setflag, Coeffs arrays)
{
  const int n = lmp->atom->ntypes;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j])
        for (double **a : arrays) fwrite(&a[i][j], sizeof(double), 1, fp);
    }
}

void Seaice::read_coeffs(LAMMPS *lmp, FILE *fp, int **setflag, Coeffs arrays)
{
  const int n = lmp->atom->ntypes;
  const bool me0 = (lmp->comm->me == 0);
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      if (me0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, lmp->error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, lmp->world);
      if (!setflag[i][j]) continue;
      for (double **a : arrays) {
        if (me0) utils::sfread(FLERR, &a[i][j], sizeof(double), 1, fp, nullptr, lmp->error);
        MPI_Bcast(&a[i][j], 1, MPI_DOUBLE, 0, lmp->world);
      }
    }
}

void Seaice::write_data_coeffs(LAMMPS *lmp, FILE *fp, Coeffs arrays, bool all)
{
  const int n = lmp->atom->ntypes;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= (all ? n : i); j++) {
      if (all)
        fprintf(fp, "%d %d", i, j);
      else
        fprintf(fp, "%d", i);
      for (double **a : arrays) fprintf(fp, " %.15g", a[i][j]);
      fprintf(fp, "\n");
    }
}
