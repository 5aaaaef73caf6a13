"""Figures of stress records (peak, post-failure level) and power-law fits with confidence
intervals (Student t quantiles computed here: numpy only)."""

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
