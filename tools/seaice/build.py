"""Side-view floe scenes: bonded triangular packings of disks at their floating equilibrium.

Geometry (2d, x horizontal, y vertical, sea level y = 0, everything per metre out of plane):
a floe of n rows and m particles per row has its disk centres on a triangular lattice of
spacing d; row j sits d sin60 above row j-1 and odd rows are shifted d/2 to the right, so
its real thickness is h = d + (n-1) d sin60 and its length d + (m-1) d (+ d/2 with 2 rows or
more).  Every pair of lattice neighbours in a floe is bonded: 3mn - 2m - 2n + 1 bonds.

Ends: the stagger leaves every other row short by d/2 at each end (`ends="lattice"`), so a
floe's end face is toothed, and which rows of two floes touch first changes with d.  With
`ends="flat"` (the default) each short row gets an end disk of radius d/4 that fills the gap
(touching its row neighbour; bonded to it and to the end disks of the rows above and below):
every row then reaches the same end line, and the end face spans the floe's whole thickness
at any resolution.  The end disks' bonds are bond type 2 (lattice bonds type 1): their section
is half the lattice bonds' (a beam bond is as wide as its smaller particle), so a deck gives
them their own coefficients (examples/two_floe: unbreakable) lest the ends be weak links.
"""

import math

import numpy as np

SIN60 = math.sqrt(3.0) / 2.0


def rows_for_thickness(h, d):
    """Number of lattice rows whose real thickness d + (n-1) d sin60 is nearest to h."""
    return max(1, math.floor((h - d) / (d * SIN60) + 0.5) + 1)


def thickness_of_rows(n, d):
    """Real thickness (m) of n lattice rows of disks of diameter d."""
    return d + (n - 1) * d * SIN60


def submerged_area(r, s):
    """Area (m^2) below sea level of a disk of radius r whose lowest point is s below it."""
    s = np.clip(s, 0.0, 2.0 * r)
    return r * r * np.arccos((r - s) / r) - (r - s) * np.sqrt(np.maximum(2.0 * r * s - s * s, 0.0))


def floating_offset(y, r, rho_ice, rho_water):
    """Vertical shift c that floats disks at heights y + c: rho_w sum A_sub = rho_i sum pi r^2.

    Solved by bisection on the discrete particle set (buoyancy falls monotonically with c).
    """
    if rho_ice >= rho_water:
        raise ValueError(f"ice denser than water ({rho_ice} >= {rho_water} kg/m^3): it sinks")
    return float_shift(y, r, rho_ice * np.sum(np.pi * r * r), rho_water, submerged_area)


def float_shift(h, r, mass, rho_water, submerged):
    """Vertical shift c at which particles of radii r at heights h + c displace `mass` of water,
    `submerged(r, depth)` the part of each under water (area in 2d, volume in 3d); by
    bisection (buoyancy falls monotonically with c)."""
    def excess(c):
        return rho_water * np.sum(submerged(r, r - (h + c))) - mass

    lo, hi = -np.max(h + r), -np.min(h - r)  # all under water / all above water
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if excess(mid) > 0.0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


class Scene:
    """Particles and bonds of a side-view scene, with per-floe figures in `floes` (dicts)."""

    def __init__(self, x, y, radius, floe, bonds, floes, diameter, rho_ice, rho_water, box,
                 types=None, bond_types=None):
        self.x, self.y, self.radius = x, y, radius
        self.floe = floe  # 1-based floe index of each particle (its molecule ID)
        self.type = floe if types is None else types
        self.bonds = bonds  # (nbonds, 2) 0-based particle indices
        # bond type 1: lattice bonds; 2: the bonds of flat_ends' end disks
        self.bond_types = np.ones(len(bonds), int) if bond_types is None else bond_types
        self.floes = floes
        self.diameter, self.rho_ice, self.rho_water = diameter, rho_ice, rho_water
        self.box = box  # xlo, xhi, ylo, yhi

    def edge(self, side):
        """0-based indices of the outermost particle of every row at the scene's 'left' end
        (of the first floe) or 'right' end (of the last floe): centres within 0.6 d of it."""
        if side == "left":
            sel = self.floe == 1
            xs = self.x[sel]
            return np.flatnonzero(sel)[xs < xs.min() + 0.6 * self.diameter]
        sel = self.floe == len(self.floes)
        xs = self.x[sel]
        return np.flatnonzero(sel)[xs > xs.max() - 0.6 * self.diameter]

    def write_data(self, path):
        """LAMMPS data file for atom_style hybrid sphere bond (masses: see write_include)."""
        xlo, xhi, ylo, yhi = self.box
        ntypes = int(self.type.max())
        out = [f"LAMMPS data file: {len(self.floes)} side-view SEAICE floe(s), diameter "
               f"{self.diameter:g} m, rho_ice {self.rho_ice:g} kg/m^3 (seaice build floes)", "",
               f"{len(self.x)} atoms", f"{len(self.bonds)} bonds", f"{ntypes} atom types",
               f"{self.bond_types.max(initial=1)} bond types", "",
               f"{xlo:.10g} {xhi:.10g} xlo xhi", f"{ylo:.10g} {yhi:.10g} ylo yhi",
               "-0.5 0.5 zlo zhi", "", "Masses", ""]
        out += [f"{t} 1.0" for t in range(1, ntypes + 1)]
        out += ["", "Atoms # hybrid", ""]
        for i in range(len(self.x)):
            out.append(f"{i + 1} {self.type[i]} {self.x[i]:.15g} {self.y[i]:.15g} 0 "
                       f"{2 * self.radius[i]:.15g} {self.rho_ice:.15g} {self.floe[i]}")
        if len(self.bonds):
            out += ["", "Bonds", ""]
            out += [f"{k + 1} {t} {a + 1} {b + 1}"
                    for k, ((a, b), t) in enumerate(zip(self.bonds, self.bond_types))]
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n")

    def write_include(self, path, data_name="the data file"):
        """LAMMPS include file: disc masses, groups floe<k>, edge_left, edge_right, and
        equal-style variables of every floe's figures.  Include it right after read_data."""
        out = [f"# SEAICE scene for {data_name}: include right after read_data",
               "# 2d masses per metre are rho pi r^2 (read_data made them 4/3 pi r^3 rho)",
               f"set group all density/disc {self.rho_ice:.15g}"]
        out += _scene_lines(self)
        out.append(f"variable nbondtypes equal {self.bond_types.max(initial=1)}")
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n")

    def report(self):
        """Table of the floes' figures, one line per floe."""
        lines = [f"diameter {self.diameter:g} m, rho_ice {self.rho_ice:g}, rho_water "
                 f"{self.rho_water:g} kg/m^3; {len(self.x)} particles, {len(self.bonds)} bonds",
                 f"{'floe':>4} {'rows':>4} {'cols':>5} {'h (m)':>9} {'length (m)':>10} "
                 f"{'particles':>9} {'m (kg/m)':>11} {'draft (m)':>9} {'freeb. (m)':>10}"]
        for k, f in enumerate(self.floes, start=1):
            lines.append(f"{k:>4} {f['rows']:>4} {f['cols']:>5} {f['h']:>9.4f} "
                         f"{f['xhi'] - f['xlo']:>10.4f} {f['particles']:>9} {f['mass']:>11.2f} "
                         f"{f['draft']:>9.4f} {f['freeboard']:>10.4f}")
        return "\n".join(lines)


def _scene_lines(scene):
    """The include file's groups floe<k>, edge_left, edge_right and the equal-style variables
    of the scene and of every floe, shared by the 2d and 3d scenes."""
    out = [f"group floe{k} molecule {k}" for k in range(1, len(scene.floes) + 1)]
    for side in ("left", "right"):
        out += _group_lines(f"edge_{side}", scene.edge(side) + 1)
    out.append(f"variable nfloes equal {len(scene.floes)}")
    out.append(f"variable diameter equal {scene.diameter:.15g}")
    out.append(f"variable rho_ice equal {scene.rho_ice:.15g}")
    out.append(f"variable rho_water equal {scene.rho_water:.15g}")
    out.append(f"variable hmin equal {min(f['h'] for f in scene.floes):.15g}")
    for k, f in enumerate(scene.floes, start=1):
        for key, name in (("h", "h"), ("draft", "draft"), ("freeboard", "freeboard"),
                          ("mass", "m"), ("xlo", "xlo"), ("xhi", "xhi")):
            out.append(f"variable {name}{k} equal {f[key]:.15g}")
    return out


def _group_lines(name, ids):
    """'group NAME id ...' lines with contiguous ids as ranges A:B, at most 20 per line."""
    tokens, start = [], 0
    ids = list(ids)
    for i in range(1, len(ids) + 1):
        if i == len(ids) or ids[i] != ids[i - 1] + 1:
            a, b = ids[start], ids[i - 1]
            tokens.append(str(a) if a == b else f"{a}:{b}")
            start = i
    return [f"group {name} id " + " ".join(tokens[k:k + 20]) for k in range(0, len(tokens), 20)]


def hex_floe(n, m, d):
    """Lattice of n rows by m columns: centres (x, y) from the floe's lower left corner
    (first centre at (d/2, d/2)) and the (a, b) index pairs of lattice neighbours."""
    j, i = np.divmod(np.arange(n * m), m)
    x = d / 2 + i * d + (j % 2) * d / 2
    y = d / 2 + j * d * SIN60
    idx = np.arange(n * m).reshape(n, m)
    pairs = [np.stack([idx[:, :-1].ravel(), idx[:, 1:].ravel()], axis=1)]  # along rows
    for jj in range(n - 1):  # row jj to jj+1: even rows reach up-left and up, odd up and up-right
        lo, up = idx[jj], idx[jj + 1]
        if jj % 2 == 0:
            pairs += [np.stack([lo, up], 1), np.stack([lo[1:], up[:-1]], 1)]
        else:
            pairs += [np.stack([lo, up], 1), np.stack([lo[:-1], up[1:]], 1)]
    return x, y, np.concatenate(pairs).reshape(-1, 2)


def flat_ends(x, y, r, pairs, n, m, d):
    """Fill the short rows of an n x m hex_floe (radii r) with end disks of radius
    d/4 flush with the floe's end lines (the left end of odd rows, the right end of even rows),
    each bonded to its row neighbour and to the end disks of the rows above and below.
    Returns the new (x, y, r, pairs); the added disks follow the lattice's n m sites.  With
    polydisperse radii the rows end flush only on average."""
    if n < 2:
        return x, y, r, pairs
    idx = np.arange(n * m).reshape(n, m)
    nx, ny, new = [], [], []
    k = n * m
    for j in range(n):
        col = 0 if j % 2 else m - 1  # the row's end site on its short side
        side = -1.0 if j % 2 else 1.0
        nx.append(x[idx[j, col]] + side * 0.75 * d)
        ny.append(y[idx[j, col]])
        new.append([k, idx[j, col]])
        new += [[k, idx[jj, col]] for jj in (j - 1, j + 1) if 0 <= jj < n]
        k += 1
    return (np.concatenate([x, nx]), np.concatenate([y, ny]),
            np.concatenate([r, np.full(n, d / 4)]), np.concatenate([pairs, np.array(new)]))


def _check_floes(floes, diameter, rows, poly, thickness):
    """Check a builder's floes (x0, length, h), diameter or rows and poly; return the diameter
    (from `rows` across the thinnest floe, with `thickness`(rows, 1.0) its thickness in d)."""
    if not floes:
        raise ValueError("no floes given")
    if (diameter is None) == (rows is None):
        raise ValueError("give either a diameter or a number of rows")
    for k, (x0, length, h) in enumerate(floes):
        if isinstance(x0, str) and (k == 0 or not x0.startswith("+") or float(x0[1:]) < 0):
            raise ValueError(f"floe {k + 1}: x0 '{x0}' must be a number, or +G (G >= 0) for a "
                             "floe after the first")
        if length <= 0 or h <= 0:
            raise ValueError(f"floe at x0 = {x0}: length and thickness must be > 0")
    if rows is not None:
        if rows < 1:
            raise ValueError(f"rows must be >= 1, got {rows}")
        diameter = min(h for _, _, h in floes) / thickness(rows, 1.0)
    d = float(diameter)
    if d <= 0:
        raise ValueError(f"diameter must be > 0, got {d}")
    if not 0.0 <= poly < 1.0:
        raise ValueError(f"polydispersity must be in [0, 1), got {poly}")
    return d


def side_floes(floes, diameter=None, rows=None, rho_ice=917.0, rho_water=1025.0, poly=0.0,
               seed=None, box=None, ylim=(-10.0, 10.0), single_type=False, ends="flat"):
    """Build a scene of floes given as (x0, length, h) tuples (m): left end, length, thickness.
    x0 may be a string '+G': the floe starts G beyond the right end of the floe before it.

    Give `diameter` d (m), or `rows`: the number of rows across the thinnest floe, which sets
    d = hmin / (1 + (rows-1) sin60).  Each floe's rows follow from d and its h
    (rows_for_thickness).  `poly` p > 0 draws radii uniformly in [r(1-p), r(1+p)] on the same
    lattice sites.  `ends`: "flat" (every row reaches the floe's end lines, the default) or
    "lattice" (toothed ends; see the module's docstring).  Each floe floats at its own
    equilibrium (floating_offset).  `box`
    (xlo, xhi, ylo, yhi) defaults to 2 d beyond the floes in x and `ylim`, widened to 4 d
    beyond the particles, in y.
    """
    d = _check_floes(floes, diameter, rows, poly, thickness_of_rows)
    if ends not in ("flat", "lattice"):
        raise ValueError(f"ends must be 'flat' or 'lattice', got '{ends}'")
    rng = np.random.default_rng(seed)
    xs, ys, rs, fl, bonds, btypes, info = [], [], [], [], [], [], []
    count = 0
    for k, (x0, length, h) in enumerate(floes, start=1):
        n = rows_for_thickness(h, d)
        stagger = d / 2 if n > 1 else 0.0
        m = max(1, math.floor((length - d - stagger) / d + 0.5) + 1)
        x, y, pairs = hex_floe(n, m, d)
        r = np.full(n * m, d / 2)
        if poly > 0:
            r = rng.uniform(d / 2 * (1 - poly), d / 2 * (1 + poly), n * m)
        nlattice = len(pairs)
        if ends == "flat":
            x, y, r, pairs = flat_ends(x, y, r, pairs, n, m, d)
        btypes.append(np.where(np.arange(len(pairs)) < nlattice, 1, 2))
        y = y + floating_offset(y, r, rho_ice, rho_water)
        if isinstance(x0, str):
            x0 = info[-1]["xhi"] + float(x0[1:])
        x = x + x0
        info.append(dict(rows=n, cols=m, h=thickness_of_rows(n, d), particles=len(x),
                         mass=rho_ice * float(np.sum(np.pi * r * r)),
                         draft=float(-np.min(y - r)), freeboard=float(np.max(y + r)),
                         xlo=float(np.min(x - r)), xhi=float(np.max(x + r))))
        xs.append(x), ys.append(y), rs.append(r), fl.append(np.full(len(x), k))
        bonds.append(pairs + count)
        count += len(x)
    spans = sorted((f["xlo"], f["xhi"], k) for k, f in enumerate(info, start=1))
    for (_, hi, a), (lo, _, b) in zip(spans, spans[1:]):
        if lo < hi:
            raise ValueError(f"floes {a} and {b} overlap ({lo:g} < {hi:g} m): move their X0")
    x, y, r = np.concatenate(xs), np.concatenate(ys), np.concatenate(rs)
    if box is None:
        box = (float(np.min(x - r)) - 2 * d, float(np.max(x + r)) + 2 * d,
               min(ylim[0], float(np.min(y - r)) - 4 * d),
               max(ylim[1], float(np.max(y + r)) + 4 * d))
    elif (np.min(x - r) < box[0] or np.max(x + r) > box[1] or np.min(y - r) < box[2]
          or np.max(y + r) > box[3]):
        raise ValueError(f"particles reach outside the box {box}")
    floe = np.concatenate(fl)
    return Scene(x, y, r, floe, np.concatenate(bonds), info, d, rho_ice, rho_water, box,
                 types=np.ones_like(floe) if single_type else None,
                 bond_types=np.concatenate(btypes))


def read_include(path):
    """The numbers an include file written by Scene.write_include defines (equal-style
    variables), as a dict: hmin, h1, xlo1, ..."""
    out = {}
    with open(path) as f:
        for line in f:
            w = line.split()
            if len(w) == 4 and w[0] == "variable" and w[2] == "equal":
                out[w[1]] = float(w[3])
    return out
