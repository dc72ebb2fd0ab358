#!/usr/bin/env python3
"""Draws the figures of `whipple validate` from the CSV files whipple writes.

Usage: plot_figures.py JOBS.json   (written by validation/figures.cpp)
Each job names its kind, the CSV files (relative to the job file's folder), the output stem
and a title; every figure is saved as stem.png and stem.svg, each written to a temporary
file first and renamed, so that no half-written figure is ever left.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402

MODE_NAMES = ["weave", "capsize", "castering"]
MODE_COLOURS = ["tab:blue", "tab:red", "tab:green"]


def read_csv(path):
    """Returns (header, columns as numpy arrays)."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().rstrip("\n").split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return header, data


def runs(mask):
    """(start, stop) index ranges where mask is True."""
    edges = np.flatnonzero(np.diff(np.concatenate(([0], mask.astype(int), [0]))))
    return list(zip(edges[0::2], edges[1::2]))


def eigenvalues(ax, folder, csv, title):
    """Figure 3: real parts solid, imaginary parts dashed, coloured by mode."""
    _, data = read_csv(os.path.join(folder, csv[0]))
    _, marks = read_csv(os.path.join(folder, csv[1]))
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
                ax.plot(v[start:stop], re[start:stop, k], "-", color=MODE_COLOURS[m], lw=1.6,
                        label=label_once(f"Re {MODE_NAMES[m]}"))
                # Im > 0 only (the conjugates mirror it); 1e-9 ignores rounding noise of real roots.
                positive = im[start:stop, k] > 1e-9
                for a, b in runs(positive):
                    if b - a < 2:
                        continue
                    ax.plot(v[start + a:start + b], im[start + a:start + b, k], "--", color=MODE_COLOURS[m],
                            lw=1.4, label=label_once(f"Im {MODE_NAMES[m]}"))
    v_d, v_w, v_c = marks[0]
    if not (math.isnan(v_w) or math.isnan(v_c)) and v_w < v_c:
        ax.axvspan(v_w, v_c, color="0.85", zorder=0, label=f"self-stable {v_w:.3f} < v < {v_c:.3f} m/s")
    for name, value in (("v_d", v_d), ("v_w", v_w), ("v_c", v_c)):
        if not math.isnan(value):
            ax.axvline(value, color="0.3", ls=":", lw=1)
            ax.annotate(f"${name[0]}_{name[2]}$ = {value:.3f}", (value, 9.6), rotation=90, va="top",
                        ha="right", fontsize=9, color="0.2")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlim(v[0], v[-1])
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


def save(fig, folder, stem):
    for extension in ("png", "svg"):
        final = os.path.join(folder, f"{stem}.{extension}")
        temporary = f"{final}.tmp-{os.getpid()}"
        fig.savefig(temporary, format=extension, dpi=150)
        os.replace(temporary, final)
    plt.close(fig)


def main():
    job_file = sys.argv[1]
    folder = os.path.dirname(os.path.abspath(job_file))
    with open(job_file, encoding="utf-8") as f:
        jobs = json.load(f)
    for job in jobs:
        kind = job["kind"]
        if kind == "figure4":
            fig = plt.figure(figsize=(7, 5), layout="constrained")
            figure4(fig, folder, job["csv"], job["title"])
        else:
            fig, ax = plt.subplots(figsize=(8.5, 5) if kind == "eigenvalues" else (7, 5), layout="constrained")
            {"eigenvalues": eigenvalues, "lean": lean, "energy": energy}[kind](ax, folder, job["csv"], job["title"])
        save(fig, folder, job["stem"])


if __name__ == "__main__":
    main()
