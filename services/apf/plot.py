"""The paper's Figure 9: each chaser's tracked path, the target nodes and the last target position."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from schemas.mission import MissionSummary
from services.apf.model import TargetModel


def write_mission_plot(
    path: str | Path,
    paths: Mapping[str, Sequence[tuple[float, float, float]]],
    model: TargetModel | None,
    summary: MissionSummary | None = None,
) -> Path:
    """Write a PNG (APF frame, z drawn up so the picture reads like the lab) and return its path."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    outcomes = {c.chaser_id: c.outcome for c in summary.chasers} if summary else {}
    figure = Figure(figsize=(8, 6.5), dpi=110)
    axes = figure.add_subplot(projection="3d")
    for chaser_id, points in paths.items():
        track = np.asarray(points, dtype=float).reshape(-1, 3)
        if len(track) == 0:
            continue
        label = f"{chaser_id} ({outcomes[chaser_id]})" if chaser_id in outcomes else chaser_id
        line = axes.plot(track[:, 0], track[:, 1], -track[:, 2], label=label)[0]
        axes.scatter(*track[0, :2], -track[0, 2], marker="o", color=line.get_color())
        axes.scatter(*track[-1, :2], -track[-1, 2], marker="x", color=line.get_color())
    if model is not None:
        for nodes, style, name in (
            (model.attractive, dict(color="tab:green", marker="^"), "attractive nodes"),
            (model.repulsive, dict(color="tab:red", marker="v"), "repulsive nodes"),
            (model.ports, dict(color="black", marker="*", s=120), "docking ports"),
        ):
            if len(nodes):
                axes.scatter(nodes[:, 0], nodes[:, 1], -nodes[:, 2], label=name, **style)
        c = model.centroid
        axes.scatter([c[0]], [c[1]], [-c[2]], color="tab:gray", marker="s", s=80, label="target (last position)")
    axes.set_xlabel("x (m, APF)")
    axes.set_ylabel("y (m, APF)")
    axes.set_zlabel("-z (m, up)")
    title = f"Mission {summary.mission_id}: {summary.duration_s:.1f} s" if summary else "Mission"
    axes.set_title(title)
    if axes.get_legend_handles_labels()[0]:
        axes.legend(loc="upper left", fontsize="small")
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    # Write then rename, so a reader never sees half a PNG.
    partial = out.with_name(out.name + ".part")
    figure.savefig(partial, format="png")
    partial.replace(out)
    return out


__all__ = ["write_mission_plot"]
