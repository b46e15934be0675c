"""What ``rgraph tradeoff`` writes for a study: ``results.json``, ``table.csv``, ``table.md``, ``plot.png``
(error against time, the Pareto front marked) and ``strip.png`` (every configuration beside the reference).

Titled by the study's name and description, never the --out folder's; the plot's titles wrap to fit the
figure and the strip's labels wrap to their tiles (tiles of tiny renders are enlarged), so neither is cut off
nor overlaps at any size.
"""

from __future__ import annotations

import csv
import io
import json
import textwrap
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..core.extras import require

__all__ = ["pareto_front", "fmt_value", "write_report", "wrap_title", "label_lines"]


def pareto_front(times: Sequence[float], errors: Sequence[float]) -> list[int]:
    """Indices of configurations no other one beats in both time and error."""
    idx = []
    for i, (t, e) in enumerate(zip(times, errors)):
        if not any((t2 <= t and e2 <= e) and (t2 < t or e2 < e) for t2, e2 in zip(times, errors)):
            idx.append(i)
    return sorted(idx, key=lambda i: times[i])


def fmt_value(v: Any) -> str:
    """A swept value as labels and overrides show it (booleans as YAML writes them)."""
    return str(v).lower() if isinstance(v, bool) else str(v)


def _cell(v: Any) -> str:
    """A table value: counts as counts (20000, not 20000.00000), errors to five places."""
    if v is None:
        return ""
    return str(int(v)) if float(v).is_integer() and abs(v) >= 1 else f"{v:.5f}"


def _title(study: dict[str, Any], limit: int = 160) -> str:
    """What a study's table and plot are titled: its name and description (cut to ``limit`` characters: a 3 MB
    description was the plot's title, 2.3 GB and two minutes to draw), else its pipeline on its scene; never
    the --out folder's name, which says nothing of the study."""
    desc = " ".join(str(study.get("description") or "").split()) or f"{study['pipeline']} on {study['scene']}"
    name = str(study.get("name") or "")
    text = f"{name}: {desc}" if name else desc
    return text if len(text) <= limit else text[: limit - 1] + "…"


def write_report(result: dict[str, Any], out_dir: str, images: list[tuple[str, np.ndarray]], ref_img: np.ndarray,
           refs: dict[str, Any]) -> None:
    from ..core.atomic import atomic_path
    from ..images.display import write_png

    d = Path(out_dir)
    d.mkdir(parents=True, exist_ok=True)
    rows = result["rows"]
    kinds = list(refs)
    # JSON (without the big arrays)
    with atomic_path(d / "results.json") as tmp:
        tmp.write_text(json.dumps(result, indent=2, default=str))
    # CSV
    buf = io.StringIO()
    w = csv.writer(buf)
    keys = list(rows[0]["config"]) if rows else []
    # a reference's own measures beyond the four (oracle-shadow's mismatch, oracle-ibl's relative error, ...)
    extra = [(k, m) for k in kinds for m in (rows[0]["errors"][k] if rows else {}) if m not in ("mae", "rms", "max", "flip")]
    metrics = [(k, m) for k in kinds for m in ("mae", "rms", "max", "flip")] + extra
    w.writerow([*keys, "effect_gpu_ms", "frame_gpu_ms", *(f"{k}_{m}" for k, m in metrics)])
    for r in rows:
        w.writerow([*(fmt_value(r["config"][k]) for k in keys), f"{r['effect_gpu_ms']:.4f}", f"{r['frame_gpu_ms']:.4f}",
                    *(("" if r["errors"][k][m] is None else f"{r['errors'][k][m]:.6g}") for k, m in metrics)])
    with atomic_path(d / "table.csv") as tmp:
        tmp.write_text(buf.getvalue())
    # Markdown
    study = result["study"]
    dev = result["device"]
    title = _title(study)
    lines = [f"# {title}", "",
             f"`{study['pipeline']}` on `{study['scene']}` at {result['size'][0]}x{result['size'][1]}, "
             f"median of {result['frames']} frames, {dev.get('renderer')} ({result['date']}).", "",
             "| " + " | ".join([*keys, "effect GPU ms", "frame GPU ms", *(f"{k} MAE" for k in kinds),
                                *(f"{k} FLIP" for k in kinds), *(f"{k} {m}" for k, m in extra), "Pareto"]) + " |",
             "| " + " | ".join(["---"] * (len(keys) + 2 + 2 * len(kinds) + len(extra) + 1)) + " |"]
    for r in rows:
        on = [k for k in kinds if r["label"] in result["pareto"][k]]
        flips = [("" if r["errors"][k]["flip"] is None else f"{r['errors'][k]['flip']:.4f}") for k in kinds]
        lines.append("| " + " | ".join([*(fmt_value(r["config"][k]) for k in keys), f"{r['effect_gpu_ms']:.3f}", f"{r['frame_gpu_ms']:.3f}",
                                         *(f"{r['errors'][k]['mae']:.5f}" for k in kinds), *flips,
                                         *(_cell(r["errors"][k][m]) for k, m in extra), "★" if on else ""]) + " |")
    lines += ["", "![error against time](plot.png)", "", "![configurations beside the reference](strip.png)", ""]
    with atomic_path(d / "table.md") as tmp:
        tmp.write_text("\n".join(lines))
    _plot(result, kinds, d / "plot.png")
    write_png(d / "strip.png", _strip(images, ref_img))


def _plot(result: dict[str, Any], kinds: list[str], path: Path) -> None:
    matplotlib = require("matplotlib", "rgraph tradeoff (its plot)", "tradeoff")

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..core.atomic import atomic_path

    rows = result["rows"]
    fig, axes = plt.subplots(1, len(kinds), figsize=(6.4 * len(kinds), 4.8), squeeze=False,
                             layout="constrained")  # the (wrapped) titles get the room they take, no more
    for ax, kind in zip(axes[0], kinds):
        t = [r["effect_gpu_ms"] for r in rows]
        e = [r["errors"][kind]["mae"] for r in rows]
        ax.scatter(t, e, color="#3060c0", zorder=3)
        for r, ti, ei in zip(rows, t, e):
            short = "/".join(fmt_value(v) for v in r["config"].values())
            ax.annotate(short, (ti, ei), fontsize=7, xytext=(3, 3), textcoords="offset points")
        front = pareto_front(t, e)
        ax.plot([t[i] for i in front], [e[i] for i in front], color="#d04020", lw=1.5, zorder=2, label="Pareto front")
        ax.set_xlabel("GPU time of the effect (ms, median)")
        ax.set_ylabel(f"mean absolute error vs {kind}")
        labels = f"{result['study']['scene']}: {kind}  (labels: {' / '.join(rows[0]['config']) if rows else ''})"
        ax.set_title("\n".join(wrap_title(labels, _PANEL_CHARS, 2)), fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.margins(x=0.1, y=0.1)  # room for the labels of the outermost points
        ax.legend(fontsize=8)
    head = wrap_title(f"{_title(result['study'])} ({str(result['device'].get('renderer'))[:60]})",
                      _PANEL_CHARS * len(kinds), 3)
    fig.suptitle("\n".join(head), fontsize=9)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)


_PANEL_CHARS = 78  # characters of a 9-pt title line across one 6.4-inch panel
_TILE_MIN_W = 160  # a strip tile's least width: labels stay legible beside renders as small as 32x18
_LABEL_LINE_H = 12


def wrap_title(text: str, width: int, most: int) -> list[str]:
    """``text`` in lines of at most ``width`` characters, at most ``most`` of them (the last cut with …):
    a title that fits its figure instead of running off its edges."""
    lines = textwrap.wrap(text, width=max(width, 8), break_long_words=True) or [""]
    if len(lines) > most:
        lines = lines[:most]
        lines[-1] = lines[-1][: max(width - 1, 1)].rstrip() + "…"
    return lines


def label_lines(draw: Any, font: Any, text: str, width: float, most: int = 3) -> list[str]:
    """``text`` broken into lines no wider than ``width`` pixels in ``font`` (at most ``most``; the last cut
    with …): each tile's label stays under its tile, whatever the render size."""
    text = text[: most * (int(width) + 2)]  # what cannot fit in `most` lines of `width` pixels is never measured
    words, lines, line = text.replace(",", ", ").split(), [], ""
    for word in words:
        trial = f"{line} {word}".strip()
        if draw.textlength(trial, font=font) <= width or not line:
            line = trial
        else:
            lines.append(line)
            line = word
    lines.append(line)
    lines = [_fit(draw, font, x, width) for x in lines]
    if len(lines) > most:
        lines = lines[: most - 1] + [_fit(draw, font, lines[most - 1] + " …", width, force=True)]
    return lines


def _fit(draw: Any, font: Any, text: str, width: float, force: bool = False) -> str:
    """``text`` cut (with …) to ``width`` pixels: a bisection over its length, so a label of 20,000
    characters costs a few measurements, not one per character."""
    text = text[: int(width) + 2]  # no glyph is narrower than a pixel: the rest cannot fit
    if draw.textlength(text, font=font) <= width and not force:
        return text
    lo, hi = 0, len(text)
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if draw.textlength(text[:mid] + "…", font=font) <= width:
            lo = mid
        else:
            hi = mid - 1
    return text[:lo].rstrip() + "…"


def _strip(images: list[tuple[str, np.ndarray]], ref_img: np.ndarray) -> np.ndarray:
    from PIL import Image, ImageDraw, ImageFont

    tiles = [("reference", ref_img), *images]
    h, w = ref_img.shape[:2]
    scale = min(240 / max(w, 1), 240 / max(h, 1), max(1.0, _TILE_MIN_W / max(w, 1)))  # bounded both ways
    tw, th = max(1, int(w * scale)), max(1, int(h * scale))
    cols = min(len(tiles), 6)
    rows = (len(tiles) + cols - 1) // cols
    probe = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    try:
        font = ImageFont.load_default(size=10)
    except TypeError:
        font = ImageFont.load_default()
    labels = [label_lines(probe, font, label, tw - 6) for label, _ in tiles]
    band = 6 + _LABEL_LINE_H * max(len(x) for x in labels)
    sheet = Image.new("RGB", (cols * tw, rows * (th + band)), (24, 24, 24))
    draw = ImageDraw.Draw(sheet)
    for i, ((_, img), lines) in enumerate(zip(tiles, labels)):
        r, c = divmod(i, cols)
        resample = Image.Resampling.NEAREST if scale > 1 else Image.Resampling.BILINEAR
        sheet.paste(Image.fromarray(img).resize((tw, th), resample), (c * tw, r * (th + band)))
        for k, line in enumerate(lines):
            draw.text((c * tw + 3, r * (th + band) + th + 3 + k * _LABEL_LINE_H), line, fill=(230, 230, 230), font=font)
    return np.asarray(sheet)
