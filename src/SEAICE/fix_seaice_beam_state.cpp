/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "fix_seaice_beam_state.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair.h"
#include "seaice_compat.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixSeaiceBeamState::FixSeaiceBeamState(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), quat(nullptr), rot(nullptr), cs(nullptr), ref(nullptr), nbond(nullptr),
      nbroken(0), edamp(0.0), ebreak(0.0), window(0), maxbond(0), nmax_atom(0), nmax_rot(0),
      forward_counts(false), last_update(-1), local(nullptr), nmax_local(0)
{
  if (narg != 3) error->all(FLERR, "Illegal fix SEAICE_BEAM_STATE command (internal fix)");
  if (!atom->molecular)
    error->all(FLERR, "Bond style seaice_beam requires an atom style with bonds");
  maxbond = atom->bond_per_atom;
  restart_global = 1;
  restart_peratom = 1;
  scalar_flag = 1;
  extscalar = 0;
  global_freq = 1;
  local_flag = 1;
  size_local_cols = 6;
  local_freq = 1;
  comm_forward = 4;
  comm_reverse = 1;
  peratom_flag = 1;
  size_peratom_cols = 0;
  peratom_freq = 1;
  create_attribute = 1;
  force_reneighbor = 1;
  next_reneighbor = -1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  size_local_rows = 0;
}

FixSeaiceBeamState::~FixSeaiceBeamState()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(quat);
  memory->destroy(rot);
  memory->destroy(cs);
  memory->destroy(ref);
  memory->destroy(nbond);
  memory->destroy(local);
}

FixSeaiceBeamState *FixSeaiceBeamState::find(Modify *modify)
{
  const int ifix = modify->find_fix(ID);
  if (ifix < 0 || strcmp(modify->fix[ifix]->style, ID) != 0) return nullptr;
  return static_cast<FixSeaiceBeamState *>(modify->fix[ifix]);
}

int FixSeaiceBeamState::setmask()
{
  return POST_INTEGRATE;
}

void FixSeaiceBeamState::init()
{
  // the local array holds one window of store/local N steps: dump local must write it every
  // N steps (LAMMPS rejects a dump local whose N is not a multiple of local_freq)
  local_freq = (window > 0) ? window : 1;
  fit_bond_slots();
}

// more bond slots per atom since the fix was made (read_data counts them after its Bond
// Coeffs, or a read_data add): the references move to the new stride
void FixSeaiceBeamState::fit_bond_slots()
{
  if (atom->bond_per_atom > maxbond) {
    const int n = atom->bond_per_atom;
    double **old = ref;
    ref = nullptr;
    memory->create(ref, nmax_atom, n * NREF, "seaice_beam:ref");
    for (int i = 0; i < nmax_atom; i++)
      for (int k = 0; k < n * NREF; k++) ref[i][k] = (k < maxbond * NREF) ? old[i][k] : 0.0;
    memory->destroy(old);
    maxbond = n;
  }
}

/* ----------------------------------------------------------------------
   q <- dq(omega dt) q for local atoms; ghosts by forward comm; rotation matrices
------------------------------------------------------------------------- */

// c = cos(angle/2) and s = sin(angle/2)/angle from angle^2; for the small angles of a time
// step from their series (to round-off: the first omitted terms are below 3e-17 for angle < 0.2)
static inline void half_turn(double angle2, double &c, double &s)
{
  if (angle2 < 0.04) {
    const double h2 = 0.25 * angle2;
    c = 1.0 + h2 * (-1.0 / 2 + h2 * (1.0 / 24 + h2 * (-1.0 / 720 + h2 * (1.0 / 40320))));
    s = 0.5 * (1.0 + h2 * (-1.0 / 6 + h2 * (1.0 / 120 + h2 * (-1.0 / 5040 + h2 * (1.0 / 362880)))));
  } else {
    const double angle = sqrt(angle2);
    c = cos(0.5 * angle);
    s = sin(0.5 * angle) / angle;
  }
}

void FixSeaiceBeamState::update_orientations()
{
  const int nlocal = atom->nlocal;
  const bool dim2 = (domain->dimension == 2);
  if (!update->setupflag && last_update != update->ntimestep) {
    last_update = update->ntimestep;
    double **omega = atom->omega;
    const double dt = update->dt;
    for (int i = 0; i < nlocal; i++) {
      if (dim2) {
        // 2d: a turn about z only (omega_x, omega_y would tilt the disk out of its plane):
        // the step below with wx = wy = 0
        const double wz = omega[i][2] * dt, angle2 = wz * wz;
        if (angle2 == 0.0) continue;
        double c, s;
        half_turn(angle2, c, s);
        const double dz = s * wz;
        double *q = quat[i];
        const double nq[4] = {c * q[0] - dz * q[3], c * q[1] - dz * q[2], c * q[2] + dz * q[1],
                              c * q[3] + dz * q[0]};
        const double n2 = nq[0] * nq[0] + nq[1] * nq[1] + nq[2] * nq[2] + nq[3] * nq[3];
        const double norm = (std::fabs(n2 - 1.0) < 1e-8) ? 1.5 - 0.5 * n2 : 1.0 / sqrt(n2);
        for (int k = 0; k < 4; k++) q[k] = nq[k] * norm;
        continue;
      }
      const double wx = omega[i][0] * dt, wy = omega[i][1] * dt;
      const double wz = omega[i][2] * dt;
      const double angle2 = wx * wx + wy * wy + wz * wz;
      if (angle2 == 0.0) continue;
      double c, s;
      half_turn(angle2, c, s);
      const double dq[4] = {c, s * wx, s * wy, s * wz};
      double *q = quat[i];
      const double nq[4] = {dq[0] * q[0] - dq[1] * q[1] - dq[2] * q[2] - dq[3] * q[3],
                            dq[0] * q[1] + dq[1] * q[0] + dq[2] * q[3] - dq[3] * q[2],
                            dq[0] * q[2] - dq[1] * q[3] + dq[2] * q[0] + dq[3] * q[1],
                            dq[0] * q[3] + dq[1] * q[2] - dq[2] * q[1] + dq[3] * q[0]};
      // back to unit length: 1/sqrt(n2), near 1 (both factors are unit quaternions to
      // round-off) from its expansion, whose first omitted term is below 4e-17
      const double n2 = nq[0] * nq[0] + nq[1] * nq[1] + nq[2] * nq[2] + nq[3] * nq[3];
      const double norm = (std::fabs(n2 - 1.0) < 1e-8) ? 1.5 - 0.5 * n2 : 1.0 / sqrt(n2);
      for (int k = 0; k < 4; k++) q[k] = nq[k] * norm;
    }
  }
  SeaiceCompat::forward_comm(comm, this);

  const int nall = nlocal + atom->nghost;
  if (nall > nmax_rot) {
    nmax_rot = atom->nmax;
    memory->destroy(rot);
    memory->destroy(cs);
    if (dim2)
      memory->create(cs, nmax_rot, 2, "seaice_beam:cs");
    else
      memory->create(rot, nmax_rot, 9, "seaice_beam:rot");
  }
  if (dim2) {
    // the first column of the rotation matrix below (x = y = 0 for a turn about z)
    for (int i = 0; i < nall; i++) {
      const double w = quat[i][0], x = quat[i][1], y = quat[i][2], z = quat[i][3];
      cs[i][0] = 1 - 2 * (y * y + z * z);
      cs[i][1] = 2 * (x * y + w * z);
    }
    return;
  }
  for (int i = 0; i < nall; i++) {
    const double w = quat[i][0], x = quat[i][1], y = quat[i][2], z = quat[i][3];
    double *r = rot[i];
    r[0] = 1 - 2 * (y * y + z * z);
    r[1] = 2 * (x * y - w * z);
    r[2] = 2 * (x * z + w * y);
    r[3] = 2 * (x * y + w * z);
    r[4] = 1 - 2 * (x * x + z * z);
    r[5] = 2 * (y * z - w * x);
    r[6] = 2 * (x * z - w * y);
    r[7] = 2 * (y * z + w * x);
    r[8] = 1 - 2 * (x * x + y * y);
  }
}

/* ---------------------------------------------------------------------- */

double *FixSeaiceBeamState::reference(int i, tagint jtag)
{
  for (int m = 0; m < atom->num_bond[i]; m++)
    if (atom->bond_atom[i][m] == jtag) return &ref[i][NREF * m];
  return nullptr;
}

void FixSeaiceBeamState::remove_bond(int i, int m)
{
  const int last = atom->num_bond[i] - 1;
  if (m != last) {
    atom->bond_atom[i][m] = atom->bond_atom[i][last];
    atom->bond_type[i][m] = atom->bond_type[i][last];
    memcpy(&ref[i][NREF * m], &ref[i][NREF * last], NREF * sizeof(double));
  }
  for (int k = 0; k < NREF; k++) ref[i][NREF * last + k] = 0.0;
  atom->num_bond[i]--;
}

/* ----------------------------------------------------------------------
   the bonds that broke on this rank (owner and partner of each, as in the bond list; every
   rank calls it): out of the atoms' bond arrays and, on every rank, out of the special lists,
   counted once, handed over to the pair style and recorded.  ledger: their elastic energy
   less that of the contacts they become goes into ebreak
------------------------------------------------------------------------- */

void FixSeaiceBeamState::break_bonds(const std::vector<std::pair<int, int>> &bonds, bool ledger)
{
  double **x = atom->x;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  std::vector<tagint> broken;
  std::vector<double> where;
  std::vector<int> ends;    // ledger: the local (then the other) end of each broken bond
  for (const auto &bond : bonds) {
    const int owner = bond.first, partner = bond.second;
    const bool swap = tag[owner] > tag[partner];
    const int a = swap ? partner : owner, b = swap ? owner : partner;
    if (ledger) {
      ends.push_back(a < nlocal ? a : b);
      ends.push_back(a < nlocal ? b : a);
    }
    broken.push_back(tag[a]);
    broken.push_back(tag[b]);
    for (int k = 0; k < 3; k++) where.push_back(0.5 * (x[a][k] + x[b][k]));
    for (int m = 0; m < atom->num_bond[owner]; m++)
      if (atom->bond_atom[owner][m] == tag[partner]) {
        remove_bond(owner, m);
        break;
      }
  }

  // broken bonds: every rank learns them now, drops them from the special lists of its atoms
  // and counts them once
  int nlocal_broken = broken.size() / 2, nall_broken = 0;
  MPI_Allreduce(&nlocal_broken, &nall_broken, 1, MPI_INT, MPI_SUM, world);
  if (nall_broken == 0) return;
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  const int mine = broken.size();
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<tagint> all(2 * nall_broken);
  MPI_Allgatherv(broken.data(), mine, MPI_LMP_TAGINT, all.data(), counts.data(), displs.data(),
                 MPI_LMP_TAGINT, world);
  tagint **special = atom->special;
  int **nspecial = atom->nspecial;
  for (int k = 0; k < nall_broken; k++)
    for (int side = 0; side < 2; side++) {
      const int i = atom->map(all[2 * k + side]);
      const tagint other = all[2 * k + 1 - side];
      if (i < 0 || i >= nlocal) continue;
      for (int s = 0; s < nspecial[i][0]; s++)
        if (special[i][s] == other) {
          for (int t = s; t < nspecial[i][2] - 1; t++) special[i][t] = special[i][t + 1];
          nspecial[i][0]--;
          nspecial[i][1]--;
          nspecial[i][2]--;
          break;
        }
    }
  atom->nbonds -= nall_broken;
  nbroken += nall_broken;
  hand_over(all);
  record_broken(broken, where);

  // ledger: a pair that overlaps as it breaks is now a contact, whose elastic energy the pair
  // style counts from the next step; the bond's energy less that one is what the break took out
  Pair *pair = force->pair;
  if (ledger && pair && pair->single_enable)
    for (size_t k = 0; k < ends.size(); k += 2) {
      const int i = ends[k], j = ends[k + 1];
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      const int ti = atom->type[i], tj = atom->type[j];
      double fforce;
      if (rsq < pair->cutsq[ti][tj]) ebreak -= pair->single(i, j, ti, tj, rsq, 1.0, 1.0, fforce);
    }
}

/* ----------------------------------------------------------------------
   hand-over of broken pairs to the pair style, without a neighbor list rebuild where the
   lists hold bonded pairs: LAMMPS keeps them (marked as 1-2 special neighbors in the top bits
   of the neighbor index) unless both special_bonds weights of 1-2 pairs are 0, and 29Sep2021
   keeps them in size (granular) lists whatever the weights.  Their marks are cleared here in
   every list, as BPM's fix update/special/bonds does, so that they interact with the full
   weight from the next step on (pair floe_coulomb, which excludes bonded pairs by their
   special lists, sees the count of broken bonds change).  Where a list left them out, the
   lists are rebuilt on the next step.
------------------------------------------------------------------------- */

void FixSeaiceBeamState::hand_over(const std::vector<tagint> &all)
{
  bool dropped = false;
  if (neighbor->special_flag[1] == 0) {
#if SEAICE_LAMMPS_MODERN
    dropped = neighbor->nlist > 0;
#else
    // (the requests of the lists in use are kept as old_requests after Neighbor::init())
    for (int l = 0; l < neighbor->nlist; l++) {
      const int r = neighbor->lists[l]->index;
      if (r < 0 || r >= neighbor->old_nrequest || !neighbor->old_requests[r]->size) dropped = true;
    }
#endif
  }
  if (dropped) {
    next_reneighbor = update->ntimestep + 1;
    return;
  }
  // marks only where the 1-2 weights are neither both 0 (29Sep2021's granular lists then hold
  // bonded pairs unmarked) nor both 1
  if (neighbor->special_flag[1] != 2) return;

  // (tag, partner) both ways, sorted; the atoms (all images) that have a broken pair
  const int nall = atom->nlocal + atom->nghost;
  std::vector<std::pair<tagint, tagint>> pairs;
  for (size_t k = 0; 2 * k < all.size(); k++) {
    pairs.emplace_back(all[2 * k], all[2 * k + 1]);
    pairs.emplace_back(all[2 * k + 1], all[2 * k]);
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> mark(nall, 0);
  for (const auto &p : pairs)
    for (int i = atom->map(p.first); i >= 0; i = atom->sametag[i])
      if (i < nall) mark[i] = 1;

  tagint *tag = atom->tag;
  const int keep = (1 << SBBITS) - 1;    // all bits but the special ones
  for (int l = 0; l < neighbor->nlist; l++) {
    NeighList *list = neighbor->lists[l];
    if (list->copy || !list->firstneigh) continue;    // a copy: its original is done
    const int n = list->inum + (list->ghost ? list->gnum : 0);
    for (int ii = 0; ii < n; ii++) {
      const int i = list->ilist[ii];
      if (!mark[i]) continue;
      int *jlist = list->firstneigh[i];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        const int j = jlist[jj];
        if (((j >> SBBITS) & 3) == 0) continue;
        const auto key = std::make_pair(tag[i], tag[j & NEIGHMASK]);
        if (std::binary_search(pairs.begin(), pairs.end(), key)) jlist[jj] = j & keep;
      }
    }
  }
}

/* ---------------------------------------------------------------------- */

void FixSeaiceBeamState::record_broken(const std::vector<tagint> &tags,
                                       const std::vector<double> &where)
{
  if (window <= 0) return;
  for (size_t k = 0; 2 * k < tags.size(); k++) {
    records.push_back(tags[2 * k]);
    records.push_back(tags[2 * k + 1]);
    records.push_back(update->atime + (update->ntimestep - update->atimestep) * update->dt);
    for (int d = 0; d < 3; d++) records.push_back(where[3 * k + d]);
  }
  refresh_local();
}

// a new output window begins on the step after each multiple of window (after its dump)
void FixSeaiceBeamState::post_integrate()
{
  if (window > 0 && (update->ntimestep - 1) % window == 0 && !records.empty()) {
    records.clear();
    refresh_local();
  }
}

void FixSeaiceBeamState::refresh_local()
{
  const int n = records.size() / 6;
  if (n > nmax_local) {
    nmax_local = n;
    memory->destroy(local);
    memory->create(local, nmax_local, 6, "seaice_beam:local");
  }
  for (int k = 0; k < n; k++)
    for (int c = 0; c < 6; c++) local[k][c] = records[6 * k + c];
  size_local_rows = n;
  array_local = local;
}

double FixSeaiceBeamState::compute_scalar()
{
  return (double)nbroken;
}

/* ---------------------------------------------------------------------- */

void FixSeaiceBeamState::write_restart(FILE *fp)
{
  double mine[2] = {edamp, ebreak}, all[2];
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    const double v[3] = {(double)nbroken, all[0], all[1]};
    int size = sizeof(v);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(v, sizeof(double), 3, fp);
  }
}

void FixSeaiceBeamState::restart(char *buf)
{
  double v[3];
  memcpy(v, buf, sizeof(v));
  nbroken = (bigint)v[0];
  edamp = (comm->me == 0) ? v[1] : 0.0;    // the sums of all ranks, counted once
  ebreak = (comm->me == 0) ? v[2] : 0.0;
}

/* ---------------------------------------------------------------------- */

void FixSeaiceBeamState::grow_arrays(int nmax)
{
  memory->grow(nbond, nmax, "seaice_beam:nbond");
  vector_atom = nbond;
  memory->grow(quat, nmax, 4, "seaice_beam:quat");
  memory->grow(ref, nmax, (maxbond > 0 ? maxbond : 1) * NREF, "seaice_beam:ref");
  // defined values for atoms that arrive without set_arrays() (those read from a restart file)
  for (int i = nmax_atom; i < nmax; i++) set_arrays(i);
  nmax_atom = std::max(nmax_atom, nmax);
}

void FixSeaiceBeamState::copy_arrays(int i, int j, int /*delflag*/)
{
  nbond[j] = nbond[i];
  memcpy(quat[j], quat[i], 4 * sizeof(double));
  memcpy(ref[j], ref[i], maxbond * NREF * sizeof(double));
}

void FixSeaiceBeamState::set_arrays(int i)
{
  nbond[i] = 0.0;
  quat[i][0] = 1.0;
  quat[i][1] = quat[i][2] = quat[i][3] = 0.0;
  for (int k = 0; k < maxbond * NREF; k++) ref[i][k] = 0.0;
}

int FixSeaiceBeamState::pack_exchange(int i, double *buf)
{
  int m = 0;
  for (int k = 0; k < 4; k++) buf[m++] = quat[i][k];
  for (int k = 0; k < maxbond * NREF; k++) buf[m++] = ref[i][k];
  return m;
}

int FixSeaiceBeamState::unpack_exchange(int i, double *buf)
{
  int m = 0;
  for (int k = 0; k < 4; k++) quat[i][k] = buf[m++];
  for (int k = 0; k < maxbond * NREF; k++) ref[i][k] = buf[m++];
  return m;
}

int FixSeaiceBeamState::pack_restart(int i, double *buf)
{
  const int n = 4 + maxbond * NREF;
  buf[0] = n + 1;
  for (int k = 0; k < 4; k++) buf[1 + k] = quat[i][k];
  for (int k = 0; k < maxbond * NREF; k++) buf[5 + k] = ref[i][k];
  return n + 1;
}

void FixSeaiceBeamState::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < 4; k++) quat[nlocal][k] = extra[nlocal][m++];
  for (int k = 0; k < maxbond * NREF; k++) ref[nlocal][k] = extra[nlocal][m++];
}

int FixSeaiceBeamState::size_restart(int /*i*/)
{
  return 5 + maxbond * NREF;
}

int FixSeaiceBeamState::maxsize_restart()
{
  return 5 + maxbond * NREF;
}

int FixSeaiceBeamState::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                          int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    if (forward_counts)
      buf[m++] = nbond[list[k]];
    else
      for (int c = 0; c < 4; c++) buf[m++] = quat[list[k]][c];
  return m;
}

void FixSeaiceBeamState::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    if (forward_counts)
      nbond[i] = buf[m++];
    else
      for (int c = 0; c < 4; c++) quat[i][c] = buf[m++];
}

void FixSeaiceBeamState::clear_counts()
{
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) nbond[i] = 0.0;
}

void FixSeaiceBeamState::finish_counts()
{
  SeaiceCompat::reverse_comm(comm, this);
}

void FixSeaiceBeamState::share_counts()
{
  forward_counts = true;
  SeaiceCompat::forward_comm(comm, this);
  forward_counts = false;
}

int FixSeaiceBeamState::pack_reverse_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) buf[k] = nbond[first + k];
  return n;
}

void FixSeaiceBeamState::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int k = 0; k < n; k++) nbond[list[k]] += buf[k];
}

double FixSeaiceBeamState::memory_usage()
{
  return (double)atom->nmax * (4 + maxbond * NREF) * sizeof(double) +
         (double)nmax_rot * (domain->dimension == 2 ? 2 : 9) * sizeof(double) +
         records.size() * sizeof(double);
}
