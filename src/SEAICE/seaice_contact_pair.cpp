/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "seaice_contact_pair.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "output.h"
#include "pair.h"
#include "seaice_cite.h"
#include "seaice_compat.h"
#include "update.h"

#include <algorithm>
#include <limits>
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
  if (lmp->atom->find_custom(names[0].c_str(), flag, cols) < 0) {
    const int ifix = lmp->modify->find_fix(id);
    if (ifix >= 0)
      lmp->error->all(FLERR, std::string("Pair ") + style + " heat yes: fix ID " + id +
                                 " is reserved for the per-atom heat vectors of the pair style; "
                                 "the fix of style " +
                                 lmp->modify->fix[ifix]->style + " with that ID must be renamed");
    lmp->modify->add_fix(id + " all property/atom d_" + names[0] + " d_" + names[1] + " ghost no");
  }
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

FixNeighHistory *Seaice::make_history_fix(LAMMPS *lmp, Pair *pair, const char *style,
                                          const std::string &id, int nvalues)
{
  const std::string args = id + " all NEIGH_HISTORY " + std::to_string(nvalues);
  const int ifix = lmp->modify->find_fix(id);
  if (ifix >= 0)
    lmp->error->all(FLERR, std::string("Pair ") + style + ": fix ID " + id +
                               " is reserved for the contact history of the pair style; the fix "
                               "of style " +
                               lmp->modify->fix[ifix]->style + " with that ID must be renamed");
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
  // (the setup flag first: in a run's setup next_restart may not be set yet)
  return !lmp->update->setupflag && lmp->output->next_restart == lmp->update->ntimestep;
}

// their number first: a file whose style kept another number of counters (another version of
// the package) stops with a message instead of being misread
void Seaice::write_counters(FILE *fp, const double *pvector, Counters which)
{
  const double n = which.size();
  fwrite(&n, sizeof(double), 1, fp);
  for (int k : which) fwrite(&pvector[k], sizeof(double), 1, fp);
}

void Seaice::read_counters(LAMMPS *lmp, FILE *fp, double *pvector, Counters which,
                           const char *style)
{
  std::vector<double> v(which.size() + 1, 0.0);
  if (lmp->comm->me == 0) {
    utils::sfread(FLERR, &v[0], sizeof(double), 1, fp, nullptr, lmp->error);
    if (v[0] == (double)which.size())
      utils::sfread(FLERR, &v[1], sizeof(double), which.size(), fp, nullptr, lmp->error);
  }
  MPI_Bcast(&v[0], 1, MPI_DOUBLE, 0, lmp->world);
  if (v[0] != (double)which.size())
    lmp->error->all(FLERR,
                    "Pair {}: the restart file does not hold this version's {} cumulative "
                    "counters (written by another version of the SEAICE package): write it "
                    "again with this one, or start from a data file",
                    style, which.size());
  // rank 0 holds the sums, the other ranks start from 0
  for (size_t k = 0; k < which.size(); k++) pvector[which[k]] = v[k + 1];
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

/* ---------------------------------------------------------------------- */

PairSeaiceContact::PairSeaiceContact(LAMMPS *lmp, const char *style_, const char *history_id_,
                                     int nhistory_, int nsingle, int nextra_, const char *heat_fix,
                                     const char *heat0, const char *heat1)
    : Pair(lmp), style(style_), history_id(history_id_), nhistory(nhistory_), heat(0),
      youngs(nullptr), poisson(nullptr), friction(nullptr), zeta_n(nullptr), zeta_t(nullptr),
      ntp1(0), maxrad(nullptr), dt(0.0), fix_history(nullptr), heat_tally(heat_fix, heat0, heat1),
      step_check((std::string("Pair ") + style_).c_str(), "contact"), warned_overlap(false)
{
  Seaice::cite(lmp);
  single_enable = 1;
  no_virial_fdotr_compute = 1;
  finitecutflag = 1;
  restartinfo = 1;
  writedata = 1;
  beyond_contact = 0;
  nondefault_history_transfer = 0;    // the partner's copy of the history is its negative
  comm_reverse = 2;                   // the heat tally
  single_extra = nsingle;
  svector = new double[single_extra];
  nextra = nextra_;
  pvector = new double[nextra];
  for (int k = 0; k < nextra; k++) pvector[k] = 0.0;
  Seaice::reserve_history_fix(lmp, history_id);
}

PairSeaiceContact::~PairSeaiceContact()
{
  if (copymode) return;
  delete[] svector;
  delete[] pvector;
  Seaice::delete_history_fix(lmp, fix_history, history_id);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    for (double ***a : coeff_arrays) memory->destroy(*a);
    delete[] maxrad;
  }
}

void PairSeaiceContact::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  for (int i = 1; i < n; i++)
    for (int j = i; j < n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n, n, "pair:cutsq");
  for (double ***a : coeff_arrays) memory->create(*a, n, n, "pair:coeff");
  ntp1 = n;
  laws.assign(n * n, TypeLaw());
  maxrad = new double[n];
  for (int i = 0; i < n; i++) maxrad[i] = 0.0;
}

Seaice::Coeffs PairSeaiceContact::coeff_values() const
{
  Seaice::Coeffs values;
  for (double ***a : coeff_arrays) values.push_back(*a);
  return values;
}

void PairSeaiceContact::set_coeffs(char **arg, double e, double nu, double mu, double zn, double zt,
                                   std::initializer_list<std::pair<double **, double>> extra)
{
  const std::string name = std::string("Pair ") + style + ": ";
  if (e <= 0.0) error->all(FLERR, name + "Young's modulus E = " + arg[2] + " must be > 0 (Pa)");
  if (nu <= -1.0 || nu >= 0.5)
    error->all(FLERR, name + "Poisson's ratio nu = " + arg[3] + " must lie in (-1, 0.5)");
  if (mu < 0.0) error->all(FLERR, name + "friction coefficient mu = " + arg[4] + " must be >= 0");
  if (zn < 0.0 || zt < 0.0)
    error->all(FLERR, name + "damping ratios zeta_n, zeta_t must be >= 0 (fractions of "
                             "critical damping)");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      youngs[i][j] = e;
      poisson[i][j] = nu;
      friction[i][j] = mu;
      zeta_n[i][j] = zn;
      zeta_t[i][j] = zt;
      for (auto &x : extra) x.first[i][j] = x.second;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0)
    error->all(FLERR, std::string("Incorrect args for pair coefficients of pair_style ") + style);
}

void PairSeaiceContact::mix(int i, int j)
{
  if (setflag[i][j] == 0) {    // Pair::init() checked that all i,i are set
    auto harmonic = [](double a, double b) { return 2.0 * a * b / (a + b); };
    for (double ***a : coeff_arrays) (*a)[i][j] = std::min((*a)[i][i], (*a)[j][j]);
    youngs[i][j] = harmonic(youngs[i][i], youngs[j][j]);
    poisson[i][j] = harmonic(poisson[i][i], poisson[j][j]);
    zeta_n[i][j] = 0.5 * (zeta_n[i][i] + zeta_n[j][j]);
    zeta_t[i][j] = 0.5 * (zeta_t[i][i] + zeta_t[j][j]);
  }
  for (double ***a : coeff_arrays) (*a)[j][i] = (*a)[i][j];
}

void PairSeaiceContact::init_style()
{
  const std::string name = std::string("Pair ") + style;
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, name + " requires an atom style with radius, rmass, omega and torque "
                             "(e.g. atom_style sphere)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, name + " requires ghost atoms to store velocities: use "
                             "'comm_modify vel yes'");
  SeaiceCompat::request_size_list(neighbor, this, instance_me, true);
  dt = update->dt;
  if (!fix_history) fix_history = Seaice::make_history_fix(lmp, this, style, history_id, nhistory);
  if (heat) heat_tally.attach(lmp, style);
  Seaice::max_radius_per_type(lmp, maxrad);           // the cutoff
  Seaice::gather_counters(lmp, pvector, counters);    // write_restart initializes first
}

void PairSeaiceContact::end_of_compute()
{
  if (update->setupflag) {
    // the timestep against the stiffest contact, touching now or to be made; start overlaps
    // (the touching pairs first: at a tie they are named)
    Seaice::StepLimit limit, overlap;
    const double icoef = Seaice::default_inertia(domain->dimension);
    scan([&](const Touch &t) {
      const tagint *tag = atom->tag;
      limit.consider(Seaice::contact_omega2(t.kn, t.kt, t.mi, t.mj, icoef), tag[t.i], tag[t.j]);
      overlap.consider(t.overlap, tag[t.i], tag[t.j]);
    });
    const Seaice::StepLimit made = stiffest_new_contact();
    limit.consider(made.omega2, made.id[0], made.id[1]);
    step_check.setup(lmp, limit);
    const Seaice::StepLimit o = Seaice::reduce_max(lmp, overlap);
    if (o.omega2 > 1.0 && !warned_overlap) {
      warned_overlap = true;
      if (comm->me == 0)
        error->warning(FLERR,
                       std::string("Pair ") + style + ": atoms " + std::to_string(o.id[0]) + " " +
                           std::to_string(o.id[1]) + " overlap by " + Seaice::gnum(o.omega2) +
                           " times the smaller radius at the start of the run: " + overlap_note);
    }
  } else if (neighbor->ago == 0)
    // a blow-up that stays finite: atoms move further in a step (and the lists are built
    // again on every step) until they are lost
    step_check.guard_motion(lmp, 1);
  // the cumulative counters onto rank 0 before a restart file is written (rank 0 writes it)
  if (Seaice::restart_step(lmp)) Seaice::gather_counters(lmp, pvector, counters);
}

/* ----------------------------------------------------------------------
   the stiffest contact that the types, sizes and masses present can make (at setup; every
   rank the same): each type's stand-ins (Stand) paired with every other's and with
   themselves where the type has more atoms.  Checks the atoms' radius and mass on the way.
------------------------------------------------------------------------- */

Seaice::StepLimit PairSeaiceContact::stiffest_new_contact()
{
  const int ntypes = atom->ntypes, nlocal = atom->nlocal;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *type = atom->type, *mask = atom->mask;
  const tagint *tag = atom->tag;
  const double inf = std::numeric_limits<double>::infinity();
  int prescribed = 0;    // the groups whose motion is prescribed
  for (int n = 0; n < modify->nfix; n++)
    if (utils::strmatch(modify->fix[n]->style, "^move") ||
        utils::strmatch(modify->fix[n]->style, "^freeze"))
      prescribed |= modify->fix[n]->groupbit;
  std::vector<int> mine(ntypes + 1, 0);    // the types of this style
  for (int t = 1; t <= ntypes; t++)
    for (int u = 1; u <= ntypes; u++) mine[t] = mine[t] || setflag[t][u];

  // this rank's stand-ins: [type][lightest, largest, largest per mass]
  const Stand none = {inf, 0.0, 0.0, 0, 0};
  std::vector<Stand> local(3 * (ntypes + 1), none);
  std::vector<double> count(ntypes + 1, 0.0);
  tagint bad = 0;
  for (int i = 0; i < nlocal; i++) {
    const int t = type[i];
    if (!mine[t]) continue;
    if (!(radius[i] > 0.0) || !(rmass[i] > 0.0)) {
      if (bad == 0 || tag[i] < bad) bad = tag[i];
      continue;
    }
    count[t] += 1.0;
    const Stand s = {(mask[i] & prescribed) ? inf : rmass[i], radius[i], size_of(i), tag[i], t};
    Stand *best = &local[3 * t];
    auto before = [](double a, double b, tagint ta, tagint tb) {
      return a < b || (a == b && ta < tb);
    };
    if (best[0].tag == 0 || before(s.m, best[0].m, s.tag, best[0].tag)) best[0] = s;
    if (best[1].tag == 0 || before(-s.size, -best[1].size, s.tag, best[1].tag)) best[1] = s;
    if (best[2].tag == 0 || before(-s.size / s.m, -best[2].size / best[2].m, s.tag, best[2].tag))
      best[2] = s;
  }
  // a particle of radius or mass 0: the first of them named (its values, from its rank)
  tagint first = bad ? bad : MAXTAGINT;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (first != MAXTAGINT) {
    double rm[2] = {0.0, 0.0};
    for (int i = 0; i < nlocal; i++)
      if (tag[i] == first) rm[0] = radius[i], rm[1] = rmass[i];
    MPI_Allreduce(MPI_IN_PLACE, rm, 2, MPI_DOUBLE, MPI_SUM, world);
    error->all(FLERR, std::string("Pair ") + style + ": atom " + std::to_string(first) +
                          " has radius " + Seaice::gnum(rm[0]) + " and mass " +
                          Seaice::gnum(rm[1]) +
                          ": a contact needs particles of radius > 0 and mass > 0");
  }
  MPI_Allreduce(MPI_IN_PLACE, count.data(), ntypes + 1, MPI_DOUBLE, MPI_SUM, world);
  // every rank's, as 5 values each
  const int nvals = 5 * 3 * (ntypes + 1);
  std::vector<double> flat(nvals), all((size_t)nvals * comm->nprocs);
  for (size_t k = 0; k < local.size(); k++) {
    const Stand &s = local[k];
    const double v[5] = {s.m, s.r, s.size, (double)s.tag, (double)s.type};
    for (int c = 0; c < 5; c++) flat[5 * k + c] = v[c];
  }
  MPI_Allgather(flat.data(), nvals, MPI_DOUBLE, all.data(), nvals, MPI_DOUBLE, world);
  std::vector<Stand> stands;
  for (size_t k = 0; k < all.size(); k += 5)
    if (all[k + 3] > 0.0)
      stands.push_back({all[k], all[k + 1], all[k + 2], (tagint)all[k + 3], (int)all[k + 4]});

  // all pairs of them (the same atoms on every rank); rank 0 alone reports the largest
  Seaice::StepLimit limit;
  const double icoef = Seaice::default_inertia(domain->dimension);
  for (size_t a = 0; a < stands.size(); a++)
    for (size_t b = a; b < stands.size(); b++) {
      const Stand &sa = stands[a], &sb = stands[b];
      if (sa.tag == sb.tag && (a != b || count[sa.type] < 2.0)) continue;
      double kn, kt;
      if (!new_contact(sa, sb, kn, kt)) return Seaice::StepLimit();
      limit.consider(Seaice::contact_omega2(kn, kt, sa.m, sb.m, icoef), sa.tag, sb.tag);
    }
  return comm->me == 0 ? limit : Seaice::StepLimit();
}

void PairSeaiceContact::count_contacts(double *count)
{
  const int nlocal = atom->nlocal, newton = force->newton_pair;
  scan([&](const Touch &t) {
    if (!(t.kn > 0.0) && !(t.kt > 0.0)) return;
    count[t.i] += 1.0;
    if (newton || t.j < nlocal) count[t.j] += 1.0;
  });
}

Seaice::StepLimit PairSeaiceContact::stable_step(int groupbit, double icoef, const double *share)
{
  Seaice::StepLimit limit;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  scan([&](const Touch &t) {
    if (!(mask[t.i] & groupbit) && !(mask[t.j] & groupbit)) return;
    limit.consider(Seaice::contact_omega2(t.kn, t.kt, t.mi / share[t.i], t.mj / share[t.j], icoef),
                   tag[t.i], tag[t.j]);
  });
  return limit;
}

int PairSeaiceContact::pack_reverse_comm(int n, int first, double *buf)
{
  return heat_tally.pack_reverse(n, first, buf);
}

void PairSeaiceContact::unpack_reverse_comm(int n, int *list_, double *buf)
{
  heat_tally.unpack_reverse(n, list_, buf);
}

void PairSeaiceContact::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  Seaice::write_coeffs(lmp, fp, setflag, coeff_values());
  Seaice::write_counters(fp, pvector, counters);    // rank 0 holds the sums
}

void PairSeaiceContact::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  Seaice::read_coeffs(lmp, fp, setflag, coeff_values());
  Seaice::read_counters(lmp, fp, pvector, counters, style);
}

void PairSeaiceContact::write_data(FILE *fp)
{
  Seaice::write_data_coeffs(lmp, fp, coeff_values(), false);
}

void PairSeaiceContact::write_data_all(FILE *fp)
{
  Seaice::write_data_coeffs(lmp, fp, coeff_values(), true);
}

double PairSeaiceContact::memory_usage()
{
  return Pair::memory_usage() + heat_tally.memory_usage();
}
