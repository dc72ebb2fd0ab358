"""The side view of `whipple draw` (FILE.png, FILE.svg): the bicycle at rest seen from its
right, in the x-z plane of the paper's axes (x forward, z down drawn upward on screen), from
the "drawing" of the animation page's data (whipple/animation/rest_drawing.hpp): every point
is the library's; this only draws them. Wheels as circles, the frames' tubes, the steer axis,
the trail c and wheelbase w dimensioned, the four mass centres and each body's principal
inertia ellipse in the x-z plane (docs/animation.md, "The bicycle at rest")."""
import json
import math
import os

import numpy as np

COLOURS = {"R": "#e67e22", "B": "#c0392b", "H": "#2e6fd8", "F": "#27ae60"}
NAMES = {"R": "rear wheel R", "B": "rear frame B", "H": "front frame H", "F": "front wheel F"}


def screen(p):
    """Paper (x, y, z) -> the figure's (x, -z): z down is drawn upward."""
    return p[0], -p[2]


def ellipse_points(e, count=100):
    """The ellipsoid's principal section in the x-z plane: the two principal axes with no y
    component (B's and H's inertia have no xy or yz entry, (3.1), and the wheels' are
    diagonal), so the ellipse through the centre spanned by them."""
    axes = np.array(e["axes"])  # rows: the principal axes
    order = np.argsort(np.abs(axes[:, 1]))[:2]
    t = np.linspace(0, 2 * math.pi, count)
    centre = np.array(e["centre"])
    points = (centre[None, :] + np.outer(np.cos(t), e["semi_axes"][order[0]] * axes[order[0]])
              + np.outer(np.sin(t), e["semi_axes"][order[1]] * axes[order[1]]))
    return points[:, 0], -points[:, 2]


def dimension(ax, x0, x1, y, text, colour):
    """A dimension line between x0 and x1 at height y below the ground, its text under it."""
    ax.annotate("", (x0, y), (x1, y), arrowprops={"arrowstyle": "<->", "color": colour, "lw": 1.2})
    for x in (x0, x1):
        ax.plot([x, x], [0, y - 0.02], color=colour, lw=0.6)
    ax.text((x0 + x1) / 2, y - 0.03, text, ha="center", va="top", color=colour, fontsize=9)


def side_view(ax, folder, csv, title):
    with open(os.path.join(folder, csv[0]), encoding="utf-8") as f:
        d = json.load(f)["drawing"]
    bodies = d["bodies"]
    for name in ("R", "B", "H", "F"):  # the inertia ellipses first, under the rest
        x, y = ellipse_points(bodies[name]["ellipsoid"])
        ax.fill(x, y, color=COLOURS[name], alpha=0.18, lw=0)
        ax.plot(x, y, color=COLOURS[name], lw=0.8, alpha=0.7)
    for name, centre, radius in (("R", d["rear_wheel_centre"], d["rR"]), ("F", d["front_wheel_centre"], d["rF"])):
        cx, cy = screen(centre)
        t = np.linspace(0, 2 * math.pi, 200)
        ax.plot(cx + radius * np.cos(t), cy + radius * np.sin(t), color="0.15", lw=2)
    for name in ("B", "H"):
        for a, b in d["tubes"][name]:
            ax.plot([a[0], b[0]], [-a[2], -b[2]], color=COLOURS[name], lw=3, solid_capstyle="round")
    (gx, gy), (tx, ty) = screen(d["steer_axis"][0]), screen(d["steer_axis"][1])
    ax.plot([gx, tx], [gy, ty], "--", color="#6c3483", lw=1.2)
    ax.text(tx, ty + 0.03, f"steer axis, $\\lambda$ = {math.degrees(d['lambda']):.1f}$\\degree$", ha="center",
            va="bottom", color="#6c3483", fontsize=9)
    ax.axhline(0, color="0.4", lw=1)
    for name in ("R", "B", "H", "F"):
        x, y = screen(bodies[name]["mass_centre"])
        ax.plot(x, y, "o", ms=7, mfc=COLOURS[name], mec="black", mew=0.8,
                label=f"{NAMES[name]}: mass centre (x, z) = ({x:.3f}, {-y:.3f}) m")
    px, qx = d["rear_contact"][0], d["front_contact"][0]
    ax.plot([px, qx], [0, 0], "k^", ms=6)
    dimension(ax, px, qx, -0.06, f"wheelbase w = {d['w']:.4f} m", "black")
    dimension(ax, qx, gx, -0.19, f"trail c = {d['c']:.4f} m", "#6c3483")
    ax.set_aspect("equal")
    ax.margins(0.05)
    ax.set_xlabel("x [m] (forward)")
    ax.set_ylabel("-z [m] (up)")
    ax.set_title(title)
    ax.plot([], [], color="0.5", lw=6, alpha=0.3, label="inertia ellipses (uniform solid ellipsoids)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=8)
