"""Movies and snapshots of floes from LAMMPS `dump custom` files (side view and plan view),
framed on the floes: the same axes for every frame, the union of the floes' extent over the
frames shown plus a margin, the figure's shape fitted to it.  Frames are drawn with
matplotlib (snapshot.draw) and joined by ffmpeg (Debian's ffmpeg).

    seaice movie snap.dump -o two_floe.mp4 --view side --color f_SEAICE_BEAM_STATE --clim 0,6
    seaice snapshot snap.dump -o snaps.png --frames 0,0.5,-1 --view side
"""

import os
import shutil
import subprocess
import tempfile

import numpy as np

from . import snapshot


def framing(frames, margin=0.05, sea_level=None):
    """Axis limits that hold every floe of every frame: the floes' extent (centres +- radii)
    widened by `margin` of its size on each side (and to the sea level, if given)."""
    lo = np.array([np.inf, np.inf])
    hi = -lo
    for _, f in frames:
        r = f["radius"]
        lo = np.minimum(lo, [np.min(f["x"] - r), np.min(f["y"] - r)])
        hi = np.maximum(hi, [np.max(f["x"] + r), np.max(f["y"] + r)])
    if sea_level is not None:
        lo[1], hi[1] = min(lo[1], sea_level), max(hi[1], sea_level)
    pad = margin * np.maximum(hi - lo, 1e-9)
    pad[1] = max(pad[1], margin * (hi[0] - lo[0]) * 0.02)  # a thin floe still gets some room
    return (lo[0] - pad[0], hi[0] + pad[0]), (lo[1] - pad[1], hi[1] + pad[1])


def pick(frames, picks):
    """Frame indices from a list of numbers: integers are indices (negative from the end),
    fractions in (0, 1) a share of the run (0.5: the middle frame)."""
    out = []
    for p in picks:
        k = int(round(p * (len(frames) - 1))) if 0 < p < 1 else int(p)
        if not -len(frames) <= k < len(frames):
            raise ValueError(f"frame {p}: the dump has {len(frames)} frames")
        out.append(k % len(frames))
    return out


def color_limits(frames, style):
    """The style's colour limits, or the column's range over all `frames`."""
    if style.clim or not style.color:
        return style.clim
    values = [f[style.color] for _, f in frames if style.color in f]
    return (float(min(np.min(v) for v in values)), float(max(np.max(v) for v in values))) \
        if values else None


class Style:
    """How frames are drawn: view ('side' with a sea level, or 'plan'), the per-atom colour
    column (None: one colour), its limits and map, the vertical exaggeration (side view),
    the timestep (titles in seconds) and the width in pixels."""

    def __init__(self, view="side", color=None, clim=None, cmap="viridis", exaggeration=1.0,
                 sea_level=0.0, dt=None, width=1280, label=None, log=False):
        if view not in ("side", "plan"):
            raise ValueError(f"view must be side or plan, not '{view}'")
        self.view, self.color, self.clim, self.cmap = view, color, clim, cmap
        self.exaggeration = exaggeration if view == "side" else 1.0
        self.sea_level = sea_level if view == "side" else None
        self.dt, self.width, self.label = dt, width, label or color
        self.log = log  # colours on a log scale (values <= 0 take the lowest colour)

    def title(self, step):
        return f"t = {step * self.dt:.4g} s (step {step})" if self.dt else f"step {step}"

    def figure(self, xlim, ylim, rows=1):
        """A figure of `rows` panels whose axes have the data's shape."""
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        w = 10.0
        h = w * self.exaggeration * (ylim[1] - ylim[0]) / (xlim[1] - xlim[0])
        h = min(max(h, 1.0), 12.0)
        extra = 1.2 if self.color else 0.0
        fig, axes = plt.subplots(rows, 1, figsize=(w + extra, rows * (h + 0.9) + 0.3),
                                 squeeze=False, layout="constrained")
        return fig, axes[:, 0]

    def draw(self, ax, step, frame, xlim, ylim):
        if self.color and self.color not in frame:
            raise ValueError(f"no column '{self.color}' in the dump (it has: "
                             f"{', '.join(frame)})")
        clim = self.clim or ((np.min(frame[self.color]), np.max(frame[self.color]))
                             if self.color else (0, 1))
        disks = snapshot.draw(ax, frame, color=self.color or "", clim=clim,
                              sea_level=self.sea_level, cmap=self.cmap,
                              exaggeration=self.exaggeration)
        if not self.color:
            disks.set_facecolor("#4a7fb5")
        elif self.log:
            from matplotlib.colors import LogNorm

            hi = max(clim[1], 1e-300)
            lo = clim[0] if clim[0] > 0 else hi * 1e-6
            disks.set_norm(LogNorm(vmin=lo, vmax=hi))
            disks.set_array(np.maximum(frame[self.color], lo))
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)" if self.exaggeration == 1.0
                      else f"y (m, vertical scale {self.exaggeration:g}x)")
        ax.set_title(self.title(step), fontsize=10)
        return disks


def snapshots(frames, picks, output, style, xlim=None, ylim=None, dpi=None):
    """A column of the frames `picks` (pick()) in one PNG, framed on the floes of those."""
    chosen = [frames[k] for k in pick(frames, picks)]
    style.clim = color_limits(chosen, style)
    fx, fy = framing(chosen, sea_level=style.sea_level)
    xlim, ylim = xlim or fx, ylim or fy
    fig, axes = style.figure(xlim, ylim, rows=len(chosen))
    for ax, (step, frame) in zip(axes, chosen):
        disks = style.draw(ax, step, frame, xlim, ylim)
    if style.color:
        fig.colorbar(disks, ax=list(axes), label=style.label, shrink=0.8)
    fig.savefig(output, dpi=dpi or style.width / fig.get_size_inches()[0])
    import matplotlib.pyplot as plt

    plt.close(fig)


def ffmpeg():
    exe = shutil.which("ffmpeg")
    if not exe:
        raise ValueError("ffmpeg not found: apt-get install ffmpeg (tools/setup.sh --debs "
                         "installs it)")
    return exe


def movie(frames, output, style, fps=10, xlim=None, ylim=None):
    """Every frame drawn on the same axes (framed on all floes of all frames), joined into
    `output`: .mp4 (H.264, yuv420p: plays everywhere) or .gif.  Returns the frame count."""
    ext = os.path.splitext(output)[1].lower()
    if ext not in (".mp4", ".gif"):
        raise ValueError(f"{output}: a movie is .mp4 or .gif")
    exe = ffmpeg()
    style.clim = color_limits(frames, style)
    fx, fy = framing(frames, sea_level=style.sea_level)
    xlim, ylim = xlim or fx, ylim or fy
    import matplotlib.pyplot as plt

    with tempfile.TemporaryDirectory(prefix="seaice-movie-") as tmp:
        fig, axes = style.figure(xlim, ylim)
        dpi = style.width / fig.get_size_inches()[0]
        for n, (step, frame) in enumerate(frames):
            ax = axes[0]
            ax.clear()
            disks = style.draw(ax, step, frame, xlim, ylim)
            if n == 0 and style.color:
                fig.colorbar(disks, ax=ax, label=style.label, shrink=0.8)
            fig.savefig(os.path.join(tmp, f"frame{n:06d}.png"), dpi=dpi)
        plt.close(fig)
        codec = (["-c:v", "libx264", "-pix_fmt", "yuv420p",
                  "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"] if ext == ".mp4" else [])
        run = subprocess.run([exe, "-y", "-loglevel", "error", "-framerate", str(fps), "-i",
                              os.path.join(tmp, "frame%06d.png")] + codec + [output],
                             capture_output=True, text=True)
        if run.returncode != 0:
            raise ValueError(f"ffmpeg failed: {run.stderr.strip()}")
    return len(frames)
