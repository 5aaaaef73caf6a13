"""Forcing files for fix buoyancy/drag's keyword netcdf: a moving cyclone's 10 m wind on a
regular x/y grid and a time axis, written as CF-convention NetCDF (netcdf.write)."""

import math

import numpy as np

from . import netcdf


class Cyclone:
    """A cyclone moving in a straight line: a modified Rankine vortex (tangential wind
    vmax r/rmax inside the radius of maximum wind rmax, vmax (rmax/r)^decay outside),
    turned `inflow` degrees towards the centre, anticlockwise in the northern hemisphere,
    plus the translation velocity weighted by v(r)/vmax (so that the far field is calm).
    Units: m, s, m/s."""

    def __init__(self, start, velocity, rmax, vmax, decay=0.6, inflow=20.0, hemisphere="north"):
        if rmax <= 0 or vmax < 0:
            raise ValueError("cyclone: rmax must be > 0 and vmax >= 0")
        if hemisphere not in ("north", "south"):
            raise ValueError(f"cyclone: hemisphere north or south, not '{hemisphere}'")
        self.start, self.velocity = np.asarray(start, float), np.asarray(velocity, float)
        self.rmax, self.vmax, self.decay = rmax, vmax, decay
        self.inflow = math.radians(inflow)
        self.sense = 1.0 if hemisphere == "north" else -1.0

    def centre(self, t):
        return self.start + self.velocity * t

    def wind(self, x, y, t):
        """(u, v) at positions x, y (arrays, m) and time t (s)."""
        cx, cy = self.centre(t)
        dx, dy = np.asarray(x, float) - cx, np.asarray(y, float) - cy
        r = np.hypot(dx, dy)
        s = np.where(r < self.rmax, r / self.rmax,
                     (self.rmax / np.maximum(r, 1e-300)) ** self.decay)
        speed = self.vmax * s
        rr = np.maximum(r, 1e-300)
        tx, ty = -self.sense * dy / rr, self.sense * dx / rr      # tangent
        ix, iy = -dx / rr, -dy / rr                               # towards the centre
        c, si = math.cos(self.inflow), math.sin(self.inflow)
        u = speed * (c * tx + si * ix) + s * self.velocity[0]
        v = speed * (c * ty + si * iy) + s * self.velocity[1]
        return u, v


def write_cyclone(path, cyclone, x, y, times):
    """The cyclone's wind u10, v10 (m s-1, float32) at the grid x, y (1-d, m) and the times
    (s since the start) into the NetCDF file `path`; dimensions (time, y, x)."""
    x, y, times = (np.asarray(a, float) for a in (x, y, times))
    X, Y = np.meshgrid(x, y)
    u = np.empty((len(times), len(y), len(x)), np.float32)
    v = np.empty_like(u)
    for k, t in enumerate(times):
        u[k], v[k] = cyclone.wind(X, Y, t)
    netcdf.write(
        path, {"time": len(times), "y": len(y), "x": len(x)},
        [("time", ("time",), times, {"units": "seconds since 2000-01-01 00:00:00",
                                     "standard_name": "time", "axis": "T"}),
         ("y", ("y",), y, {"units": "m", "standard_name": "projection_y_coordinate",
                          "axis": "Y"}),
         ("x", ("x",), x, {"units": "m", "standard_name": "projection_x_coordinate",
                          "axis": "X"}),
         ("u10", ("time", "y", "x"), u, {"units": "m s-1", "standard_name": "eastward_wind",
                                          "long_name": "10 m wind, x component"}),
         ("v10", ("time", "y", "x"), v, {"units": "m s-1", "standard_name": "northward_wind",
                                          "long_name": "10 m wind, y component"})],
        attrs={"Conventions": "CF-1.8",
               "title": "a moving cyclone (modified Rankine vortex), seaice forcing cyclone",
               "cyclone": (f"start {cyclone.start.tolist()} m, velocity "
                           f"{cyclone.velocity.tolist()} m/s, rmax {cyclone.rmax} m, vmax "
                           f"{cyclone.vmax} m/s, decay {cyclone.decay}, inflow "
                           f"{math.degrees(cyclone.inflow):g} deg")})
