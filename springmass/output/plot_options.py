"""What a reader adjusts of the figures (``plots:``): formats, resolution, which figures,
DOFs, x range, axis scales, phase and size, as one plain frozen record.

:class:`PlotOptions` is built once, by the scenario's check, from ``plots:`` and the
command line, and handed to :mod:`springmass.output.figure_files` and the figures; it
imports neither pydantic nor matplotlib. Every field at its default (``None``, or
``("png",)``) means the figures as they are without ``plots:``, to the byte.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "COMPARE_FIGURES",
    "DEFAULT_PLOTS",
    "FIGURE_NAMES",
    "FORMATS",
    "FREQUENCY_X",
    "TIME_X",
    "PlotOptions",
]

#: The file formats a figure is written in, by file extension.
FORMATS = ("png", "svg", "pdf")

#: The figures each analysis may draw, by the stem of the file it writes (``fft`` is
#: ``fft.png``); ``modes`` belongs to every scenario of more than one DOF.
FIGURE_NAMES = {
    "modes": ("mode_shapes",),
    "simulation": ("displacement", "phase_portrait", "energy", "fft", "poincare"),
    "sweep": ("sweep_amplitude", "sweep_phase", "sweep_supports"),
    "spectrum": ("spectrum",),
    "study": (
        "study_amplitude",
        "study_phase",
        "study_transmissibility",
        "study_displacement",
        "study_histograms",
        "study_scatter",
    ),
}
#: The figures ``springmass compare`` draws into ``OUT/<name>/compare/``.
COMPARE_FIGURES = (
    "compare_trajectories",
    "compare_error",
    "compare_convergence",
    "compare_energy",
    "compare_work_precision",
)
#: The figures whose x axis is time [s] (``time_range`` applies to them) ...
TIME_X = (
    "displacement",
    "energy",
    "study_displacement",
    "compare_trajectories",
    "compare_error",
    "compare_energy",
)
#: ... and those whose x axis is a frequency: ``fft`` in rad/s, the sweeps' as the ratio
#: omega / omega_ref (``frequency_range`` [rad/s] is divided by the scenario's reference).
FREQUENCY_X = (
    "fft",
    "sweep_amplitude",
    "sweep_phase",
    "sweep_supports",
    "study_amplitude",
    "study_phase",
    "study_transmissibility",
)


@dataclass(frozen=True)
class PlotOptions:
    """The figures a scenario's commands draw, and how.

    Attributes
    ----------
    formats : tuple of str
        File formats, each of :data:`FORMATS`; every figure is written once per format
        (``displacement.png``, ``displacement.svg``, ...).
    dpi : int or None
        Resolution of PNGs [dots per inch] (``None``: 100, the 1600 x 1000 px of today).
    figures : tuple of str or None
        The figures drawn, by file stem (``None``: all of them).
    dofs : tuple of int or None
        The DOFs (1-based) drawn in time and sweep figures (``None``: as without it).
    time_range : (float, float) or None
        ``(t0, t1)`` [s] of the figures whose x axis is time.
    frequency_range : (float, float) or None
        ``(omega0, omega1)`` [rad/s] of the figures whose x axis is a frequency.
    x_scale, y_scale : {"linear", "log"} or None
        Axis scales (``None``: each figure's own choice); ``x_scale`` applies to time and
        frequency axes, ``y_scale`` to every value axis (signed values: symmetric log).
    phase : {"wrapped", "continuous"} or None
        Sweep phase in (-180, 180] deg or unwrapped (``None``: continuous, as today).
    size : (float, float) or None
        Figure width and height [in] (``None``: 16 x 10).
    reference : float or None
        The sweep's reference frequency [rad/s], to draw ``frequency_range`` on a ratio axis.
    """

    formats: tuple[str, ...] = ("png",)
    dpi: int | None = None
    figures: tuple[str, ...] | None = None
    dofs: tuple[int, ...] | None = None
    time_range: tuple[float, float] | None = None
    frequency_range: tuple[float, float] | None = None
    x_scale: str | None = None
    y_scale: str | None = None
    phase: str | None = None
    size: tuple[float, float] | None = None
    reference: float | None = None

    def draws(self, stem: str) -> bool:
        """Whether the figure ``stem`` (``"fft"``) is drawn."""
        return self.figures is None or stem in self.figures

    @property
    def changes_view(self) -> bool:
        """Whether a drawn figure differs from the one drawn without ``plots:``."""
        return any(
            getattr(self, key) is not None
            for key in ("dpi", "time_range", "frequency_range", "x_scale", "y_scale", "size")
        )


#: No ``plots:``: every figure, as PNG, as it always was.
DEFAULT_PLOTS = PlotOptions()
