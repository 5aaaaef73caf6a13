/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "seaice_state.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_seaice_beam_state.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

using Ref = FixSeaiceBeamState;

namespace {
const int CHUNK = 8192;                    // rows read and broadcast at a time
const int NORIENT = 5;                     // tag, w, x, y, z
const int NREFCOLS = 2 + Ref::NREF - 1;    // tag a, tag b, L0, t_a, s_a, t_b, s_b
const char *HEADER_KEYS[] = {"dimension", "orientations", "references",
                             "broken",    "damped",       "released"};
const int NHEADER = 6;
}    // namespace

/* ---------------------------------------------------------------------- */

void SeaiceState::command(int narg, char **arg)
{
  if (narg != 2 || (strcmp(arg[0], "write") != 0 && strcmp(arg[0], "read") != 0))
    error->all(FLERR, "Illegal seaice_state command: use 'seaice_state write FILE' or "
                      "'seaice_state read FILE'");
  if (!domain->box_exist)
    error->all(FLERR, "Seaice_state command before the simulation box is defined");
  state = FixSeaiceBeamState::find(modify);
  if (!force->bond || strcmp(force->bond_style, "seaice_beam") != 0 || !state)
    error->all(FLERR, "Seaice_state requires bond_style seaice_beam with its coefficients set "
                      "(bond_coeff, or the Bond Coeffs of read_data)");
  state->fit_bond_slots();
  file = arg[1];
  if (strcmp(arg[0], "write") == 0)
    write();
  else
    read();
}

/* ----------------------------------------------------------------------
   write: every rank's rows go to rank 0 in turn
------------------------------------------------------------------------- */

static void send_rows(LAMMPS *lmp, FILE *fp, const std::vector<double> &mine, int ncols, int ntags)
{
  MPI_Comm world = lmp->world;
  const int me = lmp->comm->me, nprocs = lmp->comm->nprocs;
  int n = mine.size();
  std::vector<int> counts(nprocs);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  if (me != 0) {
    MPI_Send(mine.data(), n, MPI_DOUBLE, 0, 0, world);
    return;
  }
  std::vector<double> buf;
  for (int p = 0; p < nprocs; p++) {
    const double *rows = mine.data();
    if (p > 0) {
      buf.resize(counts[p]);
      MPI_Recv(buf.data(), counts[p], MPI_DOUBLE, p, 0, world, MPI_STATUS_IGNORE);
      rows = buf.data();
    }
    for (int k = 0; k < counts[p]; k += ncols) {
      for (int c = 0; c < ncols; c++) {
        if (c < ntags)
          fprintf(fp, "%s%lld", c ? " " : "", (long long)rows[k + c]);
        else
          fprintf(fp, " %.17g", rows[k + c]);
      }
      fputc('\n', fp);
    }
  }
}

void SeaiceState::write()
{
  const int nlocal = atom->nlocal;
  tagint *tag = atom->tag;
  std::vector<double> orient, refs;
  orient.reserve(NORIENT * nlocal);
  for (int i = 0; i < nlocal; i++) {
    orient.push_back(tag[i]);
    for (int k = 0; k < 4; k++) orient.push_back(state->quat[i][k]);
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const double *r = &state->ref[i][Ref::NREF * m];
      const tagint j = atom->bond_atom[i][m];
      if (r[Ref::TAG] != (double)j) continue;    // not computed yet: it has no reference
      refs.push_back(std::min(tag[i], j));
      refs.push_back(std::max(tag[i], j));
      for (int k = Ref::LENGTH; k < Ref::NREF; k++) refs.push_back(r[k]);
    }
  }
  bigint mine[2] = {(bigint)orient.size() / NORIENT, (bigint)refs.size() / NREFCOLS}, all[2];
  MPI_Allreduce(mine, all, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  double emine[2] = {state->edamp, state->ebreak}, eall[2];
  MPI_Allreduce(emine, eall, 2, MPI_DOUBLE, MPI_SUM, world);

  int ok = 1;
  if (comm->me == 0) {
    fp = fopen(file.c_str(), "w");
    ok = fp != nullptr;
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok) error->all(FLERR, "Seaice_state write: cannot open file " + file);
  if (comm->me == 0) {
    fprintf(fp,
            "# SEAICE: the state of bond_style seaice_beam at step " BIGINT_FORMAT
            " (seaice_state write; read it after read_data with seaice_state read)\n\n",
            update->ntimestep);
    fprintf(fp, "%d dimension\n" BIGINT_FORMAT " orientations\n" BIGINT_FORMAT " references\n",
            domain->dimension, all[0], all[1]);
    fprintf(fp, BIGINT_FORMAT " broken\n%.17g damped\n%.17g released\n\n", state->nbroken, eall[0],
            eall[1]);
    fprintf(fp, "Orientations # atom-ID w x y z (unit quaternion of the body frame)\n\n");
  }
  send_rows(lmp, fp, orient, NORIENT, 1);
  if (comm->me == 0)
    fprintf(fp, "\nReferences # atom-ID-a atom-ID-b (a < b) L0 t_a s_a t_b s_b "
                "(bond axis t and a perpendicular s in the body frames of a and b)\n\n");
  send_rows(lmp, fp, refs, NREFCOLS, 2);
  if (comm->me == 0) fclose(fp);
  fp = nullptr;
}

/* ----------------------------------------------------------------------
   read: rank 0 reads and parses, every rank keeps the rows of its own atoms and bonds
------------------------------------------------------------------------- */

bool SeaiceState::next_line(std::string &text)
{
  char buf[1024];
  while (fgets(buf, sizeof(buf), fp)) {
    line++;
    if (strlen(buf) == sizeof(buf) - 1 && buf[sizeof(buf) - 2] != '\n')
      error->one(FLERR, "Seaice_state read: line {} of {} is too long", line, file);
    char *hash = strchr(buf, '#');
    if (hash) *hash = '\0';
    text = buf;
    const size_t first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) continue;
    text = text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
    return true;
  }
  return false;
}

void SeaiceState::read_rows(bigint n, int ncols, const char *section,
                            const std::function<void(const double *)> &row)
{
  std::vector<double> buf((size_t)CHUNK * ncols);
  for (bigint done = 0; done < n;) {
    const int count = (int)std::min<bigint>(CHUNK, n - done);
    bigint bad = 0;    // the line number of a row that is not ncols numbers
    if (comm->me == 0) {
      std::string text;
      for (int r = 0; r < count && !bad; r++) {
        if (!next_line(text)) {
          bad = -1;
          break;
        }
        const char *p = text.c_str();
        for (int c = 0; c < ncols && !bad; c++) {
          char *end;
          buf[(size_t)r * ncols + c] = strtod(p, &end);
          if (end == p) bad = line;
          p = end;
        }
        while (*p == ' ' || *p == '\t') p++;
        if (*p != '\0' && !bad) bad = line;
      }
    }
    MPI_Bcast(&bad, 1, MPI_LMP_BIGINT, 0, world);
    if (bad < 0)
      error->all(FLERR, "Seaice_state read: {} ends inside its {} section", file, section);
    if (bad)
      error->all(FLERR, "Seaice_state read: line {} of {} is not {} numbers ({} section)", bad,
                 file, ncols, section);
    MPI_Bcast(buf.data(), count * ncols, MPI_DOUBLE, 0, world);
    for (int r = 0; r < count; r++) row(&buf[(size_t)r * ncols]);
    done += count;
  }
}

void SeaiceState::read()
{
  // the header: "value keyword" lines up to the first section
  double header[NHEADER];
  int missing = -1, ok = 1;
  if (comm->me == 0) {
    fp = fopen(file.c_str(), "r");
    ok = fp != nullptr;
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok) error->all(FLERR, "Seaice_state read: cannot open file " + file);
  if (comm->me == 0) {
    bool seen[NHEADER] = {};
    std::string text;
    while (next_line(text) && text != "Orientations") {
      const size_t space = text.find_first_of(" \t");
      const std::string key =
          (space == std::string::npos) ? text : text.substr(text.find_first_not_of(" \t", space));
      for (int k = 0; k < NHEADER; k++)
        if (key == HEADER_KEYS[k]) {
          header[k] = strtod(text.c_str(), nullptr);
          seen[k] = true;
        }
    }
    for (int k = NHEADER - 1; k >= 0; k--)
      if (!seen[k]) missing = k;
    if (text != "Orientations") missing = NHEADER;
  }
  MPI_Bcast(&missing, 1, MPI_INT, 0, world);
  if (missing >= 0) {
    if (comm->me == 0) fclose(fp);
    if (missing == NHEADER)
      error->all(FLERR, "Seaice_state read: {} has no Orientations section", file);
    error->all(FLERR, "Seaice_state read: the header of {} has no '{}' line", file,
               HEADER_KEYS[missing]);
  }
  MPI_Bcast(header, NHEADER, MPI_DOUBLE, 0, world);
  if ((int)header[0] != domain->dimension)
    error->all(FLERR, "Seaice_state read: {} is a {}d state, the simulation is {}d", file,
               (int)header[0], domain->dimension);

  const int nlocal = atom->nlocal;
  // the local index of an atom ID, -1 when it is not a local atom (nor any atom)
  auto local = [&](double id) {
    const tagint t = (tagint)id;
    if (t <= 0 || t > atom->map_tag_max) return -1;
    const int i = atom->map(t);
    return (i < nlocal) ? i : -1;
  };
  bigint found[2] = {0, 0};
  double worst = 0.0;    // largest departure of a quaternion from unit length
  read_rows((bigint)header[1], NORIENT, "Orientations", [&](const double *r) {
    const int i = local(r[0]);
    if (i < 0) return;
    const double n2 = r[1] * r[1] + r[2] * r[2] + r[3] * r[3] + r[4] * r[4];
    worst = std::max(worst, std::fabs(n2 - 1.0));
    for (int k = 0; k < 4; k++) state->quat[i][k] = r[1 + k];
    found[0]++;
  });

  int sectionok = 1;
  if (comm->me == 0) {
    std::string text;
    sectionok = next_line(text) && text == "References";
  }
  MPI_Bcast(&sectionok, 1, MPI_INT, 0, world);
  if (!sectionok) {
    if (comm->me == 0) fclose(fp);
    error->all(FLERR,
               "Seaice_state read: {} has no References section after its {} "
               "orientations",
               file, (bigint)header[1]);
  }
  read_rows((bigint)header[2], NREFCOLS, "References", [&](const double *r) {
    const tagint ta = (tagint)r[0], tb = (tagint)r[1];
    for (const tagint owner : {ta, tb}) {
      const int i = local(owner);
      if (i < 0) continue;
      const tagint partner = (owner == ta) ? tb : ta;
      for (int m = 0; m < atom->num_bond[i]; m++) {
        if (atom->bond_atom[i][m] != partner) continue;
        double *ref = &state->ref[i][Ref::NREF * m];
        ref[Ref::TAG] = (double)partner;
        for (int k = Ref::LENGTH; k < Ref::NREF; k++) ref[k] = r[2 + k - Ref::LENGTH];
        found[1]++;
        return;
      }
    }
  });
  if (comm->me == 0) fclose(fp);
  fp = nullptr;

  // the bonds of this system that the file left without a reference
  bigint unset = 0;
  for (int i = 0; i < nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++)
      if (state->ref[i][Ref::NREF * m + Ref::TAG] != (double)atom->bond_atom[i][m]) unset++;
  bigint mine[3] = {found[0], found[1], unset}, all[3];
  MPI_Allreduce(mine, all, 3, MPI_LMP_BIGINT, MPI_SUM, world);
  double worst_all;
  MPI_Allreduce(&worst, &worst_all, 1, MPI_DOUBLE, MPI_MAX, world);
  if (all[0] != (bigint)header[1])
    error->all(FLERR,
               "Seaice_state read: {} of the {} atom IDs of the Orientations in {} are "
               "not atoms of this system",
               (bigint)header[1] - all[0], (bigint)header[1], file);
  if (all[1] != (bigint)header[2])
    error->all(FLERR,
               "Seaice_state read: {} of the {} References in {} are not bonds of this "
               "system (a bond between their two atom IDs)",
               (bigint)header[2] - all[1], (bigint)header[2], file);
  if (worst_all > 1e-8)
    error->all(FLERR,
               "Seaice_state read: an orientation in {} is not a unit quaternion "
               "(|q|^2 - 1 = {:.3g})",
               file, worst_all);
  if (all[2] > 0 && comm->me == 0)
    error->warning(FLERR,
                   "Seaice_state read: {} bonds have no reference in {}: they take one, "
                   "unstressed, on the first step they are computed",
                   all[2], file);

  state->nbroken = (bigint)header[3];
  state->edamp = (comm->me == 0) ? header[4] : 0.0;    // the sums of all ranks, counted once
  state->ebreak = (comm->me == 0) ? header[5] : 0.0;
  if (comm->me == 0)
    utils::logmesg(lmp, "Seaice_state: read {} orientations and {} bond references from {}\n",
                   all[0], all[1], file);
}
