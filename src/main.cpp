/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   lmp_seaice: LAMMPS's own executable (all of lmp's command-line flags) with
   the SEAICE styles registered into the instance before the input is read.
------------------------------------------------------------------------- */

#include "input.h"
#include "lammps.h"
#include "seaice_compat.h"
#include "seaice_styles.h"

#if SEAICE_HAVE_EXCEPTIONS
#include "exceptions.h"
#endif

#include <cstdio>
#include <cstring>
#include <mpi.h>
#include <vector>

using namespace LAMMPS_NS;

// LAMMPS::help() is private.  Explicit template instantiation is exempt from access checks
// ([temp.explicit]), which lets us call it after the instance exists.  LAMMPS lists only the
// styles compiled into it, so lmp_seaice -h adds the package's styles in the same layout.
namespace {
struct HelpTag {
  using type = void (LAMMPS::*)();
  friend type help_of(HelpTag);
};
template <typename Tag, typename Tag::type Member> struct Expose {
  friend typename Tag::type help_of(Tag) { return Member; }
};
template struct Expose<HelpTag, &LAMMPS::help>;

int run(int argc, char **argv)
{
  // strip -h/-help: LAMMPS would print its help and exit before our styles exist
  std::vector<char *> args;
  bool help = false;
  for (int i = 0; i < argc; i++) {
    if (i > 0 && (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "-help") == 0))
      help = true;
    else
      args.push_back(argv[i]);
  }
  static char lognone[2][8] = {"-log", "none"};
  if (help) {
    args.push_back(lognone[0]);
    args.push_back(lognone[1]);
  }
  args.push_back(nullptr);

  auto lmp = new LAMMPS((int)args.size() - 1, args.data(), MPI_COMM_WORLD);
  Seaice::register_styles(lmp);
  if (help) {
    if (lmp->screen) {
      (lmp->*help_of(HelpTag()))();
      fprintf(lmp->screen, "\n* SEAICE %s styles (registered by lmp_seaice at start-up):\n\n",
              Seaice::version);
#define SEAICE_HELP(kind, name, cls, info)                                                         \
  fprintf(lmp->screen, "%-7s %-20s %s\n", #kind, name, info);
      SEAICE_STYLES(SEAICE_HELP)
#undef SEAICE_HELP
    }
  } else {
    lmp->input->file();
  }
  delete lmp;
  return 0;
}
}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
#if SEAICE_HAVE_EXCEPTIONS
  try {
    run(argc, argv);
  } catch (LAMMPSAbortException &ae) {
#if SEAICE_LAMMPS_MODERN
    MPI_Abort(ae.get_universe(), 1);
#else
    MPI_Abort(ae.universe, 1);
#endif
  } catch (LAMMPSException &) {
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Finalize();
    return 1;
  }
#else
  run(argc, argv);
#endif
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
