"""Figures of ridefmu's results with matplotlib (``pip install .[plot]``): each function draws
into the axes given (or new ones) and returns them, so figures compose in a notebook."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Iterable, Optional, Sequence

import numpy as np
import pandas as pd

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from . import Model


def _axes(ax: Optional["Axes"], rows: int = 1) -> Any:
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    _, axes = plt.subplots(rows, 1, sharex=True, figsize=(7, 2.6 * rows + 1))
    return axes


def frequency_response(model: "Model", frequencies: Iterable[float], inputs: Optional[Sequence[str]] = None,
                       outputs: Optional[Sequence[str]] = None, ax: Any = None, label: Optional[str] = None) -> Any:
    """Magnitude (log–log) and phase of every ``output/input`` pair over ``frequencies`` (Hz),
    into the two axes ``ax`` (magnitude, phase) or new ones; ``label`` prefixes the legend's
    names (to tell designs apart on the same axes)."""
    frame = model.frequency_response_frame(frequencies, inputs, outputs)
    magnitude, phase = _axes(ax, rows=2)
    for column in frame.columns:
        g = frame[column].to_numpy()
        name = column if label is None else f"{label}: {column}"
        magnitude.loglog(frame.index, np.abs(g), label=name)
        phase.semilogx(frame.index, np.degrees(np.angle(g)), label=name)
    title = f"{model.name}: frequency response" + (" (linearized)" if frame.attrs["linearized"] else "")
    magnitude.set(title=title, ylabel="|G|")
    phase.set(xlabel="frequency (Hz)", ylabel="phase (deg)")
    magnitude.legend(fontsize="small")
    return magnitude, phase


def mode_shapes(model: "Model", ax: Any = None) -> Any:
    """Each mode's mass-normalized shape over the coordinates, labelled with its frequency."""
    modes = model.modes()
    ax = _axes(ax)
    coordinates = modes["coordinates"]
    x = np.arange(len(coordinates))
    width = 0.8 / len(modes["frequency"])
    for k, f in enumerate(modes["frequency"]):
        ax.bar(x + k * width, modes["shapes"][:, k], width, label=f"mode {k + 1}: {f:.2f} Hz")
    ax.set_xticks(x + 0.4 - width / 2, coordinates, rotation=30)
    ax.set(title=f"{model.name}: mode shapes", ylabel="amplitude (mass-normalized)")
    ax.axhline(0, color="black", linewidth=0.5)
    ax.legend(fontsize="small")
    return ax


def simulation(run: pd.DataFrame, columns: Optional[Sequence[str]] = None, ax: Any = None) -> Any:
    """The columns of a :meth:`Model.simulate` run over time, one panel each (default: the
    body's acceleration and every tire force)."""
    if columns is None:
        columns = [c for c in run.columns if c == "body.a" or c.endswith("tire.force")] or list(run.columns[:3])
    axes = _axes(ax, rows=len(columns))
    axes = np.atleast_1d(axes)
    for a, column in zip(axes, columns):
        a.plot(run.index, run[column], linewidth=0.8)
        a.set(ylabel=column)
    axes[-1].set(xlabel="time (s)")
    return axes


def carpet(designs: pd.DataFrame, x: str = "body.a_wk_rms", y: str = "dynamic_tire_load", color: Optional[str] = None,
           ax: Any = None) -> Any:
    """A :func:`ridefmu.sweep`'s designs as points of two metrics (coloured by a third column,
    default the first varied parameter), with the Pareto front drawn through its designs."""
    ax = _axes(ax)
    missing = [c for c in (x, y) if c not in designs.columns]
    if missing:
        raise ValueError(f"carpet: no column {missing}; the sweep's columns are {list(designs.columns)}")
    if color is None:
        color = next((c for c in designs.columns[1:] if c not in (x, y)), None)
    points = ax.scatter(designs[x], designs[y], c=designs[color] if color else None, s=12, cmap="viridis")
    if color:
        ax.figure.colorbar(points, ax=ax, label=color)
    front = designs[designs["pareto"] == 1].sort_values(x)
    ax.plot(front[x], front[y], color="crimson", marker="o", markersize=3, label="Pareto front")
    ax.set(xlabel=x, ylabel=y, title="designs and their Pareto front")
    ax.legend(fontsize="small")
    return ax
