/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The few LAMMPS API differences between 29Sep2021 (Debian bookworm) and current LAMMPS
// (4Feb2025 and later) that the package's styles meet, in one place.  The modern API is
// recognised by platform.h, which LAMMPS added after 29Sep2021.

#ifndef LMP_SEAICE_COMPAT_H
#define LMP_SEAICE_COMPAT_H

#include "comm.h"
#include "fix.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair.h"

#if __has_include("platform.h")
#define SEAICE_LAMMPS_MODERN 1
#else
#define SEAICE_LAMMPS_MODERN 0
#endif

// current LAMMPS always throws LAMMPSException from error->all(); 29Sep2021 only when built
// with -DLAMMPS_EXCEPTIONS (Debian's is not)
#if SEAICE_LAMMPS_MODERN || defined(LAMMPS_EXCEPTIONS)
#define SEAICE_HAVE_EXCEPTIONS 1
#else
#define SEAICE_HAVE_EXCEPTIONS 0
#endif

namespace LAMMPS_NS {
namespace SeaiceCompat {

  // a half neighbor list with the sizes of finite-size particles, optionally with history
  template <class Requester>
  inline void request_size_list(Neighbor *neighbor, Requester *req, int instance, bool history)
  {
#if SEAICE_LAMMPS_MODERN
    (void)instance;
    int flags = NeighConst::REQ_SIZE;
    if (history) flags |= NeighConst::REQ_HISTORY;
    neighbor->add_request(req, flags);
#else
    int irequest = neighbor->request(req, instance);
    neighbor->requests[irequest]->size = 1;
    if (history) neighbor->requests[irequest]->history = 1;
#endif
  }

  // reverse communication of a pair style's per-atom buffers (pack/unpack_reverse_comm)
  inline void reverse_comm(Comm *comm, Pair *pair)
  {
#if SEAICE_LAMMPS_MODERN
    comm->reverse_comm(pair);
#else
    comm->reverse_comm_pair(pair);
#endif
  }

  inline void reverse_comm(Comm *comm, Fix *fix)
  {
#if SEAICE_LAMMPS_MODERN
    comm->reverse_comm(fix);
#else
    comm->reverse_comm_fix(fix);
#endif
  }

  // forward communication of a pair style's or fix's per-atom values to the ghosts
  inline void forward_comm(Comm *comm, Pair *pair)
  {
#if SEAICE_LAMMPS_MODERN
    comm->forward_comm(pair);
#else
    comm->forward_comm_pair(pair);
#endif
  }
  inline void forward_comm(Comm *comm, Fix *fix)
  {
#if SEAICE_LAMMPS_MODERN
    comm->forward_comm(fix);
#else
    comm->forward_comm_fix(fix);
#endif
  }

}    // namespace SeaiceCompat
}    // namespace LAMMPS_NS

#endif
