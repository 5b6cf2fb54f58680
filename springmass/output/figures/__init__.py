"""Figures of time runs, frequency sweeps, modes, parameter studies and comparisons.

An edge package: it imports matplotlib (never pyplot, so there is no global figure state)
and is itself imported lazily by the runner and the CLI. Every figure is a matplotlib
``Figure`` on the Agg canvas, drawn in the style of :mod:`.style`; one module per family:

- :mod:`.time`: displacement, phase portrait and energy of a run;
- :mod:`.fft`: amplitude spectra of a run and its FRF estimate;
- :mod:`.sweep`: amplitude and phase responses (resonance labels in :mod:`.labels`);
- :mod:`.modes`: mode shapes;
- :mod:`.study`: one curve per member of a parameter study;
- :mod:`.compare`: the figures of ``springmass compare``;
- :mod:`.spectrum`: the response spectrum of a ground record;
- :mod:`.supports`: the force the walls carry, and its transmissibility.
"""

from .compare import energy_drift_figure, error_figure, method_color, trajectories_figure
from .convergence import convergence_figure, work_precision_figure
from .fft import fft_figure
from .modes import mode_shapes_figure
from .spectrum import spectrum_figure
from .study import amplitude_family_figure, displacement_family_figure, phase_family_figure
from .style import dof_color, save_figure
from .supports import transmissibility_family_figure, transmitted_force_figure
from .sweep import amplitude_figure, phase_response_figure
from .time import displacement_figure, energy_figure, phase_figure

__all__ = [
    "amplitude_family_figure",
    "amplitude_figure",
    "convergence_figure",
    "displacement_family_figure",
    "displacement_figure",
    "dof_color",
    "energy_drift_figure",
    "energy_figure",
    "error_figure",
    "fft_figure",
    "method_color",
    "mode_shapes_figure",
    "phase_family_figure",
    "phase_figure",
    "phase_response_figure",
    "save_figure",
    "spectrum_figure",
    "trajectories_figure",
    "transmissibility_family_figure",
    "transmitted_force_figure",
    "work_precision_figure",
]
