/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   compute seaice/beam/local: per-bond loads of bond_style seaice_beam (the
   failure zone of a floe: which bonds are close to breaking), on both LAMMPS
   targets.
------------------------------------------------------------------------- */

#include "compute_seaice_beam_local.h"

#include "atom.h"
#include "atom_vec.h"
#include "bond_seaice_beam.h"
#include "domain.h"
#include "error.h"
#include "fix_seaice_beam_state.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using Ref = FixSeaiceBeamState;

/* ---------------------------------------------------------------------- */

ComputeSeaiceBeamLocal::ComputeSeaiceBeamLocal(LAMMPS *lmp, int narg, char **arg)
    : Compute(lmp, narg, arg), nmax(0), vlocal(nullptr), alocal(nullptr), beam(nullptr),
      state(nullptr)
{
  const char *names[] = {"id1",   "id2",    "type",  "l0",    "length", "strain",
                         "axial", "moment", "shear", "twist", "util"};
  if (narg < 4)
    error->all(FLERR, "Illegal compute seaice/beam/local command: needs at least one value of "
                      "id1 id2 type l0 length strain axial moment shear twist util");
  if (!atom->avec->bonds_allow)
    error->all(FLERR, "Compute seaice/beam/local needs an atom style with bonds");
  for (int iarg = 3; iarg < narg; iarg++) {
    int k = 0;
    while (k <= UTIL && strcmp(arg[iarg], names[k]) != 0) k++;
    if (k > UTIL)
      error->all(FLERR, std::string("Illegal compute seaice/beam/local value '") + arg[iarg] +
                            "': must be one of id1 id2 type l0 length strain axial moment "
                            "shear twist util");
    which.push_back(k);
  }
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = (which.size() == 1) ? 0 : which.size();
}

ComputeSeaiceBeamLocal::~ComputeSeaiceBeamLocal()
{
  memory->destroy(vlocal);
  memory->destroy(alocal);
}

/* ---------------------------------------------------------------------- */

void ComputeSeaiceBeamLocal::init()
{
  if (!force->bond || strcmp(force->bond_style, "seaice_beam") != 0)
    error->all(FLERR, std::string("Compute seaice/beam/local requires bond_style seaice_beam, "
                                  "not ") +
                          (force->bond ? force->bond_style : "none"));
  beam = static_cast<BondSeaiceBeam *>(force->bond);
  state = FixSeaiceBeamState::find(modify);
}

/* ---------------------------------------------------------------------- */

void ComputeSeaiceBeamLocal::compute_local()
{
  invoked_local = update->ntimestep;
  if (!beam || !state) init();

  double **x = atom->x;
  int *mask = atom->mask;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal, nv = which.size();
  std::vector<double> rows;
  SeaiceBeam::Beam bm;
  double util, row[UTIL + 1];

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const tagint jtag = atom->bond_atom[i][m];
      int j = atom->map(jtag);
      if (j < 0 || !(mask[j] & groupbit)) continue;
      if (!beam->loads(i, m, bm, util)) continue;
      j = domain->closest_image(i, j);
      const double del[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
      const double len = sqrt(del[0] * del[0] + del[1] * del[1] + del[2] * del[2]);
      const double l0 = state->ref[i][Ref::NREF * m + Ref::LENGTH];
      row[ID1] = std::min(tag[i], jtag);
      row[ID2] = std::max(tag[i], jtag);
      row[TYPE] = atom->bond_type[i][m];
      row[L0] = l0;
      row[LENGTH] = len;
      row[STRAIN] = len / l0 - 1.0;
      row[AXIAL] = bm.axial;
      row[MOMENT] = bm.moment;
      row[SHEAR] = bm.shear;
      row[TWIST] = bm.twist;
      row[UTIL] = util;
      for (int k : which) rows.push_back(row[k]);
    }
  }

  const int n = rows.size() / nv;
  if (n > nmax) {
    nmax = n;
    if (nv == 1) {
      memory->destroy(vlocal);
      memory->create(vlocal, nmax, "seaice/beam/local:vector_local");
      vector_local = vlocal;
    } else {
      memory->destroy(alocal);
      memory->create(alocal, nmax, nv, "seaice/beam/local:array_local");
      array_local = alocal;
    }
  }
  for (int r = 0; r < n; r++)
    for (int k = 0; k < nv; k++) {
      if (nv == 1)
        vlocal[r] = rows[r];
      else
        alocal[r][k] = rows[r * nv + k];
    }
  size_local_rows = n;
}

double ComputeSeaiceBeamLocal::memory_usage()
{
  return (double)nmax * which.size() * sizeof(double);
}
