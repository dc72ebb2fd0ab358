"""The video of `whipple simulate --video FILE.mp4|.gif`: the run drawn frame by frame by
matplotlib's animation writers (FFMpegWriter for MP4, PillowWriter for GIF) in a 3D view
(mplot3d) that follows the bicycle from behind, as the animation page's default camera does.
Everything drawn comes from the page's data (whipple/animation/animation_data.hpp): each
body's shape in its own frame and its world transform at every kept sample; this script only
places the shapes by those transforms. Frame k shows the sample nearest t = k / fps, and a
run that ends between frames has one more at its end (docs/animation.md, "Videos"). A progress bar goes to stderr."""
import json
import math
import os
import sys

import matplotlib.pyplot as plt
from matplotlib import animation
from mpl_toolkits.mplot3d.art3d import Line3DCollection
import numpy as np

COLOURS = {"R": "#e67e22", "B": "#c0392b", "H": "#2e6fd8", "F": "#27ae60"}
DPI = 100
HALF_WIDTH = 1.3  # the shown ground around the bicycle, each way [m]
HEIGHT = 1.6  # the shown height, centred on the middle of the wheel centres [m]
ZOOM = 1.9  # mplot3d's zoom of the axes' box into the frame


def rotation(q):
    """The rotation matrix of the unit quaternion (x, y, z, w), normalized again (the data round it)."""
    x, y, z, w = np.asarray(q) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def to_plot(points):
    """Paper axes (x forward, y right, z down) -> the plot's (x, -y, -z): z up, right-handed."""
    points = np.atleast_2d(points)
    return points[:, 0], -points[:, 1], -points[:, 2]


def wheel_polylines(r):
    """A wheel in its frame (the rim in the x-z plane, the axle y): the rim, eight spokes and
    the marked sector's edge (0 to pi/3, as the page's coloured sector)."""
    a = np.linspace(0, 2 * math.pi, 73)
    rim = np.stack([r * np.cos(a), 0 * a, r * np.sin(a)], axis=1)
    spokes = [np.array([[0, 0, 0], [r * math.cos(k * math.pi / 4), 0, r * math.sin(k * math.pi / 4)]]) for k in range(8)]
    s = np.linspace(0, math.pi / 3, 12)
    sector = np.concatenate([[[0, 0, 0]], np.stack([0.97 * r * np.cos(s), 0 * s, 0.97 * r * np.sin(s)], axis=1), [[0, 0, 0]]])
    return rim, spokes, sector


class Scene:
    """The drawn artists, placed at a sample by set(i)."""

    def __init__(self, ax, run):
        self.ax, self.run, self.S = ax, run, run["samples"]
        shapes = run["shapes"]
        self.wheels = {}
        for name, r in (("R", shapes["rR"]), ("F", shapes["rF"])):
            rim, spokes, sector = wheel_polylines(r)
            self.wheels[name] = {
                "rim": (rim, ax.plot([], [], [], color="0.15", lw=2.2)[0]),
                "spokes": (spokes, [ax.plot([], [], [], color="0.6", lw=0.6)[0] for _ in spokes]),
                "sector": (sector, ax.plot([], [], [], color=COLOURS[name], lw=2.0)[0]),
            }
        self.frames = {}
        for name in ("B", "H"):
            tubes = [np.array(t) for t in shapes[name]["tubes"]]
            self.frames[name] = (tubes, [ax.plot([], [], [], color=COLOURS[name], lw=3.0)[0] for _ in tubes],
                                 np.array(shapes[name]["mass_centre"]),
                                 ax.plot([], [], [], "o", color=COLOURS[name], ms=6)[0])
        self.tracks = {key: (np.array(self.S[key]).reshape(-1, 3), ax.plot([], [], [], color=COLOURS[c], lw=1.2)[0])
                       for key, c in (("rear_contact", "R"), ("front_contact", "F"))}
        self.grid = Line3DCollection([], colors="#5f7058", linewidths=0.6)
        ax.add_collection3d(self.grid)
        self.poses = {name: np.array(self.S[name]).reshape(-1, 7) for name in ("R", "B", "H", "F")}

    def place(self, name, i, points):
        pose = self.poses[name][i]
        return pose[None, :3] + points @ rotation(pose[3:]).T

    def set(self, i):
        for name, parts in self.wheels.items():
            for key in ("rim", "sector"):
                points, line = parts[key]
                line.set_data_3d(*to_plot(self.place(name, i, points)))
            points, lines = parts["spokes"]
            for p, line in zip(points, lines):
                line.set_data_3d(*to_plot(self.place(name, i, p)))
        for name, (tubes, lines, centre, marker) in self.frames.items():
            for tube, line in zip(tubes, lines):
                line.set_data_3d(*to_plot(self.place(name, i, tube)))
            marker.set_data_3d(*to_plot(self.place(name, i, centre[None, :])))
        goal = self.follow(i)
        for points, line in self.tracks.values():
            # The track's last stretch inside the shown ground (mplot3d does not clip lines).
            outside = np.flatnonzero(np.max(np.abs(points[: i + 1, :2] - goal[:2]), axis=1) > HALF_WIDTH)
            start = outside[-1] + 1 if len(outside) else 0
            line.set_data_3d(*to_plot(points[start: i + 1]))

    def follow(self, i):
        """The camera: behind the bicycle and a little to its left, looking at the middle of
        the wheel centres, as the page's "behind" view (animation/viewer.html)."""
        goal = 0.5 * (self.poses["R"][i, :3] + self.poses["F"][i, :3])
        B = rotation(self.poses["B"][i, 3:])
        heading = np.array([B[0, 0], B[1, 0]])
        heading /= np.linalg.norm(heading)
        right = np.array([-heading[1], heading[0]])
        offset = -4.2 * heading - 1.2 * right  # paper x, y
        ax = self.ax
        ax.view_init(elev=math.degrees(math.atan2(1.3, math.hypot(4.2, 1.2))),
                     azim=math.degrees(math.atan2(-offset[1], offset[0])))
        gx, gy = goal[0], -goal[1]
        ax.set_xlim(gx - HALF_WIDTH, gx + HALF_WIDTH)
        ax.set_ylim(gy - HALF_WIDTH, gy + HALF_WIDTH)
        ax.set_zlim(-goal[2] - HEIGHT / 2, -goal[2] + HEIGHT / 2)
        lines = []
        for k in range(math.floor(gx - HALF_WIDTH), math.ceil(gx + HALF_WIDTH) + 1):
            if gx - HALF_WIDTH <= k <= gx + HALF_WIDTH:
                lines.append([(k, gy - HALF_WIDTH, 0), (k, gy + HALF_WIDTH, 0)])
        for k in range(math.floor(gy - HALF_WIDTH), math.ceil(gy + HALF_WIDTH) + 1):
            if gy - HALF_WIDTH <= k <= gy + HALF_WIDTH:
                lines.append([(gx - HALF_WIDTH, k, 0), (gx + HALF_WIDTH, k, 0)])
        self.grid.set_segments(lines)
        return goal


def frame_samples(t, fps):
    """The sample shown in each frame: the one nearest k / fps, k = 0 .. floor(t_end fps), and
    the last sample where it is not the last frame's."""
    count = math.floor(t[-1] * fps + 1e-9) + 1
    times = np.arange(count) / fps
    right = np.clip(np.searchsorted(t, times), 1, len(t) - 1) if len(t) > 1 else np.zeros(count, dtype=int)
    if len(t) == 1:
        return right
    left = right - 1
    nearest = np.where(np.abs(t[left] - times) <= np.abs(t[right] - times), left, right)
    # A run that ends between two frame times (a fall's exact event) gets a last frame at its end.
    return nearest if nearest[-1] == len(t) - 1 else np.append(nearest, len(t) - 1)


def progress(done, total, stream=sys.stderr):
    width = 30
    filled = round(width * done / total)
    stream.write(f"\rvideo [{'#' * filled}{'.' * (width - filled)}] {done}/{total} frames")
    if done == total:
        stream.write("\n")
    stream.flush()


def write_video(folder, job):
    with open(os.path.join(folder, job["csv"][0]), encoding="utf-8") as f:
        run = json.load(f)
    extension = job["extensions"][0]
    fps = int(job["fps"])
    width, height = job["size"]
    fig = plt.figure(figsize=(width / DPI, height / DPI), dpi=DPI)
    ax = fig.add_axes([0, 0, 1, 1], projection="3d")
    ax.set_axis_off()
    ax.set_box_aspect((2 * HALF_WIDTH, 2 * HALF_WIDTH, HEIGHT), zoom=ZOOM)
    ax.set_proj_type("persp")
    fig.patch.set_facecolor("#dfe8ef")
    ax.set_facecolor("#dfe8ef")
    scene = Scene(ax, run)
    caption = fig.text(0.02, 0.97, "", va="top", fontsize=max(6, height / 60))
    t = np.array(run["samples"]["t"])
    samples = frame_samples(t, fps)
    status = run["status"]
    writer = animation.FFMpegWriter(fps=fps) if extension == ".mp4" else animation.PillowWriter(fps=fps)
    final = os.path.join(folder, job["stem"] + extension)
    temporary = os.path.join(folder, f"{job['stem']}.tmp-{os.getpid()}{extension}")
    with writer.saving(fig, temporary, dpi=DPI):
        for k, i in enumerate(samples):
            scene.set(i)
            text = f"whipple: {job['title']}   t = {t[i]:.2f} s   v = {run['samples']['v'][i]:.3f} m/s"
            if k == len(samples) - 1 and status["status"] != "completed":
                text += f"\n{status['status']} at t = {status['t_end']:.3f} s: {status['message']}"
            caption.set_text(text)
            writer.grab_frame()
            progress(k + 1, len(samples))
    plt.close(fig)
    os.replace(temporary, final)
