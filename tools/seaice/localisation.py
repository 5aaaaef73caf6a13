"""Localisation of deformation in a plan-view floe field: a coarse-grained strain-rate field
from the floes' velocities (or displacements over an interval), the share of the ice area that
carries half the deformation, and the orientation and width of deformation bands; the ice
thickness distribution g(h) and the ridged area fraction.

Sea-ice conventions: divergence eps_I = du/dx + dv/dy, maximum shear rate
eps_II = sqrt((du/dx - dv/dy)^2 + (du/dy + dv/dx)^2), total deformation
eps_tot = sqrt(eps_I^2 + eps_II^2) (1/s)."""

import math

import numpy as np


def _wrap(d, period):
    return d if period is None else d - period * np.round(d / period)


def strain_rate_field(x, y, u, v, area, box, periodic=(False, False), cell=100.0, width=None,
                      cover=0.3):
    """The coarse-grained strain rate on a grid of square cells of about `cell` (m) over the
    box (lx, ly) from 0: each node's velocity is the area-weighted Gaussian average (standard
    deviation `width`, default the cell) of the floes' velocities (u, v) (m/s) at (x, y) of
    area `area` (m^2), the minimum image along a periodic axis; its gradient by central
    differences (wrapped along a periodic axis, one-sided at an open edge).  A node is ice where
    the kernel's area fraction (the floes' area under the kernel over the kernel's) is at least
    `cover`.  Returns a dict of 2-d arrays [iy, ix]: xc, yc (node positions, m), ice (bool),
    dudx, dudy, dvdx, dvdy, div, shear, total (1/s), and the spacings dx, dy (m)."""
    x, y, u, v, area = (np.asarray(a, float) for a in (x, y, u, v, area))
    lx, ly = box
    nx, ny = max(2, int(round(lx / cell))), max(2, int(round(ly / cell)))
    dx, dy = lx / nx, ly / ny
    xc = (np.arange(nx) + 0.5) * dx
    yc = (np.arange(ny) + 0.5) * dy
    s = float(width or cell)
    px = lx if periodic[0] else None
    py = ly if periodic[1] else None
    wsum = np.zeros((ny, nx))
    usum = np.zeros((ny, nx))
    vsum = np.zeros((ny, nx))
    # kernel factors per axis: exp(-(dx^2 + dy^2)/2s^2) = ex * ey, floes within 4 s only
    ex = np.exp(-0.5 * (_wrap(xc[:, None] - x[None, :], px) / s) ** 2)  # [nx, n]
    for k in range(ny):
        ey = np.exp(-0.5 * (_wrap(yc[k] - y, py) / s) ** 2)
        near = ey > 3e-4
        w = ex[:, near] * (ey[near] * area[near])[None, :]
        wsum[k] = w.sum(axis=1)
        usum[k] = w @ u[near]
        vsum[k] = w @ v[near]
    with np.errstate(invalid="ignore", divide="ignore"):
        uc, vc = usum / wsum, vsum / wsum
    ice = wsum / (2.0 * math.pi * s * s) >= cover
    uc = np.where(ice, uc, np.nan)
    vc = np.where(ice, vc, np.nan)

    def grad(f, axis, h, per):
        if per:
            return (np.roll(f, -1, axis) - np.roll(f, 1, axis)) / (2.0 * h)
        return np.gradient(f, h, axis=axis)

    dudx, dvdx = (grad(f, 1, dx, periodic[0]) for f in (uc, vc))
    dudy, dvdy = (grad(f, 0, dy, periodic[1]) for f in (uc, vc))
    div = dudx + dvdy
    shear = np.hypot(dudx - dvdy, dudy + dvdx)
    total = np.hypot(div, shear)
    ice &= np.isfinite(total)
    X, Y = np.meshgrid(xc, yc)
    return dict(xc=X, yc=Y, ice=ice, dudx=dudx, dudy=dudy, dvdx=dvdx, dvdy=dvdy, div=div,
                shear=shear, total=np.where(ice, total, np.nan), dx=dx, dy=dy)


def half_share(total, ice, area=None):
    """Share of the ice (nodes of equal area, or items of the given `area`) that carries half
    of the summed deformation (rate times area): sorted from the most deforming down, the
    share of the area whose sum first reaches half the total (0.5 for deformation spread
    evenly, small when a few cells or floes carry it)."""
    sel = np.asarray(ice, bool)
    e = np.asarray(total, float)[sel]
    a = np.ones_like(e) if area is None else np.asarray(area, float)[sel]
    o = np.argsort(e)[::-1]
    e, a = e[o], a[o]
    if len(e) == 0 or np.sum(e * a) <= 0:
        return math.nan
    c = np.cumsum(e * a)
    k = int(np.searchsorted(c, 0.5 * c[-1]))
    # interpolated within the node (floe) that crosses half
    before = c[k - 1] if k > 0 else 0.0
    covered = (a[:k].sum() + a[k] * (0.5 * c[-1] - before) / (e[k] * a[k]))
    return float(covered / a.sum())


def neighbour_pairs(x, y, r, box, periodic=(False, False), gap=10.0):
    """The ordered pairs (i, j), i != j, of floes whose centres are closer than r_i + r_j +
    gap, found through square bins of side 2 max(r) + gap; the minimum image along a periodic
    axis of the box (lx, ly).  Returns (i, j, dx, dy), d = x_j - x_i."""
    x, y, r = (np.asarray(a, float) for a in (x, y, r))
    cut = 2.0 * float(r.max()) + gap
    bins, sizes = [], []
    for c, length, per in ((x, box[0], periodic[0]), (y, box[1], periodic[1])):
        if per:
            n = max(1, int(length // cut))
            b = np.floor(np.mod(c, length) / (length / n)).astype(int) % n
        else:
            n = int((c.max() - c.min()) // cut) + 1
            b = np.minimum(((c - c.min()) // cut).astype(int), n - 1)
        bins.append(b)
        sizes.append(n)
    cell = bins[1] * sizes[0] + bins[0]
    order = np.argsort(cell, kind="stable")
    first = np.searchsorted(cell[order], np.arange(sizes[0] * sizes[1] + 1))
    out = [[], [], [], []]
    offsets = {(ox % sizes[0] if periodic[0] else ox, oy % sizes[1] if periodic[1] else oy)
               for ox in (-1, 0, 1) for oy in (-1, 0, 1)}
    for ox, oy in offsets:
        bx, by = bins[0] + ox, bins[1] + oy
        bx = bx % sizes[0] if periodic[0] else bx
        by = by % sizes[1] if periodic[1] else by
        ok = (bx >= 0) & (bx < sizes[0]) & (by >= 0) & (by < sizes[1])
        i = np.nonzero(ok)[0]
        c = by[ok] * sizes[0] + bx[ok]
        count = first[c + 1] - first[c]
        ii = np.repeat(i, count)
        within = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
        jj = order[np.repeat(first[c], count) + within]
        dx = _wrap(x[jj] - x[ii], box[0] if periodic[0] else None)
        dy = _wrap(y[jj] - y[ii], box[1] if periodic[1] else None)
        near = (ii != jj) & (np.hypot(dx, dy) < r[ii] + r[jj] + gap)
        for k, a in enumerate((ii, jj, dx, dy)):
            out[k].append(a[near])
    return tuple(np.concatenate(a) for a in out)


def floe_strain_rate(x, y, u, v, r, box, periodic=(False, False), gap=10.0):
    """Each floe's strain rate from its neighbours, without a grid: the velocity gradient L
    that fits u_j - u_c = L (x_j - x_c) in the area-weighted least squares over the floe and
    the floes whose rims lie within `gap` (m) of its rim (neighbour_pairs: its touching
    neighbours for a small gap), about their area-weighted centre c; the minimum image along
    a periodic axis of the box (lx, ly).  Floes with fewer than three neighbours (two give a
    fit that noise in the direction across them blows up: in a compressed field those floes
    held a tenth of the deformation on 1% of the floes), or with neighbours nearly in a line,
    get nan.  Returns a dict of per-floe arrays dudx, dudy, dvdx, dvdy, div,
    shear, total (1/s; the conventions of strain_rate_field) and neighbours (their number)."""
    x, y, u, v, r = (np.asarray(a, float) for a in (x, y, u, v, r))
    n = len(x)
    a = np.pi * r * r
    i, j, dx, dy = neighbour_pairs(x, y, r, box, periodic, gap)
    w = a[j]
    du, dv = u[j] - u[i], v[j] - v[i]

    def total(f):  # sum over each floe's neighbours (the floe itself adds 0: d = 0)
        return np.bincount(i, weights=w * f, minlength=n)

    sw = a + np.bincount(i, weights=w, minlength=n)
    m = {k: total(f) / sw for k, f in (("x", dx), ("y", dy), ("u", du), ("v", dv))}
    cov = {p + q: total(fp * fq) / sw - m[p] * m[q]
           for p, fp in (("x", dx), ("y", dy), ("u", du), ("v", dv))
           for q, fq in (("x", dx), ("y", dy))}
    det = cov["xx"] * cov["yy"] - cov["xy"] ** 2
    # a fit needs a spread in both directions: det against the squared spread's scale
    count = np.bincount(i, minlength=n)
    ok = (det > 1e-6 * (cov["xx"] + cov["yy"]) ** 2) & (count >= 3)
    out = {}
    with np.errstate(invalid="ignore", divide="ignore"):
        inv = (cov["yy"] / det, -cov["xy"] / det, cov["xx"] / det)
        for f, row in (("u", ("dudx", "dudy")), ("v", ("dvdx", "dvdy"))):
            out[row[0]] = np.where(ok, cov[f + "x"] * inv[0] + cov[f + "y"] * inv[1], np.nan)
            out[row[1]] = np.where(ok, cov[f + "x"] * inv[1] + cov[f + "y"] * inv[2], np.nan)
    out["div"] = out["dudx"] + out["dvdy"]
    out["shear"] = np.hypot(out["dudx"] - out["dvdy"], out["dudy"] + out["dvdx"])
    out["total"] = np.hypot(out["div"], out["shear"])
    out["neighbours"] = count
    return out


def floe_raster(x, y, r, values, box, periodic=(False, False), spacing=20.0):
    """Per-floe values drawn on a grid of square cells of about `spacing` (m) over the box
    (lx, ly) from 0: a node takes the value of the floe that covers it (of several, the one
    whose centre is nearest in units of its radius); a node no floe covers, or whose floe's
    value is nan, is not ice.  Returns a dict as strain_rate_field's with xc, yc, ice, total,
    dx, dy (for bands() and the pictures)."""
    x, y, r, values = (np.asarray(a, float) for a in (x, y, r, values))
    lx, ly = box
    nx, ny = max(2, int(round(lx / spacing))), max(2, int(round(ly / spacing)))
    dx, dy = lx / nx, ly / ny
    best = np.full((ny, nx), np.inf)
    val = np.full((ny, nx), np.nan)
    for xi, yi, ri, vi in zip(x, y, r, values):
        ix = np.arange(int(math.floor((xi - ri) / dx - 0.5)), int(math.ceil((xi + ri) / dx)))
        iy = np.arange(int(math.floor((yi - ri) / dy - 0.5)), int(math.ceil((yi + ri) / dy)))
        if not periodic[0]:
            ix = ix[(ix >= 0) & (ix < nx)]
        if not periodic[1]:
            iy = iy[(iy >= 0) & (iy < ny)]
        if len(ix) == 0 or len(iy) == 0:
            continue
        q = (((ix + 0.5) * dx - xi)[None, :] ** 2
             + ((iy + 0.5) * dy - yi)[:, None] ** 2) / (ri * ri)
        jx, jy = np.mod(ix, nx), np.mod(iy, ny)
        sub = best[np.ix_(jy, jx)]
        take = (q < 1.0) & (q < sub)
        best[np.ix_(jy, jx)] = np.where(take, q, sub)
        vs = val[np.ix_(jy, jx)]
        val[np.ix_(jy, jx)] = np.where(take, vi, vs)
    ice = np.isfinite(val)
    X, Y = np.meshgrid((np.arange(nx) + 0.5) * dx, (np.arange(ny) + 0.5) * dy)
    return dict(xc=X, yc=Y, ice=ice, total=val, dx=dx, dy=dy)


def floe_localisation(x, y, u, v, r, box, periodic=(False, False), gap=10.0, spacing=20.0):
    """The figures of localisation() from per-floe strain rates (floe_strain_rate with `gap`):
    the half share over the floes' areas, the bands from the floes' values on a grid of
    `spacing` (floe_raster).  Returns (the raster field with the per-floe arrays under
    'floes', the figures dict)."""
    rate = floe_strain_rate(x, y, u, v, r, box, periodic, gap)
    ok = np.isfinite(rate["total"])
    fld = floe_raster(x, y, r, rate["total"], box, periodic, spacing)
    fld["floes"] = rate
    angle, aniso, wid = bands(fld, periodic)
    figs = dict(half_share=half_share(rate["total"], ok, np.pi * np.asarray(r, float) ** 2),
                band_angle=angle, band_anisotropy=aniso, band_width=wid,
                mean_total=float(np.mean(rate["total"][ok])) if ok.any() else math.nan)
    return fld, figs


def _lobe(c, centre):
    """The nodes connected to `centre` (4-neighbours) where c >= c[centre] / 2."""
    above = c >= 0.5 * c[centre]
    lobe = np.zeros_like(above)
    lobe[centre] = True
    while True:
        grow = lobe.copy()
        grow[1:, :] |= lobe[:-1, :]
        grow[:-1, :] |= lobe[1:, :]
        grow[:, 1:] |= lobe[:, :-1]
        grow[:, :-1] |= lobe[:, 1:]
        grow &= above
        if np.array_equal(grow, lobe):
            return lobe
        lobe = grow


def bands(field, periodic=(False, False)):
    """Orientation and width of the deformation bands of a strain_rate_field: from the
    autocorrelation of eps_tot less its mean over the ice (0 off the ice; zero-padded along an
    open axis, wrapped along a periodic one), its central lobe above half its peak.  Returns
    (angle of the lobe's major axis in degrees from +x, in (-90, 90]; anisotropy
    (l1 - l2)/(l1 + l2) of the lobe's second moments, 0 isotropic, towards 1 a band; width: the
    full width at half maximum of the autocorrelation across that axis (m)).  A single band
    of uniform deformation of width w covering a fraction f of the ice gives w (1 - f)."""
    ice = field["ice"]
    e = np.where(ice, field["total"], 0.0)
    if not ice.any():
        return math.nan, math.nan, math.nan
    g = np.where(ice, e - e[ice].mean(), 0.0)
    ny, nx = g.shape
    py, px = (0 if periodic[1] else ny), (0 if periodic[0] else nx)
    gp = np.pad(g, ((0, py), (0, px)))
    f = np.fft.rfft2(gp)
    c = np.fft.fftshift(np.fft.irfft2(f * np.conj(f), s=gp.shape))
    cy, cx = gp.shape[0] // 2, gp.shape[1] // 2
    if c[cy, cx] <= 0:
        return math.nan, math.nan, math.nan
    lobe = _lobe(c, (cy, cx))
    iy, ix = np.nonzero(lobe)
    ox, oy = (ix - cx) * field["dx"], (iy - cy) * field["dy"]
    w = c[iy, ix]
    m = np.array([[np.sum(w * ox * ox), np.sum(w * ox * oy)],
                  [np.sum(w * ox * oy), np.sum(w * oy * oy)]]) / w.sum()
    lam, vec = np.linalg.eigh(m)
    angle = math.degrees(math.atan2(vec[1, 1], vec[0, 1]))
    angle = angle - 180 if angle > 90 else angle + 180 if angle <= -90 else angle
    aniso = float((lam[1] - lam[0]) / (lam[1] + lam[0])) if lam.sum() > 0 else math.nan
    # across the major axis: the first half-maximum crossing, bilinear samples on both sides
    nxv, nyv = vec[0, 0], vec[1, 0]
    step = 0.25 * min(field["dx"], field["dy"])
    half = []
    for sign in (1.0, -1.0):
        prev, sprev = c[cy, cx], 0.0
        s = step
        while True:
            fx = cx + sign * s * nxv / field["dx"]
            fy = cy + sign * s * nyv / field["dy"]
            if not (0 <= fx < gp.shape[1] - 1 and 0 <= fy < gp.shape[0] - 1):
                half.append(math.nan)
                break
            x0, y0 = int(fx), int(fy)
            tx, ty = fx - x0, fy - y0
            val = ((1 - tx) * (1 - ty) * c[y0, x0] + tx * (1 - ty) * c[y0, x0 + 1]
                   + (1 - tx) * ty * c[y0 + 1, x0] + tx * ty * c[y0 + 1, x0 + 1])
            if val < 0.5 * c[cy, cx]:
                half.append(sprev + (prev - 0.5 * c[cy, cx]) / (prev - val) * (s - sprev))
                break
            prev, sprev = val, s
            s += step
    return angle, aniso, float(half[0] + half[1])


def localisation(x, y, u, v, area, box, periodic=(False, False), cell=100.0, width=None):
    """Figures of one velocity (or displacement-rate) field: the strain_rate_field and a dict
    with half_share, band_angle, band_anisotropy, band_width (m) and the mean eps_tot (1/s)."""
    fld = strain_rate_field(x, y, u, v, area, box, periodic, cell, width)
    angle, aniso, wid = bands(fld, periodic)
    figs = dict(half_share=half_share(fld["total"], fld["ice"]), band_angle=angle,
                band_anisotropy=aniso, band_width=wid,
                mean_total=float(np.nanmean(fld["total"][fld["ice"]])))
    return fld, figs


def thickness_distribution(h, r, bins):
    """Area-weighted thickness distribution g(h) (1/m) of floes of thickness h and radius r:
    the area fraction per unit thickness in each of `bins` (edges, m)."""
    h, r = np.asarray(h, float), np.asarray(r, float)
    a = np.pi * r * r
    hist, edges = np.histogram(h, bins=bins, weights=a)
    return hist / (a.sum() * np.diff(edges))


def ridged_fraction(h, r, h0, rtol=1e-9):
    """Share of the floe area whose thickness is above its start h0 (ridged ice)."""
    h, r, h0 = (np.asarray(a, float) for a in (h, r, h0))
    a = np.pi * r * r
    return float(a[h > h0 * (1 + rtol)].sum() / a.sum())


def _circular_mean_angle(angles):
    """Mean of axial angles (degrees, period 180) in (-90, 90]."""
    a = np.radians(2.0 * np.asarray(angles, float))
    a = a[np.isfinite(a)]
    if len(a) == 0:
        return math.nan
    m = math.degrees(math.atan2(np.sin(a).mean(), np.cos(a).mean())) / 2.0
    return m + 180 if m <= -90 else m


def run_record(frames, strains, period, cell=200.0, window=0.02, start=0.15, gap=None,
               spacing=20.0):
    """Localisation over a run's snapshots (snapshot.read_dump frames with id, xu, yu, radius;
    `strains` the imposed strain of each frame): from `start` on, the floes' displacements over
    windows of at least `window` of imposed strain, per unit of that strain (a deformation
    rate per unit imposed strain, dimensionless), through localisation() on cells of `cell`
    (m; kernel width cell / 2), or, with a `gap` (m), through floe_localisation() (each floe's
    rate from its neighbours within that gap, the bands on a raster of `spacing`).
    period = (px, py), None along an open axis (the field's extent
    there is taken from the window's first frame).  Returns (a dict of arrays over the windows:
    strain (the window's end), half_share, band_angle, band_anisotropy, band_width; the last
    window's field; its first frame's x, y (as gridded))."""
    strains = np.asarray(strains, float)
    out = {k: [] for k in ("strain", "half_share", "band_angle", "band_anisotropy",
                           "band_width", "mean_total")}
    last = None
    k = int(np.searchsorted(strains, start))
    while k < len(frames) - 1:
        m = k + 1
        while m < len(frames) - 1 and strains[m] - strains[k] < window:
            m += 1
        de = strains[m] - strains[k]
        if de <= 0:
            break
        a, b = frames[k][1], frames[m][1]
        ia, ib = np.argsort(a["id"]), np.argsort(b["id"])
        if not np.array_equal(a["id"][ia], b["id"][ib]):
            raise ValueError("run_record: frames with different floes")
        r = a["radius"][ia]
        pos, box = [], []
        for c, p in (("xu", period[0]), ("yu", period[1])):
            v = a[c][ia]
            if p is None:
                lo = float(np.min(v - r))
                pos.append(v - lo)
                box.append(float(np.max(v + r)) - lo)
            else:
                pos.append(np.mod(v, p))
                box.append(float(p))
        u = (b["xu"][ib] - a["xu"][ia]) / de
        w = (b["yu"][ib] - a["yu"][ia]) / de
        per = (period[0] is not None, period[1] is not None)
        if gap is None:
            fld, figs = localisation(pos[0], pos[1], u, w, np.pi * r * r, tuple(box), per, cell,
                                     cell / 2)
        else:
            fld, figs = floe_localisation(pos[0], pos[1], u, w, r, tuple(box), per, gap,
                                          spacing)
        out["strain"].append(strains[m])
        for key in ("half_share", "band_angle", "band_anisotropy", "band_width", "mean_total"):
            out[key].append(figs[key])
        last = (fld, pos)
        k = m
    return {key: np.array(v) for key, v in out.items()}, last


def summary(record):
    """Median half share, mean band angle (axial), median anisotropy and width of a
    run_record, the quartiles over its windows of the half share and the width
    (half_share_q25, ..., band_width_q75), and the median of the mean deformation (per unit
    imposed strain: about 1 where the ice takes up the imposed strain through its depth);
    nan when empty."""
    keys = ("half_share_q25", "half_share_q75", "band_width_q25", "band_width_q75")
    if len(record["strain"]) == 0:
        return dict(half_share=math.nan, band_angle=math.nan, band_anisotropy=math.nan,
                    band_width=math.nan, mean_total=math.nan, windows=0,
                    **{k: math.nan for k in keys})
    q = {f"{k}_q{p}": float(np.nanpercentile(record[k], p))
         for k in ("half_share", "band_width") for p in (25, 75)}
    return dict(half_share=float(np.nanmedian(record["half_share"])),
                band_angle=_circular_mean_angle(record["band_angle"]),
                band_anisotropy=float(np.nanmedian(record["band_anisotropy"])),
                band_width=float(np.nanmedian(record["band_width"])),
                mean_total=float(np.nanmedian(record["mean_total"])),
                windows=len(record["strain"]), **q)


CELLS = (100.0, 200.0, 400.0)  # coarse-graining cells of a run's figures (m): D_max / 2 to 2 D_max
GAPS = (10.0, 100.0, 200.0)  # per-floe neighbourhoods (m): touching neighbours to 2 shells


def run_figures(frames, strains, period, start, window=0.02, cells=CELLS, gaps=GAPS, main=200.0,
                main_gap=10.0):
    """The localisation figures of a run for its figures dict: per cell size c, loc_half_c,
    loc_angle_c, loc_aniso_c, loc_width_c (the summary of run_record from `start`; with the
    quartiles over the windows loc_half_q25_c, loc_half_q75_c, loc_width_q25_c,
    loc_width_q75_c), and loc_*
    without the suffix for the `main` cell; per neighbourhood gap g of the per-floe rates the
    same as loc_half_fg, ... and floe_loc_* for `main_gap`.  Returns (figures, the main cell's
    last window (field, positions) or None, the main gap's)."""
    figs, last, last_floe = {}, None, None
    for tag, c, g in ([(f"_{c:g}", c, None) for c in cells]
                      + [(f"_f{g:g}", main, g) for g in gaps]):
        rec, lw = run_record(frames, strains, period, c, window, start, g)
        s = summary(rec)
        figs.update({"loc_half" + tag: s["half_share"], "loc_angle" + tag: s["band_angle"],
                     "loc_aniso" + tag: s["band_anisotropy"], "loc_width" + tag: s["band_width"],
                     "loc_half_q25" + tag: s["half_share_q25"],
                     "loc_half_q75" + tag: s["half_share_q75"],
                     "loc_width_q25" + tag: s["band_width_q25"],
                     "loc_width_q75" + tag: s["band_width_q75"],
                     "loc_mean" + tag: s["mean_total"]})
        if tag in (f"_{main:g}", f"_f{main_gap:g}"):
            pre = "loc_" if g is None else "floe_loc_"
            figs.update({pre + "half": s["half_share"], pre + "angle": s["band_angle"],
                         pre + "aniso": s["band_anisotropy"], pre + "width": s["band_width"],
                         pre + "windows": s["windows"]})
            if g is None:
                last = lw
            else:
                last_floe = lw
    return figs, last, last_floe


def picture_fields(figs, last, last_floe):
    """The deformation columns of snapshot.strain_panels for a run's figures (run_figures'
    loc_* and floe_loc_*) and its last windows (run_figures' second and third values)."""
    out = []
    if last is not None:
        out.append((last[0], f"grid of {last[0]['dx']:.0f} m: half the deformation on "
                    f"{figs['loc_half']:.2f} of the ice, bands {figs['loc_angle']:.0f} deg, "
                    f"{figs['loc_width']:.0f} m"))
    if last_floe is not None:
        out.append((last_floe[0], f"per floe: half on {figs['floe_loc_half']:.2f}, bands "
                    f"{figs['floe_loc_angle']:.0f} deg, {figs['floe_loc_width']:.0f} m"))
    return out


def thickness_record(frames, box_area):
    """Per frame (with radius and d_thickness): the ice volume sum pi r^2 h (m^3), floe area
    sum pi r^2 (m^2), the area-weighted mean thickness V / A (m), the volume balance's V_0 /
    box_area (m; box_area per frame, the thickness the first frame's volume would have spread
    over the whole box), and the ridged area fraction (thicker than in the first frame)."""
    h0 = frames[0][1]["d_thickness"][np.argsort(frames[0][1]["id"])]
    out = {k: [] for k in ("volume", "area", "mean_h", "balance_h", "ridged")}
    for (_, f), ab in zip(frames, box_area):
        o = np.argsort(f["id"])
        r, h = f["radius"][o], f["d_thickness"][o]
        a = np.pi * r * r
        out["volume"].append(float(np.sum(a * h)))
        out["area"].append(float(a.sum()))
        out["mean_h"].append(out["volume"][-1] / out["area"][-1])
        out["balance_h"].append(out["volume"][0] / ab)
        out["ridged"].append(ridged_fraction(h, r, h0))
    return {k: np.array(v) for k, v in out.items()}
