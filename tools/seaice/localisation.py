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


def half_share(total, ice):
    """Share of the ice nodes (equal areas) that carry half of the summed deformation: sorted
    from the most deforming down, the fraction of them whose sum first reaches half the total
    (0.5 for deformation spread evenly, small when a few cells carry it)."""
    e = np.sort(np.asarray(total)[np.asarray(ice)])[::-1]
    if len(e) == 0 or e.sum() <= 0:
        return math.nan
    c = np.cumsum(e)
    k = int(np.searchsorted(c, 0.5 * c[-1]))
    # interpolated within the node that crosses half
    before = c[k - 1] if k > 0 else 0.0
    return float((k + (0.5 * c[-1] - before) / e[k]) / len(e))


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


def run_record(frames, strains, period, cell=200.0, window=0.02, start=0.15):
    """Localisation over a run's snapshots (snapshot.read_dump frames with id, xu, yu, radius;
    `strains` the imposed strain of each frame): from `start` on, the floes' displacements over
    windows of at least `window` of imposed strain, per unit of that strain (a deformation
    rate per unit imposed strain, dimensionless), through localisation() on cells of `cell`
    (m; kernel width cell / 2).  period = (px, py), None along an open axis (the field's extent
    there is taken from the window's first frame).  Returns (a dict of arrays over the windows:
    strain (the window's end), half_share, band_angle, band_anisotropy, band_width; the last
    window's field; its first frame's x, y (as gridded))."""
    strains = np.asarray(strains, float)
    out = {k: [] for k in ("strain", "half_share", "band_angle", "band_anisotropy",
                           "band_width")}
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
        fld, figs = localisation(pos[0], pos[1], u, w, np.pi * r * r, tuple(box),
                                 (period[0] is not None, period[1] is not None), cell, cell / 2)
        out["strain"].append(strains[m])
        for key in ("half_share", "band_angle", "band_anisotropy", "band_width"):
            out[key].append(figs[key])
        last = (fld, pos)
        k = m
    return {key: np.array(v) for key, v in out.items()}, last


def summary(record):
    """Median half share, mean band angle (axial), median anisotropy and width of a
    run_record (nan when empty)."""
    if len(record["strain"]) == 0:
        return dict(half_share=math.nan, band_angle=math.nan, band_anisotropy=math.nan,
                    band_width=math.nan, windows=0)
    return dict(half_share=float(np.nanmedian(record["half_share"])),
                band_angle=_circular_mean_angle(record["band_angle"]),
                band_anisotropy=float(np.nanmedian(record["band_anisotropy"])),
                band_width=float(np.nanmedian(record["band_width"])),
                windows=len(record["strain"]))


CELLS = (100.0, 200.0, 400.0)  # coarse-graining cells of a run's figures (m): D_max / 2 to 2 D_max


def run_figures(frames, strains, period, start, window=0.02, cells=CELLS, main=200.0):
    """The localisation figures of a run for its figures dict: per cell size c, loc_half_c,
    loc_angle_c, loc_aniso_c, loc_width_c (the summary of run_record from `start`), and loc_*
    without the suffix for the `main` cell; returns (figures, the main cell's last window (field,
    positions) or None)."""
    figs, last = {}, None
    for c in cells:
        rec, lw = run_record(frames, strains, period, c, window, start)
        s = summary(rec)
        tag = f"_{c:g}"
        figs.update({"loc_half" + tag: s["half_share"], "loc_angle" + tag: s["band_angle"],
                     "loc_aniso" + tag: s["band_anisotropy"], "loc_width" + tag: s["band_width"]})
        if c == main:
            figs.update(loc_half=s["half_share"], loc_angle=s["band_angle"],
                        loc_aniso=s["band_anisotropy"], loc_width=s["band_width"],
                        loc_windows=s["windows"])
            last = lw
    return figs, last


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
