"""Plan-view floe fields: random non-overlapping disks (one LAMMPS particle per floe).

Method: draw the diameters, size the box for the target area fraction (or take the box and
draw floes until their area fills that fraction of it), put the floes at uniformly random
centres (overlapping), then remove the overlaps by relaxation: every iteration moves the two
floes of each overlapping pair apart along their line of centres, each by half the overlap of
radii inflated by a small gap, all pairs at once (numpy), from a cell-list pair list with a
skin that is rebuilt only when a floe has moved more than half the skin.  Below the jamming
fraction of a polydisperse disk packing (about 0.84) the overlaps vanish; the floes end at
least the gap apart.  Periodic directions use the minimum image; in a closed direction the
floes are kept inside the box.
"""

import math

import numpy as np


def diameters(n, dmin, dmax, dist="uniform", alpha=3.0, rng=None):
    """n floe diameters (m) in [dmin, dmax]: 'uniform' in D, or 'powerlaw' with number
    density p(D) ~ D^-alpha (alpha > 0; inverse-CDF sampling)."""
    rng = np.random.default_rng(rng)
    if not 0 < dmin <= dmax:
        raise ValueError(f"diameters: need 0 < dmin <= dmax, got {dmin}, {dmax}")
    u = rng.random(n)
    if dist == "uniform":
        return dmin + (dmax - dmin) * u
    if dist != "powerlaw":
        raise ValueError(f"size distribution '{dist}': use uniform or powerlaw")
    if alpha <= 0:
        raise ValueError(f"powerlaw exponent alpha must be > 0, got {alpha}")
    if abs(alpha - 1.0) < 1e-12:
        return dmin * (dmax / dmin) ** u
    a, b = dmin ** (1 - alpha), dmax ** (1 - alpha)
    return (a + u * (b - a)) ** (1.0 / (1 - alpha))


def pairs_within(x, y, cut, box, periodic):
    """All pairs (i, j), i < j, of points closer than `cut` (minimum image in periodic
    directions), from a cell list of cells no smaller than cut.  box = (lx, ly) from 0."""
    n = len(x)
    ncell, size = [], []
    for length, per in zip(box, periodic):
        m = max(1, int(length // cut))
        if m < 3:  # fewer than 3 cells: one cell, every pair a candidate in this direction
            m = 1
        ncell.append(m)
        size.append(length / m)
    cx = np.minimum((x // size[0]).astype(np.int64), ncell[0] - 1)
    cy = np.minimum((y // size[1]).astype(np.int64), ncell[1] - 1)
    cx, cy = np.maximum(cx, 0), np.maximum(cy, 0)
    cell = cx * ncell[1] + cy
    order = np.argsort(cell, kind="stable")
    counts = np.bincount(cell, minlength=ncell[0] * ncell[1])
    start = np.concatenate([[0], np.cumsum(counts)[:-1]])
    offs = sorted({(ox if ncell[0] > 1 else 0, oy if ncell[1] > 1 else 0)
                   for ox in (-1, 0, 1) for oy in (-1, 0, 1)})
    ii, jj = [], []
    for ox, oy in offs:
        nx, ny = cx + ox, cy + oy
        ok = np.ones(n, bool)
        if periodic[0]:
            nx %= ncell[0]
        else:
            ok &= (nx >= 0) & (nx < ncell[0])
        if periodic[1]:
            ny %= ncell[1]
        else:
            ok &= (ny >= 0) & (ny < ncell[1])
        src = np.flatnonzero(ok)
        other = nx[src] * ncell[1] + ny[src]
        cnt = counts[other]
        i = np.repeat(src, cnt)
        first = np.repeat(start[other] - np.concatenate([[0], np.cumsum(cnt)[:-1]]), cnt)
        j = order[first + np.arange(len(i))]
        keep = i < j
        ii.append(i[keep]), jj.append(j[keep])
    i, j = np.concatenate(ii), np.concatenate(jj)
    dx, dy = _separation(x, y, i, j, box, periodic)
    close = dx * dx + dy * dy < cut * cut
    return i[close], j[close]


def _separation(x, y, i, j, box, periodic):
    """x_j - x_i, y_j - y_i, minimum image in periodic directions."""
    dx, dy = x[j] - x[i], y[j] - y[i]
    for c, length, per in ((dx, box[0], periodic[0]), (dy, box[1], periodic[1])):
        if per:  # coordinates are wrapped into [0, length): one image shift at most
            c[c > 0.5 * length] -= length
            c[c < -0.5 * length] += length
    return dx, dy


def overlaps(x, y, r, box, periodic):
    """(i, j, overlap) of every overlapping pair: overlap = r_i + r_j - distance > 0."""
    i, j = pairs_within(x, y, 2 * r.max(), box, periodic)
    dx, dy = _separation(x, y, i, j, box, periodic)
    ov = r[i] + r[j] - np.sqrt(dx * dx + dy * dy)
    sel = ov > 0
    return i[sel], j[sel], ov[sel]


def relax(x, y, r, box, periodic, gap=1e-3, max_iter=5000, rng=None):
    """Remove all overlaps of disks of radii r (in place on x, y): they end at least
    (1 + gap/2)(r_i + r_j) apart.  Each iteration moves the two disks of every pair that
    overlaps with radii r (1 + gap) apart by 1.5 times half that overlap, with momentum 0.8
    (heavy ball; the momentum is dropped when the summed squared overlap grows): about 50-200
    iterations at an area fraction of 0.7, against several hundred without momentum.
    Returns the number of iterations; ValueError if not done in max_iter."""
    rng = np.random.default_rng(rng)
    ri = r * (1 + gap)
    skin = 0.5 * float(np.min(r))
    cut = 2 * float(ri.max()) + skin
    n = len(x)
    vx, vy = np.zeros(n), np.zeros(n)
    x0 = y0 = None
    last = math.inf
    for it in range(1, max_iter + 1):
        if x0 is None or np.max((x - x0) ** 2 + (y - y0) ** 2) > (0.5 * skin) ** 2:
            i, j = pairs_within(x, y, cut, box, periodic)
            x0, y0 = x.copy(), y.copy()
        dx, dy = _separation(x, y, i, j, box, periodic)
        dist = np.sqrt(dx * dx + dy * dy)
        ov = ri[i] + ri[j] - dist
        sel = ov > 0.5 * gap * (r[i] + r[j])
        if not np.any(sel):
            return it
        i_, j_, ov_, d_, dx, dy = i[sel], j[sel], ov[sel], dist[sel], dx[sel], dy[sel]
        same = d_ == 0
        if np.any(same):  # coincident centres: a random direction
            ang = rng.random(np.count_nonzero(same)) * 2 * np.pi
            dx[same], dy[same], d_[same] = np.cos(ang), np.sin(ang), 1.0
        energy = float(np.sum(ov_ * ov_))
        if energy > last:
            vx[:], vy[:] = 0.0, 0.0
        last = energy
        push = 0.75 * ov_ / d_  # each floe of a pair: 1.5 x half the overlap, away from the other
        ux, uy = dx * push, dy * push
        vx = 0.8 * vx - np.bincount(i_, ux, n) + np.bincount(j_, ux, n)
        vy = 0.8 * vy - np.bincount(i_, uy, n) + np.bincount(j_, uy, n)
        x += vx
        y += vy
        _confine(x, y, r, box, periodic)
    raise ValueError(f"field: overlaps remain after {max_iter} relaxation iterations: lower "
                     "the area fraction")


def _confine(x, y, r, box, periodic):
    for c, length, per in ((x, box[0], periodic[0]), (y, box[1], periodic[1])):
        if per:
            np.mod(c, length, out=c)
        else:
            np.clip(c, r, length - r, out=c)


class Field:
    """Floes of a plan-view field: centres x, y (m), radius r (m), thickness h (m), wall
    label per floe (0 for the field, else an index into WALLS + 1), box (lx, ly) from 0."""

    WALLS = ("xlo", "xhi", "ylo", "yhi")

    def __init__(self, x, y, r, h, wall, box, periodic, rho_ice, iterations):
        self.x, self.y, self.r, self.h, self.wall = x, y, r, h, wall
        self.box, self.periodic, self.rho_ice = box, periodic, rho_ice
        self.iterations = iterations

    @property
    def fraction(self):
        """Area fraction of the floes in the box."""
        return float(np.sum(np.pi * self.r ** 2) / (self.box[0] * self.box[1]))

    @property
    def mass(self):
        """Floe masses rho_i pi r^2 h (kg)."""
        return self.rho_ice * np.pi * self.r ** 2 * self.h

    def zextent(self):
        """Half the z extent of the box: 2d LAMMPS 29Sep2021 bins z too and stops with
        'box size << cutoff' when lz < cutneighmax/200; 2 D_max leaves room for any skin."""
        return 2.0 * float(np.max(2 * self.r))

    def write_data(self, path):
        """LAMMPS data file for atom_style sphere with a Thickness section for read_data's
        'fix ID NULL Thickness'.  The density column is 3 rho_i h / (4 r): read_data makes the
        mass 4/3 pi r^3 density, which is then the floe's mass rho_i pi r^2 h."""
        lx, ly = self.box
        zh = self.zextent()
        dens = 0.75 * self.rho_ice * self.h / self.r
        n = len(self.x)
        lines = [f"LAMMPS data file: plan-view SEAICE floe field, {n} floes, area fraction "
                 f"{self.fraction:.4f}, rho_ice {self.rho_ice:g} kg/m^3 (seaice build field)",
                 "", f"{n} atoms", f"{int(self.wall.max()) and 2 or 1} atom types", "",
                 f"0 {lx:.17g} xlo xhi", f"0 {ly:.17g} ylo yhi", f"{-zh:.17g} {zh:.17g} zlo zhi",
                 "", "Atoms # sphere", ""]
        ids = np.arange(1, n + 1)
        types = np.where(self.wall > 0, 2, 1)
        lines += [f"{k} {t} {2 * r:.15g} {d:.15g} {x:.15g} {y:.15g} 0"
                  for k, t, r, d, x, y in zip(ids, types, self.r, dens, self.x, self.y)]
        lines += ["", "Thickness", ""]
        lines += [f"{k} {h:.15g}" for k, h in zip(ids, self.h)]
        with open(path, "w") as f:
            f.write("\n".join(lines) + "\n")

    def write_include(self, path, data_name="the data file"):
        """Groups (field, walls, wall_<side>) and equal-style variables of the field."""
        from .build import _group_lines
        out = [f"# SEAICE plan-view field {data_name}: groups and figures; include after read_data"]
        ids = np.arange(1, len(self.x) + 1)
        out += _group_lines("field", ids[self.wall == 0])
        present = []
        for k, side in enumerate(self.WALLS, start=1):
            sel = self.wall == k
            if np.any(sel):
                out += _group_lines(f"wall_{side}", ids[sel])
                present.append(f"wall_{side}")
        out.append(f"group walls union {' '.join(present)}" if present else "group walls empty")
        d = 2 * self.r
        figures = dict(n=len(self.x), nfield=int(np.sum(self.wall == 0)),
                       fraction=self.fraction, dmin=d.min(), dmax=d.max(), hmin=self.h.min(),
                       hmax=self.h.max(), rho_ice=self.rho_ice, lx=self.box[0], ly=self.box[1])
        out += [f"variable field_{k} equal {v:.15g}" for k, v in figures.items()]
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n")

    def report(self):
        d = 2 * self.r
        walls = ", ".join(f"wall_{s} {int(np.sum(self.wall == k))}"
                          for k, s in enumerate(self.WALLS, start=1) if np.any(self.wall == k))
        return (f"{len(self.x)} floes ({walls or 'no walls'}), D {d.min():.4g}..{d.max():.4g} m, "
                f"h {self.h.min():.4g}..{self.h.max():.4g} m, box {self.box[0]:.6g} x "
                f"{self.box[1]:.6g} m, periodic {'x' if self.periodic[0] else ''}"
                f"{'y' if self.periodic[1] else ''}{'' if any(self.periodic) else 'none'}, "
                f"area fraction {self.fraction:.4f}, {self.iterations} relaxation iterations")


def field(fraction=0.7, number=None, box=None, aspect=1.0, dmin=40.0, dmax=200.0,
          dist="uniform", alpha=3.0, thickness=(1.0, 1.0), periodic=(False, True),
          walls=(True, True, False, False), wall_width=None, rho_ice=917.0, gap=1e-3,
          seed=None):
    """A random non-overlapping field of disks.

    Give `number` floes (box from the area fraction and `aspect` = ly/lx), or `box` (lx, ly),
    which the floes fill to `fraction` (drawn until their area reaches it).  Thickness
    (lo, hi): uniform in [lo, hi] per floe (lo == hi: constant).  `walls` (xlo, xhi, ylo,
    yhi): mark the floes whose disks reach within `wall_width` (default dmax) of that side as
    its wall group; only in a closed (non-periodic) direction.
    """
    rng = np.random.default_rng(seed)
    if not 0 < fraction < 0.84:
        raise ValueError(f"area fraction must be in (0, 0.84) (below jamming), got {fraction}")
    if (number is None) == (box is None):
        raise ValueError("give either a number of floes or a box")
    for k, side in enumerate(Field.WALLS):
        if walls[k] and periodic[k // 2]:
            raise ValueError(f"wall at {side}: the {'xy'[k // 2]} direction is periodic")
    if number is not None:
        if number < 1:
            raise ValueError(f"number of floes must be >= 1, got {number}")
        d = diameters(int(number), dmin, dmax, dist, alpha, rng)
        area = float(np.sum(np.pi * d * d / 4)) / fraction
        lx = math.sqrt(area / aspect)
        box = (lx, aspect * lx)
    else:
        box = (float(box[0]), float(box[1]))
        target = fraction * box[0] * box[1]
        d = np.zeros(0)
        while np.sum(np.pi * d * d / 4) < target:
            d = np.concatenate([d, diameters(max(16, len(d)), dmin, dmax, dist, alpha, rng)])
        d = d[:int(np.searchsorted(np.cumsum(np.pi * d * d / 4), target)) + 1]
    r = 0.5 * d
    for length, per, name in zip(box, periodic, "xy"):
        if length < (4 if per else 1) * dmax * (1 + gap):
            raise ValueError(f"box length {length:g} m in {name} too small for floes of "
                             f"{dmax:g} m (at least {4 if per else 1} diameters)")
    lo, hi = thickness
    if not 0 < lo <= hi:
        raise ValueError(f"thickness: need 0 < lo <= hi, got {lo}, {hi}")
    h = np.full(len(r), lo) if lo == hi else rng.uniform(lo, hi, len(r))
    x = rng.random(len(r)) * box[0]
    y = rng.random(len(r)) * box[1]
    _confine(x, y, r, box, periodic)
    its = relax(x, y, r, box, periodic, gap, rng=rng)
    ww = dmax if wall_width is None else wall_width
    wall = np.zeros(len(r), dtype=int)
    for k, (c, length) in enumerate(((x, box[0]), (x, box[0]), (y, box[1]), (y, box[1]))):
        if walls[k]:
            near = (c - r < ww) if k % 2 == 0 else (c + r > length - ww)
            wall[(wall == 0) & near] = k + 1
    order = np.argsort(wall, kind="stable")  # field first, then each wall: contiguous ids
    return Field(x[order], y[order], r[order], h[order], wall[order], box, tuple(periodic),
                 rho_ice, its)
