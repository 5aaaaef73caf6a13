"""Figures with matplotlib (Agg): stress records and power-law fits."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import analysis, lammpsio  # noqa: E402


def stress(files, output, x=None, y=None, labels=None, xlabel=None, ylabel=None, logy=False,
           run=-1, title=None):
    """y against x from fix ave/time files or logs (columns as lammpsio.column takes them;
    default the first and second), one curve per file, labelled by `labels` or file names."""
    labels = list(labels or [])
    if labels and len(labels) != len(files):
        raise ValueError(f"{len(labels)} labels for {len(files)} files")
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for k, path in enumerate(files):
        t = lammpsio.read_table(path, run)
        xs, xv, ys, yv = lammpsio.xy(t, x, y, path)
        ax.plot(xv, yv, label=labels[k] if labels else path)
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel or xs)
    ax.set_ylabel(ylabel or ys)
    if title:
        ax.set_title(title)
    if len(files) > 1 or labels:
        ax.legend()
    fig.tight_layout()
    fig.savefig(output, dpi=150)
    plt.close(fig)


def fit(table, output, x, y, xlabel=None, ylabel=None, confidence=0.95, title=None):
    """Points y(x) of a table (a sweep's results.csv) and the power law fitted to them
    (analysis.powerlaw_fit), log-log, with the exponent and its interval in the legend."""
    t = lammpsio.read_table(table)
    xs, ys = lammpsio.column(t, x, table), lammpsio.column(t, y, table)
    f = analysis.powerlaw_fit(xs, ys, confidence)
    fig, ax = plt.subplots(figsize=(5.4, 4.2))
    ax.loglog(xs, ys, "o", label="runs")
    good = np.isfinite(xs) & np.isfinite(ys)
    line = np.geomspace(np.min(xs[good]), np.max(xs[good]), 100)
    pct = round(100 * confidence)
    ax.loglog(line, f["a"] * line ** f["b"], "-",
              label=f"{f['a']:.3g} x$^{{{f['b']:.3f}}}$, b in [{f['b_lo']:.3f}, "
                    f"{f['b_hi']:.3f}] ({pct}%)")
    ax.set_xlabel(xlabel or x)
    ax.set_ylabel(ylabel or y)
    if title:
        ax.set_title(title)
    ax.legend()
    fig.tight_layout()
    fig.savefig(output, dpi=150)
    plt.close(fig)
    return f


def runtime(tables, output, y, labels, names=None, ylabel=None, title=None):
    """Error against CPU time of sweeps (their results.csv): for each table, y against cpu_s
    on log-log axes, each point annotated with its value of the column labels[k] (e.g. dt);
    cases that did not finish (status not ok) are listed in the legend.  Returns, per
    table, the finished rows as (label value, cpu_s, y), in the order of the label."""
    if len(labels) != len(tables):
        raise ValueError(f"{len(labels)} --label columns for {len(tables)} tables")
    names = list(names or tables)
    fig, ax = plt.subplots(figsize=(6.0, 4.4))
    out = []
    for path, key, name in zip(tables, labels, names):
        t = lammpsio.read_table(path)
        ok = lammpsio.column(t, "status", path) == "ok"
        lab, cpu, err = (lammpsio.column(t, c, path) for c in (key, "cpu_s", y))
        good = ok & np.isfinite(err) & (err > 0)
        order = np.argsort(lab[good])    # the line follows the ladder
        xs, ys, ls = cpu[good][order], err[good][order], lab[good][order]
        failed = ", ".join(f"{v:g}" for v in np.sort(lab[~ok]))
        line, = ax.loglog(xs, ys, "o-", label=name + (f" (failed: {key} = {failed})"
                                                       if failed else ""))
        for xv, yv, lv in zip(xs, ys, ls):
            ax.annotate(f"{lv:g}", (xv, yv), textcoords="offset points", xytext=(4, 4),
                        fontsize=7, color=line.get_color())
        out.append(list(zip(ls, xs, ys)))
    ax.set_xlabel("CPU time (s)")
    ax.set_ylabel(ylabel or y)
    if title:
        ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(output, dpi=150)
    plt.close(fig)
    return out


def exceedance(ax, values, label):
    """The share of `values` at least as large as each of them (log-log steps) on ax, labelled
    with their count: the distribution of stress-drop sizes.  Nothing for no values."""
    v = np.sort(np.asarray(values, float))
    if len(v):
        ax.step(v, 1.0 - np.arange(len(v)) / len(v), where="post", lw=0.8,
                label=f"{label} ({len(v)})")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylabel("share of the drops at least this large")
