"""3D slab floes: bonded close packings of spheres in layers, at their floating equilibrium.

Geometry (3d, x along the compression, y along the ridge line, z vertical, sea level z = 0):
each layer is a triangular lattice of spheres of diameter d in the x-y plane, rows along x
(spacing d) stacked d sin60 apart in y, odd rows shifted d/2 in x; layer k+1 sits sqrt(2/3) d
above layer k in the hollows of layer k, shifted (d/2, d sin60/3) in x-y (ABC stacking: a
face-centred cubic packing).  A slab of n layers is d + (n-1) sqrt(2/3) d thick.  Every row
starts within d/2 of the floe's left end (the row shifts are taken modulo d), so the floe ends
are flat to d/2 as in 2d.  Every pair of lattice neighbours (centres d apart) is bonded:
an interior sphere has 12 bonds, 6 in its layer and 3 to each neighbouring layer.

Along y the scene is periodic by default: ny rows (ny even, at least 4) fill a box of width
W = ny d sin60 exactly and bonds cross the boundary (minimum image).  With free lateral edges
the slab has ny rows and its width is d + (ny-1) d sin60, plus d sin60 / 3 with 2 layers and
2 d sin60 / 3 with 3 or more (the layers' shifts in y).
"""

import math

import numpy as np

from .build import SIN60, Scene, _check_floes, _scene_lines, float_shift

LAYER = math.sqrt(2.0 / 3.0)  # layer spacing of a close packing, in diameters


def layers_for_thickness(h, d):
    """Number of layers whose real thickness d + (n-1) sqrt(2/3) d is nearest to h."""
    return max(1, math.floor((h - d) / (d * LAYER) + 0.5) + 1)


def thickness_of_layers(n, d):
    """Real thickness (m) of n close-packed layers of spheres of diameter d."""
    return d + (n - 1) * d * LAYER


def submerged_volume(r, s):
    """Volume (m^3) below sea level of a sphere of radius r whose lowest point is s below it:
    the cap pi s^2 (3r - s) / 3."""
    s = np.clip(s, 0.0, 2.0 * r)
    return np.pi * s * s * (3.0 * r - s) / 3.0


def floating_offset(z, r, rho_ice, rho_water):
    """Vertical shift c that floats spheres at heights z + c:
    rho_w sum V_cap = rho_i sum 4/3 pi r^3, by bisection on the discrete spheres."""
    if rho_ice >= rho_water:
        raise ValueError(f"ice denser than water ({rho_ice} >= {rho_water} kg/m^3): it sinks")
    return float_shift(z, r, rho_ice * np.sum(4.0 / 3.0 * np.pi * r**3), rho_water,
                       submerged_volume)


def heave_stiffness(z, r, rho_water, g=9.81):
    """Vertical restoring stiffness (N/m) of spheres floating with centres at z: rho_w g times
    their waterplane area sum pi (r^2 - z^2) over the spheres that cut sea level."""
    cut = np.abs(z) < r
    return rho_water * g * float(np.sum(np.pi * (r[cut] ** 2 - z[cut] ** 2)))


def slab_lattice(m, ny, n, d, periodic):
    """Sites of a slab of n layers of ny rows of m spheres: centres (x, y, z) from the floe's
    lower left corner (first centre at (d/2, d/2, d/2)) and the (a, b) pairs of lattice
    neighbours, across y = 0 / W when periodic (W = ny d sin60)."""
    k, rest = np.divmod(np.arange(n * ny * m), ny * m)
    j, i = np.divmod(rest, m)
    shift = ((j % 2) * 0.5 + (k % 3) * 0.5) % 1.0  # row start in x, modulo d
    x = d / 2 + (i + shift) * d
    y = d / 2 + j * d * SIN60 + (k % 3) * d * SIN60 / 3
    z = d / 2 + k * d * LAYER
    width = ny * d * SIN60
    if periodic:
        y %= width
    idx = np.arange(n * ny * m).reshape(n, ny, m)
    pairs = []
    for dk in (0, 1):  # candidates in this and the next layer, within 2 sites and 1 row
        for dj in (-1, 0, 1):
            for di in range(-2, 3):
                a = idx[: n - dk]
                jj = np.arange(ny) + dj
                if periodic:
                    jj %= ny
                ok = (jj >= 0) & (jj < ny)
                ii = np.arange(m) + di
                oki = (ii >= 0) & (ii < m)
                a = a[:, ok][:, :, oki]
                b = idx[dk:][:, jj[ok]][:, :, ii[oki]]
                pairs.append(np.stack([a.ravel(), b.ravel()], 1))
    pairs = np.concatenate(pairs)
    pairs = pairs[pairs[:, 0] != pairs[:, 1]]
    dy = y[pairs[:, 1]] - y[pairs[:, 0]]
    if periodic:
        dy -= width * np.round(dy / width)
    dist = np.sqrt((x[pairs[:, 1]] - x[pairs[:, 0]]) ** 2 + dy**2
                   + (z[pairs[:, 1]] - z[pairs[:, 0]]) ** 2)
    pairs = np.sort(pairs[dist < 1.01 * d], axis=1)
    return x, y, z, np.unique(pairs, axis=0)


class Slabs(Scene):
    """Particles and bonds of a 3D scene of slab floes; y periodic unless `periodic` is False.
    The same groups and variables as the side view, with z vertical, plus the width."""

    def __init__(self, x, y, z, radius, floe, bonds, floes, diameter, rho_ice, rho_water, box,
                 periodic, types=None):
        super().__init__(x, y, radius, floe, bonds, floes, diameter, rho_ice, rho_water, box,
                         types)
        self.z, self.periodic = z, periodic
        self.width = box[3] - box[2] if periodic else max(f["width"] for f in floes)

    def write_data(self, path):
        """LAMMPS data file for atom_style hybrid sphere bond (3d; masses from the density)."""
        xlo, xhi, ylo, yhi, zlo, zhi = self.box
        ntypes = int(self.type.max())
        out = [f"LAMMPS data file: {len(self.floes)} 3d SEAICE slab floe(s), diameter "
               f"{self.diameter:g} m, rho_ice {self.rho_ice:g} kg/m^3, "
               f"{'periodic' if self.periodic else 'free'} in y (seaice build floes --width)", "",
               f"{len(self.x)} atoms", f"{len(self.bonds)} bonds", f"{ntypes} atom types",
               "1 bond types", "",
               f"{xlo:.10g} {xhi:.10g} xlo xhi", f"{ylo:.15g} {yhi:.15g} ylo yhi",
               f"{zlo:.10g} {zhi:.10g} zlo zhi", "", "Masses", ""]
        out += [f"{t} 1.0" for t in range(1, ntypes + 1)]
        out += ["", "Atoms # hybrid", ""]
        out += [f"{i + 1} {self.type[i]} {self.x[i]:.15g} {self.y[i]:.15g} {self.z[i]:.15g} "
                f"{2 * self.radius[i]:.15g} {self.rho_ice:.15g} {self.floe[i]}"
                for i in range(len(self.x))]
        if len(self.bonds):
            out += ["", "Bonds", ""]
            out += [f"{k + 1} 1 {a + 1} {b + 1}" for k, (a, b) in enumerate(self.bonds)]
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n")

    def write_include(self, path, data_name="the data file"):
        """LAMMPS include file: groups floe<k>, edge_left, edge_right, and equal-style
        variables of every floe's figures (masses per metre of ridge).  Include it right after
        read_data (the sphere masses 4/3 pi r^3 rho are read_data's own)."""
        out = [f"# SEAICE 3d slab scene for {data_name}: include right after read_data"]
        out += _scene_lines(self)
        out.append(f"variable slab_width equal {self.width:.15g}")
        out.append(f"variable periodic_y equal {int(self.periodic)}")
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n")

    def report(self):
        """Table of the floes' figures, one line per floe."""
        lines = [f"diameter {self.diameter:g} m, rho_ice {self.rho_ice:g}, rho_water "
                 f"{self.rho_water:g} kg/m^3; width {self.width:.4f} m "
                 f"({'periodic' if self.periodic else 'free edges'}); {len(self.x)} particles, "
                 f"{len(self.bonds)} bonds",
                 f"{'floe':>4} {'layers':>6} {'rows':>4} {'cols':>5} {'h (m)':>9} "
                 f"{'length (m)':>10} {'particles':>9} {'m (kg/m)':>11} {'draft (m)':>9} "
                 f"{'freeb. (m)':>10}"]
        for k, f in enumerate(self.floes, start=1):
            lines.append(f"{k:>4} {f['layers']:>6} {f['rows']:>4} {f['cols']:>5} {f['h']:>9.4f} "
                         f"{f['xhi'] - f['xlo']:>10.4f} {f['particles']:>9} {f['mass']:>11.2f} "
                         f"{f['draft']:>9.4f} {f['freeboard']:>10.4f}")
        return "\n".join(lines)


def _shift_to_gap(xa, ya, za, ra, xb, yb, zb, rb, gap, width):
    """Shift along x that leaves particles b (to the right) `gap` from particles a at the
    closest: max over pairs of sqrt((r_a + r_b + gap)^2 - dy^2 - dz^2) - (x_b - x_a), over the
    pairs that can touch (minimum image in y when `width` is given)."""
    near_a = xa > xa.max() - 2.5 * ra.max()
    near_b = xb < xb.min() + 2.5 * rb.max()
    xa, ya, za, ra = xa[near_a], ya[near_a], za[near_a], ra[near_a]
    xb, yb, zb, rb = xb[near_b], yb[near_b], zb[near_b], rb[near_b]
    dy = yb[None, :] - ya[:, None]
    if width is not None:
        dy -= width * np.round(dy / width)
    reach = (ra[:, None] + rb[None, :] + gap) ** 2 - dy**2 - (zb[None, :] - za[:, None]) ** 2
    ok = reach > 0
    need = np.sqrt(reach[ok]) - (xb[None, :] - xa[:, None])[ok]
    return float(need.max()) if need.size else 0.0


def rows_for_width(width, d, periodic):
    """Rows along y: the even number >= 4 nearest width / (d sin60) when periodic, else the
    number whose extent d + (ny-1) d sin60 is nearest the width (at least 1)."""
    if periodic:
        return max(4, 2 * math.floor(width / (2 * d * SIN60) + 0.5))
    return max(1, math.floor((width - d) / (d * SIN60) + 0.5) + 1)


def slab_floes(floes, width, diameter=None, rows=None, rho_ice=917.0, rho_water=1025.0,
               poly=0.0, seed=None, box=None, zlim=(-10.0, 10.0), periodic=True,
               single_type=False):
    """Build a 3D scene of slab floes given as (x0, length, h) tuples (m), all `width` wide in
    y; x0 = '+G' puts a floe's closest particle G from the floe before it (the ends are
    staggered, so the floe's xlo lies up to d/2 closer than xhi + G).

    Give `diameter` d (m), or `rows`: the number of layers across the thinnest floe, which
    sets d = hmin / (1 + (rows-1) sqrt(2/3)).  `poly` p > 0 draws radii uniformly in
    [r(1-p), r(1+p)] on the same lattice sites.  Each floe floats at its own equilibrium
    (floating_offset, sphere caps).  `box` (xlo, xhi, zlo, zhi) defaults to 2 d beyond the
    floes in x and `zlim`, widened to 4 d beyond the particles, in z; y is [0, W] periodic, or
    2 d beyond the particles with free lateral edges (`periodic` False).
    """

    d = _check_floes(floes, diameter, rows, poly, thickness_of_layers)
    if width <= 0:
        raise ValueError(f"width must be > 0, got {width}")
    ny = rows_for_width(width, d, periodic)
    rng = np.random.default_rng(seed)
    xs, ys, zs, rs, fl, bonds, info = [], [], [], [], [], [], []
    count = 0
    for k, (x0, length, h) in enumerate(floes, start=1):
        n = layers_for_thickness(h, d)
        m = max(1, math.floor((length - 1.5 * d) / d + 0.5) + 1)
        x, y, z, pairs = slab_lattice(m, ny, n, d, periodic)
        r = np.full(len(x), d / 2)
        if poly > 0:
            r = rng.uniform(d / 2 * (1 - poly), d / 2 * (1 + poly), len(x))
        z = z + floating_offset(z, r, rho_ice, rho_water)
        if isinstance(x0, str):  # the smallest surface gap to the floe before is G
            gap = float(x0[1:])
            x = x + info[-1]["xhi"] + gap - d / 2
            x = x + _shift_to_gap(xs[-1], ys[-1], zs[-1], rs[-1], x, y, z, r, gap,
                                  ny * d * SIN60 if periodic else None)
        else:
            x = x + x0
        ext = float(np.max(y + r) - np.min(y - r))
        w = ny * d * SIN60 if periodic else ext
        info.append(dict(layers=n, rows=ny, cols=m, h=thickness_of_layers(n, d),
                         particles=len(x), width=w,
                         mass=rho_ice * float(np.sum(4.0 / 3.0 * np.pi * r**3)) / w,
                         draft=float(-np.min(z - r)), freeboard=float(np.max(z + r)),
                         xlo=float(np.min(x - r)), xhi=float(np.max(x + r))))
        xs.append(x), ys.append(y), zs.append(z), rs.append(r), fl.append(np.full(len(x), k))
        bonds.append(pairs + count)
        count += len(x)
    spans = sorted((f["xlo"], f["xhi"], k) for k, f in enumerate(info, start=1))
    for (_, hi, a), (lo, _, b) in zip(spans, spans[1:]):  # a '+G' floe interleaves its ends
        if lo < hi and not (b == a + 1 and isinstance(floes[b - 1][0], str)):
            raise ValueError(f"floes {a} and {b} overlap ({lo:g} < {hi:g} m): move their X0")
    x, y, z, r = (np.concatenate(v) for v in (xs, ys, zs, rs))
    if periodic:
        yb = (0.0, ny * d * SIN60)
    else:
        yb = (float(np.min(y - r)) - 2 * d, float(np.max(y + r)) + 2 * d)
    if box is None:
        box = (float(np.min(x - r)) - 2 * d, float(np.max(x + r)) + 2 * d,
               min(zlim[0], float(np.min(z - r)) - 4 * d),
               max(zlim[1], float(np.max(z + r)) + 4 * d))
    elif (np.min(x - r) < box[0] or np.max(x + r) > box[1] or np.min(z - r) < box[2]
          or np.max(z + r) > box[3]):
        raise ValueError(f"particles reach outside the box {box}")
    floe = np.concatenate(fl)
    return Slabs(x, y, z, r, floe, np.concatenate(bonds), info, d, rho_ice, rho_water,
                 (box[0], box[1], yb[0], yb[1], box[2], box[3]), periodic,
                 types=np.ones_like(floe) if single_type else None)
