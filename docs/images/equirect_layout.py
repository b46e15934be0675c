"""Draws docs/images/equirect_layout.png: where world directions fall in an rgraph environment image
(rgraph/scene/environment.py's layout) and which way `rotation:` turns it. Run: python docs/images/equirect_layout.py"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from rgraph.scene.environment import rotate_y  # noqa: E402


def direction(u: float, v: float) -> np.ndarray:
    """The world direction of image point (u, v), v = 0 the top row (the layout's own formula)."""
    phi, theta = 2 * np.pi * u - np.pi, v * np.pi
    return np.array([np.sin(theta) * np.sin(phi), np.cos(theta), -np.sin(theta) * np.cos(phi)])


def main() -> None:
    fig, ax = plt.subplots(figsize=(9, 4.8))
    uu, vv = np.meshgrid(np.linspace(0, 1, 256), np.linspace(0, 1, 128))
    d = direction(uu, vv)
    ax.imshow(np.clip(np.stack([d[0], d[1], d[2]], -1) * 0.5 + 0.5, 0, 1), extent=(0, 1, 1, 0), aspect="auto")
    for u, name in ((0.0, "+Z"), (0.25, "-X"), (0.5, "-Z"), (0.75, "+X"), (1.0, "+Z")):
        ax.axvline(u, color="k", lw=0.6)
        ax.text(u, 0.5, name, ha="center", va="center", fontsize=12, bbox={"fc": "w", "ec": "k"})
    ax.text(0.5, 0.04, "+Y (zenith): row 0", ha="center", va="top", fontsize=10, bbox={"fc": "w"})
    ax.text(0.5, 0.96, "-Y (nadir): last row", ha="center", va="bottom", fontsize=10, bbox={"fc": "w"})
    moved = rotate_y(direction(0.5, 0.5)[None], 90.0)[0]  # where rotation: 90 shows the image centre
    ax.annotate("", xy=(0.25, 0.62), xytext=(0.5, 0.62), arrowprops={"arrowstyle": "->", "lw": 2, "color": "w"})
    ax.text(0.375, 0.66, f"rotation: 90 shows the centre at {'-X' if moved[0] < -0.5 else moved.round(2)}",
            ha="center", va="top", color="w", fontsize=9)
    ax.set_xlabel("u (column): azimuth phi = 2 pi u - pi, from -Z towards +X")
    ax.set_ylabel("v (row from the top): theta = pi v from +Y")
    ax.set_title("environment image layout (colour: the direction, xyz * 0.5 + 0.5)")
    fig.tight_layout()
    fig.savefig(Path(__file__).with_name("equirect_layout.png"), dpi=90)


if __name__ == "__main__":
    main()
