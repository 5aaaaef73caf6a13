/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: sea-ice floes and pressure ridges.
   This software is distributed under the GNU General Public License v2.

   Seaice::GridFlow: currents and winds from gridded model output (NetCDF, CF
   conventions).  Only the two time records around the current time are held
   in memory, read when the run reaches them.  Built only with libnetcdf
   (SEAICE_NETCDF); without it the constructor stops with an error.
------------------------------------------------------------------------- */

#include "seaice_grid_flow.h"

#include "error.h"
#include "math_const.h"

#include <algorithm>
#include <cmath>
#include <limits>

#ifdef SEAICE_NETCDF
#include <netcdf.h>
#endif

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::Seaice;

#ifndef SEAICE_NETCDF

GridFlow::GridFlow(LAMMPS *lmp, const std::string &who_, const std::string &,
                   const std::vector<std::string> &, const Options &)
    : Pointers(lmp), ncid(-1), lonlat(false), loaded(-1), points(0)
{
  error->all(FLERR, who_ + ": this build of the SEAICE package has no NetCDF support (libnetcdf "
                           "was not found when it was configured): install libnetcdf-dev "
                           "(tools/setup.sh --debs) and configure again with -DSEAICE_NETCDF=ON");
}
GridFlow::~GridFlow() = default;
void GridFlow::sample(double, double **, const int *, int, int, double **) {}
double GridFlow::memory_usage() const
{
  return 0.0;
}

#else

namespace {
const double EARTH_RADIUS = 6371000.0;    // m, the sphere of the lon/lat to metres mapping

bool one_of(const std::string &s, std::initializer_list<const char *> set)
{
  for (const char *c : set)
    if (s == c) return true;
  return false;
}
}    // namespace

GridFlow::GridFlow(LAMMPS *lmp, const std::string &who_, const std::string &file_,
                   const std::vector<std::string> &names, const Options &opt_)
    : Pointers(lmp), who(who_), file(file_), opt(opt_), ncid(-1), lonlat(false), loaded(-1),
      points(1)
{
  check(nc_open(file.c_str(), NC_NOWRITE, &ncid), "cannot open it");
  open_variables(names);
  for (const auto &a : axis) points *= a.n;
  rec.resize(2 * var.size() * points);
  if (lonlat && !opt.has_origin)
    fail("its grid is in longitude and latitude: give the keyword 'origin LON LAT' (degrees) "
         "where the simulation's x = y = 0 lies");
}

GridFlow::~GridFlow()
{
  if (ncid >= 0) nc_close(ncid);
}

void GridFlow::fail(const std::string &what)
{
  error->all(FLERR, who + ": file " + file + ": " + what);
}

void GridFlow::check(int status, const std::string &what)
{
  if (status != NC_NOERR) fail(what + " (" + nc_strerror(status) + ")");
}

// a text attribute, or "" when the variable has none
std::string GridFlow::text_attribute(int varid, const char *name)
{
  nc_type type;
  size_t len;
  if (nc_inq_att(ncid, varid, name, &type, &len) != NC_NOERR || type != NC_CHAR) return "";
  std::string s(len, '\0');
  check(nc_get_att_text(ncid, varid, name, &s[0]), std::string("attribute ") + name);
  while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) s.pop_back();
  return s;
}

/* ---------------------------------------------------------------------- */

void GridFlow::open_variables(const std::vector<std::string> &names)
{
  const int rank = (opt.kind == PLAN) ? 3 : 2;
  const std::string expect =
      (opt.kind == PLAN) ? "(time, y, x) or (time, lat, lon)" : "(time, z) or (time, depth)";
  std::vector<int> dims0;
  for (const auto &name : names) {
    Var v;
    v.name = name;
    if (nc_inq_varid(ncid, name.c_str(), &v.id) != NC_NOERR) {
      int nvars = 0;
      nc_inq_nvars(ncid, &nvars);
      std::string have;
      for (int id = 0; id < nvars; id++) {
        char buf[NC_MAX_NAME + 1];
        if (nc_inq_varname(ncid, id, buf) == NC_NOERR)
          have += (have.empty() ? "" : ", ") + std::string(buf);
      }
      fail("no variable '" + name + "' (it has: " + (have.empty() ? "none" : have) + ")");
    }
    int ndims = 0;
    check(nc_inq_varndims(ncid, v.id, &ndims), "variable '" + name + "'");
    std::vector<int> dims(ndims);
    check(nc_inq_vardimid(ncid, v.id, dims.data()), "variable '" + name + "'");
    std::string dimtext;
    for (int d : dims) {
      char buf[NC_MAX_NAME + 1];
      check(nc_inq_dimname(ncid, d, buf), "variable '" + name + "'");
      dimtext += (dimtext.empty() ? "" : ", ") + std::string(buf);
    }
    if (ndims != rank)
      fail("variable '" + name + "' has dimensions (" + dimtext + "): expected " + expect);
    if (dims0.empty()) {
      dims0 = dims;
      read_time(dims[0], name);
      for (int d = 1; d < rank; d++) axis.push_back(read_axis(dims[d], name));
      if (opt.kind == PLAN) {
        const bool ydeg = axis[0].scale == 0.0, xdeg = axis[1].scale == 0.0;
        if (ydeg != xdeg)
          fail("variable '" + name + "' has dimensions (" + dimtext +
               "): one axis in metres and one in degrees; expected " + expect);
        lonlat = xdeg;
        for (auto &a : axis)
          if (lonlat) a.scale = 1.0;
      }
    } else if (dims != dims0) {
      fail("variables '" + names[0] + "' and '" + name + "' lie on different dimensions");
    }

    const std::string units = text_attribute(v.id, "units");
    if (units.empty()) fail("variable '" + name + "' has no units (a velocity in m s-1)");
    if (!one_of(units,
                {"m s-1", "m/s", "m s^-1", "m s**-1", "m.s-1", "meter second-1", "meters second-1",
                 "metre second-1", "metres second-1", "meter/second", "meters/second"}))
      fail("variable '" + name + "' has units '" + units + "': expected a velocity in m s-1");
    nc_get_att_double(ncid, v.id, "scale_factor", &v.scale);
    nc_get_att_double(ncid, v.id, "add_offset", &v.offset);
    v.has_fill = nc_get_att_double(ncid, v.id, "_FillValue", &v.fill) == NC_NOERR ||
                 nc_get_att_double(ncid, v.id, "missing_value", &v.fill) == NC_NOERR;
    var.push_back(v);
  }
}

/* ----------------------------------------------------------------------
   the time axis: CF units 'seconds|minutes|hours|days since REFERENCE', increasing
------------------------------------------------------------------------- */

void GridFlow::read_time(int dimid, const std::string &of)
{
  char buf[NC_MAX_NAME + 1];
  check(nc_inq_dimname(ncid, dimid, buf), "dimension of '" + of + "'");
  const std::string name(buf);
  int id;
  if (nc_inq_varid(ncid, buf, &id) != NC_NOERR)
    fail("the first dimension '" + name + "' of variable '" + of +
         "' has no coordinate variable (a time axis '" + name + "(" + name + ")')");
  const std::string units = text_attribute(id, "units");
  const auto since = units.find(" since ");
  const std::string unit = units.substr(0, since);
  double scale = 0.0;
  if (one_of(unit, {"seconds", "second", "secs", "sec", "s"}))
    scale = 1.0;
  else if (one_of(unit, {"minutes", "minute", "mins", "min"}))
    scale = 60.0;
  else if (one_of(unit, {"hours", "hour", "hrs", "hr", "h"}))
    scale = 3600.0;
  else if (one_of(unit, {"days", "day", "d"}))
    scale = 86400.0;
  if (since == std::string::npos || scale == 0.0)
    fail("the first dimension '" + name + "' of variable '" + of +
         "' is not a time axis: its units are '" + units +
         "', expected 'seconds (minutes, hours, days) since REFERENCE'");
  size_t n;
  check(nc_inq_dimlen(ncid, dimid, &n), "time axis '" + name + "'");
  if (n == 0) fail("time axis '" + name + "' has no records");
  times.resize(n);
  check(nc_get_var_double(ncid, id, times.data()), "time axis '" + name + "'");
  for (auto &t : times) t *= scale;
  for (size_t i = 1; i < n; i++)
    if (!(times[i] > times[i - 1])) fail("time axis '" + name + "' does not increase");
}

/* ----------------------------------------------------------------------
   a space axis: regular and increasing; metres or km (x, y; a profile's z with positive
   'up' or 'down'), or degrees (lon, lat: scale 0 until open_variables checks both)
------------------------------------------------------------------------- */

GridFlow::Axis GridFlow::read_axis(int dimid, const std::string &of)
{
  char buf[NC_MAX_NAME + 1];
  check(nc_inq_dimname(ncid, dimid, buf), "dimension of '" + of + "'");
  Axis a;
  a.name = buf;
  const bool xslot = (opt.kind == PLAN) && axis.size() == 1;
  int id;
  if (nc_inq_varid(ncid, buf, &id) != NC_NOERR)
    fail("dimension '" + a.name + "' of variable '" + of + "' has no coordinate variable");
  // an axis named or marked (CF attribute axis) as the other horizontal one is out of order
  if (opt.kind == PLAN) {
    std::string letter = text_attribute(id, "axis");
    if (letter.empty()) {
      if (one_of(a.name, {"x", "lon", "longitude", "nav_lon"})) letter = "X";
      if (one_of(a.name, {"y", "lat", "latitude", "nav_lat"})) letter = "Y";
    }
    if (!letter.empty() && letter != (xslot ? "X" : "Y"))
      fail("variable '" + of + "': its dimension '" + a.name + "' is the " + letter +
           " axis, but stands where the " + (xslot ? "X" : "Y") +
           " axis belongs: the dimensions must be ordered (time, y, x) or (time, lat, lon)");
  }
  const std::string units = text_attribute(id, "units");
  const bool metres = one_of(units, {"m", "meter", "meters", "metre", "metres"});
  if (metres || units == "km") {
    a.scale = metres ? 1.0 : 1000.0;
  } else if (opt.kind == PLAN &&
             (xslot ? one_of(units, {"degrees_east", "degree_east", "degrees_E", "degree_E",
                                     "degreesE", "degreeE"})
                    : one_of(units, {"degrees_north", "degree_north", "degrees_N", "degree_N",
                                     "degreesN", "degreeN"}))) {
    a.scale = 0.0;
  } else {
    const char *which = (opt.kind == PROFILE) ? "a vertical axis in m (or km)"
                        : xslot ? "the x axis in m (or km), or longitude in degrees_east"
                                : "the y axis in m (or km), or latitude in degrees_north";
    fail("dimension '" + a.name + "' of variable '" + of + "' has units '" + units +
         "': expected " + which + "; the dimensions must be ordered " +
         (opt.kind == PLAN ? "(time, y, x) or (time, lat, lon)" : "(time, z)"));
  }
  if (opt.kind == PROFILE) {
    std::string positive = text_attribute(id, "positive");
    if (positive.empty() && a.name == "depth") positive = "down";
    if (positive != "up" && positive != "down")
      fail("vertical axis '" + a.name + "' needs the attribute positive = \"up\" or \"down\"");
    if (positive == "down") a.scale = -a.scale;
  }
  size_t n;
  check(nc_inq_dimlen(ncid, dimid, &n), "axis '" + a.name + "'");
  if (n < 2)
    fail("axis '" + a.name + "' has " + std::to_string(n) + " point(s): a grid needs 2 or more");
  std::vector<double> c(n);
  check(nc_get_var_double(ncid, id, c.data()), "axis '" + a.name + "'");
  a.n = (int)n;
  a.start = c[0];
  a.step = (c[n - 1] - c[0]) / (n - 1);
  if (!(a.step > 0.0)) fail("axis '" + a.name + "' does not increase");
  for (size_t i = 0; i < n; i++)
    if (std::fabs(c[i] - (a.start + i * a.step)) > 1e-6 * a.step)
      fail("axis '" + a.name + "' is not a regular grid: point " + std::to_string(i) + " is " +
           std::to_string(c[i]) + ", expected " + std::to_string(a.start + i * a.step));
  return a;
}

/* ----------------------------------------------------------------------
   records first and first + 1 of every component into rec, unpacked (scale_factor,
   add_offset; fill values as NaN)
------------------------------------------------------------------------- */

void GridFlow::load(int first)
{
  const int nrec = (times.size() > 1) ? 2 : 1;
  for (int r = 0; r < nrec; r++)
    for (size_t k = 0; k < var.size(); k++) {
      size_t start[3] = {(size_t)(first + r), 0, 0}, count[3] = {1, 1, 1};
      for (size_t d = 0; d < axis.size(); d++) count[1 + d] = axis[d].n;
      double *out = &rec[(r * var.size() + k) * points];
      check(nc_get_vara_double(ncid, var[k].id, start, count, out),
            "reading record " + std::to_string(first + r) + " of '" + var[k].name + "'");
      for (size_t p = 0; p < points; p++)
        out[p] = (var[k].has_fill && out[p] == var[k].fill)
                     ? std::numeric_limits<double>::quiet_NaN()
                     : out[p] * var[k].scale + var[k].offset;
    }
  loaded = first;
}

/* ---------------------------------------------------------------------- */

void GridFlow::sample(double t, double **x, const int *mask, int groupbit, int nlocal, double **out)
{
  // the two records around the file time, and the weight of the second
  const double tf = t + opt.time_offset;
  int first = 0;
  double w = 0.0;
  if (times.size() > 1) {
    const double eps = 1e-9 * (times.back() - times.front());
    if (tf < times.front() - eps || tf > times.back() + eps)
      fail("the simulation time " + std::to_string(t) + " s (file time " + std::to_string(tf) +
           " s) lies outside its time axis, " + std::to_string(times.front()) + " to " +
           std::to_string(times.back()) + " s");
    first = (int)(std::upper_bound(times.begin(), times.end(), tf) - times.begin()) - 1;
    first = std::max(0, std::min(first, (int)times.size() - 2));
    w = std::max(0.0, std::min(1.0, (tf - times[first]) / (times[first + 1] - times[first])));
  }
  if (first != loaded) load(first);
  const size_t second = (times.size() > 1) ? var.size() * points : 0;

  // fractional index of a position (m) along an axis; a plan grid's outside is an error
  double mx = 1.0, my = 1.0;
  if (lonlat) {
    my = 180.0 / (MathConst::MY_PI * EARTH_RADIUS);
    mx = my / std::cos(opt.lat0 * MathConst::MY_PI / 180.0);
  }
  auto index = [](const Axis &a, double c, int &i0) {
    const double f = (c - a.start) / a.step;
    i0 = std::max(0, std::min((int)std::floor(f), a.n - 2));
    return f;
  };
  const double tol = 1e-9;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    size_t corner[4];
    double cw[4];
    int nc;
    if (opt.kind == PLAN) {
      const double cx = lonlat ? opt.lon0 + x[i][0] * mx : x[i][0] / axis[1].scale;
      const double cy = lonlat ? opt.lat0 + x[i][1] * my : x[i][1] / axis[0].scale;
      int ix, iy;
      const double fx = index(axis[1], cx, ix), fy = index(axis[0], cy, iy);
      if (fx < -tol || fx > axis[1].n - 1 + tol || fy < -tol || fy > axis[0].n - 1 + tol) {
        const Axis &ax = axis[1], &ay = axis[0];
        error->one(FLERR, who + ": file " + file + ": atom at (" + std::to_string(x[i][0]) + ", " +
                              std::to_string(x[i][1]) + ") m lies outside the grid ('" + ax.name +
                              "' " + std::to_string(ax.start) + " to " +
                              std::to_string(ax.start + (ax.n - 1) * ax.step) + ", '" + ay.name +
                              "' " + std::to_string(ay.start) + " to " +
                              std::to_string(ay.start + (ay.n - 1) * ay.step) +
                              (lonlat ? " degrees)" : " in its units)"));
      }
      const double wx = std::max(0.0, std::min(1.0, fx - ix));
      const double wy = std::max(0.0, std::min(1.0, fy - iy));
      const size_t p = (size_t)iy * axis[1].n + ix;
      corner[0] = p;
      corner[1] = p + 1;
      corner[2] = p + axis[1].n;
      corner[3] = p + axis[1].n + 1;
      cw[0] = (1 - wx) * (1 - wy);
      cw[1] = wx * (1 - wy);
      cw[2] = (1 - wx) * wy;
      cw[3] = wx * wy;
      nc = 4;
    } else {    // a profile: the end values hold above its top and below its bottom
      const double c = (x[i][opt.vert] - opt.sea_level) / axis[0].scale;
      int iz;
      const double fz = index(axis[0], c, iz);
      const double wz = std::max(0.0, std::min(1.0, fz - iz));
      corner[0] = iz;
      corner[1] = iz + 1;
      cw[0] = 1 - wz;
      cw[1] = wz;
      nc = 2;
    }
    for (size_t k = 0; k < var.size(); k++) {
      const double *r0 = &rec[k * points], *r1 = r0 + second;
      double u = 0.0;
      for (int c = 0; c < nc; c++)
        if (cw[c] != 0.0) u += cw[c] * ((1 - w) * r0[corner[c]] + w * r1[corner[c]]);
      if (!std::isfinite(u))
        error->one(FLERR, who + ": file " + file + ": variable '" + var[k].name +
                              "' has no value (fill value or NaN) around the atom at (" +
                              std::to_string(x[i][0]) + ", " + std::to_string(x[i][1]) + ") m");
      out[k][i] = u;
    }
  }
}

double GridFlow::memory_usage() const
{
  return rec.size() * sizeof(double);
}

#endif
