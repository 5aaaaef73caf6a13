/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   compute seaice/energy: one energy ledger of a scene, per mechanism.  It
   gathers what the styles already tally (pair and bond energies, the
   dissipation of floe_coulomb, ridge and buoyancy/drag, fix gravity's
   potential) and asks bond_style seaice_beam for its dampers' work and the
   energy of broken bonds, which it tallies only for a ledger; from each fix
   seaice/wall its work, the energy in its springs and what its dashpot and
   friction took out.
------------------------------------------------------------------------- */

#include "compute_seaice_energy.h"

#include "atom.h"
#include "bond.h"
#include "bond_seaice_beam.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_buoyancy_drag.h"
#include "fix_seaice_beam_state.h"
#include "fix_seaice_wall.h"
#include "fix_seaice_work.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "seaice_stability.h"
#include "update.h"

#include <cstring>
#include <string>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   compute ID all seaice/energy [inertia disc|sphere]
------------------------------------------------------------------------- */

ComputeSeaiceEnergy::ComputeSeaiceEnergy(LAMMPS *lmp, int narg, char **arg)
    : Compute(lmp, narg, arg), icoef(Seaice::default_inertia(domain->dimension)), bond(nullptr),
      state(nullptr)
{
  if (igroup != 0)
    error->all(FLERR, "Compute seaice/energy must use group all (the bond, contact and fix "
                      "energies it sums are those of all atoms)");
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key != "inertia")
      error->all(FLERR, "Illegal compute seaice/energy keyword '" + key + "': must be inertia");
    if (iarg + 1 >= narg) error->all(FLERR, "Illegal compute seaice/energy inertia: needs a value");
    icoef = Seaice::inertia_coef(lmp, "compute seaice/energy", arg[iarg + 1]);
    iarg += 2;
  }
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    error->all(FLERR, "Compute seaice/energy requires an atom style with radius, rmass and "
                      "omega (e.g. atom_style sphere)");
  scalar_flag = vector_flag = 1;
  size_vector = NVALUES;
  extscalar = extvector = 1;
  peflag = 1;    // the integrator tallies the pair and bond energies on the steps it is used
  timeflag = 1;
  vector = values;
  for (double &v : values) v = 0.0;
}

/* ---------------------------------------------------------------------- */

void ComputeSeaiceEnergy::init()
{
  bond = dynamic_cast<BondSeaiceBeam *>(force->bond_match("seaice_beam"));
  state = nullptr;
  if (bond) {
    bond->tally_energy();
    state = FixSeaiceBeamState::find(modify);
  }
}

/* ---------------------------------------------------------------------- */

double ComputeSeaiceEnergy::compute_scalar()
{
  compute_vector();
  invoked_scalar = update->ntimestep;
  scalar = values[TOTAL];
  return scalar;
}

/* ---------------------------------------------------------------------- */

void ComputeSeaiceEnergy::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (update->eflag_global != invoked_vector)
    error->all(FLERR, "Compute seaice/energy: energy was not tallied on step " +
                          std::to_string(update->ntimestep) +
                          " (use it in thermo output or on steps a fix asks for)");

  double local[NVALUES] = {0.0};
  Seaice::kinetic_energy(lmp, groupbit, icoef, local[KE_TRANS], local[KE_ROT]);
  if (force->bond) local[BOND] = force->bond->energy;
  if (force->pair) local[CONTACT] = force->pair->eng_vdwl + force->pair->eng_coul;
  // the contact styles' cumulative dissipation, kept per rank in their compute pair values
  if (Pair *p = force->pair_match("floe_coulomb", 1)) {
    local[FRICTION] = p->pvector[0];
    local[CONTACT_DAMPING] = p->pvector[1];
  }
  if (Pair *p = force->pair_match("ridge", 1)) {
    // its value 2 includes the energy released at failure, its value 6
    local[RIDGE_INTACT] = p->pvector[0];
    local[RIDGE_FAILED] = p->pvector[1] - p->pvector[5];
    local[RIDGE_RELEASED] = p->pvector[5];
    local[RIDGE_REDISTRIBUTED] = p->pvector[7];
  }
  if (state) {
    local[BOND_DAMPING] = state->edamp;
    local[BOND_BREAKING] = state->ebreak;
  }
  MPI_Allreduce(local, values, NVALUES, MPI_DOUBLE, MPI_SUM, world);

  // fixes give global (already summed) values: fix gravity its potential energy, fix
  // buoyancy/drag its hydrostatic potential and the work of its drag
  for (int n = 0; n < modify->nfix; n++) {
    Fix *f = modify->fix[n];
    if (strncmp(f->style, "gravity", 7) == 0)
      values[GRAVITY] += f->compute_scalar();
    else if (auto bd = dynamic_cast<FixBuoyancyDrag *>(f)) {
      values[DRAG] += bd->compute_scalar();
      if (bd->has_buoyancy()) values[BUOYANCY] += bd->compute_vector(4);
    } else if (auto work = dynamic_cast<FixSeaiceWork *>(f))
      values[WORK_IN] += work->compute_scalar();
    else if (auto wall = dynamic_cast<FixSeaiceWall *>(f)) {
      values[WALL_WORK] += wall->compute_vector(4);
      values[WALL_ELASTIC] += wall->compute_vector(6);
      values[WALL_DISSIPATED] += wall->compute_vector(7);
    }
  }

  // the energy of the particles and what the mechanisms took out, less what was put in
  values[TOTAL] = values[WALL_ELASTIC] + values[WALL_DISSIPATED] + values[RIDGE_REDISTRIBUTED] -
                  values[WORK_IN] - values[WALL_WORK];
  for (int k = TOTAL + 1; k < WORK_IN; k++) values[TOTAL] += values[k];
}
