"""beatlab — vibration analysis of coupled, lumped-parameter oscillators.

The Rust library behind the ``beatlab`` command line, from Python with NumPy:

>>> import beatlab
>>> m = beatlab.Model.preset("paper")
>>> r = m.modes()
>>> r.frequency_hz.round(4).tolist()      # Hz: the paper's f1 = 2.97, f2 = 5.71
[2.9685, 5.7108]
>>> round(r.beat_period, 4)               # s: 2π/(ω2 − ω1)
0.3647

Units are SI everywhere (kg, m, N/m, N·s/m, s, rad/s, Hz); parameters and
times may also be given as strings with units ("25 N/cm", "1 ms"). Arrays
are NumPy float64 (complex128 for frequency responses) and read-only.
Errors raise :class:`BeatlabError` (a ``ValueError``) with the library's
message. Models pickle, so they can be sent to worker processes
(multiprocessing, Dask, Ray); :mod:`beatlab.distributed` spreads a map over
a Dask cluster.
"""

from ._beatlab import (
    PRESETS,
    BeatlabError,
    Frf,
    Model,
    Modes,
    Simulation,
    Sweep,
    __version__,
    identify,
)

__all__ = [
    "PRESETS",
    "BeatlabError",
    "Frf",
    "Model",
    "Modes",
    "Simulation",
    "Sweep",
    "__version__",
    "identify",
]
