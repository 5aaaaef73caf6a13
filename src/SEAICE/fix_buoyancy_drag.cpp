/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   fix buoyancy/drag: buoyancy of the submerged volume at sea level and water
   drag (side view, 2d disks and 3d spheres); ocean and atmosphere form and
   skin drag (plan view, one 2d disk per floe).
------------------------------------------------------------------------- */

#include "fix_buoyancy_drag.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "seaice_cite.h"
#include "seaice_grid_flow.h"
#include "seaice_thickness.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>
#include <type_traits>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::MY_PI;

// Implicit (backward-Euler) velocity update of one component for
//   m dv/dt = f + c (u - v),   c = sum of the drag coefficients (N s/m), cu = sum c_k u_k,
// with the drag coefficients (which contain |u_k - v|) taken at the start of the step and f the
// forces already on the particle: v_new = (v + a (f + cu)) / (1 + a c), a = dt / m.  Returns
// the drag force that gives this update over one step, m (v_new - v) / dt - f, in the form
// (cu - c (v + a f)) g with g = 1 / (1 + a c) (shared by the components, whose c is the same):
// it can never reverse the relative velocity, whatever c dt / m is.  For one quadratic drag it
// reproduces the exact solution v/(1 + k|v| dt/m) of the drag law over the step.
static inline double implicit_drag(double a, double g, double v, double f, double cu, double c)
{
  return (cu - c * (v + a * f)) * g;
}

/* ---------------------------------------------------------------------- */

FixBuoyancyDrag::FixBuoyancyDrag(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), thickness_index(-1), grid_time_offset(0.0), grid_lon0(0.0),
      grid_lat0(0.0), grid_origin(false), nmax(0),
      step_check("Fix buoyancy/drag", "water-line spring"), ediss(0.0), epending(0.0), vec_step(-1)
{
  Seaice::cite(lmp);
  Seaice::require_si(lmp, "Fix buoyancy/drag");
  if (narg < 4)
    error->all(FLERR,
               "Illegal fix buoyancy/drag command: expected 'side' or 'plan' after the style name");

  if (strcmp(arg[3], "side") == 0)
    mode = SIDE;
  else if (strcmp(arg[3], "plan") == 0)
    mode = PLAN;
  else
    error->all(FLERR, std::string("Illegal fix buoyancy/drag mode '") + arg[3] +
                          "': must be 'side' or 'plan'");

  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix buoyancy/drag requires an atom style with radius, rmass, omega and "
                      "torque (e.g. atom_style sphere)");

  dim = domain->dimension;
  vert = (dim == 2) ? 1 : 2;
  if (mode == PLAN && dim != 2)
    error->all(FLERR, "Fix buoyancy/drag plan requires a 2d simulation (dimension 2)");

  sea_level = 0.0;
  rho_w = 1000.0;
  rho_a = 1.2754;
  gravity = 9.81;
  cd = 1.0;
  clin = 0.0;
  crot = 0.0;
  co_form = 0.85;
  co_skin = 5.0e-4;
  ca_form = 0.4;
  ca_skin = 2.5e-4;
  draft_fraction = 0.9;
  thickness_name = "thickness";
  integrate = false;

  auto need = [&](int iarg, int n) {
    if (iarg + n >= narg)
      error->all(FLERR, std::string("Illegal fix buoyancy/drag command: keyword '") + arg[iarg] +
                            "' needs " + std::to_string(n) + " value(s)");
  };
  auto only = [&](const char *key, int which) {
    if (which != BOTH && mode != which)
      error->all(FLERR, std::string("Fix buoyancy/drag keyword '") + key + "' is only valid with " +
                            (which == SIDE ? "'side'" : "'plan'"));
  };

  // keywords with one or two numbers: which mode takes them and what they may be
  enum { ANY, NONNEGATIVE, POSITIVE, FRACTION };
  struct Numeric {
    const char *key;
    int mode;
    double *first, *second;
    int bound;
  };
  const Numeric numerics[] = {{"sea_level", SIDE, &sea_level, nullptr, ANY},
                              {"rho_water", BOTH, &rho_w, nullptr, POSITIVE},
                              {"rho_air", PLAN, &rho_a, nullptr, NONNEGATIVE},
                              {"g", SIDE, &gravity, nullptr, NONNEGATIVE},
                              {"drag", SIDE, &cd, nullptr, NONNEGATIVE},
                              {"lin_drag", SIDE, &clin, nullptr, NONNEGATIVE},
                              {"rot_drag", SIDE, &crot, nullptr, NONNEGATIVE},
                              {"ocean_drag", PLAN, &co_form, &co_skin, NONNEGATIVE},
                              {"air_drag", PLAN, &ca_form, &ca_skin, NONNEGATIVE},
                              {"draft", PLAN, &draft_fraction, nullptr, FRACTION}};
  const char *allowed[] = {"", ": must be >= 0", ": must be > 0", ": must be in (0,1]"};

  int iarg = 4;
  while (iarg < narg) {
    const char *key = arg[iarg];
    const Numeric *num = nullptr;
    for (const auto &n : numerics)
      if (strcmp(key, n.key) == 0) num = &n;
    if (num) {
      only(key, num->mode);
      const int nvalues = num->second ? 2 : 1;
      need(iarg, nvalues);
      for (int k = 0; k < nvalues; k++) {
        const char *text = arg[iarg + 1 + k];
        const double value = utils::numeric(FLERR, text, false, lmp);
        const bool bad = (num->bound == NONNEGATIVE && value < 0.0) ||
                         (num->bound == POSITIVE && value <= 0.0) ||
                         (num->bound == FRACTION && (value <= 0.0 || value > 1.0));
        if (bad)
          error->all(FLERR, std::string("Illegal fix buoyancy/drag ") + key + " value " + text +
                                allowed[num->bound]);
        *(k == 0 ? num->first : num->second) = value;
      }
      iarg += 1 + nvalues;
    } else if (strcmp(key, "thickness") == 0) {
      only(key, PLAN);
      need(iarg, 1);
      thickness_name = Seaice::thickness_name(lmp, "Fix buoyancy/drag", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(key, "current") == 0) {
      iarg = parse_flow(current, iarg, narg, arg);
    } else if (strcmp(key, "integrate") == 0) {
      only(key, PLAN);
      need(iarg, 1);
      if (strcmp(arg[iarg + 1], "yes") != 0 && strcmp(arg[iarg + 1], "no") != 0)
        error->all(FLERR, std::string("Illegal fix buoyancy/drag integrate value '") +
                              arg[iarg + 1] + "': must be yes or no");
      integrate = strcmp(arg[iarg + 1], "yes") == 0;
      iarg += 2;
    } else if (strcmp(key, "wind") == 0) {
      only(key, PLAN);
      iarg = parse_flow(wind, iarg, narg, arg);
    } else if (strcmp(key, "time_offset") == 0) {
      need(iarg, 1);
      grid_time_offset = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(key, "origin") == 0) {
      only(key, PLAN);
      need(iarg, 2);
      grid_lon0 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      grid_lat0 = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (std::fabs(grid_lat0) >= 89.0)
        error->all(FLERR, std::string("Illegal fix buoyancy/drag origin latitude ") +
                              arg[iarg + 2] + ": must lie within 89 degrees of the equator");
      grid_origin = true;
      iarg += 3;
    } else {
      error->all(FLERR, std::string("Illegal fix buoyancy/drag keyword '") + key + "'");
    }
  }

  scalar_flag = 1;
  global_freq = 1;
  extscalar = 1;
  ecouple_flag = 1;
  vector_flag = 1;
  size_vector = 5;
  extvector = 1;
  restart_global = 1;
  dynamic_group_allow = 1;
  time_integrate = integrate ? 1 : 0;
  for (double &v : fsum) v = 0.0;
  for (double &v : vec_all) v = 0.0;
  make_grid(current, "current");
  make_grid(wind, "wind");
}

/* ---------------------------------------------------------------------- */

FixBuoyancyDrag::~FixBuoyancyDrag()
{
  for (int k = 0; k < 3; k++) {
    memory->destroy(current.peratom[k]);
    memory->destroy(wind.peratom[k]);
  }
  delete current.grid;
  delete wind.grid;
}

/* ---------------------------------------------------------------------- */

int FixBuoyancyDrag::setmask()
{
  return integrate ? INITIAL_INTEGRATE | FINAL_INTEGRATE : POST_FORCE;
}

/* ----------------------------------------------------------------------
   keyword ux uy [uz]: one value per dimension, each a number or v_name
------------------------------------------------------------------------- */

int FixBuoyancyDrag::parse_flow(Flow &flow, int iarg, int narg, char **arg)
{
  // keyword netcdf FILE U [V]: the horizontal components, from gridded model output
  const int ngrid = (mode == PLAN) ? 2 : dim - 1;
  if (iarg + 1 < narg && strcmp(arg[iarg + 1], "netcdf") == 0) {
    if (iarg + 2 + ngrid >= narg)
      error->all(FLERR, std::string("Illegal fix buoyancy/drag command: '") + arg[iarg] +
                            " netcdf' needs a file and " + std::to_string(ngrid) +
                            " variable name(s)" + (ngrid > 1 ? " (x and y components)" : ""));
    flow.netcdf.assign(arg + iarg + 2, arg + iarg + 3 + ngrid);
    flow.varying = true;
    flow.zero = false;
    for (int k = 0; k < dim; k++) {
      flow.style[k] = (k < ngrid) ? ATOM : CONSTANT;
      flow.value[k] = 0.0;
    }
    return iarg + 3 + ngrid;
  }
  if (iarg + dim >= narg)
    error->all(FLERR, std::string("Illegal fix buoyancy/drag command: keyword '") + arg[iarg] +
                          "' needs " + std::to_string(dim) + " values (one per dimension)");
  flow.varying = false;
  flow.zero = true;
  for (int k = 0; k < dim; k++) {
    const char *s = arg[iarg + 1 + k];
    if (utils::strmatch(s, "^v_")) {
      flow.style[k] = EQUAL;    // equal or atom: decided in init()
      flow.name[k] = s + 2;
      flow.varying = true;
      flow.zero = false;
    } else {
      flow.style[k] = CONSTANT;
      flow.value[k] = utils::numeric(FLERR, s, false, lmp);
      if (flow.value[k] != 0.0) flow.zero = false;
    }
  }
  // one value too many (3 in 2d) would be read as the next keyword
  const int next = iarg + 1 + dim;
  if (next < narg && (utils::is_double(arg[next]) || utils::strmatch(arg[next], "^v_")))
    error->all(FLERR, std::string("Illegal fix buoyancy/drag ") + arg[iarg] + ": it takes " +
                          std::to_string(dim) + " values in " + std::to_string(dim) +
                          "d (one per dimension), not '" + arg[next] + "' as well");
  return next;
}

/* ----------------------------------------------------------------------
   a flow's keyword netcdf: open and check its file now (all keywords are read)
------------------------------------------------------------------------- */

void FixBuoyancyDrag::make_grid(Flow &flow, const char *key)
{
  if (flow.netcdf.empty()) return;
  Seaice::GridFlow::Options opt;
  opt.kind = (mode == PLAN) ? Seaice::GridFlow::PLAN : Seaice::GridFlow::PROFILE;
  opt.vert = vert;
  opt.sea_level = sea_level;
  opt.time_offset = grid_time_offset;
  opt.has_origin = grid_origin;
  opt.lon0 = grid_lon0;
  opt.lat0 = grid_lat0;
  const std::vector<std::string> names(flow.netcdf.begin() + 1, flow.netcdf.end());
  flow.grid = new Seaice::GridFlow(lmp, std::string("Fix buoyancy/drag ") + key + " netcdf",
                                   flow.netcdf[0], names, opt);
}

/* ---------------------------------------------------------------------- */

void FixBuoyancyDrag::init_flow(Flow &flow, const char *key)
{
  for (int k = 0; k < dim; k++) {
    if (flow.name[k].empty()) continue;
    flow.ivar[k] = input->variable->find(flow.name[k].c_str());
    if (flow.ivar[k] < 0)
      error->all(FLERR,
                 "Variable " + flow.name[k] + " for fix buoyancy/drag " + key + " does not exist");
    if (input->variable->equalstyle(flow.ivar[k]))
      flow.style[k] = EQUAL;
    else if (input->variable->atomstyle(flow.ivar[k]))
      flow.style[k] = ATOM;
    else
      error->all(FLERR, "Variable " + flow.name[k] + " for fix buoyancy/drag " + key +
                            " must be an equal-style or atom-style variable");
  }
}

/* ---------------------------------------------------------------------- */

void FixBuoyancyDrag::eval_flow(Flow &flow, const char *key)
{
  if (!flow.varying) return;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    for (int k = 0; k < 3; k++) {
      memory->destroy(current.peratom[k]);
      memory->destroy(wind.peratom[k]);
    }
  }
  if (flow.grid) {
    for (int k = 0; k < flow.grid->components(); k++)
      if (!flow.peratom[k]) memory->create(flow.peratom[k], nmax, "buoyancy/drag:flow");
    const double t = update->atime + (update->ntimestep - update->atimestep) * update->dt;
    flow.grid->sample(t, atom->x, atom->mask, groupbit, atom->nlocal, flow.peratom);
    return;
  }
  modify->clearstep_compute();
  // a non-finite velocity would make every drag force NaN: stop with the variable's name
  auto bad = [&](int k, const std::string &where) {
    return "Fix buoyancy/drag " + std::string(key) + ": variable " + flow.name[k] +
           " evaluates to a non-finite velocity" + where + " on step " +
           std::to_string(update->ntimestep);
  };
  for (int k = 0; k < dim; k++) {
    if (flow.style[k] == EQUAL) {
      flow.value[k] = input->variable->compute_equal(flow.ivar[k]);
      if (!std::isfinite(flow.value[k])) error->all(FLERR, bad(k, ""));
    } else if (flow.style[k] == ATOM) {
      if (!flow.peratom[k]) memory->create(flow.peratom[k], nmax, "buoyancy/drag:flow");
      input->variable->compute_atom(flow.ivar[k], igroup, flow.peratom[k], 1, 0);
      const double *u = flow.peratom[k];
      for (int i = 0; i < atom->nlocal; i++)
        if ((atom->mask[i] & groupbit) && !std::isfinite(u[i]))
          error->one(FLERR, bad(k, " at atom " + std::to_string(atom->tag[i])));
    }
  }
  modify->addstep_compute(update->ntimestep + 1);
}

inline double FixBuoyancyDrag::flow_at(const Flow &flow, int k, int i) const
{
  return (flow.style[k] == ATOM) ? flow.peratom[k][i] : flow.value[k];
}

/* ---------------------------------------------------------------------- */

void FixBuoyancyDrag::init()
{
  init_flow(current, "current");
  init_flow(wind, "wind");

  if (mode == PLAN) {
    thickness_index = Seaice::find_thickness(lmp, "Fix buoyancy/drag plan", thickness_name);
  }

  // the drag is implicit in dt (a velocity update over one step): a zero timestep has none
  const bool drag = (mode != SIDE) || cd > 0.0 || clin > 0.0 || crot > 0.0;
  if (drag && !(update->dt > 0.0))
    error->all(FLERR, "Fix buoyancy/drag: the timestep is " + Seaice::gnum(update->dt) +
                          " s: its implicit drag needs a timestep > 0 (set one with 'timestep')");

  // integrate yes: this fix moves its floes, no other fix may
  if (integrate) {
    if (utils::strmatch(update->integrate_style, "^respa"))
      error->all(FLERR, "Fix buoyancy/drag plan integrate yes does not support run_style respa");
    for (int n = 0; n < modify->nfix; n++) {
      Fix *other = modify->fix[n];
      if (other == this || !other->time_integrate) continue;
      int both = 0, all = 0;
      for (int i = 0; i < atom->nlocal; i++)
        if ((atom->mask[i] & groupbit) && (atom->mask[i] & other->groupbit)) both++;
      MPI_Allreduce(&both, &all, 1, MPI_INT, MPI_SUM, world);
      if (all)
        error->all(FLERR, "Fix buoyancy/drag " + std::string(id) + " integrate yes moves " +
                              std::to_string(all) + " atoms that fix " + other->id + " (" +
                              other->style + ") moves too: leave that fix out for them");
    }
  }

  // another buoyancy/drag fix of the same view earlier in the list that acts on some of the
  // same atoms counts their buoyancy (side) or drag (plan) twice
  const int mine = modify->find_fix(id);
  for (int n = 0; n < mine; n++) {
    if (strcmp(modify->fix[n]->style, "buoyancy/drag") != 0) continue;
    auto other = dynamic_cast<FixBuoyancyDrag *>(modify->fix[n]);
    if (!other || other->mode != mode) continue;
    int both = 0, all = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && (atom->mask[i] & other->groupbit)) both++;
    MPI_Allreduce(&both, &all, 1, MPI_INT, MPI_SUM, world);
    if (all && comm->me == 0)
      error->warning(FLERR, "Fix buoyancy/drag " + std::string(id) + " and fix " + other->id +
                                " act on the same " + std::to_string(all) + " atoms: their " +
                                (mode == SIDE ? "buoyancy" : "drag") +
                                " is counted twice (use one fix, or disjoint groups)");
  }

  // gravity: this fix never applies the weight, LAMMPS's fix gravity does.  Check that there
  // is exactly one and that it agrees with this fix's g and vertical axis.

  int ngrav = 0, igrav = -1;
  for (int i = 0; i < modify->nfix; i++)
    if (utils::strmatch(modify->fix[i]->style, "^gravity")) {
      ngrav++;
      if (igrav < 0) igrav = i;
    }
  if (comm->me == 0) {
    if (mode == PLAN && ngrav > 0)
      error->warning(FLERR, "Fix buoyancy/drag plan: a fix gravity acts in the plane of a "
                            "plan-view run");
    if (mode == SIDE && ngrav == 0 && gravity > 0.0)
      error->warning(FLERR, "Fix buoyancy/drag side: no fix gravity is defined, so the "
                            "particles feel buoyancy but no weight");
    if (ngrav > 1)
      error->warning(FLERR, "Fix buoyancy/drag: " + std::to_string(ngrav) +
                                " fix gravity commands are defined: the weight is counted " +
                                std::to_string(ngrav) + " times");
    if (mode == SIDE && igrav > mine)
      error->warning(FLERR, "Fix buoyancy/drag should be defined after fix gravity, so that its "
                            "implicit drag update includes the weight");
  }
}

/* ---------------------------------------------------------------------- */

void FixBuoyancyDrag::setup(int vflag)
{
  // fix gravity sets its vector in its own init(): compare here, when all are initialized
  if (mode == SIDE && comm->me == 0) {
    for (int i = 0; i < modify->nfix; i++) {
      if (!utils::strmatch(modify->fix[i]->style, "^gravity")) continue;
      int tmp;
      auto gvec = (double *)modify->fix[i]->extract("gvec", tmp);
      if (!gvec) continue;
      double expect[3] = {0.0, 0.0, 0.0};
      expect[vert] = -gravity;
      double diff = 0.0;
      for (int k = 0; k < dim; k++) diff += (gvec[k] - expect[k]) * (gvec[k] - expect[k]);
      if (sqrt(diff) > 1.0e-6 * (gravity > 0.0 ? gravity : 1.0))
        error->warning(FLERR, "Fix buoyancy/drag: fix " + std::string(modify->fix[i]->id) +
                                  " accelerates by (" + std::to_string(gvec[0]) + "," +
                                  std::to_string(gvec[1]) + "," + std::to_string(gvec[2]) +
                                  "), not by g = " + std::to_string(gravity) +
                                  " downward along the vertical axis of this fix");
    }
  }

  // finite-size particles only; plan view needs a positive thickness for each

  double *radius = atom->radius;
  int *mask = atom->mask;
  int bad = 0, badh = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (radius[i] <= 0.0 || atom->rmass[i] <= 0.0) bad++;
    if (mode == PLAN && !(atom->dvector[thickness_index][i] > 0.0)) badh++;
  }
  int counts[2] = {bad, badh}, all[2];
  MPI_Allreduce(counts, all, 2, MPI_INT, MPI_SUM, world);
  if (all[0])
    error->all(FLERR, "Fix buoyancy/drag requires finite-size particles (radius > 0, mass > 0): " +
                          std::to_string(all[0]) + " point particles in the group");
  if (all[1])
    error->all(FLERR, "Fix buoyancy/drag plan: " + std::to_string(all[1]) +
                          " particles have a thickness d_" + thickness_name + " <= 0");

  // the timestep against the stiffest water-line spring any particle can meet: at its widest
  Seaice::StepLimit widest;
  if (mode == SIDE)
    for (int i = 0; i < atom->nlocal; i++)
      if (mask[i] & groupbit)
        widest.consider(spring(radius[i], 0.0) / atom->rmass[i], atom->tag[i], 0);
  step_check.setup(lmp, widest);

  // the forces of setup act on the first initial half kick only (v_0 -> v_1/2, the work
  // that post_force counts as its final half kick); nothing is owed from an earlier run
  const double keep = ediss;
  epending = 0.0;
  post_force(vflag);
  epending = ediss - keep;
  ediss = keep;
}

/* ----------------------------------------------------------------------
   submerged volume of a disk (per unit out-of-plane length, dim 2) or a sphere (dim 3) of
   radius r whose lowest point is a depth d below the water line
------------------------------------------------------------------------- */

double FixBuoyancyDrag::submerged_volume(int dim, double r, double d)
{
  if (d <= 0.0) return 0.0;
  if (dim == 2) {
    if (d >= 2.0 * r) return MY_PI * r * r;
    const double u = r - d;    // height of the water line above the centre
    return r * r * acos(u / r) - u * sqrt(d * (2.0 * r - d));
  }
  if (d >= 2.0 * r) return 4.0 / 3.0 * MY_PI * r * r * r;
  return MY_PI * d * d * (3.0 * r - d) / 3.0;
}

/* ----------------------------------------------------------------------
   U(d) = integral_0^d V_sub(s) ds, the hydrostatic potential energy / (rho_w g), so that
   the buoyancy force rho_w g V_sub(d) = rho_w g dU/dd
------------------------------------------------------------------------- */

double FixBuoyancyDrag::submerged_potential(int dim, double r, double d)
{
  if (d <= 0.0) return 0.0;
  const double vfull = submerged_volume(dim, r, 2.0 * r);
  if (d >= 2.0 * r) return vfull * (r + (d - 2.0 * r));
  if (dim == 2) {
    // antiderivative in u = r - s of the segment area: F(u) with U(d) = F(r) - F(r - d), F(r) = 0
    const double u = r - d;
    const double w = d * (2.0 * r - d);    // r^2 - u^2
    return -(r * r * u * acos(u / r) - r * r * sqrt(w) + w * sqrt(w) / 3.0);
  }
  return MY_PI * (r * d * d * d - 0.25 * d * d * d * d) / 3.0;
}

/* ----------------------------------------------------------------------
   work of the drag, exact for velocity Verlet: a force computed now acts on the final half
   kick of this step (v_n-1/2 -> v_n, work e1 dt/2, counted now) and on the initial half kick
   of the next (v_n -> v_n+1/2, work e2 dt/2, counted at the next force evaluation), so that
   the scalar holds the work done up to the velocities LAMMPS reports.  e1 and e2 sum
   -F_drag . (v_a + v_b)/2 over the two kicks, with h = dt/2 (f + F_drag)/m.
------------------------------------------------------------------------- */

void FixBuoyancyDrag::finish_tally(double e1, double e2)
{
  const double half = 0.5 * update->dt;
  ediss += epending + e1 * half;
  epending = e2 * half;
}

/* ---------------------------------------------------------------------- */

void FixBuoyancyDrag::post_force(int /*vflag*/)
{
  // a blow-up of the water-line spring that stays finite: the heave (see the pair styles); the
  // drag is implicit, and the plan view has no spring
  if (mode == SIDE && !update->setupflag && neighbor->ago == 0)
    step_check.guard_motion(lmp, groupbit, domain->dimension - 1);
  eval_flow(current, "current");
  eval_flow(wind, "wind");
  for (double &v : fsum) v = 0.0;
  if (mode == SIDE)
    side_view();
  else
    plan_view(false);
}

/* ----------------------------------------------------------------------
   integrate yes (plan view): the floes' first half kick and drift, as fix nve/sphere disc
   does them (the same arithmetic), in the plane: x, y and the spin about z
------------------------------------------------------------------------- */

void FixBuoyancyDrag::initial_integrate(int /*vflag*/)
{
  double *__restrict x = atom->x ? atom->x[0] : nullptr;
  double *__restrict v = atom->v ? atom->v[0] : nullptr;
  const double *__restrict f = atom->f ? atom->f[0] : nullptr;
  double *__restrict omega = atom->omega ? atom->omega[0] : nullptr;
  const double *__restrict torque = atom->torque ? atom->torque[0] : nullptr;
  const double *__restrict radius = atom->radius;
  const double *__restrict rmass = atom->rmass;
  const int *__restrict mask = atom->mask;
  const int nlocal = atom->nlocal, bit = groupbit;
  const double dtv = update->dt, dtf = 0.5 * update->dt * force->ftm2v, dtfrotate = dtf / 0.5;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & bit)) continue;
    const double dtfm = dtf / rmass[i];
    v[3 * i] += dtfm * f[3 * i];
    v[3 * i + 1] += dtfm * f[3 * i + 1];
    x[3 * i] += dtv * v[3 * i];
    x[3 * i + 1] += dtv * v[3 * i + 1];
    const double dtirotate = dtfrotate / (radius[i] * radius[i] * rmass[i]);
    omega[3 * i + 2] += dtirotate * torque[3 * i + 2];
  }
}

/* ----------------------------------------------------------------------
   integrate yes: the drag (as post_force would add it, from the forces of the step, all
   fixes' included) and the final half kick in one pass over the floes
------------------------------------------------------------------------- */

void FixBuoyancyDrag::final_integrate()
{
  eval_flow(current, "current");
  eval_flow(wind, "wind");
  for (double &v : fsum) v = 0.0;
  plan_view(true);
}

/* ----------------------------------------------------------------------
   a run gone to inf or NaN stops here, on the step it happens, with the atom: the forces of
   the pair and bond styles and of the fixes before this one are summed in by now.  The loops
   of side_view() and plan_view() sum each atom's velocity and force (side view: and height)
   as they go, in registers; only when that sum is not finite does this scan find the atom
------------------------------------------------------------------------- */

void FixBuoyancyDrag::check_finite()
{
  Seaice::check_finite(lmp, "Fix buoyancy/drag", groupbit);
}

/* ---------------------------------------------------------------------- */

void FixBuoyancyDrag::side_view()
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal, bit = groupbit, up = vert;
  const double dt = update->dt, level = sea_level;
  const double wg = rho_w * gravity;
  const bool translational = (cd > 0.0 || clin > 0.0), rotational = (crot > 0.0);
  const double quad = 0.5 * rho_w * cd, lin = clin, turn = crot * rho_w;
  const double icoef = Seaice::default_inertia(dim);
  double e1 = 0.0, e2 = 0.0;
  auto tally = [&](double fd, double va, double h) {
    e1 -= fd * (va + 0.5 * h);
    e2 -= fd * (va + 1.5 * h);
  };

  double sum = 0.0;    // of heights, velocities and forces: inf or NaN if any is
  double fb_sum = 0.0, fd_sum[3] = {0.0, 0.0, 0.0};
  // one loop per dimension (D, a constant), for currents that are the same for every particle
  // (their values in registers) and for per-atom currents: flow(i, u) gives particle i's
  auto loop = [&](auto dc, auto flow) {
    constexpr int D = decltype(dc)::value;
    const double vref_area = (D == 2) ? 2.0 : MY_PI;
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & bit)) continue;
      double *vi = v[i], *fi = f[i];
      sum += x[i][up] + vi[0] + vi[1] + vi[2] + fi[0] + fi[1] + fi[2];
      const double r = radius[i];
      const double depth = r - (x[i][up] - level);
      if (depth <= 0.0) continue;    // dry: neither buoyancy nor water drag

      // submerged_volume(D, r, depth), and of the whole particle
      const double vfull = (D == 2) ? MY_PI * r * r : 4.0 / 3.0 * MY_PI * r * r * r;
      const double vsub = (depth >= 2.0 * r) ? vfull : submerged_volume(D, r, depth);
      const double fb = wg * vsub;
      fi[up] += fb;
      fb_sum += fb;

      const double frac = vsub / vfull;
      const double m = rmass[i];
      if (translational) {
        // submerged projected area: the fraction of the full cross-section 2r (2d) or pi r^2 (3d)
        const double area = frac * vref_area * r * (D == 2 ? 1.0 : r);
        double u[3], vrel[3], speed2 = 0.0;
        flow(i, u);
        for (int k = 0; k < D; k++) {
          vrel[k] = vi[k] - u[k];
          speed2 += vrel[k] * vrel[k];
        }
        const double c = quad * area * sqrt(speed2) + lin * area;
        const double a = dt / m, g = 1.0 / (1.0 + a * c);
        for (int k = 0; k < D; k++) {
          const double fd = implicit_drag(a, g, vi[k], fi[k], c * u[k], c);
          tally(fd, vi[k], 0.5 * a * (fi[k] + fd));
          fi[k] += fd;
          fd_sum[k] += fd;
        }
      }
      if (rotational) {
        const double inertia = icoef * m * r * r;
        const double r4 = r * r * r * r * (D == 2 ? 1.0 : r);
        const int k0 = (D == 2) ? 2 : 0;
        double *wi = omega[i], *ti = torque[i];
        double w2 = 0.0;
        for (int k = k0; k < 3; k++) w2 += wi[k] * wi[k];
        const double c = turn * frac * r4 * sqrt(w2);
        const double a = dt / inertia, g = 1.0 / (1.0 + a * c);
        for (int k = k0; k < 3; k++) {
          const double td = implicit_drag(a, g, wi[k], ti[k], 0.0, c);
          tally(td, wi[k], 0.5 * a * (ti[k] + td));
          ti[k] += td;
        }
      }
    }
  };
  bool uniform = true;
  for (int k = 0; k < dim; k++)
    if (current.style[k] == ATOM) uniform = false;
  const double u0 = current.value[0], u1 = current.value[1], u2 = current.value[2];
  auto same = [=](int, double *u) {
    u[0] = u0;
    u[1] = u1;
    u[2] = u2;
  };
  auto each = [&](int i, double *u) {
    for (int k = 0; k < 3; k++) u[k] = flow_at(current, k, i);
  };
  if (dim == 2) {
    if (uniform)
      loop(std::integral_constant<int, 2>(), same);
    else
      loop(std::integral_constant<int, 2>(), each);
  } else {
    if (uniform)
      loop(std::integral_constant<int, 3>(), same);
    else
      loop(std::integral_constant<int, 3>(), each);
  }
  fsum[0] += fb_sum;
  for (int k = 0; k < dim; k++) fsum[1 + k] += fd_sum[k];
  if (!std::isfinite(sum)) check_finite();
  finish_tally(e1, e2);
}

/* ---------------------------------------------------------------------- */

void FixBuoyancyDrag::plan_view(bool kick)
{
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  double *thickness = atom->dvector[thickness_index];
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int bit = groupbit;
  const double dt = update->dt, df = draft_fraction;
  double e1 = 0.0, e2 = 0.0, fx = 0.0, fy = 0.0;

  // the drag coefficients per unit radius (form: side area 2 pi r h) and area (skin: pi r^2),
  // with the densities, and of the turning floe (skin r/5, form h, times pi r^4 |omega|)
  const double form_o = 2.0 * MY_PI * rho_w * co_form, skin_o = MY_PI * rho_w * co_skin;
  const double form_a = 2.0 * MY_PI * rho_a * ca_form, skin_a = MY_PI * rho_a * ca_skin;
  const double turn_skin = (rho_w * co_skin + rho_a * ca_skin) / 5.0;
  const double turn_o = rho_w * co_form, turn_a = rho_a * ca_form;

  // kick (integrate yes): then the final half kick of fix nve/sphere disc, with the drag
  const double dtf = 0.5 * dt * force->ftm2v, dtfrotate = dtf / 0.5;

  double sum = 0.0;    // of velocities and forces: inf or NaN if any is
  // one loop for flows that are the same for every floe (their values in registers) and for
  // per-atom flows: flow(i, uo, ua) gives floe i's current and wind; KICK: with the final
  // half kick
  auto loop = [&](auto flow, auto kick_tag) {
    constexpr bool KICK = decltype(kick_tag)::value;
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & bit)) continue;
      double *vi = v[i], *fi = f[i];
      sum += vi[0] + vi[1] + fi[0] + fi[1];
      const double r = radius[i], r2 = r * r;
      const double m = rmass[i];
      const double draft = df * thickness[i];
      const double freeboard = thickness[i] - draft;
      double uo[2], ua[2];
      flow(i, uo, ua);

      // quadratic form (side) and skin (bottom) drag of ocean and atmosphere, no 1/2 factor
      const double ko = r * (form_o * draft + skin_o * r);
      const double ka = r * (form_a * freeboard + skin_a * r);
      const double dvo0 = uo[0] - vi[0], dva0 = ua[0] - vi[0];
      const double dvo1 = uo[1] - vi[1], dva1 = ua[1] - vi[1];
      const double so = 0.0 + dvo0 * dvo0 + dvo1 * dvo1, sa = 0.0 + dva0 * dva0 + dva1 * dva1;
      const double co = ko * sqrt(so), ca = ka * sqrt(sa), c = co + ca;
      // rotational drag of a floe turning in still water and air
      const double w = omega[i][2];
      const double cr =
          MY_PI * r2 * r2 * fabs(w) * (turn_skin * r + turn_o * draft + turn_a * freeboard);

      // backward Euler of both drags (implicit_drag), their denominators (translation,
      // rotation with I = m r^2 / 2) from one division
      const double a = dt / m, ar = (cr > 0.0) ? 2.0 * a / r2 : 0.0;
      const double dtr = 1.0 + a * c, drr = 1.0 + ar * cr, both = 1.0 / (dtr * drr);
      const double gt = drr * both, gr = dtr * both;
      const double f0 = fi[0], f1 = fi[1];
      const double fd0 = implicit_drag(a, gt, vi[0], f0, co * uo[0] + ca * ua[0], c);
      const double fd1 = implicit_drag(a, gt, vi[1], f1, co * uo[1] + ca * ua[1], c);
      const double h0 = 0.5 * a * (f0 + fd0), h1 = 0.5 * a * (f1 + fd1);
      e1 -= fd0 * (vi[0] + 0.5 * h0);
      e2 -= fd0 * (vi[0] + 1.5 * h0);
      e1 -= fd1 * (vi[1] + 0.5 * h1);
      e2 -= fd1 * (vi[1] + 1.5 * h1);
      fi[0] = f0 + fd0;
      fi[1] = f1 + fd1;
      fx += fd0;
      fy += fd1;
      if (cr > 0.0) {
        const double tq = torque[i][2];
        const double td = implicit_drag(ar, gr, w, tq, 0.0, cr);
        const double h = 0.5 * ar * (tq + td);
        e1 -= td * (w + 0.5 * h);
        e2 -= td * (w + 1.5 * h);
        torque[i][2] = tq + td;
      }
      if (KICK) {
        const double dtfm = dtf / m;
        vi[0] += dtfm * fi[0];
        vi[1] += dtfm * fi[1];
        const double dtirotate = dtfrotate / (r * r * m);
        omega[i][2] += dtirotate * torque[i][2];
      }
    }
  };
  // the loop for each flow, with or without the kick
  auto run = [&](auto flow) {
    if (kick)
      loop(flow, std::true_type());
    else
      loop(flow, std::false_type());
  };
  bool uniform = true;
  for (int k = 0; k < 2; k++)
    if (current.style[k] == ATOM || wind.style[k] == ATOM) uniform = false;
  if (uniform) {
    const double uo0 = current.value[0], uo1 = current.value[1];
    const double ua0 = wind.value[0], ua1 = wind.value[1];
    run([=](int, double *uo, double *ua) {
      uo[0] = uo0;
      uo[1] = uo1;
      ua[0] = ua0;
      ua[1] = ua1;
    });
  } else {
    run([&](int i, double *uo, double *ua) {
      for (int k = 0; k < 2; k++) {
        uo[k] = flow_at(current, k, i);
        ua[k] = flow_at(wind, k, i);
      }
    });
  }
  fsum[1] = fx;
  fsum[2] = fy;
  if (!std::isfinite(sum)) check_finite();
  finish_tally(e1, e2);
}

/* ----------------------------------------------------------------------
   cumulative energy taken out of the particles by drag (J, or J/m in a 2d side view)
------------------------------------------------------------------------- */

double FixBuoyancyDrag::compute_scalar()
{
  double all;
  MPI_Allreduce(&ediss, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   1 = total buoyancy force (vertical), 2-4 = total drag force (x,y,z),
   5 = hydrostatic potential energy of buoyancy, rho_w g sum U(d)
------------------------------------------------------------------------- */

double FixBuoyancyDrag::compute_vector(int n)
{
  if (vec_step != update->ntimestep) {
    double local[5] = {fsum[0], fsum[1], fsum[2], fsum[3], 0.0};
    if (mode == SIDE) {
      double **x = atom->x;
      int *mask = atom->mask;
      for (int i = 0; i < atom->nlocal; i++)
        if (mask[i] & groupbit) {
          const double r = atom->radius[i];
          local[4] += submerged_potential(dim, r, r - (x[i][vert] - sea_level));
        }
      local[4] *= rho_w * gravity;
    }
    MPI_Allreduce(local, vec_all, 5, MPI_DOUBLE, MPI_SUM, world);
    vec_step = update->ntimestep;
  }
  return vec_all[n];
}

/* ---------------------------------------------------------------------- */

void FixBuoyancyDrag::write_restart(FILE *fp)
{
  double all = compute_scalar();
  if (comm->me == 0) {
    int size = sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(&all, sizeof(double), 1, fp);
  }
}

void FixBuoyancyDrag::restart(char *buf)
{
  double all;
  memcpy(&all, buf, sizeof(double));
  ediss = (comm->me == 0) ? all : 0.0;
}

/* ----------------------------------------------------------------------
   the water-line spring of a floating particle: d(buoyancy)/d(depth) = rho_w g times the
   chord 2 sqrt(r^2 - u^2) of the water line across a disk (per unit length), or the area
   pi (r^2 - u^2) across a sphere, u the height of the centre above it; omega^2 = k / m
------------------------------------------------------------------------- */

Seaice::StepLimit FixBuoyancyDrag::stable_step(int gbit, double /*icoef*/)
{
  Seaice::StepLimit limit;
  if (mode != SIDE) return limit;
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || !(atom->mask[i] & gbit)) continue;
    const double r = atom->radius[i], u = x[i][vert] - sea_level;
    if (std::fabs(u) >= r || !(atom->rmass[i] > 0.0)) continue;
    limit.consider(spring(r, u) / atom->rmass[i], atom->tag[i], 0);
  }
  return limit;
}

double FixBuoyancyDrag::spring(double r, double u) const
{
  const double w2 = r * r - u * u;
  return rho_w * gravity * ((dim == 2) ? 2.0 * sqrt(w2) : MY_PI * w2);
}

/* ---------------------------------------------------------------------- */

double FixBuoyancyDrag::memory_usage()
{
  double bytes = 0.0;
  for (int k = 0; k < 3; k++) {
    if (current.peratom[k]) bytes += nmax * sizeof(double);
    if (wind.peratom[k]) bytes += nmax * sizeof(double);
  }
  if (current.grid) bytes += current.grid->memory_usage();
  if (wind.grid) bytes += wind.grid->memory_usage();
  return bytes;
}
