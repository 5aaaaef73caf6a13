"""Snapshots of side-view floes from a LAMMPS `dump custom` file: particles drawn as disks of
their true size, coloured by a per-atom value (e.g. intact bonds per particle), with the sea
level, on axes in metres."""

import os

import numpy as np

from . import analysis, lammpsio


def read_dump(path):
    """All frames of a `dump custom` text file: a list of (step, {column: array})."""
    frames = []
    with open(path) as f:
        step, natoms = None, 0
        for line in f:
            if line.startswith("ITEM: TIMESTEP"):
                step = int(next(f))
            elif line.startswith("ITEM: NUMBER OF ATOMS"):
                natoms = int(next(f))
            elif line.startswith("ITEM: ATOMS"):
                cols = line.split()[2:]
                rows = [next(f) for _ in range(natoms)]
                data = np.loadtxt(rows, ndmin=2) if rows else np.zeros((0, len(cols)))
                frames.append((step, {c: data[:, k] for k, c in enumerate(cols)}))
    if not frames:
        raise ValueError(f"{path}: no dump frames")
    return frames


def final_state(folder, name, period=(None, None)):
    """The last state of a plan-view run in folder: the last frame of final_NAME.dump, its
    floes' frictional heat c_q[1] + c_q[2] and its contacts (analysis.contact_flags of
    pairs_NAME.dump and flags_NAME.dump, period as there): (frame, heat, contacts), as
    plan_view takes them."""
    final = read_dump(os.path.join(folder, f"final_{name}.dump"))[-1][1]
    pairs, flags = (lammpsio.read_local(os.path.join(folder, f"{what}_{name}.dump"))
                    for what in ("pairs", "flags"))
    return (final, final["c_q[1]"] + final["c_q[2]"],
            analysis.contact_flags(final, pairs, flags, period))


def draw(ax, frame, color="f_SEAICE_BEAM_STATE", clim=(0, 6), sea_level=0.0, cmap="viridis",
         exaggeration=1.0):
    """Draw one frame's particles on ax (vertical scale stretched by `exaggeration`: disks
    then look like ellipses); returns the collection (for a colour bar)."""
    from matplotlib.collections import EllipseCollection

    x, y, r = frame["x"], frame["y"], frame["radius"]
    disks = EllipseCollection(2 * r, 2 * r, np.zeros_like(r), units="xy",
                              offsets=np.column_stack([x, y]), offset_transform=ax.transData,
                              cmap=cmap)
    if color in frame:
        disks.set_array(frame[color])
        disks.set_clim(*clim)
    ax.add_collection(disks)
    if sea_level is not None:  # None: a plan view
        ax.axhline(sea_level, color="m", lw=0.8)
    ax.set_aspect(exaggeration)
    return disks


def panel(frames, picks, output, titles=None, xlim=None, ylim=None, color="f_SEAICE_BEAM_STATE",
          clabel="intact bonds per particle", clim=(0, 6), exaggeration=1.0):
    """A column of snapshots (frames[k] for k in picks) written to output (PNG), the vertical
    scale stretched by `exaggeration` (said in the y label)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    allx = np.concatenate([frames[k][1]["x"] for k in picks])
    ally = np.concatenate([frames[k][1]["y"] for k in picks])
    xlim = xlim or (allx.min() - 0.5, allx.max() + 0.5)
    ylim = ylim or (ally.min() - 0.5, ally.max() + 0.5)
    height = exaggeration * (ylim[1] - ylim[0]) / (xlim[1] - xlim[0]) * 10.0
    fig, axes = plt.subplots(len(picks), 1, figsize=(10, max(1.2, height) * len(picks) + 0.8),
                             sharex=True, squeeze=False)
    for n, (ax, k) in enumerate(zip(axes[:, 0], picks)):
        disks = draw(ax, frames[k][1], color=color, clim=clim, exaggeration=exaggeration)
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_ylabel("y (m)" if exaggeration == 1.0 else f"y (m, {exaggeration:g}x)")
        ax.set_title(titles[n] if titles else f"step {frames[k][0]}", fontsize=9)
    axes[-1, 0].set_xlabel("x (m)")
    fig.colorbar(disks, ax=axes[:, 0].tolist(), label=clabel, shrink=0.8)
    fig.savefig(output, dpi=120)
    plt.close(fig)


def plan_view(ax, frame, heat, contacts, ylim=None, title=None):
    """One plan-view frame on ax: floes as disks of their size coloured by `heat` (log scale),
    contacts (analysis.contact_flags) as lines from centre to centre, white intact, black
    failed, red where the flag is unknown.  Returns the disks (for a colour bar)."""
    from matplotlib.collections import EllipseCollection, LineCollection
    from matplotlib.colors import LogNorm

    x, y, r = frame["x"], frame["y"], frame["radius"]
    pos = heat > 0
    norm = (LogNorm(vmin=max(heat[pos].min(), heat[pos].max() * 1e-6), vmax=heat[pos].max())
            if np.any(pos) else None)
    disks = EllipseCollection(2 * r, 2 * r, np.zeros_like(r), units="xy",
                              offsets=np.column_stack([x, y]), offset_transform=ax.transData,
                              cmap="viridis", norm=norm)
    disks.set_array(np.maximum(heat, norm.vmin) if norm else heat)
    ax.add_collection(disks)
    i, j, dx, dy, failed = contacts
    seg = np.stack([np.column_stack([x[i], y[i]]), np.column_stack([x[i] + dx, y[i] + dy])],
                   axis=1)
    for sel, colour, width in ((failed == 0, "white", 0.5), (failed == 1, "black", 0.6),
                               (np.isnan(failed), "red", 0.5)):
        if np.any(sel):
            ax.add_collection(LineCollection(seg[sel], colors=colour, linewidths=width))
    ax.set_xlim(x.min() - r.max(), x.max() + r.max())
    ax.set_ylim(*(ylim or (y.min() - r.max(), y.max() + r.max())))
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if title:
        ax.set_title(title, fontsize=9)
    return disks


def plan_view_panels(output, panels, dpi=110):
    """Plan-view snapshots two to a row, written to `output` (PNG): panels is a list of
    (frame, heat, contacts, xlim, ylim, title) for plan_view (xlim, ylim: None for the floes'
    extent), each with a colour bar of the frictional heat."""
    import math

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cols = 2 if len(panels) > 1 else 1
    rows = math.ceil(len(panels) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6.5 * cols, 6.2 * rows), squeeze=False)
    for ax, (frame, heat, contacts, xlim, ylim, title) in zip(axes.ravel(), panels):
        disks = plan_view(ax, frame, heat, contacts, ylim, title)
        if xlim:
            ax.set_xlim(*xlim)
        fig.colorbar(disks, ax=ax, shrink=0.7, label="frictional heat per floe (J)")
    for ax in axes.ravel()[len(panels):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(output, dpi=dpi)
    plt.close(fig)


def strain_panels(output, panels, dpi=55):
    """Plan-view heat snapshots beside their deformation: one row per panel, (frame, heat,
    contacts, ylim, fields, offset, title) with fields a list of (field, label): a
    localisation.strain_rate_field or floe_localisation raster of positions shifted by offset
    (x0, y0) from the frame's, drawn as eps_tot per unit imposed strain (log colours), one
    column each."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    ncol = 1 + max(len(p[4]) for p in panels)
    fig, axes = plt.subplots(len(panels), ncol, figsize=(6 * ncol, 5.6 * len(panels)),
                             squeeze=False)
    for row, (frame, heat, contacts, ylim, fields, offset, title) in zip(axes, panels):
        disks = plan_view(row[0], frame, heat, contacts, ylim, title)
        fig.colorbar(disks, ax=row[0], shrink=0.7, label="frictional heat per floe (J)")
        for ax, (fld, label) in zip(row[1:], fields):
            e = np.where(fld["ice"], fld["total"], np.nan)
            pos = e[np.isfinite(e) & (e > 0)]
            # colours from the 2nd to the 99.5th percentile: a few floes' rates are far
            # out (the per-floe fit of a floe with few neighbours)
            top = np.percentile(pos, 99.5) if len(pos) else 1.0
            norm = (LogNorm(vmin=max(np.percentile(pos, 2), top * 1e-3), vmax=top)
                    if len(pos) else None)
            half = (0.5 * fld["dx"], 0.5 * fld["dy"])
            ext = (fld["xc"].min() - half[0] + offset[0], fld["xc"].max() + half[0] + offset[0],
                   fld["yc"].min() - half[1] + offset[1], fld["yc"].max() + half[1] + offset[1])
            im = ax.imshow(e, origin="lower", extent=ext, norm=norm, cmap="magma",
                           interpolation="nearest")
            ax.set_xlim(*row[0].get_xlim())
            ax.set_ylim(*row[0].get_ylim())
            ax.set_aspect("equal")
            ax.set_xlabel("x (m)")
            ax.set_title(label, fontsize=9)
            fig.colorbar(im, ax=ax, shrink=0.7, label="eps_tot per unit imposed strain (-)")
        for ax in row[1 + len(fields):]:
            ax.axis("off")
    fig.tight_layout()
    fig.savefig(output, dpi=dpi)
    plt.close(fig)


def kic_label(kic):
    """Legend text of a run with fracture toughness kic (Pa m^1/2)."""
    return f"K_Ic = {kic:.4g} Pa m$^{{1/2}}$" if kic else "K_Ic = 0 (no ridging)"
