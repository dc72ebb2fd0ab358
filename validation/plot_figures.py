#!/usr/bin/env python3
"""Draws the figures of `whipple validate` from the CSV files whipple writes.

Usage: plot_figures.py JOBS.json   (written by common/figures.cpp)
Each job names its kind, the CSV files (relative to the job file's folder), the output stem
and a title (a "boundary" job may also name its "push", e.g. "lean_rate [rad/s]", and an
"eigenvalues_compare" job its bicycles' "labels"); every
figure is saved as stem.png and stem.svg, each written to a temporary file first and
renamed, so that no half-written figure is ever left. Two kinds read the animation page's
data (a JSON file) instead: "bicycle_side", the side view of `whipple draw` (side_view.py),
and "video", the video of `simulate --video` (run_video.py: the job's "extension", ".mp4"
or ".gif", "fps" and "size", written as stem + extension). An unknown kind exits with status 2
before any figure is drawn.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
from matplotlib import colors, lines, patches, patheffects  # noqa: E402
import numpy as np  # noqa: E402

# side_view.py and run_video.py lie beside this script (installed or linked into the build tree).
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_video  # noqa: E402
import side_view  # noqa: E402

MODE_NAMES = ["weave", "capsize", "castering"]
MODE_COLOURS = ["tab:blue", "tab:red", "tab:green"]

# The outcome codes of a parameter study's runs (the "outcome" column), with their colours.
OUTCOME_NAMES = ["recovered", "capsizes", "weave_grows", "bounded_weave", "steady_turn", "undecided",
                 "fell", "lifted", "failed", "refused"]
OUTCOME_COLOURS = ["tab:green", "tab:pink", "tab:olive", "tab:orange", "tab:blue", "white", "tab:red",
                   "tab:purple", "black", "0.65"]
# The critical speeds of the linear model: name, line style; v_d dotted, v_w and v_c dashed.
CRITICAL_SPEEDS = [("d", ":"), ("w", "--"), ("c", "--")]


def read_csv(path):
    """Returns (header, columns as numpy arrays)."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().rstrip("\n").split(",")
        if not f.readline():  # a table without rows (a study none of whose pushes recover)
            return header, np.empty((0, len(header)))
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return header, data


def runs(mask):
    """(start, stop) index ranges where mask is True."""
    edges = np.flatnonzero(np.diff(np.concatenate(([0], mask.astype(int), [0]))))
    return list(zip(edges[0::2], edges[1::2]))


def eigenvalues(ax, folder, csv, title):
    """Figure 3: real parts solid, imaginary parts dashed, coloured by mode. A third CSV
    (`whipple eigen --figure`) adds the uncertainty band of each curve (Re low 1-4, Re high
    1-4, Im low 1-4, Im high 1-4), and then the speeds file has two more rows, the low and
    high ends of v_d, v_w, v_c."""
    _, data = read_csv(os.path.join(folder, csv[0]))
    _, marks = read_csv(os.path.join(folder, csv[1]))
    bands = read_csv(os.path.join(folder, csv[2]))[1] if len(csv) > 2 else None
    v = data[:, 0]
    re, im, mode = data[:, 1:5], data[:, 5:9], data[:, 9:13].astype(int)
    labelled = set()

    def label_once(text):
        """The legend label the first time a curve kind is drawn, None afterwards."""
        if text in labelled:
            return None
        labelled.add(text)
        return text

    for k in range(4):
        for m in range(3):
            for start, stop in runs(mode[:, k] == m):
                stop = min(stop + 1, len(v))  # join the run to the next point
                if bands is not None:
                    ax.fill_between(v[start:stop], bands[start:stop, 1 + k], bands[start:stop, 5 + k],
                                    color=MODE_COLOURS[m], alpha=0.25, lw=0)
                ax.plot(v[start:stop], re[start:stop, k], "-", color=MODE_COLOURS[m], lw=1.6,
                        label=label_once(f"Re {MODE_NAMES[m]}"))
                # Im > 0 only (the conjugates mirror it); 1e-9 ignores rounding noise of real roots.
                positive = im[start:stop, k] > 1e-9
                for a, b in runs(positive):
                    if b - a < 2:
                        continue
                    if bands is not None:
                        ax.fill_between(v[start + a:start + b], bands[start + a:start + b, 9 + k],
                                        bands[start + a:start + b, 13 + k], color=MODE_COLOURS[m], alpha=0.15,
                                        lw=0)
                    ax.plot(v[start + a:start + b], im[start + a:start + b, k], "--", color=MODE_COLOURS[m],
                            lw=1.4, label=label_once(f"Im {MODE_NAMES[m]}"))
    v_d, v_w, v_c = marks[0]
    if not (math.isnan(v_w) or math.isnan(v_c)) and v_w < v_c:
        ax.axvspan(v_w, v_c, color="0.85", zorder=0, label=f"self-stable {v_w:.3f} < v < {v_c:.3f} m/s")
        if len(marks) == 3:
            # The uncertain ends of the self-stable range, lighter.
            for low, high in ((marks[1][1], marks[2][1]), (marks[1][2], marks[2][2])):
                ax.axvspan(low, high, facecolor="0.93", zorder=0, hatch="//", edgecolor="0.75", lw=0,
                           label=label_once("uncertain end of the self-stable range"))
    for name, value in (("v_d", v_d), ("v_w", v_w), ("v_c", v_c)):
        if not math.isnan(value):
            ax.axvline(value, color="0.3", ls=":", lw=1)
            ax.annotate(f"${name[0]}_{name[2]}$ = {value:.3f}", (value, 9.6), rotation=90, va="top",
                        ha="right", fontsize=9, color="0.2")
    if bands is not None:
        ax.add_patch(patches.Rectangle((0, 0), 0, 0, color="0.5", alpha=0.25, lw=0,
                                       label="uncertainty band (95 %)"))
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlim(v[0], v[-1])
    ax.set_ylim(-10, 10)
    ax.set_xlabel("forward speed v [m/s]")
    ax.set_ylabel("eigenvalue $\\lambda$ [1/s]")
    ax.set_title(title)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)


def eigenvalues_compare(ax, folder, csv, title, labels=None):
    """Figure 3 of several bicycles in one figure (`whipple eigen --bicycle B1,B2,...
    --figure`): one colour per bicycle, real parts solid, imaginary parts (> 0) dashed, and
    each bicycle's v_w and v_c as vertical lines of its colour. `csv` pairs each bicycle's
    eigenvalue table with its speeds file; `labels` names the bicycles in that order."""
    colours = matplotlib.colormaps["tab10"].colors
    v_low, v_high = math.inf, -math.inf
    for b in range(len(csv) // 2):
        colour = colours[b % len(colours)]
        _, data = read_csv(os.path.join(folder, csv[2 * b]))
        _, marks = read_csv(os.path.join(folder, csv[2 * b + 1]))
        v = data[:, 0]
        v_low, v_high = min(v_low, v[0]), max(v_high, v[-1])
        for k in range(4):
            ax.plot(v, data[:, 1 + k], "-", color=colour, lw=1.4, label=labels[b] if k == 0 else None)
            for start, stop in runs(data[:, 5 + k] > 1e-9):  # Im > 0 only, as Figure 3
                if stop - start >= 2:
                    ax.plot(v[start:stop], data[start:stop, 5 + k], "--", color=colour, lw=1.1)
        for letter, value in (("w", marks[0][1]), ("c", marks[0][2])):
            if not math.isnan(value):
                ax.axvline(value, color=colour, ls=":", lw=1.2)
                ax.annotate(f"$v_{letter}$ = {value:.3f}", (value, 9.6), rotation=90, va="top", ha="right",
                            fontsize=8, color=colour)
    ax.plot([], [], "-", color="0.3", label="Re $\\lambda$")
    ax.plot([], [], "--", color="0.3", label="Im $\\lambda$ > 0")
    ax.plot([], [], ":", color="0.3", label="$v_w$, $v_c$")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlim(v_low, v_high)
    ax.set_ylim(-10, 10)
    ax.set_xlabel("forward speed v [m/s]")
    ax.set_ylabel("eigenvalue $\\lambda$ [1/s]")
    ax.set_title(title)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)


def figure4(fig, folder, csv, title):
    """Figure 4: lean and steer rates, and the forward speed, against time."""
    header, data = read_csv(os.path.join(folder, csv[0]))
    t = data[:, 0]
    top, bottom = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    top.plot(t, data[:, 1], label="roll rate $\\dot\\phi$")
    top.plot(t, data[:, 2], label="steer rate $\\dot\\delta$")
    top.axhline(0, color="k", lw=0.6)
    top.set_ylabel("angular velocity [rad/s]")
    top.legend(loc="upper right")
    top.set_title(title)
    bottom.plot(t, data[:, 3], color="tab:green", label="forward speed $v = -\\dot\\theta_R r_R$")
    bottom.set_ylabel("v [m/s]")
    bottom.set_xlabel("time t [s]")
    bottom.legend(loc="upper right")
    bottom.ticklabel_format(axis="y", useOffset=False)


def bode(fig, folder, csv, title):
    """`whipple bode`: the magnitude [dB] and the unwrapped phase [deg] of a transfer function
    of (5.3) against the frequency on a log axis, one colour per speed (the CSV holds omega,
    the magnitude at each speed, then the phase at each speed)."""
    header, data = read_csv(os.path.join(folder, csv[0]))
    omega = data[:, 0]
    count = (len(header) - 1) // 2
    top, bottom = fig.subplots(2, 1, sharex=True)
    for k in range(count):
        label = header[1 + k].split(" at ", 1)[1].rsplit(" [", 1)[0]  # "v = 5 m/s"
        top.semilogx(omega, data[:, 1 + k], lw=1.4, label=label)
        bottom.semilogx(omega, data[:, 1 + count + k], lw=1.4, label=label)
    top.set_ylabel("magnitude [dB]")
    top.set_title(title)
    top.grid(True, which="both", lw=0.3)
    top.legend(loc="best", fontsize=8)
    bottom.set_ylabel("phase [deg]")
    bottom.set_xlabel("frequency $\\omega$ [rad/s]")
    bottom.grid(True, which="both", lw=0.3)
    bottom.set_xlim(omega[0], omega[-1])


def phasors(fig, folder, csv, title):
    """`whipple modes --figure`: each eigenvector as phasors in the complex plane, one panel
    per eigenvalue: the lean phi = 1 (black) and the steer delta / phi (the mode's colour),
    whose angle from the lean is the steer's phase lead (the CSV: slot, mode code, Re and Im
    of the eigenvalue, Re and Im of delta / phi)."""
    _, data = read_csv(os.path.join(folder, csv[0]))
    axes = fig.subplots(1, len(data))
    for ax, (slot, mode, re, im, d_re, d_im) in zip(np.atleast_1d(axes), data):
        reach = 1.15 * max(1.0, math.hypot(d_re, d_im))
        ax.annotate("", (1.0, 0.0), (0.0, 0.0), arrowprops={"arrowstyle": "-|>", "color": "k", "lw": 1.4})
        ax.annotate("", (d_re, d_im), (0.0, 0.0),
                    arrowprops={"arrowstyle": "-|>", "color": MODE_COLOURS[int(mode)], "lw": 1.8})
        ax.text(1.0, 0.0, " $\\phi$", va="bottom", fontsize=9)
        ax.text(d_re, d_im, " $\\delta$", va="bottom", fontsize=9, color=MODE_COLOURS[int(mode)])
        ax.axhline(0, color="0.7", lw=0.5)
        ax.axvline(0, color="0.7", lw=0.5)
        ax.set_xlim(-reach, reach)
        ax.set_ylim(-reach, reach)
        ax.set_aspect("equal")
        ax.set_title(f"{int(slot)}: {MODE_NAMES[int(mode)]}\n$\\lambda$ = {re:.3f} {im:+.3f}i", fontsize=9)
        ax.set_xlabel("Re", fontsize=8)
        ax.tick_params(labelsize=7)
    fig.suptitle(title)


def lean(ax, folder, csv, title):
    """The lean angle of the nonlinear run beside the linear model's prediction."""
    _, data = read_csv(os.path.join(folder, csv[0]))
    ax.plot(data[:, 0], data[:, 1], label="nonlinear (IDA)")
    ax.plot(data[:, 0], data[:, 2], "--", label="linear (5.3)")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("lean $\\phi$ [rad]")
    ax.set_title(title)
    ax.legend(loc="upper right")


def energy(ax, folder, csv, title):
    """The relative energy error of the nonlinear run against time."""
    _, data = read_csv(os.path.join(folder, csv[0]))
    ax.plot(data[:, 0], data[:, 1], label="$(E - E_0) / |E_0|$")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("relative energy error [-]")
    ax.set_title(title)
    ax.legend(loc="lower right")

def quantity(label):
    """The quantity of a header or push label: "lean_rate [rad/s]" -> "lean_rate"."""
    return label.split("[")[0].strip()


def unit(label):
    """The unit of a header or push label: "lean_rate [rad/s]" -> "rad/s", "" when none."""
    return label.split("[", 1)[1].rsplit("]", 1)[0].strip() if "[" in label else ""


def cell_edges(values):
    """Edges of the cells centred on sorted distinct values: halfway between neighbours, the
    outer ones as far out as the nearest inner one (half a unit, or 5 %, for a single value)."""
    if len(values) == 1:
        half = 0.05 * abs(values[0]) if values[0] != 0 else 0.5
        return np.array([values[0] - half, values[0] + half])
    middle = 0.5 * (values[1:] + values[:-1])
    return np.concatenate(([2 * values[0] - middle[0]], middle, [2 * values[-1] - middle[-1]]))


def full_grid(x, y):
    """(distinct x, distinct y, row index of each cell as an (ny, nx) array) when the points
    are every x value with every y value once each, else None (a scattered sample)."""
    xs, ys = np.unique(x), np.unique(y)
    if len(xs) * len(ys) != len(x) or not (np.isfinite(xs).all() and np.isfinite(ys).all()):
        return None
    cell = np.full((len(ys), len(xs)), -1)
    cell[np.searchsorted(ys, y), np.searchsorted(xs, x)] = np.arange(len(x))
    return (xs, ys, cell) if (cell >= 0).all() else None


def point_layer(ax, x, y, values, grid, cmap, norm):
    """The values drawn as grid cells (pcolormesh, NaN cells blank) or as small markers (NaN
    points as small open grey circles); returns the artist, for a colorbar."""
    if grid is not None:
        xs, ys, cell = grid
        x_edges, y_edges = cell_edges(xs), cell_edges(ys)
        artist = ax.pcolormesh(x_edges, y_edges, np.ma.masked_invalid(values[cell]), cmap=cmap, norm=norm,
                               shading="flat")
        ax.set_xlim(x_edges[0], x_edges[-1])
        ax.set_ylim(y_edges[0], y_edges[-1])
        return artist
    known = np.isfinite(values)
    if not known.all():
        ax.scatter(x[~known], y[~known], s=10, facecolors="none", edgecolors="0.6", linewidths=0.6)
    artist = ax.scatter(x[known], y[known], c=values[known], s=12, cmap=cmap, norm=norm, linewidths=0)
    ax.margins(0.03)
    return artist


def critical_speed_lines(ax, marks):
    """Vertical lines at the linear model's critical speeds v_d (dotted), v_w and v_c (dashed)
    inside the x range, black with a white edge (visible on any colour), each labelled
    "v_w (linear) = ... m/s" for the legend and named on a top axis; NaN ones are skipped.
    Returns the handles of the lines drawn."""
    low, high = ax.get_xlim()
    handles, ticks, names = [], [], []
    for (letter, style), value in zip(CRITICAL_SPEEDS, marks):
        if math.isnan(value) or not low <= value <= high:
            continue
        handles.append(ax.axvline(value, color="k", ls=style, lw=1.2, label=f"v_{letter} (linear) = {value:.3f} m/s",
                                  path_effects=[patheffects.withStroke(linewidth=2.6, foreground="white")]))
        ticks.append(value)
        names.append(f"$v_{letter}$")
    ax.set_xlim(low, high)  # axvline does not widen the view
    if ticks:
        top = ax.secondary_xaxis("top")
        top.set_xticks(ticks, names)
        top.tick_params(length=3, labelsize=9)
    return handles


def study_points(folder, csv):
    """The outcomes CSV and the critical speeds of a map: (header, x, y, outcome, time, grid,
    marks); the critical speeds only when x is the forward speed, else all NaN."""
    header, data = read_csv(os.path.join(folder, csv[0]))
    _, marks = read_csv(os.path.join(folder, csv[1]))
    x, y = data[:, 0], data[:, 1]
    marks = marks[0] if quantity(header[0]) == "speed" else [math.nan] * 3
    return header, x, y, data[:, 2], data[:, 3], full_grid(x, y), marks


def outcome_map(ax, folder, csv, title):
    """A parameter study's outcome (recovered, capsizes, bounded_weave, fell, ...) over its two start
    quantities: a categorical map when the runs form a full grid, else a scatter; the legend,
    beside the axes, lists only the outcomes that occur."""
    header, x, y, outcome, _, grid, marks = study_points(folder, csv)
    codes = np.where(np.isfinite(outcome), outcome, -1).astype(int)
    count = len(OUTCOME_NAMES)
    known = (codes >= 0) & (codes < count)
    values = np.where(known, codes, math.nan)
    cmap = colors.ListedColormap(OUTCOME_COLOURS)
    norm = colors.BoundaryNorm(np.arange(-0.5, count + 0.5), count)
    point_layer(ax, x, y, values, grid, cmap, norm)
    handles = [patches.Patch(facecolor=OUTCOME_COLOURS[k], edgecolor="0.5", label=OUTCOME_NAMES[k])
               for k in range(count) if (codes == k).any()]
    if not known.all():
        handles.append(patches.Patch(facecolor="white", edgecolor="0.5", label="unknown code"))
    handles += critical_speed_lines(ax, marks)
    ax.set_xlabel(header[0])
    ax.set_ylabel(header[1])
    ax.set_title(title)
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)


def time_map(ax, folder, csv, title):
    """A parameter study's time to the outcome (when it was decided, or fell or lifted) over
    its two start quantities, on a continuous colour scale; runs without a time are blank
    (grid) or open grey circles (scatter)."""
    header, x, y, _, time, grid, marks = study_points(folder, csv)
    cmap = matplotlib.colormaps["viridis"].copy()
    cmap.set_bad("white")
    finite = time[np.isfinite(time)]
    norm = colors.Normalize(*(finite.min(), finite.max()) if len(finite) else (0, 1))
    artist = point_layer(ax, x, y, time, grid, cmap, norm)
    ax.figure.colorbar(artist, ax=ax, label="time to the outcome [s]")
    handles = critical_speed_lines(ax, marks)
    if len(finite) < len(time):
        handles.append(patches.Patch(facecolor="white", edgecolor="0.5", label="no time")
                       if grid is not None else
                       lines.Line2D([], [], ls="none", marker="o", ms=4, mfc="none", mec="0.6",
                                               label="no time"))
    ax.set_xlabel(header[0])
    ax.set_ylabel(header[1])
    ax.set_title(title)
    if handles:  # below the axes: the colorbar is beside them
        ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, fontsize=8)


def boundary(ax, folder, csv, title, push=None):
    """The recovery boundary against forward speed: every interval of pushes that recover
    (green bars), the largest push that recovers and the smallest above it that does not, the
    push below which the linear model predicts the run to 10 % (dashed), speeds whose search
    did not converge in the maximum duration (hollow), and the linear critical speeds with the
    self-stable range v_w < v < v_c. `push` names the pushed quantity with its unit, e.g.
    "lean_rate [rad/s]"."""
    header, data = read_csv(os.path.join(folder, csv[0]))
    _, marks = read_csv(os.path.join(folder, csv[1]))
    _, intervals = read_csv(os.path.join(folder, csv[2]))
    v, recovers, fails, linear, converged = (data[:, k] for k in range(5))
    name = f"{quantity(push)} push [{unit(push)}]" if push else f"push [{unit(header[1])}]"
    width = 0.6 * (np.min(np.diff(np.unique(v))) if len(np.unique(v)) > 1 else 1.0)
    for k, (speed, low, high) in enumerate(intervals):
        ax.bar(speed, high - low, width, bottom=low, color="tab:green", alpha=0.3, lw=0,
               label="pushes that recover" if k == 0 else None)
    solid = converged > 0.5
    ax.plot(v, recovers, "-", color="tab:green", lw=1.4)
    ax.plot(v[solid], recovers[solid], "o", color="tab:green", ms=4, label="largest push that recovers")
    ax.plot(v[solid], fails[solid], "x", color="tab:red", ms=4, label="smallest push above it that does not")
    if (~solid).any():
        ax.plot(v[~solid], recovers[~solid], "o", mfc="none", mec="tab:green", ms=6, ls="none",
                label="not converged in the maximum duration")
        ax.plot(v[~solid], fails[~solid], "o", mfc="none", mec="tab:red", ms=6, ls="none")
    ax.plot(v, linear, "--", color="tab:blue", lw=1.2, label="linear model within 10 % below this")
    never = ~np.isfinite(recovers)
    if never.any():
        ax.plot(v[never], np.zeros(never.sum()), "v", color="tab:red", ms=6, ls="none", clip_on=False,
                label="no push recovers")
    always = np.isfinite(recovers) & ~np.isfinite(fails)
    if always.any():
        ax.plot(v[always], recovers[always], "^", color="tab:green", ms=7, ls="none",
                label="largest push tried recovers")
    ax.margins(x=0.02)
    ax.set_ylim(bottom=0)
    v_w, v_c = marks[0][1], marks[0][2]
    low, high = ax.get_xlim()
    if not (math.isnan(v_w) or math.isnan(v_c)) and v_w < v_c and v_w < high and v_c > low:
        ax.axvspan(v_w, v_c, color="0.9", zorder=0, label="self-stable (linear) $v_w < v < v_c$")
    critical_speed_lines(ax, marks[0])
    ax.set_xlabel("forward speed v [m/s]")
    ax.set_ylabel(name)
    ax.set_title(title)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)


def turn_lines(ax, x, y, family, stable, wrap=None):
    """Each family of steady turns as one line through its points in order: thin grey where
    unstable, bold blue where stable (a stable run joined to the next point, as Figure 3's
    modes are), its number at its first point. The line breaks where x jumps by more than
    `wrap` (a steer family crossing +-pi). Returns the legend's handles."""
    for k in np.unique(family):
        rows = np.flatnonzero(family == k)
        xs, ys, st = x[rows], y[rows], stable[rows] > 0.5
        breaks = np.flatnonzero(np.abs(np.diff(xs)) > wrap) + 1 if wrap is not None else []
        for px, py, ps in zip(np.split(xs, breaks), np.split(ys, breaks), np.split(st, breaks)):
            ax.plot(px, py, "-", color="0.55", lw=0.9)
            for start, stop in runs(ps):
                stop = min(stop + 1, len(px))
                ax.plot(px[start:stop], py[start:stop], "-", color="tab:blue", lw=2.6, solid_capstyle="round")
        ax.annotate(f"{int(k)}", (xs[0], ys[0]), fontsize=8, color="0.2", xytext=(3, 3), textcoords="offset points")
    return [lines.Line2D([], [], color="0.55", lw=0.9, label="unstable"),
            lines.Line2D([], [], color="tab:blue", lw=2.6, label="stable (every eigenvalue Re < 0)")]


def turn_plane(ax, folder, csv, title):
    """`whipple turns`: the families of steady turns in the lean-steer plane over the whole
    range of both angles, each family numbered as in the command's summary."""
    header, data = read_csv(os.path.join(folder, csv[0]))
    handles = turn_lines(ax, data[:, 2], data[:, 1], data[:, 0], data[:, 4], wrap=math.pi)
    ax.axhline(0, color="k", lw=0.6)
    ax.axvline(0, color="k", lw=0.6)
    ax.set_xlim(-math.pi, math.pi)
    ax.set_ylim(-math.pi / 2, math.pi / 2)
    ax.set_xlabel(f"steer $\\delta$ [{unit(header[2])}]")
    ax.set_ylabel(f"lean $\\phi$ [{unit(header[1])}]")
    ax.set_title(title)
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)


def turn_curve(ax, folder, csv, title):
    """`whipple turns`: the speed (hands-free families) or the steer torque (families at one
    speed) of each steady turn against its lean; the fourth column's header names which."""
    header, data = read_csv(os.path.join(folder, csv[0]))
    handles = turn_lines(ax, data[:, 1], data[:, 3], data[:, 0], data[:, 4])
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlim(-math.pi / 2, math.pi / 2)
    if quantity(header[3]) == "T_delta":
        # Where the steer nears +-pi/2 the rear contact's circle shrinks to millimetres, the
        # yaw rate grows into thousands of rad/s and the torque into millions of N m; a
        # symmetric log scale, linear within +-1 N m, keeps the turns of ordinary riding visible.
        ax.set_yscale("symlog", linthresh=1.0)
    names = {"v": "forward speed v", "T_delta": "steer torque $T_\\delta$"}
    ax.set_xlabel(f"lean $\\phi$ [{unit(header[1])}]")
    ax.set_ylabel(f"{names.get(quantity(header[3]), quantity(header[3]))} [{unit(header[3])}]")
    ax.set_title(title)
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)


def turn_stability_map(ax, folder, csv, title):
    """`whipple turns --stability-map`: the (speed, lean) plane of the turns through upright,
    the stable grid cells shaded, each boundary drawn by kind (a complex pair crossing, "hopf";
    a real eigenvalue crossing 0, "real"), the meeting points and the largest stable lean
    marked, and the linear model's v_w and v_c on lean 0, where the boundaries end."""
    header, grid = read_csv(os.path.join(folder, csv[0]))
    _, curves = read_csv(os.path.join(folder, csv[1]))
    _, speeds = read_csv(os.path.join(folder, csv[2]))
    v, phi, turn, stable = grid[:, 0], grid[:, 1], grid[:, 2], grid[:, 7]
    cells = np.where(turn > 0.5, stable, np.nan)
    point_layer(ax, v, phi, cells, full_grid(v, phi), colors.ListedColormap(["white", "#b9dcb0"]),
                colors.Normalize(0.0, 1.0))
    styles = {0: ("tab:red", "-", "hopf: a complex pair crosses"), 1: ("tab:blue", "--", "real: an eigenvalue crosses 0")}
    handles = [patches.Patch(facecolor="#b9dcb0", edgecolor="0.5", label="stable grid point")]
    for kind, (colour, style, label) in styles.items():
        handles.append(lines.Line2D([], [], color=colour, ls=style, lw=1.8, label=label))
    for curve in np.unique(curves[curves[:, 0] >= 0, 0]):
        rows = curves[curves[:, 0] == curve]
        colour, style, _ = styles[int(rows[0, 1])]
        ax.plot(rows[:, 2], rows[:, 3], ls=style, color=colour, lw=1.8)
    meeting_styles = {2: ("o", "k", "hopf-real: a real and a complex crossing meet"),
                      4: ("D", "tab:purple", "hopf-hopf: two complex pairs cross together"),
                      5: ("s", "white", "double-zero: a Hopf boundary ends on a real one")}
    for code, (marker, colour, label) in meeting_styles.items():
        meetings = curves[curves[:, 1] == code]
        if len(meetings):
            handles.append(ax.plot(meetings[:, 2], meetings[:, 3], marker, color=colour, mec="k", ms=6,
                                   label=label)[0])
    top = curves[curves[:, 1] == 3]
    if len(top):
        handles.append(ax.plot(top[:, 2], top[:, 3], "*", color="gold", mec="k", ms=13,
                               label=f"largest stable lean {top[0, 3]:.4f} rad at {top[0, 2]:.3f} m/s")[0])
    for value, name, marker in zip(speeds[0], ("w", "c"), ("v", "^")):
        if math.isfinite(value):
            handles.append(ax.plot([value], [phi.min()], marker, color="k", ms=8, clip_on=False,
                                   label=f"$v_{name}$ (linear) = {value:.4f} m/s")[0])
    ax.set_xlabel(f"forward speed v [{unit(header[0])}]")
    ax.set_ylabel(f"lean $\\phi$ [{unit(header[1])}]")
    ax.set_title(title)
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)


def save(fig, folder, stem, extensions=(".png", ".svg")):
    for extension in (e.lstrip(".") for e in extensions):
        final = os.path.join(folder, f"{stem}.{extension}")
        temporary = f"{final}.tmp-{os.getpid()}"
        fig.savefig(temporary, format=extension, dpi=150)
        os.replace(temporary, final)
    plt.close(fig)


# kind -> (figure size in inches, drawing function taking (ax, folder, csv, title));
# figure4, bode and phasors draw their own axes and are called with the figure instead.
KINDS = {
    "eigenvalues": ((8.5, 5), eigenvalues),
    "eigenvalues_compare": ((9, 5), eigenvalues_compare),
    "figure4": ((7, 5), figure4),
    "bode": ((7, 6), bode),
    "phasors": ((11, 3.6), phasors),
    "lean": ((7, 5), lean),
    "energy": ((7, 5), energy),
    "outcome_map": ((8.5, 5), outcome_map),
    "time_map": ((7.5, 5.5), time_map),
    "boundary": ((8.5, 5), boundary),
    "turn_plane": ((8.5, 5), turn_plane),
    "turn_curve": ((8.5, 5), turn_curve),
    "turn_stability_map": ((9.5, 5), turn_stability_map),
    "bicycle_side": ((8, 7.5), side_view.side_view),
}

FIGURE_KINDS = {"figure4", "bode", "phasors"}


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_figures.py JOBS.json")  # exit status 1
    job_file = sys.argv[1]
    folder = os.path.dirname(os.path.abspath(job_file))
    with open(job_file, encoding="utf-8") as f:
        jobs = json.load(f)
    for job in jobs:  # all kinds checked before any figure is drawn
        if job.get("kind") not in KINDS and job.get("kind") != "video":
            print(f"plot_figures.py: unknown figure kind {job.get('kind')!r} (stem {job.get('stem')!r})",
                  file=sys.stderr)
            sys.exit(2)
    for job in jobs:
        kind = job["kind"]
        if kind == "video":
            run_video.write_video(folder, job)
            continue
        size, draw = KINDS[kind]
        if kind in FIGURE_KINDS:
            fig = plt.figure(figsize=size, layout="constrained")
            draw(fig, folder, job["csv"], job["title"])
        else:
            fig, ax = plt.subplots(figsize=size, layout="constrained")
            extra = {"push": job.get("push")} if kind == "boundary" else {}
            if kind == "eigenvalues_compare":
                extra = {"labels": job.get("labels") or [f"bicycle {b + 1}" for b in range(len(job["csv"]) // 2)]}
            draw(ax, folder, job["csv"], job["title"], **extra)
        save(fig, folder, job["stem"], job.get("extensions", (".png", ".svg")))


if __name__ == "__main__":
    main()
