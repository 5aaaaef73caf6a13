/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// The scan of floe_coulomb's neighbor pairs for any processor: each pair's code (touching now,
// touching before) and the lists of the touching pairs and of the contacts that begin or end.
// Written with GCC's and Clang's generic vectors (16 bytes: SSE2 on every x86-64, NEON on
// AArch64), 4 pairs at a time, with the lists compressed by a 16-entry lookup; the same bits
// as one pair at a time.  No LAMMPS header: unittest/test_floe_coulomb_scan.cpp tests it alone,
// also cross-compiled for AArch64 and run under QEMU.

#ifndef LMP_SEAICE_SCAN_H
#define LMP_SEAICE_SCAN_H

#include "seaice_contact.h"

#include <cstring>

#if defined(__ARM_NEON) && !defined(__SSE2__)
#include <arm_neon.h>
#endif

namespace LAMMPS_NS {
namespace Seaice {

  // a pair's code from its squared distance, radius sum and state: bit 0 touching now (a NaN
  // distance counts as touching, so that the forces show it; a bonded pair, state bit 1, does
  // not touch), bit 1 touching before (state bit 0)
  SEAICE_INLINE int pair_code(double rsq, double radsum, int state)
  {
    return (!(rsq >= radsum * radsum) & ((state & 2) == 0)) | ((state & 1) << 1);
  }

  // pair q, of code c, appended to the touching pairs (bit 0) and to the contacts that begin
  // or end (code 1 or 2), without branches
  SEAICE_INLINE void append_code(int c, int q, int *touching, int &n, int *changed, int &nchange)
  {
    touching[n] = q;
    n += c & 1;
    changed[nchange] = q;
    nchange += (c == 1) | (c == 2);
  }

  // pairs q0 to m - 1 of a chunk one at a time (x: 3 values per atom): their codes, appended
  // to the lists
  template <int DIM>
  SEAICE_INLINE void pair_codes_one(const double *x, const double *radius, const int *pi,
                                    const int *pj, const int *state, int q0, int m, int *code,
                                    int *touching, int &n, int *changed, int &nchange)
  {
    for (int q = q0; q < m; q++) {
      const int i = pi[q], j = pj[q];
      double rsq = 0.0;
      for (int d = 0; d < DIM; d++) {
        const double dd = x[3 * i + d] - x[3 * j + d];
        rsq += dd * dd;
      }
      code[q] = pair_code(rsq, radius[i] + radius[j], state[q]);
      append_code(code[q], q, touching, n, changed, nchange);
    }
  }

#if defined(__GNUC__) && (defined(__SSE2__) || defined(__ARM_NEON))
#define SEAICE_SCAN_VECTOR 1
  namespace Scan {
    typedef double V2d __attribute__((vector_size(16)));
    typedef long long V2l __attribute__((vector_size(16)));
    typedef int V4i __attribute__((vector_size(16)));

    SEAICE_INLINE V2d load2(const double *p)
    {
      V2d v;
      memcpy(&v, p, sizeof v);
      return v;
    }
    SEAICE_INLINE V4i load4(const int *p)
    {
      V4i v;
      memcpy(&v, p, sizeof v);
      return v;
    }

    // lanes picked from two vectors: {a0, b0}, {a1, b1} and {a0, a2, b0, b2} (GCC before 12
    // has __builtin_shuffle only, Clang __builtin_shufflevector only)
#if defined(__clang__) || __GNUC__ >= 12
#define SEAICE_SHUFFLE(a, b, mask, ...) __builtin_shufflevector(a, b, __VA_ARGS__)
#else
#define SEAICE_SHUFFLE(a, b, mask, ...) __builtin_shuffle(a, b, mask{__VA_ARGS__})
#endif
    SEAICE_INLINE V2d low2(V2d a, V2d b)
    {
      return SEAICE_SHUFFLE(a, b, V2l, 0, 2);
    }
    SEAICE_INLINE V2d high2(V2d a, V2d b)
    {
      return SEAICE_SHUFFLE(a, b, V2l, 1, 3);
    }
    SEAICE_INLINE V4i even4(V4i a, V4i b)
    {
      return SEAICE_SHUFFLE(a, b, V4i, 0, 2, 4, 6);
    }
#undef SEAICE_SHUFFLE

    // for each set of 4 bits, the places of its set bits in order (a list compressed by
    // lookup), and their number
    struct Compress4 {
      alignas(16) int lanes[16][4];
      int count[16];
      constexpr Compress4() : lanes(), count()
      {
        for (int bits = 0; bits < 16; bits++)
          for (int k = 0; k < 4; k++)
            if (bits & (1 << k)) lanes[bits][count[bits]++] = k;
      }
    };
    constexpr Compress4 compress4;

    // the lanes of a mask (each 0 or -1) as bits 0-3: the one step that has no generic
    // vector form (written with the lanes, it takes some 10 instructions)
    SEAICE_INLINE unsigned bits4(V4i mask)
    {
#ifdef __SSE2__
      typedef float V4f __attribute__((vector_size(16)));
      return (unsigned)__builtin_ia32_movmskps((V4f)mask);    // movmskps
#else
      return vaddvq_u32((uint32x4_t)(mask & V4i{1, 2, 4, 8}));    // and, addv
#endif
    }

    // appends q + (the places of bits' set bits) to list (room for 4 more entries)
    SEAICE_INLINE void append4(unsigned bits, int q, int *list, int &n)
    {
      const V4i k = load4(compress4.lanes[bits]) + q;
      memcpy(list + n, &k, sizeof k);
      n += compress4.count[bits];
    }

    // 2 pairs' "apart" (rsq >= radsum^2, false for NaN) as lane masks, with x and y of an atom
    // in one 16-byte load; rsq = (dx^2 + dy^2) + dz^2, as the loop for one pair sums it
    template <int DIM>
    SEAICE_INLINE V2l apart2(const double *x, const double *radius, const int *pi, const int *pj)
    {
      const int i0 = 3 * pi[0], i1 = 3 * pi[1], j0 = 3 * pj[0], j1 = 3 * pj[1];
      const V2d d0 = load2(x + i0) - load2(x + j0), d1 = load2(x + i1) - load2(x + j1);
      const V2d dx = low2(d0, d1), dy = high2(d0, d1);
      V2d rsq = dx * dx + dy * dy;
      if (DIM == 3) {
        const V2d dz = V2d{x[i0 + 2], x[i1 + 2]} - V2d{x[j0 + 2], x[j1 + 2]};
        rsq = rsq + dz * dz;
      }
      const V2d radsum = V2d{radius[pi[0]], radius[pi[1]]} + V2d{radius[pj[0]], radius[pj[1]]};
      return (V2l)(rsq >= radsum * radsum);
    }
  }    // namespace Scan
#endif

  // the codes of a chunk's m pairs (pair_code()) and the lists of the touching pairs and of
  // the contacts that begin or end (their places in the chunk; room for m + 4 entries each):
  // 4 pairs at a time in 16-byte vectors, their distances 2 at a time, the lists compressed
  // by lookup (the same bits as one pair at a time, pair_codes_one())
  template <int DIM>
  SEAICE_INLINE void pair_codes(const double *x, const double *radius, const int *pi, const int *pj,
                                const int *state, int m, int *code, int *touching, int &n,
                                int *changed, int &nchange)
  {
    n = nchange = 0;
    int q = 0;
#ifdef SEAICE_SCAN_VECTOR
    using namespace Scan;
    for (; q + 4 <= m; q += 4) {
      const V4i ap = even4((V4i)apart2<DIM>(x, radius, pi + q, pj + q),
                           (V4i)apart2<DIM>(x, radius, pi + q + 2, pj + q + 2));
      const V4i st = load4(state + q);
      const V4i now = ~(ap | ((st & 2) != 0));    // -1 where touching now
      const V4i c = ((st & 1) << 1) | (now & 1);
      memcpy(code + q, &c, sizeof c);
      append4(bits4(now), q, touching, n);
      append4(bits4((c == 1) | (c == 2)), q, changed, nchange);
    }
#endif
    pair_codes_one<DIM>(x, radius, pi, pj, state, q, m, code, touching, n, changed, nchange);
  }

}    // namespace Seaice
}    // namespace LAMMPS_NS

#endif
