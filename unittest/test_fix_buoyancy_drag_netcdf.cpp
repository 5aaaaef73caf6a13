/* ----------------------------------------------------------------------
   SEAICE package for LAMMPS: tests of fix buoyancy/drag's currents and winds
   from gridded model output (keyword netcdf): the files are written here with
   libnetcdf, the drag checked against its closed form and against the same
   field given as an atom-style variable.
------------------------------------------------------------------------- */

#include "seaice_test.h"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#ifdef SEAICE_NETCDF
#include <netcdf.h>
#endif

using namespace SeaiceTest;

namespace {

const double PI = 3.14159265358979323846;
const double RHO_W = 1000.0;
const double MASS = 916.0 * PI * 20.0 * 20.0 * 1.0;    // a floe of 40 m across, 1 m thick

#ifndef SEAICE_NETCDF

class BuoyancyDragNetcdf : public Fixture {};

TEST_F(BuoyancyDragNetcdf, KeywordWithoutNetcdfIsAnError)
{
  deck("units si\ndimension 2\natom_style sphere\nregion box block -5 5 -5 5 -0.5 0.5\n"
       "create_box 1 box\nfix th all property/atom d_thickness\n");
  EXPECT_LMP_ERROR("current netcdf: this build of the SEAICE package has no NetCDF support",
                   deck("fix bd all buoyancy/drag plan current netcdf f.nc u v"));
}

#else

// one coordinate axis of a file: name, units, an optional extra text attribute, values
struct Axis {
  std::string name, units, attr, attr_value;
  std::vector<double> values;
};
struct Var {
  std::string name, units;
};

std::vector<double> range(double start, double step, int n)
{
  std::vector<double> v(n);
  for (int i = 0; i < n; i++) v[i] = start + i * step;
  return v;
}

// writes a NetCDF file (rank 0, all ranks wait) with the axes as dimensions and coordinate
// variables, and each variable on all of them: value(var, {t, a1, a2, ...}) at every point
void write_nc(const std::string &path, const std::vector<Axis> &axes, const std::vector<Var> &vars,
              const std::function<double(int, const std::vector<double> &)> &value)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) {
    int nc, status = nc_create(path.c_str(), NC_CLOBBER, &nc);
    ASSERT_EQ(status, NC_NOERR) << nc_strerror(status);
    std::vector<int> dims(axes.size()), ids(axes.size()), vids(vars.size());
    for (size_t d = 0; d < axes.size(); d++) {
      nc_def_dim(nc, axes[d].name.c_str(), axes[d].values.size(), &dims[d]);
      nc_def_var(nc, axes[d].name.c_str(), NC_DOUBLE, 1, &dims[d], &ids[d]);
      if (!axes[d].units.empty())
        nc_put_att_text(nc, ids[d], "units", axes[d].units.size(), axes[d].units.c_str());
      if (!axes[d].attr.empty())
        nc_put_att_text(nc, ids[d], axes[d].attr.c_str(), axes[d].attr_value.size(),
                        axes[d].attr_value.c_str());
    }
    for (size_t k = 0; k < vars.size(); k++) {
      nc_def_var(nc, vars[k].name.c_str(), NC_DOUBLE, dims.size(), dims.data(), &vids[k]);
      if (!vars[k].units.empty())
        nc_put_att_text(nc, vids[k], "units", vars[k].units.size(), vars[k].units.c_str());
    }
    ASSERT_EQ(nc_enddef(nc), NC_NOERR);
    size_t total = 1;
    for (size_t d = 0; d < axes.size(); d++) {
      nc_put_var_double(nc, ids[d], axes[d].values.data());
      total *= axes[d].values.size();
    }
    for (size_t k = 0; k < vars.size(); k++) {
      std::vector<double> data(total), c(axes.size());
      for (size_t p = 0; p < total; p++) {
        size_t rest = p;
        for (int d = (int)axes.size() - 1; d >= 0; d--) {
          c[d] = axes[d].values[rest % axes[d].values.size()];
          rest /= axes[d].values.size();
        }
        data[p] = value((int)k, c);
      }
      nc_put_var_double(nc, vids[k], data.data());
    }
    ASSERT_EQ(nc_close(nc), NC_NOERR);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

// a linear field in time (file time in minutes) and space, exact for (bi)linear interpolation
double lin_u(double t, double x, double y)
{
  return 0.1 + 2e-4 * x - 3e-4 * y + 1e-3 * t;
}
double lin_v(double t, double x, double y)
{
  return -0.2 - 1e-4 * x + 5e-4 * y - 2e-3 * t;
}

// records at uneven times: 0, 2, 3, 10 minutes; x -600..600 m, y -400..400 m
void write_plan(const std::string &path)
{
  const std::vector<Axis> axes = {
      {"time", "minutes since 2000-01-01 00:00:00", "", "", {0, 2, 3, 10}},
      {"y", "m", "", "", range(-400, 100, 9)},
      {"x", "km", "", "", range(-0.6, 0.15, 9)}};
  write_nc(path, axes, {{"uo", "m s-1"}, {"vo", "m/s"}}, [](int k, const std::vector<double> &c) {
    const double t = c[0] * 60, y = c[1], x = c[2] * 1000;
    return k == 0 ? lin_u(t, x, y) : lin_v(t, x, y);
  });
}

// floes at rest (no time integration) at spread positions, thickness 1 m
std::string plan_deck(int n, double dt)
{
  std::string d = "units si\n"
                  "dimension 2\n"
                  "atom_style sphere\n"
                  "atom_modify map array\n"
                  "region box block -500 500 -350 350 -0.5 0.5\n"
                  "create_box 1 box\n"
                  "fix th all property/atom d_thickness\n";
  for (int i = 0; i < n; i++)
    d += "create_atoms 1 single " + num(-480 + 960.0 * ((i * 37) % n) / n) + " " +
         num(-330 + 660.0 * ((i * 53) % n) / n) + " 0\n";
  d += "set group all diameter 40\n"
       "set group all mass " +
       num(MASS) +
       "\n"
       "set group all d_thickness 1\n"
       "variable vx atom 0.3*sin(id)\n"
       "variable vy atom 0.2*cos(id)\n"
       "velocity all set v_vx v_vy 0\n"
       "timestep " +
       num(dt) + "\n";
  return d;
}

// the drag force (x) over a step dt of a floe of MASS at velocity (v, vw) with no other force,
// in a flow (u, w) with the quadratic drag coefficient k |u - v| (N s/m): the implicit update
// v' = (v + a c u) / (1 + a c), a = dt / MASS, of fix buoyancy/drag, m (v' - v) / dt
double drag(double k, double u, double v, double w, double vw, double dt)
{
  const double c = k * std::hypot(u - v, w - vw);
  return c * (u - v) / (1.0 + dt / MASS * c);
}
// ocean drag of the 40 m, 1 m floes (air drag off)
const double KO = RHO_W * (0.85 * 2 * PI * 20.0 * 0.9 + 5e-4 * PI * 20.0 * 20.0);

class BuoyancyDragNetcdf : public Fixture {
 protected:
  // every atom's ocean drag at time t from the linear field, against the closed form
  void expect_linear_drag(double t, double tol)
  {
    const double dt = eval("dt");
    auto x = gather("x", 3), v = gather("v", 3), f = gather("f", 3);
    for (size_t i = 0; i < x.size() / 3; i++) {
      const double u = lin_u(t, x[3 * i], x[3 * i + 1]), w = lin_v(t, x[3 * i], x[3 * i + 1]);
      const double fx = drag(KO, u, v[3 * i], w, v[3 * i + 1], dt);
      const double fy = drag(KO, w, v[3 * i + 1], u, v[3 * i], dt);
      const double scale = std::hypot(fx, fy);
      EXPECT_NEAR(f[3 * i], fx, tol * scale) << "atom " << i + 1 << " t = " << t;
      EXPECT_NEAR(f[3 * i + 1], fy, tol * scale) << "atom " << i + 1 << " t = " << t;
    }
  }
};

TEST_F(BuoyancyDragNetcdf, ConstantFieldEqualsTheConstantCurrent)
{
  const std::string file = "test_netcdf_const.nc";
  write_nc(file,
           {{"time", "seconds since 2000-01-01", "", "", {0, 100}},
            {"y", "m", "", "", range(-400, 200, 5)},
            {"x", "m", "", "", range(-600, 300, 5)}},
           {{"u", "m s-1"}, {"v", "m s-1"}},
           [](int k, const std::vector<double> &) { return k == 0 ? 0.37 : -0.21; });
  deck(plan_deck(12, 7.0));
  deck("group a id 1:6\n"
       "group b id 7:12\n"
       "fix grid a buoyancy/drag plan current netcdf " +
       file +
       " u v air_drag 0 0\n"
       "fix const b buoyancy/drag plan current 0.37 -0.21 air_drag 0 0\n"
       "run 3\n");
  // the same floes in the constant current: atom i of a against the closed form, to round-off
  auto v = gather("v", 3), f = gather("f", 3);
  for (int i = 0; i < 12; i++) {
    const double fx = drag(KO, 0.37, v[3 * i], -0.21, v[3 * i + 1], 7.0);
    const double fy = drag(KO, -0.21, v[3 * i + 1], 0.37, v[3 * i], 7.0);
    const double scale = std::hypot(fx, fy);
    EXPECT_NEAR(f[3 * i], fx, 1e-13 * scale) << "atom " << i + 1;
    EXPECT_NEAR(f[3 * i + 1], fy, 1e-13 * scale) << "atom " << i + 1;
  }
  remove_shared(file.c_str());
}

TEST_F(BuoyancyDragNetcdf, LinearFieldGivesTheAnalyticDrag)
{
  const std::string file = "test_netcdf_linear.nc";
  write_plan(file);
  deck(plan_deck(30, 1.0));
  deck("fix bd all buoyancy/drag plan current netcdf " + file + " uo vo air_drag 0 0\nrun 0\n");
  expect_linear_drag(0.0, 1e-11);
  remove_shared(file.c_str());
}

TEST_F(BuoyancyDragNetcdf, TimesBetweenRecords)
{
  // records at 0, 2, 3 and 10 min; the floes stay where they are (no integrator)
  const std::string file = "test_netcdf_times.nc";
  write_plan(file);
  deck(plan_deck(20, 13.0));
  deck("fix bd all buoyancy/drag plan current netcdf " + file + " uo vo air_drag 0 0\n");
  int step = 0;
  for (int steps : {7, 4, 3, 20}) {    // t = 91, 143, 182, 442 s: in each of the 3 intervals
    deck("run " + std::to_string(steps) + "\n");
    step += steps;
    expect_linear_drag(13.0 * step, 1e-11);
  }
  // time_offset: simulation time 0 is file time 300 s
  delete lmp;
  lmp = make_lammps(MPI_COMM_WORLD);
  deck(plan_deck(20, 13.0));
  deck("fix bd all buoyancy/drag plan current netcdf " + file +
       " uo vo air_drag 0 0 time_offset 300\nrun 10\n");
  expect_linear_drag(300.0 + 130.0, 1e-11);
  remove_shared(file.c_str());
}

TEST_F(BuoyancyDragNetcdf, WindFromALonLatGrid)
{
  // u, v linear in longitude and latitude about the origin 10 E, 60 N: the floes' degrees are
  // their metres on a sphere of 6371 km
  const std::string file = "test_netcdf_lonlat.nc";
  const double lon0 = 10.0, lat0 = 60.0, R = 6371000.0;
  const double dlat = 180.0 / (PI * R), dlon = dlat / std::cos(lat0 * PI / 180.0);
  auto u = [&](double lon, double lat) {
    return 12.0 + 300.0 * (lon - lon0) - 200.0 * (lat - lat0);
  };
  auto w = [&](double lon, double lat) {
    return -4.0 + 100.0 * (lon - lon0) + 400.0 * (lat - lat0);
  };
  write_nc(file,
           {{"time", "hours since 2020-01-01", "", "", {0, 1}},
            {"latitude", "degrees_north", "", "", range(59.99, 0.005, 5)},
            {"longitude", "degrees_east", "", "", range(9.98, 0.01, 5)}},
           {{"u10", "m s-1"}, {"v10", "m s-1"}}, [&](int k, const std::vector<double> &c) {
             return k == 0 ? u(c[2], c[1]) : w(c[2], c[1]);
           });
  deck(plan_deck(10, 1.0));
  EXPECT_LMP_ERROR("its grid is in longitude and latitude: give the keyword 'origin LON LAT'",
                   deck("fix bad all buoyancy/drag plan wind netcdf " + file + " u10 v10"));
  deck("fix bd all buoyancy/drag plan wind netcdf " + file +
       " u10 v10 origin 10 60 ocean_drag 0 0\nrun 0\n");
  const double r = 20.0, ka = 1.2754 * (0.4 * 2 * PI * r * 0.1 + 2.5e-4 * PI * r * r);
  auto x = gather("x", 3), v = gather("v", 3), f = gather("f", 3);
  for (int i = 0; i < 10; i++) {
    const double lon = lon0 + x[3 * i] * dlon, lat = lat0 + x[3 * i + 1] * dlat;
    const double uu = u(lon, lat), ww = w(lon, lat);
    const double fx = drag(ka, uu, v[3 * i], ww, v[3 * i + 1], 1.0);
    const double fy = drag(ka, ww, v[3 * i + 1], uu, v[3 * i], 1.0);
    const double scale = std::hypot(fx, fy);
    EXPECT_NEAR(f[3 * i], fx, 1e-9 * scale) << "atom " << i + 1;
    EXPECT_NEAR(f[3 * i + 1], fy, 1e-9 * scale) << "atom " << i + 1;
  }
  remove_shared(file.c_str());
}

TEST_F(BuoyancyDragNetcdf, SideViewCurrentProfile)
{
  // u(t, depth) linear in both; the same field as an atom-style variable on a twin of every
  // particle (same place, same velocity, another fix): the drags agree to round-off
  const std::string file = "test_netcdf_profile.nc";
  write_nc(file,
           {{"time", "seconds since 2000-01-01", "", "", {0, 50, 60}},
            {"depth", "m", "positive", "down", range(0, 0.5, 9)}},
           {{"u", "m s-1"}},
           [](int, const std::vector<double> &c) { return 0.2 - 0.05 * c[1] + 0.002 * c[0]; });
  std::string d = "units si\ndimension 2\natom_style sphere\natom_modify map array\n"
                  "region box block -50 50 -50 50 -0.5 0.5\ncreate_box 1 box\n";
  for (int twin = 0; twin < 2; twin++)
    for (int i = 0; i < 6; i++)
      d += "create_atoms 1 single " + num(-10 + 3.0 * i) + " " + num(0.4 - 0.6 * i) + " 0\n";
  deck(d +
       "set group all diameter 1\nset group all density 900\n"
       "group a id 1:6\ngroup b id 7:12\n"
       "variable vx atom 0.5*sin(id%6)\nvelocity all set v_vx 0 0\n"
       "variable u atom 0.2+0.05*(y-1)+0.002*time\n"
       "fix pa a buoyancy/drag side g 0 drag 1 lin_drag 3 sea_level 1 current netcdf " +
       file +
       " u\n"
       "fix pb b buoyancy/drag side g 0 drag 1 lin_drag 3 sea_level 1 current v_u 0\n"
       "timestep 4.5\nrun 5\n");
  auto f = gather("f", 3);
  for (int i = 0; i < 6; i++) {
    EXPECT_NEAR(f[3 * i], f[3 * (i + 6)], 1e-12 * std::fabs(f[3 * (i + 6)])) << "atom " << i + 1;
    EXPECT_NE(f[3 * i], 0.0);
  }
  remove_shared(file.c_str());
}

TEST_F(BuoyancyDragNetcdf, BadFilesAreClearErrors)
{
  const std::string file = "test_netcdf_bad.nc";
  deck(plan_deck(4, 1.0));
  const std::string fix = "fix bd all buoyancy/drag plan current netcdf " + file;
  EXPECT_LMP_ERROR("current netcdf: file test_netcdf_bad.nc: cannot open it", deck(fix + " u v"));

  write_plan(file);
  EXPECT_LMP_ERROR("file test_netcdf_bad.nc: no variable 'u' \\(it has: time, y, x, uo, vo\\)",
                   deck(fix + " u vo"));
  EXPECT_LMP_ERROR("'current netcdf' needs a file and 2 variable name\\(s\\)", deck(fix + " uo"));

  // wrong dimensions: too few, the axes swapped, time not first
  auto grid = [](int k, const std::vector<double> &) { return 0.1 * k; };
  write_nc(file,
           {{"time", "s since 2000-01-01", "", "", {0, 1}}, {"x", "m", "", "", range(0, 1, 3)}},
           {{"u", "m s-1"}, {"v", "m s-1"}}, grid);
  EXPECT_LMP_ERROR("variable 'u' has dimensions \\(time, x\\): expected \\(time, y, x\\) or "
                   "\\(time, lat, lon\\)",
                   deck(fix + " u v"));
  write_nc(file,
           {{"time", "s since 2000-01-01", "", "", {0, 1}},
            {"x", "m", "", "", range(0, 1, 3)},
            {"y", "m", "", "", range(0, 1, 3)}},
           {{"u", "m s-1"}, {"v", "m s-1"}}, grid);
  EXPECT_LMP_ERROR("its dimension 'x' is the X axis, but stands where the Y axis belongs",
                   deck(fix + " u v"));
  write_nc(file,
           {{"y", "m", "", "", range(0, 1, 3)},
            {"time", "s since 2000-01-01", "", "", {0, 1}},
            {"x", "m", "", "", range(0, 1, 3)}},
           {{"u", "m s-1"}, {"v", "m s-1"}}, grid);
  EXPECT_LMP_ERROR("the first dimension 'y' of variable 'u' is not a time axis: its units are "
                   "'m'",
                   deck(fix + " u v"));
  write_nc(file,
           {{"time", "s since 2000-01-01", "", "", {0, 1}},
            {"lat", "degrees_north", "", "", range(0, 1, 3)},
            {"x", "m", "", "", range(0, 1, 3)}},
           {{"u", "m s-1"}, {"v", "m s-1"}}, grid);
  EXPECT_LMP_ERROR("one axis in metres and one in degrees", deck(fix + " u v"));

  // units, and grids that are not regular
  write_nc(file,
           {{"time", "s since 2000-01-01", "", "", {0, 1}},
            {"y", "m", "", "", range(0, 1, 3)},
            {"x", "m", "", "", range(0, 1, 3)}},
           {{"u", "cm s-1"}, {"v", "m s-1"}}, grid);
  EXPECT_LMP_ERROR("variable 'u' has units 'cm s-1': expected a velocity in m s-1",
                   deck(fix + " u v"));
  write_nc(file,
           {{"time", "s since 2000-01-01", "", "", {0, 1}},
            {"y", "m", "", "", {0, 1, 2, 4}},
            {"x", "m", "", "", range(0, 1, 3)}},
           {{"u", "m s-1"}, {"v", "m s-1"}}, grid);
  EXPECT_LMP_ERROR("axis 'y' is not a regular grid: point 1 is 1.000000, expected 1.333333",
                   deck(fix + " u v"));

  remove_shared(file.c_str());
}

TEST_F(BuoyancyDragNetcdf, TimeAfterTheLastRecordIsAnError)
{
  const std::string file = "test_netcdf_late.nc";
  write_plan(file);    // records end at 10 min
  deck(plan_deck(4, 100.0) + "fix bd all buoyancy/drag plan current netcdf " + file +
       " uo vo\nrun 6\n");
  EXPECT_LMP_ERROR("the simulation time 700.000000 s \\(file time 700.000000 s\\) lies outside "
                   "its time axis, 0.000000 to 600.000000 s",
                   deck("run 1"));
  remove_shared(file.c_str());
}

TEST_F(BuoyancyDragNetcdf, TimeBeforeTheFirstRecordIsAnError)
{
  const std::string file = "test_netcdf_early.nc";
  write_plan(file);
  deck(plan_deck(4, 1.0) + "fix bd all buoyancy/drag plan current netcdf " + file +
       " uo vo time_offset -1\n");
  EXPECT_LMP_ERROR("file time -1.000000 s\\) lies outside its time axis", deck("run 0"));
  remove_shared(file.c_str());
}

TEST_F(BuoyancyDragNetcdf, FloeOutsideTheGridIsAnError)
{
  const std::string file = "test_netcdf_small.nc";
  write_nc(file,
           {{"time", "s since 2000-01-01", "", "", {0, 1}},
            {"y", "m", "", "", range(0, 1, 3)},
            {"x", "m", "", "", range(0, 1, 3)}},
           {{"u", "m s-1"}, {"v", "m s-1"}}, [](int, const std::vector<double> &) { return 0.1; });
  deck(plan_deck(4, 1.0) + "fix bd all buoyancy/drag plan current netcdf " + file + " u v\n");
  EXPECT_LMP_ERROR("lies outside the grid \\('x' 0.000000 to 2.000000, 'y' 0.000000 to 2.000000 "
                   "in its units\\)",
                   deck("run 0"));
  remove_shared(file.c_str());
}

// the same floes and field on 2 ranks and on 1: the same drag on every floe
TEST(BuoyancyDragNetcdfMPI, TwoRanksMatchOneRank)
{
  int nprocs, me;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
  const std::string file = "test_netcdf_mpi.nc";
  write_plan(file);
  const std::string deck = plan_deck(40, 5.0) + "fix nve all nve/sphere disc\n" +
                           "fix bd all buoyancy/drag plan current netcdf " + file +
                           " uo vo wind 5 2\nrun 20\n";
  auto lmp = make_lammps(MPI_COMM_WORLD);
  run_deck(lmp, deck);
  auto x = gather(lmp, "x", 3), v = gather(lmp, "v", 3);
  const double e = eval(lmp, "f_bd");
  delete lmp;
  if (me == 0) {
    auto ref = make_lammps(MPI_COMM_SELF);
    run_deck(ref, deck);
    auto x1 = gather(ref, "x", 3), v1 = gather(ref, "v", 3);
    for (size_t i = 0; i < x.size(); i++) {
      EXPECT_NEAR(x[i], x1[i], 1e-9) << "x " << i;
      EXPECT_NEAR(v[i], v1[i], 1e-12) << "v " << i;
    }
    EXPECT_NEAR(e, eval(ref, "f_bd"), 1e-9 * std::fabs(e));
    delete ref;
  }
  remove_shared(file.c_str());
}

#endif

}    // namespace
