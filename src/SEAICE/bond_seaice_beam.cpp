/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   bond_style seaice_beam: a beam between two finite-size particles (2d disks
   or 3d spheres) in a total, co-rotational form: axial stretch, bending and
   shear of both ends relative to the chord (Timoshenko beam element) and, in
   3d, twist, from the particles' orientations.  Elastic (first fibre) or
   fully plastic breaking criteria from beam theory.  This file holds the
   style's LAMMPS side (parsing, init, the per-bond constants, the bond list
   loop, restart); the beam's physics is in seaice_beam.h, the breaking and
   hand-over of bonds in the state fix (fix_seaice_beam_state.cpp).
------------------------------------------------------------------------- */

#include "bond_seaice_beam.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_seaice_beam_state.h"
#include "fix_seaice_timestep.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "seaice_beam.h"
#include "seaice_cite.h"
#include "seaice_compat.h"
#include "seaice_contact.h"
#include "seaice_stability.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;
using namespace SeaiceBeam;
using Ref = FixSeaiceBeamState;

/* ---------------------------------------------------------------------- */

BondSeaiceBeam::BondSeaiceBeam(LAMMPS *lmp)
    : Bond(lmp), items_list(nullptr), items_n(-1), items_lastcall(-1), items_ncalls(-1),
      any_damped(false), any_breaking(false), ledger(false), width(1.0), window(0), simd(1),
      kernels(0), youngs(nullptr), poisson(nullptr), lambda(nullptr), zeta(nullptr),
      sigma_t(nullptr), tau_c(nullptr), sigma_c(nullptr), mode(nullptr), maxlength(nullptr),
      state(nullptr), state_before_restart_data(false), comm_cutoff(0.0), stretch_warned(false),
      step_check("Bond seaice_beam", "bond")
{
  Seaice::cite(lmp);
#if SEAICE_LAMMPS_MODERN
  // extra values of single() for compute bond/local: L0, strain, N, |M|, |V|, |T|
  single_extra = 6;
  svector = new double[single_extra];
#endif
}

BondSeaiceBeam::~BondSeaiceBeam()
{
  if (copymode) return;
#if SEAICE_LAMMPS_MODERN
  delete[] svector;
#endif
  if (allocated) {
    memory->destroy(setflag);
    for (double *a : {youngs, poisson, lambda, zeta, sigma_t, tau_c, sigma_c, maxlength})
      memory->destroy(a);
    memory->destroy(mode);
  }
}

void BondSeaiceBeam::allocate()
{
  allocated = 1;
  const int n = atom->nbondtypes + 1;
  memory->create(setflag, n, "bond:setflag");
  for (double **a : {&youngs, &poisson, &lambda, &zeta, &sigma_t, &tau_c, &sigma_c, &maxlength})
    memory->create(*a, n, "bond:seaice_beam");
  memory->create(mode, n, "bond:mode");
  for (int i = 0; i < n; i++) {
    setflag[i] = 0;
    maxlength[i] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   bond_style seaice_beam [width w] [store/local N] [simd yes|no|avx2]
------------------------------------------------------------------------- */

void BondSeaiceBeam::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "width") != 0 && strcmp(arg[iarg], "store/local") != 0 &&
        strcmp(arg[iarg], "simd") != 0)
      error->all(FLERR, "Illegal bond_style seaice_beam keyword '" + std::string(arg[iarg]) +
                            "': must be width, store/local or simd");
    if (iarg + 1 >= narg)
      error->all(FLERR,
                 std::string("Illegal bond_style seaice_beam: ") + arg[iarg] + " needs a value");
    if (strcmp(arg[iarg], "width") == 0) {
      width = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (width <= 0.0)
        error->all(FLERR, "Illegal bond_style seaice_beam width " + std::string(arg[iarg + 1]) +
                              ": must be > 0");
    } else if (strcmp(arg[iarg], "simd") == 0) {
      simd = Seaice::simd_setting(lmp, "bond_style seaice_beam", arg[iarg + 1]);
    } else {
      window = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (window <= 0)
        error->all(FLERR, "Illegal bond_style seaice_beam store/local " +
                              std::string(arg[iarg + 1]) + ": must be a number of steps > 0");
    }
    iarg += 2;
  }
}

/* ----------------------------------------------------------------------
   bond_coeff T E nu lambda zeta never
   bond_coeff T E nu lambda zeta elastic|plastic sigma_t tau_c [sigma_c]
------------------------------------------------------------------------- */

void BondSeaiceBeam::coeff(int narg, char **arg)
{
  const char *usage = "bond_coeff T E nu lambda zeta never|elastic|plastic [sigma_t tau_c "
                      "[sigma_c]] for bond_style seaice_beam";
  if (narg < 6) error->all(FLERR, std::string("Incorrect args: ") + usage);
  if (!allocated) allocate();
  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);
  const double e = utils::numeric(FLERR, arg[1], false, lmp);
  const double nu = utils::numeric(FLERR, arg[2], false, lmp);
  const double lam = utils::numeric(FLERR, arg[3], false, lmp);
  const double z = utils::numeric(FLERR, arg[4], false, lmp);
  int m;
  if (strcmp(arg[5], "never") == 0)
    m = NEVER;
  else if (strcmp(arg[5], "elastic") == 0)
    m = ELASTIC;
  else if (strcmp(arg[5], "plastic") == 0)
    m = PLASTIC;
  else
    error->all(FLERR, "Bond seaice_beam: breaking criterion '" + std::string(arg[5]) +
                          "' must be never, elastic or plastic");
  if (m == NEVER && narg != 6) error->all(FLERR, "Bond seaice_beam: 'never' takes no strengths");
  if (m != NEVER && narg != 8 && narg != 9)
    error->all(FLERR, std::string("Bond seaice_beam: '") + arg[5] +
                          "' needs sigma_t and tau_c (and optionally sigma_c)");
  const double st = (m != NEVER) ? utils::numeric(FLERR, arg[6], false, lmp) : 0.0;
  const double tc = (m != NEVER) ? utils::numeric(FLERR, arg[7], false, lmp) : 0.0;
  const double sc = (narg == 9) ? utils::numeric(FLERR, arg[8], false, lmp) : 0.0;
  if (e <= 0.0)
    error->all(FLERR, "Bond seaice_beam: Young's modulus E = " + std::string(arg[1]) +
                          " must be > 0 (Pa)");
  if (nu <= -1.0 || nu >= 0.5)
    error->all(FLERR, "Bond seaice_beam: Poisson's ratio nu = " + std::string(arg[2]) +
                          " must lie in (-1, 0.5)");
  if (lam <= 0.0 || lam > 1.0)
    error->all(FLERR, "Bond seaice_beam: lambda = " + std::string(arg[3]) +
                          " (bond radius / smaller particle radius) must lie in (0, 1]");
  if (z < 0.0) error->all(FLERR, "Bond seaice_beam: damping ratio zeta must be >= 0");
  if (m != NEVER && (st <= 0.0 || tc <= 0.0 || sc < 0.0))
    error->all(FLERR, "Bond seaice_beam: strengths sigma_t, tau_c must be > 0 and sigma_c >= 0 "
                      "(Pa; sigma_c = 0 or omitted: no compressive failure)");

  for (int i = ilo; i <= ihi; i++) {
    youngs[i] = e;
    poisson[i] = nu;
    lambda[i] = lam;
    zeta[i] = z;
    mode[i] = m;
    sigma_t[i] = st;
    tau_c[i] = tc;
    sigma_c[i] = sc;
    setflag[i] = 1;
  }
  if (domain->box_exist) attach_state();
}

/* ---------------------------------------------------------------------- */

void BondSeaiceBeam::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Bond seaice_beam requires an atom style with radius, rmass, omega and "
                      "torque and bonds (e.g. atom_style hybrid sphere bond)");
  if (!force->newton_bond)
    error->all(FLERR, "Bond seaice_beam requires newton_bond on (the default 'newton on')");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Bond seaice_beam requires ghost atoms to store velocities: use "
                      "'comm_modify vel yes'");
  // (pair styles skip bonded pairs with special_bonds lj 0, but 29Sep2021's granular styles)
  if (comm->me == 0 && force->pair && !utils::strmatch(force->pair_style, "^floe_coulomb") &&
      (force->special_lj[1] != 0.0 ||
       (!SEAICE_LAMMPS_MODERN && utils::strmatch(force->pair_style, "^gran"))))
    error->warning(FLERR, "Bond seaice_beam: pair style " + std::string(force->pair_style) +
                              " also acts on bonded pairs; pair_style floe_coulomb does not");

  if (state && !state_before_restart_data && !FixSeaiceBeamState::find(modify))
    error->all(FLERR, std::string("Bond seaice_beam: its internal fix ") + FixSeaiceBeamState::ID +
                          " was deleted (unfix?): it holds the particles' orientations and the "
                          "bonds' reference states, which went with it; it must not be unfixed "
                          "(a new bond_style seaice_beam with its bond_coeff starts the bonds "
                          "anew from the current positions)");
  if (state_before_restart_data) {    // made again: LAMMPS hands it the restart file's state
    modify->delete_fix(FixSeaiceBeamState::ID);
    state_before_restart_data = false;
  }
  attach_state();
  state->window = window;
  kernels = Seaice::simd_kernels(lmp, "Bond seaice_beam", simd);

  // what the kernel needs: dampers, breaking criteria (per type: the pre-check thresholds,
  // half of the smallest strength, below which no criterion can be met)
  any_damped = any_breaking = false;
  ledger = false;    // until a compute seaice/energy asks again (its init() follows this one)
  smin_half.assign(atom->nbondtypes + 1, 0.0);
  tauc_half.assign(atom->nbondtypes + 1, 0.0);
  for (int t = 1; t <= atom->nbondtypes; t++) {
    if (zeta[t] > 0.0) any_damped = true;
    if (mode[t] == NEVER) continue;
    any_breaking = true;
    smin_half[t] = 0.5 * (sigma_c[t] > 0.0 ? std::min(sigma_t[t], sigma_c[t]) : sigma_t[t]);
    tauc_half[t] = 0.5 * tau_c[t];
  }
  items_n = -1;    // the per-bond constants are made again in the next setup

  // longest bond of each type (the reference length, or the current one): for the
  // communication cutoff that LAMMPS derives from equilibrium_distance().  The same on any
  // number of ranks: a partner that is not here (no ghosts before the first run, or beyond
  // them) is looked up on its rank
  std::vector<double> local(atom->nbondtypes + 1, 0.0);
  std::vector<tagint> wanted;             // partners not here
  std::vector<std::pair<int, int>> at;    // their bonds: atom, slot
  double **x = atom->x;
  auto length_to = [&](int i, const double *xj) {
    double del[3] = {x[i][0] - xj[0], x[i][1] - xj[1], x[i][2] - xj[2]};
    domain->minimum_image(del);
    return sqrt(dot(del, del));
  };
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int type = atom->bond_type[i][m];
      if (type <= 0) continue;
      const double *ref = &state->ref[i][Ref::NREF * m];
      double len = (ref[Ref::TAG] != 0.0) ? ref[Ref::LENGTH] : 0.0;
      const int j = atom->map(atom->bond_atom[i][m]);
      if (j >= 0)
        len = std::max(len, length_to(i, x[j]));
      else {
        wanted.push_back(atom->bond_atom[i][m]);
        at.emplace_back(i, m);
      }
      local[type] = std::max(local[type], len);
    }
  int nwanted = wanted.size(), nprocs = comm->nprocs;
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Allgather(&nwanted, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  const int total = displs[nprocs - 1] + counts[nprocs - 1];
  if (total > 0) {
    std::vector<tagint> all(total);
    MPI_Allgatherv(wanted.data(), nwanted, MPI_LMP_TAGINT, all.data(), counts.data(), displs.data(),
                   MPI_LMP_TAGINT, world);
    const double none = -std::numeric_limits<double>::max();
    std::vector<double> pos(3 * (size_t)total, none);
    for (int k = 0; k < total; k++) {
      const int j = atom->map(all[k]);
      if (j >= 0 && j < atom->nlocal)
        for (int d = 0; d < 3; d++) pos[3 * k + d] = x[j][d];
    }
    MPI_Allreduce(MPI_IN_PLACE, pos.data(), 3 * total, MPI_DOUBLE, MPI_MAX, world);
    for (int k = 0; k < nwanted; k++) {
      const double *xj = &pos[3 * (displs[comm->me] + k)];
      if (xj[0] == none) continue;    // not on any rank
      const int i = at[k].first, type = atom->bond_type[i][at[k].second];
      local[type] = std::max(local[type], length_to(i, xj));
    }
  }
  MPI_Allreduce(local.data(), maxlength, atom->nbondtypes + 1, MPI_DOUBLE, MPI_MAX, world);

  // ghosts must reach the far end of the longest bond until it breaks (elastic: at the
  // stretch sigma_t / E)
  double reach = 0.0;
  for (int t = 1; t <= atom->nbondtypes; t++)
    reach =
        std::max(reach, maxlength[t] * (1.0 + (mode[t] == NEVER ? 0.0 : sigma_t[t] / youngs[t])));
  comm_cutoff =
      std::max(comm->cutghostuser, force->pair ? force->pair->cutforce + neighbor->skin : 0.0);
  stretch_warned = false;
  if (comm->me == 0 && reach > comm_cutoff)
    error->warning(FLERR, "Bond seaice_beam: the communication cutoff " +
                              std::to_string(comm_cutoff) +
                              " is shorter than the longest bond at its breaking stretch, " +
                              std::to_string(reach) + ": set comm_modify cutoff");
}

/* ----------------------------------------------------------------------
   at each neighbor list build of a run: once, a warning when a bond has grown longer than the
   communication cutoff (a 'never' bond has no breaking stretch to bound it), before its atoms
   go missing on different ranks; the same on any number of ranks
------------------------------------------------------------------------- */

void BondSeaiceBeam::check_stretch()
{
  double **x = atom->x;
  int **bondlist = neighbor->bondlist;
  double longest = 0.0;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    const int i = bondlist[n][0], j = bondlist[n][1];
    const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
    longest = std::max(longest, dot(del, del));
  }
  double all;
  MPI_Allreduce(&longest, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  all = sqrt(all);
  if (all <= comm_cutoff) return;
  stretch_warned = true;
  if (comm->me == 0)
    error->warning(FLERR, "Bond seaice_beam: a bond is " + std::to_string(all) + " long on step " +
                              std::to_string(update->ntimestep) +
                              ", longer than the communication cutoff " +
                              std::to_string(comm_cutoff) +
                              ": its atoms go missing when they lie on different ranks; set "
                              "comm_modify cutoff");
}

/* ----------------------------------------------------------------------
   the internal state fix, made as soon as there is a box (bond_coeff, read_restart) so that
   thermo, variables and dumps can name f_SEAICE_BEAM_STATE before the first run
------------------------------------------------------------------------- */

void BondSeaiceBeam::attach_state()
{
  const char *id = FixSeaiceBeamState::ID;
  state = FixSeaiceBeamState::find(modify);
  if (state) return;
  const int ifix = modify->find_fix(id);
  if (ifix >= 0)
    error->all(FLERR, std::string("Bond seaice_beam: fix ID ") + id +
                          " is reserved for the bond style's internal state; the fix of style " +
                          modify->fix[ifix]->style + " with that ID must be renamed");
  state = (FixSeaiceBeamState *)modify->add_fix(std::string(id) + " all " + id);
}

double BondSeaiceBeam::equilibrium_distance(int type)
{
  return maxlength ? maxlength[type] : 0.0;
}

/* ----------------------------------------------------------------------
   the reference state of a new bond: its length, and the chord and a perpendicular in the
   body frames of both particles (a = lower tag)
------------------------------------------------------------------------- */

void BondSeaiceBeam::make_reference(int a, int b, double *ref)
{
  double **x = atom->x;
  double d[3] = {x[b][0] - x[a][0], x[b][1] - x[a][1], x[b][2] - x[a][2]};
  const double len = sqrt(dot(d, d));
  double e[3] = {d[0] / len, d[1] / len, d[2] / len}, p[3];
  if (domain->dimension == 2) {
    p[0] = -e[1];
    p[1] = e[0];
    p[2] = 0.0;
  } else {
    // any unit vector across the chord
    const double axis[3] = {std::fabs(e[0]) < 0.9 ? 1.0 : 0.0, std::fabs(e[0]) < 0.9 ? 0.0 : 1.0,
                            0.0};
    cross(e, axis, p);
    const double n = sqrt(dot(p, p));
    for (double &c : p) c /= n;
  }
  ref[Ref::LENGTH] = len;
  if (domain->dimension == 2) {
    // R^T v for a turn about z by (cos, sin)
    const double *ca = state->cs[a], *cb = state->cs[b];
    ref[Ref::TA] = ca[0] * e[0] + ca[1] * e[1];
    ref[Ref::TA + 1] = -ca[1] * e[0] + ca[0] * e[1];
    ref[Ref::SA] = ca[0] * p[0] + ca[1] * p[1];
    ref[Ref::SA + 1] = -ca[1] * p[0] + ca[0] * p[1];
    ref[Ref::TB] = cb[0] * e[0] + cb[1] * e[1];
    ref[Ref::TB + 1] = -cb[1] * e[0] + cb[0] * e[1];
    ref[Ref::SB] = cb[0] * p[0] + cb[1] * p[1];
    ref[Ref::SB + 1] = -cb[1] * p[0] + cb[0] * p[1];
    ref[Ref::TA + 2] = ref[Ref::SA + 2] = ref[Ref::TB + 2] = ref[Ref::SB + 2] = 0.0;
    return;
  }
  rotate_t(state->rot[a], e, &ref[Ref::TA]);
  rotate_t(state->rot[a], p, &ref[Ref::SA]);
  rotate_t(state->rot[b], e, &ref[Ref::TB]);
  rotate_t(state->rot[b], p, &ref[Ref::SB]);
}

// section and stiffness of the bond between a and b of length l0
void BondSeaiceBeam::section(int a, int b, int type, double l0, Beam &bm) const
{
  SeaiceBeam::section(atom->radius[a], atom->radius[b], youngs[type], poisson[type], lambda[type],
                      width, domain->dimension == 2, l0, bm);
}

// the section (in bm) and the stiffness and, when damped, damper constants (in it) of a bond
// of reference length l0 between a and b
void BondSeaiceBeam::constants(int a, int b, int type, double l0, bool damped, Item &it, Beam &bm)
{
  it.l0 = l0;
  section(a, b, type, l0, bm);
  it.ka = bm.ka;
  it.c1 = SeaiceBeam::bending_c1(bm);
  it.c2 = SeaiceBeam::bending_c2(bm);
  it.ktw = bm.ktw;
  it.cax = it.cbx = it.ctx = 0.0;
  if (damped && zeta[type] > 0.0) {
    // dampers on the rates of the same deformations, 2 zeta sqrt(m k) per channel
    const double ma = atom->rmass[a], mb = atom->rmass[b];
    const double ra = atom->radius[a], rb = atom->radius[b];
    const double icoef = Seaice::default_inertia(domain->dimension);
    const double ia = icoef * ma * ra * ra, ib = icoef * mb * rb * rb;
    const double meff = ma * mb / (ma + mb), ieff = ia * ib / (ia + ib), z2 = 2.0 * zeta[type];
    it.cax = z2 * sqrt(meff * it.ka);
    it.cbx = z2 * sqrt(ieff * it.c1);
    it.ctx = z2 * sqrt(ieff * it.ktw);
  }
}

// the constants of bond list entry n (and its reference, if the bond is new)
void BondSeaiceBeam::make_item(int n, Item &it, double *dir)
{
  int **bondlist = neighbor->bondlist;
  tagint *tag = atom->tag;
  it.owner = bondlist[n][0];
  it.partner = bondlist[n][1];
  it.a = -1;
  const int type = bondlist[n][2];
  if (type <= 0) return;
  double *ref = state->reference(it.owner, tag[it.partner]);
  if (!ref) return;
  const bool swap = tag[it.owner] > tag[it.partner];
  const int a = swap ? it.partner : it.owner, b = swap ? it.owner : it.partner;
  if (ref[Ref::TAG] != (double)tag[it.partner]) {    // a new bond: its state now
    make_reference(a, b, ref);
    ref[Ref::TAG] = (double)tag[it.partner];
  }
  // the section and the dampers come from the radii and masses: none may be 0
  for (int k : {a, b})
    if (!(atom->radius[k] > 0.0) || !(atom->rmass[k] > 0.0)) {
      char what[64];
      snprintf(what, sizeof(what), "radius %g and mass %g", atom->radius[k], atom->rmass[k]);
      error->one(FLERR, "Bond seaice_beam: atom " + std::to_string(tag[k]) + " of bond " +
                            std::to_string(tag[a]) + "-" + std::to_string(tag[b]) + " has " + what +
                            ": a beam bond needs particles of radius > 0 and mass > 0");
    }
  it.a = a;
  it.b = b;
  Beam bm;
  constants(a, b, type, ref[Ref::LENGTH], true, it, bm);
  const bool dim2 = (domain->dimension == 2);
  it.area = bm.area;
  it.inva = 1.0 / bm.area;
  it.ic = bm.inertia / bm.rbar;
  it.cj = dim2 ? 0.0 : bm.rbar / bm.polar;
  if (dim2) {
    dir[0] = ref[Ref::TA];
    dir[1] = ref[Ref::TA + 1];
    dir[2] = ref[Ref::TB];
    dir[3] = ref[Ref::TB + 1];
  } else
    for (int k = 0; k < 12; k++) dir[k] = ref[Ref::TA + k];
}

void BondSeaiceBeam::make_items()
{
  // during a run an entry that holds the same bond as before (same atoms, tags and type, not
  // broken) keeps its constants: the radii and masses are those of the run's setup
  const int nb = neighbor->nbondlist, stride = (domain->dimension == 2) ? 4 : 12;
  const int keep = update->setupflag ? 0 : std::min(nb, (int)items.size());
  int **bondlist = neighbor->bondlist;
  tagint *tag = atom->tag;
  items.resize(nb);
  keys.resize(nb);
  dirs.resize((size_t)stride * nb);
  for (int n = 0; n < nb; n++) {
    Item &it = items[n];
    Key &k = keys[n];
    const int owner = bondlist[n][0], partner = bondlist[n][1], type = bondlist[n][2];
    if (n < keep && it.a >= 0 && it.owner == owner && it.partner == partner && k.type == type &&
        k.owner == tag[owner] && k.partner == tag[partner])
      continue;
    make_item(n, it, &dirs[(size_t)stride * n]);
    k = {tag[owner], tag[partner], type};
  }
  items_n = nb;
  items_list = neighbor->bondlist;
  items_lastcall = neighbor->lastcall;
  items_ncalls = neighbor->ncalls;
}

void BondSeaiceBeam::beam(int a, int b, int type, const double *ref, bool damped, Beam &bm)
{
  Item it;
  damped = damped && zeta[type] > 0.0;
  constants(a, b, type, ref[Ref::LENGTH], damped, it, bm);
  const bool dim2 = (domain->dimension == 2);
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  Out o;
  double li[2];
  if (dim2 && x[a][2] == x[b][2])
    chord<2>(x[a], x[b], li);
  else
    chord<3>(x[a], x[b], li);
  if (dim2 && x[a][2] != x[b][2]) {
    // a 2d bond out of the plane (atoms displaced in z by hand): the 3d kernel, turns about z
    double rta[9], rtb[9];
    planar_rot(state->cs[a], rta);
    planar_rot(state->cs[b], rtb);
    if (damped)
      beam_kernel<3, 1, 1, 1>(it, li, &ref[Ref::TA], x[a], x[b], rta, rtb, v[a], v[b], omega[a],
                              omega[b], o);
    else
      beam_kernel<3, 0, 1, 1>(it, li, &ref[Ref::TA], x[a], x[b], rta, rtb, v[a], v[b], omega[a],
                              omega[b], o);
  } else if (dim2) {
    const double dir[4] = {ref[Ref::TA], ref[Ref::TA + 1], ref[Ref::TB], ref[Ref::TB + 1]};
    if (damped)
      beam_kernel<2, 1, 1, 1>(it, li, dir, x[a], x[b], state->cs[a], state->cs[b], v[a], v[b],
                              omega[a], omega[b], o);
    else
      beam_kernel<2, 0, 1, 1>(it, li, dir, x[a], x[b], state->cs[a], state->cs[b], v[a], v[b],
                              omega[a], omega[b], o);
  } else {
    if (damped)
      beam_kernel<3, 1, 1, 1>(it, li, &ref[Ref::TA], x[a], x[b], state->rot[a], state->rot[b], v[a],
                              v[b], omega[a], omega[b], o);
    else
      beam_kernel<3, 0, 1, 1>(it, li, &ref[Ref::TA], x[a], x[b], state->rot[a], state->rot[b], v[a],
                              v[b], omega[a], omega[b], o);
  }
  for (int k = 0; k < 3; k++) {
    bm.fa[k] = o.fa[k];
    bm.ta[k] = o.ta[k];
    bm.tb[k] = o.tb[k];
  }
  bm.energy = o.energy;
  bm.axial = o.axial;
  bm.moment = sqrt(o.moment2);
  bm.shear = sqrt(o.shear2);
  bm.twist = o.twist;
}

/* ----------------------------------------------------------------------
   the utilisation of the breaking criterion of a bond of type (SeaiceBeam::utilisation);
   breaks() is utilisation >= 1 with decide = true
------------------------------------------------------------------------- */

double BondSeaiceBeam::utilisation(int type, const Beam &bm) const
{
  return utilisation(type, bm, false);
}

bool BondSeaiceBeam::breaks(int type, const Beam &bm) const
{
  return utilisation(type, bm, true) >= 1.0;
}

double BondSeaiceBeam::utilisation(int type, const Beam &bm, bool decide) const
{
  const SeaiceBeam::Strength s = {mode[type], sigma_t[type], tau_c[type], sigma_c[type]};
  return SeaiceBeam::utilisation(s, bm, domain->dimension == 2, width, decide);
}

/* ----------------------------------------------------------------------
   the elastic loads of bond slot m of local atom i, as single() gives them
------------------------------------------------------------------------- */

double BondSeaiceBeam::bonds_at(int i) const
{
  if (!state || !state->nbond || i < 0 || i >= atom->nlocal) return 0.0;
  return state->nbond[i];
}

bool BondSeaiceBeam::loads(int i, int m, Beam &bm, double &util)
{
  util = 0.0;
  if (!state || !state->ref || i < 0 || i >= atom->nlocal || m < 0 || m >= atom->num_bond[i])
    return false;
  const int type = atom->bond_type[i][m];
  const tagint jtag = atom->bond_atom[i][m];
  const double *ref = &state->ref[i][Ref::NREF * m];
  if (type <= 0 || ref[Ref::TAG] != (double)jtag) return false;
  int j = atom->map(jtag);
  if (j < 0) return false;
  j = domain->closest_image(i, j);
  const bool swap = atom->tag[i] > jtag;
  beam(swap ? j : i, swap ? i : j, type, ref, false, bm);
  util = utilisation(type, bm);
  return true;
}

/* ----------------------------------------------------------------------
   the stiffest bond element with an end in groupbit (every bond of a local atom: the bond
   style's own section and stiffness, loads(), at its current length), each particle's mass
   and inertia I = icoef m r^2 divided by share (its elements: bonds and contacts for fix
   seaice/timestep, bonds for the bond style's own check), of local and ghost atoms
------------------------------------------------------------------------- */

Seaice::StepLimit BondSeaiceBeam::stable_step(int groupbit, double icoef, const double *share)
{
  Seaice::StepLimit limit;
  if (!atom->num_bond) return limit;
  double **x = atom->x;
  double *radius = atom->radius, *rmass = atom->rmass;
  int *mask = atom->mask;
  tagint *tag = atom->tag;
  const bool dim3 = (domain->dimension == 3);
  Beam bm;
  double util;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (!loads(i, m, bm, util)) continue;
      int j = atom->map(atom->bond_atom[i][m]);
      if (j < 0) continue;
      j = domain->closest_image(i, j);
      if (!(mask[i] & groupbit) && !(mask[j] & groupbit)) continue;
      double len2 = 0.0;
      for (int k = 0; k < 3; k++) len2 += (x[j][k] - x[i][k]) * (x[j][k] - x[i][k]);
      const double ia = icoef * rmass[i] * radius[i] * radius[i];
      const double ib = icoef * rmass[j] * radius[j] * radius[j];
      if (!(ia > 0.0) || !(ib > 0.0) || !(len2 > 0.0)) continue;
      // each particle's mass and inertia shared out among its elements: the highest element
      // frequency then bounds the assembled system's (Irons' element eigenvalue theorem)
      const double na = share[i], nb = share[j];
      const double w2 = FixSeaiceTimestep::beam_omega2(bm, sqrt(len2), rmass[i] / na, rmass[j] / nb,
                                                       ia / na, ib / nb, dim3);
      // the dampers, 2 zeta sqrt(m_eff k) with the full masses, damp the element of shared
      // masses by zeta sqrt(m_eff / m_eff,shared) = zeta sqrt((na mb + nb ma)/(ma + mb)); the
      // velocity Verlet limit of a mode of damping ratio z is 2/omega (sqrt(1+z^2) - z)
      const double s = std::fmax((na * rmass[j] + nb * rmass[i]) / (rmass[i] + rmass[j]),
                                 (na * ib + nb * ia) / (ia + ib));
      const double z = zeta[atom->bond_type[i][m]] * sqrt(s);
      const double cut = sqrt(1.0 + z * z) - z;
      limit.consider(w2 / (cut * cut), tag[i], tag[j]);
    }
  }
  return limit;
}

/* ----------------------------------------------------------------------
   at a run's setup: the timestep against the stiffest bond, each particle's mass shared
   among its intact bonds (as counted by this setup's force evaluation)
------------------------------------------------------------------------- */

void BondSeaiceBeam::check_setup()
{
  state->share_counts();
  const int nall = atom->nlocal + atom->nghost;
  std::vector<double> share(nall);
  for (int i = 0; i < nall; i++) share[i] = std::max(1.0, state->nbond[i]);
  step_check.setup(lmp, stable_step(1, Seaice::default_inertia(domain->dimension), share.data()));
}

/* ---------------------------------------------------------------------- */

void BondSeaiceBeam::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  state->update_orientations();

  if (!stretch_warned && neighbor->ago == 0 && !update->setupflag) check_stretch();

  // the per-bond constants: made again when the bond list may have changed
  if (update->setupflag || items_n != neighbor->nbondlist || items_list != neighbor->bondlist ||
      items_lastcall != neighbor->lastcall || items_ncalls != neighbor->ncalls)
    make_items();

  state->clear_counts();
  std::vector<int> broken_n;
  // the features of this scene and step: dampers, breaking (not in a run's setup), energy
  const int damp = any_damped, brk = any_breaking && !update->setupflag, ev = evflag || ledger;
  const Eval eval = (domain->dimension == 2) ? kernel<2>(damp, brk, ev, kernels)
                                             : kernel<3>(damp, brk, ev, kernels);
  (this->*eval)(broken_n);
  state->finish_counts();
  if (update->setupflag)
    check_setup();
  else if (neighbor->ago == 0)
    step_check.guard_motion(lmp, 1);    // a blow-up that stays finite (see the pair styles)
  if (!any_breaking) return;

  // this rank's broken bonds: out of the bond list here; the state fix takes them out of the
  // atoms' arrays and the special lists and hands them over to the pair style
  int **bondlist = neighbor->bondlist;
  std::vector<std::pair<int, int>> broken;
  for (int n : broken_n) {
    broken.emplace_back(items[n].owner, items[n].partner);
    bondlist[n][2] = 0;
    items[n].a = -1;
  }
  state->break_bonds(broken, ledger);
}

/* ----------------------------------------------------------------------
   L bonds of the 3d bond list in the L lanes of V (double, v2d, v4d, v8d): the same
   operations as for one, lane by lane, so the same results; finish() then takes them in order
------------------------------------------------------------------------- */

template <class V, int DAMP, int BREAK, int EVFLAG, class F>
SEAICE_INLINE void BondSeaiceBeam::beam_lanes(const int *nb, F &finish, V &length2, V &stretch)
{
  constexpr int L = sizeof(V) / sizeof(double);
  double **x = atom->x, **v = atom->v, **omega = atom->omega, **rot = state->rot;
  const Item *it[L];
  const double *xa[L], *xb[L], *va[L], *vb[L], *wa[L], *wb[L], *ra[L], *rb[L], *dir[L];
  for (int j = 0; j < L; j++) {
    it[j] = &items[nb[j]];
    const int a = it[j]->a, b = it[j]->b;
    xa[j] = x[a];
    xb[j] = x[b];
    va[j] = v[a];
    vb[j] = v[b];
    wa[j] = omega[a];
    wb[j] = omega[b];
    ra[j] = rot[a];
    rb[j] = rot[b];
    dir[j] = &dirs[12 * (size_t)nb[j]];
  }
  // the lanes p[j][c] of the L bonds
  auto gather = [&](const double *const *p, int c) SEAICE_LAMBDA_INLINE -> V {
    if constexpr (L == 1)
      return p[0][c];
    else if constexpr (L == 2)
      return V{p[0][c], p[1][c]};
    else if constexpr (L == 4)
      return V{p[0][c], p[1][c], p[2][c], p[3][c]};
    else
      return V{p[0][c], p[1][c], p[2][c], p[3][c], p[4][c], p[5][c], p[6][c], p[7][c]};
  };
  // the values p[j][0 .. n-1] of the L bonds as n vectors: blocks of L values loaded whole and
  // transposed, the rest gathered
  auto rows = [&](const double *const *p, int n, V *out) SEAICE_LAMBDA_INLINE {
    int c = 0;
    if constexpr (L == 2 || L == 4)
      for (; c + L <= n; c += L) transpose(p, c, out + c);
    for (; c < n; c++) out[c] = gather(p, c);
  };
  // the constants l0 .. ctx, 8 doubles in a row in each Item
  static_assert(offsetof(Item, ctx) == offsetof(Item, l0) + 7 * sizeof(double), "Item's layout");
  const double *kp[L];
  for (int j = 0; j < L; j++) kp[j] = &it[j]->l0;
  V kv[8];
  rows(kp, 8, kv);
  struct {
    V l0, ka, c1, c2, ktw, cax, cbx, ctx;
  } k = {kv[0], kv[1], kv[2], kv[3], kv[4], kv[5], kv[6], kv[7]};
  V lv[2], dv[12], rav[9], rbv[9], dd[3], vr[3], wav[3], wbv[3], pa[3], pb[3];
  rows(xa, 3, pa);
  rows(xb, 3, pb);
  for (int c = 0; c < 3; c++) dd[c] = pb[c] - pa[c];
  // the chords, as chord<3>(), and the checks of the lengths (see eval_lanes)
  const V l2 = dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2];
  lv[0] = l2;
  for (int j = 0; j < L; j++) lv[0][j] = sqrt(lv[0][j]);
  lv[1] = 1.0 / lv[0];
  length2 += l2;
  stretch = vmax(stretch, l2 - 4.0 * k.l0 * k.l0);
  rows(dir, 12, dv);
  rows(ra, 9, rav);
  rows(rb, 9, rbv);
  rows(va, 3, pa);
  rows(vb, 3, pb);
  for (int c = 0; c < 3; c++) vr[c] = pb[c] - pa[c];
  rows(wa, 3, wav);
  rows(wb, 3, wbv);
  OutT<V> ov;
  beam3<V, DAMP, BREAK, EVFLAG>(k, lv, dv, dd, rav, rbv, vr, wav, wbv, ov);
  for (int j = 0; j < L; j++) {
    Out o;
    for (int c = 0; c < 3; c++) {
      o.fa[c] = ov.fa[c][j];
      o.ta[c] = ov.ta[c][j];
      o.tb[c] = ov.tb[c][j];
    }
    if (EVFLAG) {
      o.energy = ov.energy[j];
      if (DAMP) o.dissip = ov.dissip[j];
    }
    if (BREAK) {
      o.axial = ov.axial[j];
      o.moment2 = ov.moment2[j];
      o.shear2 = ov.shear2[j];
      o.twist = ov.twist[j];
    }
    finish(nb[j], *it[j], o, false);
  }
}

/* ----------------------------------------------------------------------
   the bond list loop.  BREAK: the loads are checked against the criteria, first by a
   necessary condition (the axial plus bending stress, or the shear stress, at least half of
   the smallest strength: no criterion, elastic or plastic, is met below that), then by breaks()
------------------------------------------------------------------------- */

template <class V, int DIM, int DAMP, int BREAK, int EVFLAG>
SEAICE_INLINE void BondSeaiceBeam::eval_lanes(std::vector<int> &broken_n)
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  double **f = atom->f, **torque = atom->torque;
  double **rot = (DIM == 2) ? state->cs : state->rot;
  double *nbond = state->nbond;
  const int nlocal = atom->nlocal;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int stride = (DIM == 2) ? 4 : 12;
  const double dt = update->setupflag ? 0.0 : update->dt;    // damper work: once per step
  Out o;

  // after the kernel: the breaking check, then the forces and tallies
  auto finish = [&](int n, const Item &it, const Out &o, bool planar) SEAICE_LAMBDA_INLINE {
    const int a = it.a, b = it.b, type = bondlist[n][2];
    if (BREAK && mode[type] != NEVER) {
      // |N|/A + |M| c/I >= smin/2, or |V|/A + |T| c/J >= tau_c/2, without square roots
      const double mrest = (smin_half[type] - std::fabs(o.axial) * it.inva) * it.ic;
      const double vrest = (tauc_half[type] - o.twist * it.cj) * it.area;
      if (mrest <= 0.0 || o.moment2 >= mrest * mrest || vrest <= 0.0 || o.shear2 >= vrest * vrest) {
        Beam bm;
        section(a, b, type, it.l0, bm);
        bm.axial = o.axial;
        bm.moment = sqrt(o.moment2);
        bm.shear = sqrt(o.shear2);
        bm.twist = o.twist;
        if (breaks(type, bm)) {
          broken_n.push_back(n);
          if (EVFLAG && ledger) state->ebreak += o.energy;
          return;
        }
      }
    }

    nbond[a] += 1.0;
    nbond[b] += 1.0;
    if (DAMP && EVFLAG && ledger) state->edamp += o.dissip * dt;
    if (planar) {
      f[a][0] += o.fa[0];
      f[a][1] += o.fa[1];
      f[b][0] -= o.fa[0];
      f[b][1] -= o.fa[1];
      torque[a][2] += o.ta[2];
      torque[b][2] += o.tb[2];
    } else {
      for (int k = 0; k < 3; k++) {
        f[a][k] += o.fa[k];
        f[b][k] -= o.fa[k];
        torque[a][k] += o.ta[k];
        torque[b][k] += o.tb[k];
      }
    }
    if (EVFLAG) {
      // newton_bond is on: every bond once; virial of the force on a at x_a - x_b
      const double del[3] = {x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]};
      if (eflag_global) energy += o.energy;
      if (eflag_atom) {
        if (a < nlocal) eatom[a] += 0.5 * o.energy;
        if (b < nlocal) eatom[b] += 0.5 * o.energy;
      }
      if (vflag_either) {
        const double vv[6] = {del[0] * o.fa[0], del[1] * o.fa[1], del[2] * o.fa[2],
                              del[0] * o.fa[1], del[0] * o.fa[2], del[1] * o.fa[2]};
        for (int k = 0; k < 6; k++) {
          if (vflag_global) virial[k] += vv[k];
          if (vflag_atom) {
            if (a < nlocal) vatom[a][k] += 0.5 * vv[k];
            if (b < nlocal) vatom[b][k] += 0.5 * vv[k];
          }
        }
      }
    }
  };

  double length2 = 0.0;     // the squared lengths summed: inf or NaN when a position is
  double stretch = -1.0;    // L^2 - (2 L0)^2 at most: > 0 when a bond is twice its length
  // 3d: bonds wait until there are L of them, to be computed at once in the L lanes of V
  constexpr int L = sizeof(V) / sizeof(double);
  int pending[L], npending = 0;
  V length2v = {}, stretchv = length2v - 1.0;    // the same, lane by lane
  chords.resize(2 * (size_t)nbondlist);
  double *li0 = chords.data();
  const int BLOCK = 256;
  for (int nblock = 0; nblock < nbondlist; nblock += BLOCK) {
    // 2d: first the chord lengths of a block of bonds: their square roots and divisions,
    // independent from bond to bond, then do not hold up the rest of the kernel (in blocks,
    // so that the block's constants are still in the cache for the kernel).  3d: in the
    // lanes (beam_lanes), where they come L at once
    const int nend = std::min(nbondlist, nblock + BLOCK);
    for (int n = nblock; DIM == 2 && n < nend; n++) {
      const Item &it = items[n];
      if (it.a < 0) {
        li0[2 * n] = 1.0;
        continue;
      }
      const double *xa = x[it.a], *xb = x[it.b];
      const double dx = xb[0] - xa[0], dy = xb[1] - xa[1], dz = xb[2] - xa[2];
      li0[2 * n] = dx * dx + dy * dy + dz * dz;
      length2 += li0[2 * n];
      stretch = std::max(stretch, li0[2 * n] - 4.0 * it.l0 * it.l0);
    }
    for (int n = nblock; DIM == 2 && n < nend; n++) {    // as chord<3>(), on contiguous data
      const double len = sqrt(li0[2 * n]);
      li0[2 * n] = len;
      li0[2 * n + 1] = 1.0 / len;
    }

    for (int n = nblock; n < nend; n++) {
      const int type = bondlist[n][2];
      if (type <= 0) continue;
      Item &it = items[n];
      double *li = &chords[2 * (size_t)n];
      if (it.owner != bondlist[n][0] || it.partner != bondlist[n][1]) {
        make_item(n, it, &dirs[(size_t)stride * n]);    // the list changed under us
        keys[n] = {atom->tag[it.owner], atom->tag[it.partner], type};
        if (it.a >= 0) chord<3>(x[it.a], x[it.b], li);
      }
      if (it.a < 0) continue;
      const int a = it.a, b = it.b;
      if (DIM == 3) {
        pending[npending++] = n;
        if (npending == L) {
          beam_lanes<V, DAMP, BREAK, EVFLAG>(pending, finish, length2v, stretchv);
          npending = 0;
        }
        continue;
      }
      const bool planar = (DIM == 2 && x[a][2] == x[b][2]);
      if (DIM == 2 && !planar) {
        // a 2d bond out of the plane (atoms displaced in z by hand): the 3d kernel, turns about z
        double rta[9], rtb[9];
        planar_rot(rot[a], rta);
        planar_rot(rot[b], rtb);
        const double *ref = state->reference(it.owner, atom->tag[it.partner]);
        beam_kernel<3, DAMP, BREAK, EVFLAG>(it, li, &ref[Ref::TA], x[a], x[b], rta, rtb, v[a], v[b],
                                            omega[a], omega[b], o);
      } else
        beam_kernel<DIM, DAMP, BREAK, EVFLAG>(it, li, &dirs[(size_t)stride * n], x[a], x[b], rot[a],
                                              rot[b], v[a], v[b], omega[a], omega[b], o);
      finish(n, it, o, planar);
    }
  }
  for (int p = 0; p < npending; p++) {    // the last ones, one by one
    const Item &it = items[pending[p]];
    double *li = &chords[2 * (size_t)pending[p]];
    chord<3>(x[it.a], x[it.b], li);
    length2 += li[0] * li[0];
    stretch = std::max(stretch, li[0] * li[0] - 4.0 * it.l0 * it.l0);
    beam_kernel<3, DAMP, BREAK, EVFLAG>(
        it, &chords[2 * (size_t)pending[p]], &dirs[(size_t)stride * pending[p]], x[it.a], x[it.b],
        rot[it.a], rot[it.b], v[it.a], v[it.b], omega[it.a], omega[it.b], o);
    finish(pending[p], it, o, false);
  }
  for (int j = 0; j < L; j++) {
    length2 += lane(length2v, j);
    stretch = std::max(stretch, lane(stretchv, j));
  }
  // a position gone to inf or NaN (the run blew up): stop now, naming the atom
  if (!std::isfinite(length2)) Seaice::check_finite(lmp, "Bond seaice_beam");
  // a blow-up that stays finite: a bond stretched to twice its length and more
  if (stretch > 0.0 && !update->setupflag)
    for (int n = 0; n < nbondlist; n++) {
      const Item &it = items[n];
      if (it.a < 0 || bondlist[n][2] <= 0) continue;
      double li[2];
      chord<3>(x[it.a], x[it.b], li);
      if (!(li[0] > 2.0 * it.l0)) continue;
      step_check.blown_up(lmp, "bond " + std::to_string(atom->tag[it.a]) + "-" +
                                   std::to_string(atom->tag[it.b]) + " is " +
                                   Seaice::gnum(li[0] / it.l0) + " times its length " +
                                   Seaice::gnum(it.l0) + " m");
    }
}

// the lanes of the 3d loop: two bonds in a 16-byte vector for any x86-64 (SSE2), four in a
// 32-byte vector for AVX2 and for AVX-512 (with its 32 registers; eight, its full width, were
// slower); one bond on other compilers
#if defined(__GNUC__)
template <int VEC> using Lanes = typename std::conditional<VEC == 0, v2d, v4d>::type;
#else
template <int VEC> using Lanes = double;
#endif

// the loop as any processor runs it
template <int DIM, int DAMP, int BREAK, int EVFLAG>
void BondSeaiceBeam::eval_generic(std::vector<int> &broken_n)
{
  eval_lanes<Lanes<0>, DIM, DAMP, BREAK, EVFLAG>(broken_n);
}

#ifdef SEAICE_AVX512
// compiled for AVX-512 and for AVX2 (the contraction of products into FMAs is off for this
// file: the same roundings)
template <int DIM, int DAMP, int BREAK, int EVFLAG>
SEAICE_AVX512_TARGET void BondSeaiceBeam::eval_avx512(std::vector<int> &broken_n)
{
  eval_lanes<Lanes<1>, DIM, DAMP, BREAK, EVFLAG>(broken_n);
}

template <int DIM, int DAMP, int BREAK, int EVFLAG>
SEAICE_AVX2_TARGET void BondSeaiceBeam::eval_avx2(std::vector<int> &broken_n)
{
  eval_lanes<Lanes<2>, DIM, DAMP, BREAK, EVFLAG>(broken_n);
}
#endif

// the loop for the features and kernels (Seaice::simd_kernels) asked for
template <int DIM>
BondSeaiceBeam::Eval BondSeaiceBeam::kernel(int damp, int brk, int ev, int kernels)
{
#define SEAICE_BEAM_LOOPS(name)                                                                    \
  {                                                                                                \
    &BondSeaiceBeam::name<DIM, 0, 0, 0>, &BondSeaiceBeam::name<DIM, 0, 0, 1>,                      \
        &BondSeaiceBeam::name<DIM, 0, 1, 0>, &BondSeaiceBeam::name<DIM, 0, 1, 1>,                  \
        &BondSeaiceBeam::name<DIM, 1, 0, 0>, &BondSeaiceBeam::name<DIM, 1, 0, 1>,                  \
        &BondSeaiceBeam::name<DIM, 1, 1, 0>, &BondSeaiceBeam::name<DIM, 1, 1, 1>                   \
  }
  static const Eval generic[8] = SEAICE_BEAM_LOOPS(eval_generic);
#ifdef SEAICE_AVX512
  static const Eval avx512[8] = SEAICE_BEAM_LOOPS(eval_avx512);
  static const Eval avx2[8] = SEAICE_BEAM_LOOPS(eval_avx2);
  if (kernels == 1) return avx512[4 * damp + 2 * brk + ev];
  if (kernels == 2) return avx2[4 * damp + 2 * brk + ev];
#endif
#undef SEAICE_BEAM_LOOPS
  (void)kernels;
  return generic[4 * damp + 2 * brk + ev];
}

/* ---------------------------------------------------------------------- */

double BondSeaiceBeam::single(int type, double /*rsq*/, int i, int j, double &fforce)
{
  fforce = 0.0;
  if (!state || type <= 0) return 0.0;
  tagint *tag = atom->tag;
  double *ref = state->reference(i, tag[j]);
  if (!ref) ref = state->reference(j, tag[i]);
  if (!ref || ref[Ref::TAG] == 0.0) return 0.0;
  const bool swap = tag[i] > tag[j];
  Beam bm;
  beam(swap ? j : i, swap ? i : j, type, ref, false, bm);
  double **x = atom->x;
  const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  const double r = sqrt(dot(del, del));
  fforce = -bm.axial / r;    // the axial force along del = x_i - x_j
#if SEAICE_LAMMPS_MODERN
  const double vals[6] = {
      ref[Ref::LENGTH], r / ref[Ref::LENGTH] - 1.0, bm.axial, bm.moment, bm.shear, bm.twist};
  for (int k = 0; k < 6; k++) svector[k] = vals[k];
#endif
  return bm.energy;
}

void *BondSeaiceBeam::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "seaice_nbroken") == 0 && state) return (void *)&state->nbroken;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

// the record starts with the negative number of its version (-2: with simd): a record written
// before the simd keyword starts with the width (> 0) and is read as simd yes
static constexpr double RESTART_VERSION = -2.0;

void BondSeaiceBeam::write_restart(FILE *fp)
{
  fwrite(&RESTART_VERSION, sizeof(double), 1, fp);
  fwrite(&width, sizeof(double), 1, fp);
  fwrite(&window, sizeof(int), 1, fp);
  fwrite(&simd, sizeof(int), 1, fp);
  const int n = atom->nbondtypes;
  for (double *a : {youngs, poisson, lambda, zeta, sigma_t, tau_c, sigma_c})
    fwrite(&a[1], sizeof(double), n, fp);
  fwrite(&mode[1], sizeof(int), n, fp);
}

void BondSeaiceBeam::read_restart(FILE *fp)
{
  allocate();
  const int n = atom->nbondtypes;
  double version = 0.0;
  simd = 1;
  if (comm->me == 0) {
    utils::sfread(FLERR, &version, sizeof(double), 1, fp, nullptr, error);
    if (version < 0.0 && version != RESTART_VERSION)
      error->one(FLERR, "Bond seaice_beam: the restart file was written by a newer version of "
                        "the SEAICE package (its record's version " +
                            std::to_string((int)-version) + ")");
    if (version < 0.0)
      utils::sfread(FLERR, &width, sizeof(double), 1, fp, nullptr, error);
    else
      width = version;
    utils::sfread(FLERR, &window, sizeof(int), 1, fp, nullptr, error);
    if (version < 0.0) utils::sfread(FLERR, &simd, sizeof(int), 1, fp, nullptr, error);
    for (double *a : {youngs, poisson, lambda, zeta, sigma_t, tau_c, sigma_c})
      utils::sfread(FLERR, &a[1], sizeof(double), n, fp, nullptr, error);
    utils::sfread(FLERR, &mode[1], sizeof(int), n, fp, nullptr, error);
  }
  MPI_Bcast(&width, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&window, 1, MPI_INT, 0, world);
  MPI_Bcast(&simd, 1, MPI_INT, 0, world);
  for (double *a : {youngs, poisson, lambda, zeta, sigma_t, tau_c, sigma_c})
    MPI_Bcast(&a[1], n, MPI_DOUBLE, 0, world);
  MPI_Bcast(&mode[1], n, MPI_INT, 0, world);
  for (int i = 1; i <= n; i++) setflag[i] = 1;
  // read_restart reads the styles before the fixes' and the atoms' data: a state fix made
  // now gets none of them, so it is made again at the first init (until then it counts 0)
  if (!FixSeaiceBeamState::find(modify)) {
    attach_state();
    state_before_restart_data = true;
  }
}

void BondSeaiceBeam::write_data(FILE *fp)
{
  const char *names[] = {"never", "elastic", "plastic"};
  for (int i = 1; i <= atom->nbondtypes; i++) {
    fprintf(fp, "%d %.15g %.15g %.15g %.15g %s", i, youngs[i], poisson[i], lambda[i], zeta[i],
            names[mode[i]]);
    if (mode[i] != NEVER) fprintf(fp, " %.15g %.15g %.15g", sigma_t[i], tau_c[i], sigma_c[i]);
    fprintf(fp, "\n");
  }
}
