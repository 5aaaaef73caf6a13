/* -*- c++ -*- ----------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   A velocity field (ocean current or wind) read from gridded model output in a
   NetCDF file (CF conventions): a regular x/y or lon/lat grid and a time axis
   (plan view), or a vertical profile and a time axis (side view), interpolated
   bilinearly (linearly) in space and linearly in time at the atoms.
------------------------------------------------------------------------- */

#ifndef LMP_SEAICE_GRID_FLOW_H
#define LMP_SEAICE_GRID_FLOW_H

#include "pointers.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace Seaice {

  class GridFlow : protected Pointers {
   public:
    enum Kind { PLAN, PROFILE };
    struct Options {
      Kind kind = PLAN;
      int vert = 1;                     // PROFILE: the vertical axis of the atoms' coordinates
      double sea_level = 0.0;           // PROFILE: heights are above it, depths below it (m)
      double time_offset = 0.0;         // file time (s after its reference) at simulation time 0
      bool has_origin = false;          // lon/lat grids: the simulation's (0,0) lies at
      double lon0 = 0.0, lat0 = 0.0;    // longitude lon0, latitude lat0 (degrees)
    };

    // opens `file` and checks its variables `names` (the velocity components: PLAN x and y;
    // PROFILE x, and y in 3d); every problem is an error naming `who`, the file and the fault
    GridFlow(LAMMPS *, const std::string &who, const std::string &file,
             const std::vector<std::string> &names, const Options &);
    ~GridFlow() override;
    GridFlow(const GridFlow &) = delete;
    GridFlow &operator=(const GridFlow &) = delete;

    int components() const { return (int)var.size(); }
    // out[k][i] = component k at the atoms i < nlocal of groupbit at simulation time t (s)
    void sample(double t, double **x, const int *mask, int groupbit, int nlocal, double **out);
    double memory_usage() const;

   private:
    struct Axis {
      std::string name;
      int n = 0;
      double start = 0.0, step = 1.0;    // regular: value i = start + i step
      double scale = 1.0;                // to metres (x/y, z) or 1 (degrees)
    };
    struct Var {
      std::string name;
      int id = -1;
      double scale = 1.0, offset = 0.0, fill = 0.0;
      bool has_fill = false;
    };

    std::string who, file;
    Options opt;
    int ncid;
    bool lonlat;
    std::vector<Var> var;
    std::vector<Axis> axis;       // PLAN: y, x; PROFILE: z
    std::vector<double> times;    // seconds, file time
    int loaded;                   // first of the two records in `rec` (-1: none)
    std::vector<double> rec;      // [2 records][components][points]
    size_t points;

    [[noreturn]] void fail(const std::string &what);
    void check(int status, const std::string &what);
    std::string text_attribute(int varid, const char *name);
    void open_variables(const std::vector<std::string> &names);
    Axis read_axis(int dimid, const std::string &of);
    void read_time(int dimid, const std::string &of);
    void load(int first);
  };

}    // namespace Seaice
}    // namespace LAMMPS_NS

#endif
