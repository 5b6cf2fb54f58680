"""Result objects of the numerical core: raw arrays plus named, documented properties.

Axis order, once for all time results: ``[initial_state, time, dof]``. Units are SI:
time [s], displacement [m], velocity [m/s], energy [J].
"""

from .comparison import Comparison, MethodResult, OrderFit
from .modal_run import ModalRun
from .modes import ModalResult
from .sample import SampleStudy
from .spectrum import OscillatorResponse, ResponseSpectrum
from .sweep import Antiresonance, FrequencySweep, ModeResonance, Resonance, SupportForce
from .time_series import TimeSeries

__all__ = [
    "Antiresonance",
    "Comparison",
    "FrequencySweep",
    "MethodResult",
    "ModalResult",
    "ModalRun",
    "ModeResonance",
    "OrderFit",
    "OscillatorResponse",
    "Resonance",
    "ResponseSpectrum",
    "SampleStudy",
    "SupportForce",
    "TimeSeries",
]
