"""Figures of stress records (peak, post-failure level) and power-law fits with confidence
intervals (Student t quantiles computed here: numpy only)."""

import json
import math

import numpy as np


def peak(x, y):
    """The peak: the largest y and the x where it is first reached. Returns (y_peak, x_peak)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(y) == 0:
        raise ValueError("empty record")
    i = int(np.argmax(y))
    return float(y[i]), float(x[i])


def post_failure_level(x, y, fraction=0.5, offset=None):
    """Post-failure level: the median of y over the part of the record after failure, which
    starts at the first sample after the peak where y < fraction * y_peak, or, when `offset`
    is given, at the first sample with x >= x_peak + offset; it runs to the end of the record.
    Returns (level, x_start); (nan, nan) when the record has no such part (no failure seen)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    i = int(np.argmax(y))
    if offset is None:
        after = np.flatnonzero(y[i:] < fraction * y[i])
    else:
        after = np.flatnonzero(x[i:] >= x[i] + offset)
    if len(after) == 0:
        return math.nan, math.nan
    start = i + int(after[0])
    return float(np.median(y[start:])), float(x[start])


def ridging(x, y, fraction=0.5, offset=None):
    """Figures of a stress (or force) record y(x): peak, x_peak, level (post_failure_level),
    x_level (where that part starts) and drop_ratio = peak / level."""
    p, xp = peak(x, y)
    level, xs = post_failure_level(x, y, fraction, offset)
    ratio = p / level if level and not math.isnan(level) else math.nan
    return dict(peak=p, x_peak=xp, level=level, x_level=xs, drop_ratio=ratio)


def t_cdf(t, dof, steps=4000):
    """Student t cumulative distribution with `dof` degrees of freedom (Simpson's rule on
    the density from 0 to |t|, in the variable u = atan(x), where the density is smooth)."""
    c = math.exp(math.lgamma((dof + 1) / 2) - math.lgamma(dof / 2)) / math.sqrt(dof * math.pi)
    u = np.linspace(0.0, math.atan(abs(t)), steps + 1)
    x = np.tan(u)
    f = c * (1 + x * x / dof) ** (-(dof + 1) / 2) / np.cos(u) ** 2  # dx = du / cos^2 u
    w = np.ones(steps + 1)
    w[1:-1:2], w[2:-1:2] = 4, 2
    half = float(np.sum(w * f)) * (u[1] - u[0]) / 3
    return 0.5 + math.copysign(half, t)


def t_quantile(p, dof):
    """The t with t_cdf(t, dof) = p (0 < p < 1), by bisection."""
    if not 0 < p < 1:
        raise ValueError(f"probability must be in (0, 1), got {p}")
    if p < 0.5:
        return -t_quantile(1 - p, dof)
    lo, hi = 0.0, 1.0
    while t_cdf(hi, dof) < p:
        lo, hi = hi, 2 * hi
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if t_cdf(mid, dof) < p else (lo, mid)
    return 0.5 * (lo + hi)


def mean_interval(values, confidence=0.95):
    """The mean of `values` (NaNs left out) with its Student's t interval, mean -+
    t_{(1+confidence)/2, n-1} s / sqrt(n), s the sample standard deviation.  Returns a dict:
    mean, lo, hi, std and n (lo, hi and std NaN for fewer than 2 values)."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    n = len(v)
    if n == 0:
        raise ValueError("a mean needs at least one finite value")
    m = float(np.mean(v))
    if n < 2:
        return dict(mean=m, lo=math.nan, hi=math.nan, std=math.nan, n=n)
    s = float(np.std(v, ddof=1))
    half = t_quantile((1 + confidence) / 2, n - 1) * s / math.sqrt(n)
    return dict(mean=m, lo=m - half, hi=m + half, std=s, n=n)


def relative_spread(groups):
    """The pooled relative standard deviation of realisations: groups is a list of samples
    (each the realisations of one case, of different means); every value is taken relative to
    its group's mean, and the squared deviations are pooled over the groups of 2 or more
    values, sum (x / mean - 1)^2 / sum (n - 1).  Returns (spread, degrees of freedom)."""
    ss, dof = 0.0, 0
    for g in groups:
        g = np.asarray(g, float)
        g = g[np.isfinite(g)]
        if len(g) < 2:
            continue
        ss += float(np.sum((g / np.mean(g) - 1.0) ** 2))
        dof += len(g) - 1
    if dof == 0:
        raise ValueError("a spread needs a group of at least 2 values")
    return math.sqrt(ss / dof), dof


def f_cdf(f, dof1, dof2, steps=4000):
    """The F distribution's cumulative distribution with (dof1, dof2) degrees of freedom: the
    regularised incomplete beta function I_z(dof1 / 2, dof2 / 2), z = dof1 f / (dof1 f + dof2)
    (Simpson's rule on the beta density in the variable u with z = sin^2 u, where it is smooth
    for any dof >= 1)."""
    if f <= 0:
        return 0.0
    a, b = dof1 / 2, dof2 / 2
    c = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b))
    z = dof1 * f / (dof1 * f + dof2)
    u = np.linspace(0.0, math.asin(math.sqrt(z)), steps + 1)
    g = 2 * c * np.sin(u) ** (2 * a - 1) * np.cos(u) ** (2 * b - 1)  # dz = 2 sin u cos u du
    w = np.ones(steps + 1)
    w[1:-1:2], w[2:-1:2] = 4, 2
    return min(1.0, float(np.sum(w * g)) * (u[1] - u[0]) / 3)


def spread_test(s1, dof1, s2, dof2):
    """Whether two spreads (sample standard deviations, or relative_spread's) with dof1 and
    dof2 degrees of freedom can come from one population: the F test of (s1 / s2)^2.  Returns
    (F, p), p the two-sided probability of a ratio at least this far from 1."""
    ratio = (s1 / s2) ** 2
    lower = f_cdf(ratio, dof1, dof2)
    return ratio, min(1.0, 2 * min(lower, 1.0 - lower))


def welch_test(a, b):
    """Whether two samples (NaNs left out, at least 2 values each) can share a mean without
    assuming equal spreads: Welch's t = (mean a - mean b) / sqrt(s_a^2 / n_a + s_b^2 / n_b) on
    the Welch-Satterthwaite degrees of freedom.  Returns (difference of the means, t, dof, p),
    p the two-sided probability of a |t| at least this large."""
    a, b = (np.asarray(v, float) for v in (a, b))
    a, b = a[np.isfinite(a)], b[np.isfinite(b)]
    if len(a) < 2 or len(b) < 2:
        raise ValueError(f"Welch's test needs 2 values in each sample, got {len(a)} and {len(b)}")
    va, vb = np.var(a, ddof=1) / len(a), np.var(b, ddof=1) / len(b)
    d = float(np.mean(a) - np.mean(b))
    t = d / math.sqrt(va + vb)
    dof = float((va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1)))
    return d, t, dof, 2 * (1 - t_cdf(abs(t), dof))


def line_limit(x, y, x0=0.0, confidence=0.95):
    """Fit y = a + b x by ordinary least squares (at least 3 points at 2 or more different x;
    NaNs left out) and give the line's value at x0 with its Student's t interval: y0 -+
    t_{(1+confidence)/2, n-2} s sqrt(1/n + (x0 - mean x)^2 / Sxx), s^2 the residuals' sum of
    squares over n - 2 (an extrapolation to x0 = 0, v -> 0, when x are speeds).  Returns a
    dict: y0, lo, hi, b with b_lo and b_hi (its interval), s and n."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    keep = np.isfinite(x) & np.isfinite(y)
    x, y = x[keep], y[keep]
    n = len(x)
    if n < 3 or len(np.unique(x)) < 2:
        raise ValueError(f"a line with an interval needs 3 points at 2 different x, got {n} "
                         f"at {len(np.unique(x))}")
    a, b, rss, _ = (float(v[0]) for v in _line_fit(x[None], y, np.ones(n)))
    sxx = float(np.sum((x - x.mean()) ** 2))
    s = math.sqrt(rss / (n - 2))
    t = t_quantile((1 + confidence) / 2, n - 2)
    y0 = a + b * x0
    half = t * s * math.sqrt(1 / n + (x0 - x.mean()) ** 2 / sxx)
    slope = t * s / math.sqrt(sxx)
    return dict(y0=y0, lo=y0 - half, hi=y0 + half, b=b, b_lo=b - slope, b_hi=b + slope, s=s,
                n=n)


def powerlaw_fit(x, y, confidence=0.95):
    """Fit y = a x^b by least squares on log y = log a + b log x (x, y > 0, at least 3
    points).  Returns a dict: a, b, b_lo and b_hi (the `confidence` interval of b: b -+
    t_{(1+confidence)/2, n-2} * standard error of b), r2 (of the log-log fit) and n."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    keep = np.isfinite(x) & np.isfinite(y)
    x, y = x[keep], y[keep]
    if np.any(x <= 0) or np.any(y <= 0):
        raise ValueError("a power-law fit needs x > 0 and y > 0")
    n = len(x)
    if n < 3:
        raise ValueError(f"a power-law fit with a confidence interval needs 3 points, got {n}")
    lx, ly = np.log(x), np.log(y)
    sxx = np.sum((lx - lx.mean()) ** 2)
    if sxx == 0:
        raise ValueError("all x are equal: no exponent to fit")
    b = float(np.sum((lx - lx.mean()) * (ly - ly.mean())) / sxx)
    loga = float(ly.mean() - b * lx.mean())
    ssr = float(np.sum((ly - loga - b * lx) ** 2))
    sst = float(np.sum((ly - ly.mean()) ** 2))
    half = t_quantile((1 + confidence) / 2, n - 2) * math.sqrt(ssr / (n - 2) / sxx)
    return dict(a=math.exp(loga), b=b, b_lo=b - half, b_hi=b + half,
                r2=1.0 - ssr / sst if sst > 0 else 1.0, n=n)


def inertial_number(gamma_dot, d, rho, sigma):
    """Inertial number I = gamma_dot d sqrt(rho / sigma) of a layer of grains of size d and
    density rho sheared at the rate gamma_dot under the normal stress sigma (GDR MiDi 2004): the
    time a grain takes to be pushed by the pressure over its own size, d sqrt(rho / sigma),
    over the shear's time 1 / gamma_dot.  In plan view, floes of thickness h under a stress
    sigma taken as the wall's force per length over h: the force per length sigma h against the
    mass per area rho h, so h cancels and I has this form with the ice density."""
    return np.asarray(gamma_dot, float) * d * np.sqrt(rho / np.asarray(sigma, float))


def _line_fit(x, y, w):
    """Weighted least squares y = m + c x along the last axis of x (one fit per row): (m, c,
    chi^2, variance of m)."""
    sw, sx, sy = w.sum(), (w * x).sum(-1), (w * y).sum()
    sxx, sxy = (w * x * x).sum(-1), (w * x * y).sum(-1)
    det = sw * sxx - sx * sx
    c = (sw * sxy - sx * sy) / det
    m = (sy - c * sx) / sw
    return m, c, (w * (y - m[..., None] - c[..., None] * x) ** 2).sum(-1), sxx / det


def mu_of_i_fit(i, mu, se, confidence=0.95, exponents=np.geomspace(0.01, 4.0, 1201)):
    """Fit mu(I) = mu_s + c I^a to stress ratios mu at inertial numbers i with standard errors
    se by weighted least squares (chi^2 = sum ((mu - model) / se)^2), at least 2 points.  For
    each exponent a of the grid the law is linear in (mu_s, c).  mu_s's interval is the profile
    likelihood's: every mu_s whose chi^2, minimised over a and c, lies within z^2 of the best (z
    the normal quantile of (1 + confidence) / 2; 3.84 at 95%).  The quasi-static limit mu_s is
    determined only when that interval closes inside the grid: as a -> 0, c I^a -> c (1 + a ln
    I), a logarithmic law with no limit at I -> 0, so mu_s falls without bound wherever the
    smallest a of the grid fits (then mu_s_lo is -inf, and mu_s_hi inf if the data do not fall
    with I either).  As a grows the law is flat below the largest I and mu_s tends to the mean of
    the other points: that end stays finite.  Jop et al.
    (2006)'s mu_s + (mu_2 - mu_s) / (1 + I_0 / I) is the case a = 1 at I << I_0: mu_s_lin and its
    interval (mu_s -+ z sigma) with chi2_lin, and the slope c_lin = (mu_2 - mu_s) / I_0.
    Returns a dict: mu_s, c, a, chi2 (the best fit), dof (points - 3), mu_s_lo, mu_s_hi, a_lo,
    a_hi (the exponents whose best chi^2 is within z^2), chi2_log (mu = A + B ln I, the a -> 0
    limit), mu_s_lin, mu_s_lin_lo, mu_s_lin_hi, c_lin, chi2_lin, n."""
    from statistics import NormalDist
    i, mu, se = (np.asarray(v, float) for v in (i, mu, se))
    if not len(i) == len(mu) == len(se):
        raise ValueError(f"i, mu and se differ in length ({len(i)}, {len(mu)}, {len(se)})")
    if len(i) < 2:
        raise ValueError(f"a mu(I) fit needs 2 points, got {len(i)}")
    if np.any(i <= 0) or np.any(se <= 0) or len(np.unique(i)) < 2:
        raise ValueError("a mu(I) fit needs I > 0, se > 0 and two different I")
    w = 1.0 / se**2
    z2 = NormalDist().inv_cdf((1 + confidence) / 2) ** 2
    exponents = np.asarray(exponents, float)
    m, c, chi2, var = _line_fit(i[None, :] ** exponents[:, None], mu, w)
    best = int(np.argmin(chi2))
    room = chi2[best] + z2 - chi2
    ok = room >= 0
    half = np.sqrt(np.where(ok, room, 0.0) * var)
    lo_k = int(np.argmin(np.where(ok, m - half, np.inf)))
    hi_k = int(np.argmax(np.where(ok, m + half, -np.inf)))
    chi2_log = _line_fit(np.log(i), mu, w)[2]
    m1, c1, chi2_1, var1 = _line_fit(i, mu, w)
    z = math.sqrt(z2)
    return dict(mu_s=float(m[best]), c=float(c[best]), a=float(exponents[best]),
                chi2=float(chi2[best]), dof=len(i) - 3,
                mu_s_lo=-math.inf if lo_k == 0 else float(m[lo_k] - half[lo_k]),
                mu_s_hi=math.inf if hi_k == 0 else float(m[hi_k] + half[hi_k]),
                a_lo=float(exponents[ok].min()), a_hi=float(exponents[ok].max()),
                chi2_log=float(chi2_log), mu_s_lin=float(m1),
                mu_s_lin_lo=float(m1 - z * math.sqrt(var1)),
                mu_s_lin_hi=float(m1 + z * math.sqrt(var1)), c_lin=float(c1),
                chi2_lin=float(chi2_1), n=len(i))


def elastic_rise(x, y, lo=0.2, hi=0.6):
    """Straight-line fit of y(x) before the peak, over the samples where lo * peak < y < hi *
    peak: returns (slope, r^2), or (nan, nan) with fewer than 4 such samples."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    i = int(np.argmax(y))
    sel = (y[:i] > lo * y[i]) & (y[:i] < hi * y[i])
    if sel.sum() < 4:
        return math.nan, math.nan
    a = np.polyfit(x[:i][sel], y[:i][sel], 1)
    resid = y[:i][sel] - np.polyval(a, x[:i][sel])
    return float(a[0]), float(1.0 - resid.var() / y[:i][sel].var())


def floating_plate(D, h, rho_w, g=9.81):
    """(sigma_cr in Pa, Lambda in m): the buckling stress and wavelength of a floating plate of
    flexural stiffness D (N m; E h^3 / 12 per metre of a beam, E h^3 / (12 (1 - nu^2)) of a
    plate) and thickness h on a Winkler foundation k = rho_w g: sigma_cr = 2 sqrt(k D) / h,
    Lambda = 2 pi (D / k)^(1/4)."""
    k = rho_w * g
    return 2.0 * math.sqrt(k * D) / h, 2.0 * math.pi * (D / k) ** 0.25


def lens_area(d, ri, rj):
    """Area (m^2) where two disks of radii ri, rj with centres d apart overlap: 0 apart,
    pi min(r)^2 when one lies inside the other, else the circle-circle lens."""
    d, ri, rj = np.broadcast_arrays(*(np.asarray(v, float) for v in (d, ri, rj)))
    out = np.zeros(d.shape)
    small = np.minimum(ri, rj)
    inside = d <= np.abs(ri - rj)
    out[inside] = np.pi * small[inside] ** 2
    lens = (d < ri + rj) & ~inside
    a, b, c = d[lens], ri[lens], rj[lens]
    out[lens] = (b * b * np.arccos(np.clip((a * a + b * b - c * c) / (2 * a * b), -1, 1))
                 + c * c * np.arccos(np.clip((a * a + c * c - b * b) / (2 * a * c), -1, 1))
                 - 0.5 * np.sqrt(np.maximum((-a + b + c) * (a + b - c) * (a - b + c)
                                            * (a + b + c), 0.0)))
    return out


def contacts(x, y, r, period=(None, None)):
    """Overlapping pairs of disks (i, j, dx, dy): dx, dy from i to j, the minimum image in a
    direction with a period (its box length), none in a direction without (period None)."""
    from . import field
    x, y, r = (np.asarray(v, float) for v in (x, y, r))
    coords, box = [], []
    for c, p in ((x, period[0]), (y, period[1])):
        if p is None:  # open: shift into [0, span] with room for the largest disk
            coords.append(c - c.min() + r.max())
            box.append(float(np.ptp(c) + 2 * r.max() + 1.0))
        else:
            coords.append(np.mod(c, p))
            box.append(float(p))
    per = (period[0] is not None, period[1] is not None)
    i, j, _ = field.overlaps(coords[0], coords[1], r, tuple(box), per)
    dx, dy = field._separation(coords[0], coords[1], i, j, tuple(box), per)
    return i, j, dx, dy


def overlap_fraction(x, y, r, period=(None, None)):
    """Summed overlap (lens) area of all overlapping pairs over the summed floe area."""
    i, j, dx, dy = contacts(x, y, r, period)
    r = np.asarray(r, float)
    return float(np.sum(lens_area(np.hypot(dx, dy), r[i], r[j])) / np.sum(np.pi * r * r))


def stress_drop_sizes(y, min_drop=0.1):
    """Stress drops of a record y: every run of consecutive decreasing samples whose fall is at
    least min_drop times the value where it starts.  Returns an array of rows (start value,
    fall), in the order they happen."""
    y = np.asarray(y, float)
    out, k = [], 0
    while k < len(y) - 1:
        if y[k + 1] < y[k]:
            m = k
            while m < len(y) - 1 and y[m + 1] < y[m]:
                m += 1
            if y[k] > 0 and (y[k] - y[m]) >= min_drop * y[k]:
                out.append((y[k], y[k] - y[m]))
            k = m
        else:
            k += 1
    return np.array(out, float).reshape(-1, 2)


def drop_figures(sizes):
    """The figures of a run's stress_drop_sizes rows: drops (their number), drop_pa_median,
    drop_pa_q25, drop_pa_q75 (the quartiles) and drop_pa_max of the falls (0 without drops)."""
    fall = np.asarray(sizes, float).reshape(-1, 2)[:, 1]
    q = np.percentile(fall, [25, 50, 75]) if len(fall) else np.zeros(3)
    return dict(drops=len(fall), drop_pa_median=float(q[1]), drop_pa_q25=float(q[0]),
                drop_pa_q75=float(q[2]), drop_pa_max=float(fall.max()) if len(fall) else 0.0)


def stress_drops(y, min_drop=0.1):
    """The relative sizes (fall / start value) of the stress_drop_sizes of y."""
    d = stress_drop_sizes(y, min_drop)
    return d[:, 1] / d[:, 0]


def top_share(values, fraction=0.1):
    """Share of the sum of `values` held by the largest `fraction` of them (localisation: 0.1
    for values spread evenly, towards 1 when a few floes hold all)."""
    v = np.sort(np.asarray(values, float))[::-1]
    total = v.sum()
    if total <= 0:
        return math.nan
    return float(v[:max(1, int(round(fraction * len(v))))].sum() / total)


def orientation_tensor(dx, dy):
    """Fabric (orientation) tensor Q = <n n> of contact directions n = (dx, dy)/|.|: returns
    (Q, angle of its major axis in degrees in (-90, 90] from +x, anisotropy lambda1 - lambda2
    (0: isotropic, 1: all parallel))."""
    dx, dy = np.asarray(dx, float), np.asarray(dy, float)
    if len(dx) == 0:
        return np.full((2, 2), math.nan), math.nan, math.nan
    n = np.hypot(dx, dy)
    nx, ny = dx / n, dy / n
    q = np.array([[np.mean(nx * nx), np.mean(nx * ny)], [np.mean(nx * ny), np.mean(ny * ny)]])
    w, v = np.linalg.eigh(q)
    angle = math.degrees(math.atan2(v[1, 1], v[0, 1]))
    angle = angle - 180 if angle > 90 else angle + 180 if angle <= -90 else angle
    return q, angle, float(w[1] - w[0])


def failed_fraction(failed, contacts):
    """failed / contacts sample by sample (pair_style ridge's failed contacts over its
    contacts), nan where there are no contacts."""
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(contacts > 0, failed / contacts, np.nan)


def contact_flags(final, pairs, flags, period=(None, None)):
    """Contacts of one frame: `final` a dump custom frame (id, x, y), `pairs` the rows
    (atom1, atom2) of compute property/local patom1 patom2 and `flags` the rows (failed, ...,
    distance) of compute pair/local p6 ... dist (pair_style ridge) of the same step.  Returns
    (i, j, dx, dy, failed): rows of `final`, the vector from i to j (minimum image in a
    direction with a period), and failed 1/0, or nan where pair/local did not list the pair
    (LAMMPS 29Sep2021 can list fewer pairs than property/local: then the flags are given to
    the pairs by their distance, within 1e-6 of it)."""
    row = {int(t): k for k, t in enumerate(final["id"])}
    i = np.array([row[int(a)] for a in pairs[:, 0]], dtype=int)
    j = np.array([row[int(b)] for b in pairs[:, 1]], dtype=int)
    d = [final["x"][j] - final["x"][i], final["y"][j] - final["y"][i]]
    for c, p in zip(d, period):
        if p is not None:
            c -= p * np.round(c / p)
    failed = np.full(len(i), np.nan)
    if len(flags) == len(i):
        failed = flags[:, 0].astype(float)
    elif len(flags) and len(i):
        dist = np.hypot(*d)
        order = np.argsort(dist)
        for want, flag in zip(flags[:, -1], flags[:, 0]):
            k = int(np.searchsorted(dist[order], want))
            best = min((c for c in (k - 1, k) if 0 <= c < len(i)),
                       key=lambda c: abs(dist[order[c]] - want))
            if abs(dist[order[best]] - want) <= 1e-6 * want:
                failed[order[best]] = flag
    return i, j, d[0], d[1], failed


def steady(t, y, fraction=0.25):
    """The steady value of a record y(t): its mean over the last `fraction` of the time span,
    with the standard deviation there and the drift, the mean of the second half of that window
    minus the mean of its first half.  Returns a dict: mean, std, drift, t_start (where the
    window starts) and n (its samples)."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    if len(t) < 4:
        raise ValueError(f"a steady value needs at least 4 samples, got {len(t)}")
    if not 0 < fraction <= 1:
        raise ValueError(f"fraction must be in (0, 1], got {fraction}")
    t0 = t[-1] - fraction * (t[-1] - t[0])
    w = y[t >= t0]
    if len(w) < 2:
        raise ValueError(f"the last {fraction} of the record holds {len(w)} sample")
    half = len(w) // 2
    return dict(mean=float(w.mean()), std=float(w.std()),
                drift=float(w[half:].mean() - w[:half].mean()), t_start=float(t0), n=len(w))


# where the work of driven boundaries goes: compute seaice/energy's values (1-based, c_led[k])
# in the order they are reported; the kinetic energy is translational plus rotational (2, 3)
LEDGER_TERMS = (("post-failure sliding", (12,)), ("released at failure", (15,)),
                ("pre-failure friction, damping", (11,)), ("contact friction", (9,)),
                ("contact damping", (10,)), ("bond dampers", (13,)), ("broken bonds", (14,)),
                ("drag", (8,)), ("potential (gravity, buoyancy)", (6, 7)),
                ("bonds' elastic energy", (4,)), ("contacts' elastic energy", (5,)),
                ("kinetic energy", (2, 3)), ("plane walls' springs", (18,)),
                ("plane walls' dashpots and friction", (19,)),
                ("redistribute's radius changes", (20,)))


def ledger_budget(table, prefix="c_led"):
    """Where the work put in went, from a fix ave/time record of compute seaice/energy's
    vector (columns prefix[1] ... prefix[16] or [19], as lammpsio.read_avetime reads them):
    the work is value 16 (fix seaice/work) plus, where the record has it, value 17 (fix
    seaice/wall).  A dict with work (its record), terms (label: the record of each
    LEDGER_TERMS term's change since the first row; terms that stay 0 or that the record
    lacks are left out), scale (the largest |work| over the record: the work at the end where
    it only grows; a field that pushes its walls back, as one unloading under a servo, gives
    work back and ends with less or a negative work), shares (label: its change at the end over
    scale) and closure (the largest change of the total, value 1, over scale)."""
    col = lambda k: np.asarray(table[f"{prefix}[{k}]"], float)
    has = lambda k: f"{prefix}[{k}]" in table
    work = col(16) + (col(17) if has(17) else 0.0)
    scale = float(np.abs(work - work[0]).max())
    if not scale > 0:
        raise ValueError("no work done (values 16 and 17 stay at "
                         f"{work[0]}): no fix seaice/work or seaice/wall, or nothing done")
    terms = {}
    for label, ks in LEDGER_TERMS:
        if not all(has(k) for k in ks):
            continue
        change = sum(col(k) - col(k)[0] for k in ks)
        if np.any(change != 0):
            terms[label] = change
    total = col(1)
    return dict(work=work, terms=terms, scale=scale,
                shares={label: float(v[-1] / scale) for label, v in terms.items()},
                closure=float(np.abs(total - total[0]).max() / scale))


def ridging_energy(table, prefix="c_led", x="v_shortening", tail=0.25):
    """The ridging work over the potential-energy gain, W/dPE, from a fix ave/time record of
    compute seaice/energy's vector beside the shortening, column x (ledger_budget's table): W is the work put in (value 16), dPE the change of the gravitational plus buoyancy
    potential (6 + 7) since the first row.  A dict: ratio (W / dPE at the end), band (the
    smallest and largest W / dPE over the last `tail` of the shortening: how much the ratio
    still moves), incremental (dW / dPE over the second half of the shortening) and
    incremental_band (the same over its two halves, the third and the last quarter; nan where
    the potential energy did not grow), ratio_nodrag
    ((W - drag) / dPE at the end, the drag being value 8), work, dpe and drag (J; J/m in 2d)
    at the end, and drag_share (drag / W)."""
    col = lambda k: np.asarray(table[f"{prefix}[{k}]"], float)
    s = np.asarray(table[x], float)
    work, drag = col(16) - col(16)[0], col(8) - col(8)[0]
    dpe = col(6) + col(7) - col(6)[0] - col(7)[0]
    if not (work[-1] > 0 and dpe[-1] > 0):
        raise ValueError(f"W/dPE needs work and a potential-energy gain, got W = {work[-1]:.4g} "
                         f"and dPE = {dpe[-1]:.4g}")
    late = (s >= s[-1] - tail * (s[-1] - s[0])) & (dpe > 0)
    r = work[late] / dpe[late]
    at = lambda q: int(np.argmax(s >= s[0] + q * (s[-1] - s[0])))  # first row past fraction q
    step = lambda i, j: ((work[j] - work[i]) / (dpe[j] - dpe[i]) if dpe[j] > dpe[i]
                         else math.nan)
    half, three = at(0.5), at(0.75)
    return dict(ratio=float(work[-1] / dpe[-1]), band=(float(r.min()), float(r.max())),
                incremental=float(step(half, -1)),
                incremental_band=(float(step(half, three)), float(step(three, -1))),
                ratio_nodrag=float((work[-1] - drag[-1]) / dpe[-1]), work=float(work[-1]),
                dpe=float(dpe[-1]), drag=float(drag[-1]), drag_share=float(drag[-1] / work[-1]))


def ridge_profile(x, y, r, width, sea_level=0.0):
    """The side-view outline of a pile of disks (centres x, y, radii r) in bins of `width`
    along x: per bin with a disk centre in it, the bin's centre, the top (the highest disk top),
    the bottom (the lowest disk bottom), both relative to the sea level, and the disks' area
    (each disk counted in its centre's bin).  Returns (centres, top, bottom, area), arrays."""
    x, y, r = (np.asarray(v, float) for v in (x, y, r))
    k = np.floor((x - x.min()) / width).astype(int)
    n = int(k.max()) + 1
    top, bottom, area = np.full(n, -np.inf), np.full(n, np.inf), np.zeros(n)
    np.maximum.at(top, k, y + r - sea_level)
    np.minimum.at(bottom, k, y - r - sea_level)
    np.add.at(area, k, np.pi * r * r)
    used = area > 0
    centres = x.min() + (np.arange(n) + 0.5) * width
    return centres[used], top[used], bottom[used], area[used]


def _finite_mean(values):
    """the mean of the finite values, nan when there is none"""
    v = [a for a in values if math.isfinite(a)]
    return float(np.mean(v)) if v else math.nan


def _flank_angle(x, z, i, foot, step):
    """The slope angle (degrees) of a pile's outline z(x) from its extreme at index i to the
    first bin on the side `step` (+1 or -1) where z reaches `foot` (an array: the foot's
    height per bin): a least-squares line through the bins between, both ends included"""
    j = i
    while 0 <= j + step < len(z) and z[j] > foot[j]:
        j += step
    lo, hi = min(i, j), max(i, j)
    if hi - lo < 1:
        return math.nan
    slope = np.polyfit(x[lo:hi + 1], z[lo:hi + 1], 1)[0]
    return float(math.degrees(math.atan(abs(slope))))


def ridge_shape(x, y, r, width, freeboard, draft, sea_level=0.0):
    """A side-view ridge's shape from its disks (centres x, y, radii r) with ridge_profile's
    outline in bins of `width`: the level ice around it has the given freeboard and draft (m;
    numbers, or functions of x giving them at the bins' centres, where the level ice differs
    from place to place).  The ridge is the run of adjacent bins where the ice reaches deeper
    than the level ice's draft or higher than its freeboard, by more than the disks' median
    radius, that holds the most ice (the disks' area; a piece thrown clear is a run of its
    own).  A dict:
    sail (the highest top above the sea level) and keel (the deepest bottom below it), m;
    keel_over_sail; sail_angle and keel_angle (degrees, the mean of the two flanks' angles,
    each a least-squares line from the extreme to the foot, where the outline reaches the
    level ice), and sail_angles, keel_angles (the flanks' own, left and right); width (m, of
    the ridge's bins); porosity, 1 - the disks' area over the area between the outline's top
    and bottom, over the ridge's bins; x_ridge (the keel's x)."""
    c, top, bot, area = ridge_profile(x, y, r, width, sea_level)
    tol = float(np.median(r))
    freeboard = np.broadcast_to(freeboard(c) if callable(freeboard) else freeboard, c.shape)
    draft = np.broadcast_to(draft(c) if callable(draft) else draft, c.shape)
    deformed = (bot < -draft - tol) | (top > freeboard + tol)
    if not deformed.any():
        raise ValueError("no ridge: the ice is nowhere deeper or higher than the level ice")
    runs, start = [], None  # (lo, hi) of each run of adjacent deformed bins
    for k in range(len(c) + 1):
        inside = k < len(c) and deformed[k] and (start is None or c[k] - c[k - 1] < 1.5 * width)
        if start is not None and not inside:
            runs.append((start, k - 1))
            start = None
        if start is None and k < len(c) and deformed[k]:
            start = k
    lo, hi = max(runs, key=lambda run: area[run[0]:run[1] + 1].sum())
    ridge = slice(lo, hi + 1)
    i_keel = lo + int(np.argmin(bot[ridge]))
    i_sail = lo + int(np.argmax(top[ridge]))
    sail_angles = tuple(_flank_angle(c, top, i_sail, freeboard + tol, s) for s in (-1, 1))
    keel_angles = tuple(_flank_angle(c, -bot, i_keel, draft + tol, s) for s in (-1, 1))
    sail, keel = float(max(top[i_sail], 0.0)), float(max(-bot[i_keel], 0.0))
    envelope = float(np.sum((top[ridge] - bot[ridge]) * width))
    return dict(sail=sail, keel=keel, keel_over_sail=keel / sail if sail > 0 else math.nan,
                sail_angle=_finite_mean(sail_angles), keel_angle=_finite_mean(keel_angles),
                sail_angles=sail_angles, keel_angles=keel_angles, width=float((hi - lo + 1) * width),
                porosity=float(1.0 - np.sum(area[ridge]) / envelope), x_ridge=float(c[i_keel]))


def first_failure_by_strip(t, x, y, ylo, width, nstrips):
    """Where and when each strip along the ridge line failed first, from the broken bonds'
    times t and midpoints (x, y): the box's y extent [ylo, ylo + width) in `nstrips` equal
    strips (periodic: y wrapped into it).  Returns a dict of per-strip arrays y (centres),
    t, x (the strip's first broken bond; NaN where none broke), and the spread: t_spread and
    x_spread (max - min over the strips that broke), t_std, x_std, and broken (how many)."""
    t, x, y = (np.asarray(v, float) for v in (t, x, y))
    if nstrips < 1 or width <= 0:
        raise ValueError(f"need nstrips >= 1 and width > 0, got {nstrips} and {width}")
    k = np.clip(np.floor(((y - ylo) % width) / (width / nstrips)).astype(int), 0, nstrips - 1)
    first_t = np.full(nstrips, np.nan)
    first_x = np.full(nstrips, np.nan)
    for i in np.argsort(t, kind="stable")[::-1]:  # the earliest last: it stays
        first_t[k[i]], first_x[k[i]] = t[i], x[i]
    ok = ~np.isnan(first_t)
    out = dict(y=ylo + (np.arange(nstrips) + 0.5) * width / nstrips, t=first_t, x=first_x,
               broken=int(ok.sum()))
    for name, v in (("t", first_t[ok]), ("x", first_x[ok])):
        out[f"{name}_spread"] = float(np.ptp(v)) if len(v) else math.nan
        out[f"{name}_std"] = float(np.std(v)) if len(v) else math.nan
    return out


def richardson(h, f, safety=1.25):
    """Extrapolate f(h) = f0 + C h^p to h -> 0 from three values at h1 < h2 < h3 (any spacing:
    grid spacings, or speeds for a quasi-static limit).  The order p solves
    (f3 - f2) / (f2 - f1) = (h3^p - h2^p) / (h2^p - h1^p) (bisection on 0.05 <= p <= 8).
    Returns a dict: f0, p, C and err, Roache's grid-convergence error band of the finest value
    safety |f1 - f2| / ((h2/h1)^p - 1) (a 95% band for safety 1.25 when p is observed), and
    gci = err / |f1|; p is nan (and f0 the finest value, err |f1 - f2|) when the differences
    change sign (no monotone convergence) or no such p exists."""
    order = np.argsort(np.asarray(h, float))
    h = np.asarray(h, float)[order]
    f = np.asarray(f, float)[order]
    if len(h) != 3 or h[0] <= 0 or len(set(h)) != 3:
        raise ValueError("richardson needs three distinct h > 0")
    d21, d32 = f[1] - f[0], f[2] - f[1]
    nan = dict(f0=float(f[0]), p=math.nan, C=math.nan, err=abs(float(d21)),
               gci=abs(float(d21)) / abs(float(f[0])) if f[0] else math.nan)
    if d21 == 0 or d32 == 0 or (d21 > 0) != (d32 > 0):
        return nan
    ratio = d32 / d21

    def g(p):
        return (h[2] ** p - h[1] ** p) / (h[1] ** p - h[0] ** p) - ratio

    lo, hi = 0.05, 8.0
    if g(lo) * g(hi) > 0:
        return nan
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if g(lo) * g(mid) > 0 else (lo, mid)
    p = 0.5 * (lo + hi)
    c = d21 / (h[1] ** p - h[0] ** p)
    err = safety * abs(d21) / ((h[1] / h[0]) ** p - 1.0)
    return dict(f0=float(f[0] - c * h[0] ** p), p=float(p), C=float(c), err=float(err),
                gci=float(err / abs(f[0])))


def record_difference(ref, other, columns, key="TimeStep"):
    """How far two records of one scene (lammpsio.read_avetime tables: another rank count, a
    restart) lie apart: per column, the largest |other - ref| over the rows of the same key
    (the step) relative to the largest |ref| of that column; and the rows compared.  A record
    in parts (a run, then its continuation from a restart file) is passed as their tables
    joined (join_records)."""
    a, b = np.asarray(ref[key]), np.asarray(other[key])
    common, ia, ib = np.intersect1d(a, b, return_indices=True)
    if len(common) == 0:
        raise ValueError(f"the two records share no {key}")
    out = {}
    for c in columns:
        x, y = np.asarray(ref[c], float)[ia], np.asarray(other[c], float)[ib]
        scale = np.abs(x).max()
        out[c] = float(np.abs(y - x).max() / scale) if scale > 0 else float(np.abs(y - x).max())
    return out, len(common)


def join_records(*tables):
    """Tables of one record in parts (the same columns), as one: the later part's rows win
    where two parts have the same first column (a restart's setup row)."""
    names = list(tables[0])
    rows = {}
    for t in tables:
        if list(t) != names:
            raise ValueError(f"the parts' columns differ: {names} and {list(t)}")
        for k in range(len(t[names[0]])):
            rows[float(t[names[0]][k])] = [t[n][k] for n in names]
    keys = sorted(rows)
    return {n: np.array([rows[k][j] for k in keys]) for j, n in enumerate(names)}


def in_band(name, band, value):
    """a check that value lies in band = (lo, hi), as report() takes it"""
    lo, hi = band
    return name, lo <= value <= hi, f"{value:.3f} in [{lo}, {hi}]"


def report(tests):
    """print each check (name, passed, detail) as 'ok   name: detail' or 'FAIL name: detail';
    True when all passed"""
    ok = True
    for name, good, detail in tests:
        print(f"{'ok  ' if good else 'FAIL'} {name}: {detail}")
        ok = ok and bool(good)
    return ok


def figures_main(argv, figures, check):
    """an example's `plot.py [RUN] [--json | --check]`: the figures of the run in RUN (default
    the current folder); --json prints them as JSON, otherwise they are printed and --check
    returns 1 when a check fails (the exit code)"""
    args = [a for a in argv if not a.startswith("--")]
    fig = figures(args[0] if args else ".")
    if "--json" in argv:
        print(json.dumps(fig))
        return 0
    print("  ".join(f"{k} = {v:.4g}" for k, v in fig.items()))
    if "--check" in argv:
        return 0 if check(fig) else 1
    return 0
