"""Type stubs of the compiled module ``beatlab._beatlab`` (units in the docstrings)."""

from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
PRESETS: list[str]

ArrayLike = npt.ArrayLike
Quantity = Union[float, int, str]
F64 = npt.NDArray[np.float64]
# One name or a list of names ("x1" is ["x1"]).
Names = Union[str, Sequence[str]]

class BeatlabError(ValueError):
    """Bad input (the message names the field, value and what is allowed) or
    a result refused by its own self-checks. Arrays must be real and finite
    (complex, bool and object arrays are refused, never truncated); counts,
    mode numbers and rows must be integers in range."""

def identify(data: ArrayLike, rate: Optional[Quantity] = None, *,
             frequencies_hz: Optional[ArrayLike] = None,
             channels: Optional[Names] = None,
             kind: Optional[str] = None,
             method: Optional[str] = None,
             orders: Optional[Tuple[int, int, int]] = None,
             band_hz: Optional[Tuple[float, float]] = None,
             allow_clipped: bool = False) -> Dict[str, Any]:
    """Modes from a measurement (``beatlab identify``): a time record ``data``
    (samples × channels, SI) at ``rate`` Hz — method "era" (default, free
    decay) or "ssi-cov" (ambient) — or, with ``frequencies_hz``, measured
    FRFs ``data`` (lines × outputs, complex; ``kind`` "receptance" (default)
    | "mobility" | "accelerance") — method "lscf". ``orders`` (min, max,
    step), default (2, 40, 2); ``band_hz`` (lo, hi) keeps only the poles in
    it. Returns the ``--json`` dict (method, modes, diagram, channels,
    beats) and arrays: ``frequency_hz``, ``damped_frequency_hz``,
    ``damping_ratio``, ``mpc``, ``sigma_frequency_hz``,
    ``sigma_damping_ratio`` (F64, one per mode), ``stable_orders`` (int64),
    ``shapes`` (complex128, modes × channels, largest component 1+0j), and the
    diagram one entry per pole: ``diagram_order``, ``diagram_frequency_hz``,
    ``diagram_damping_ratio``, ``diagram_status`` (list of str)."""

class Model:
    """A vibration model (coordinates, SI parameters, elements, matrices or
    energies). Immutable; pickles (by its recipe)."""

    @staticmethod
    def preset(name: str) -> "Model":
        """A built-in model: one of ``PRESETS`` ("paper" is the study's system)."""
    @staticmethod
    def load(path: Union[str, "os.PathLike[str]"]) -> "Model":
        """A TOML model file; matrix files are read relative to its folder."""
    @staticmethod
    def from_toml(text: str) -> "Model":
        """A model from TOML text (the model-file format)."""
    @staticmethod
    def from_matrices(M: ArrayLike, K: ArrayLike, C: Optional[ArrayLike] = None,
                      coordinates: Optional[Names] = None,
                      name: str = "matrices") -> "Model":
        """M (kg), K (N/m), optional C (N·s/m): n × n, symmetric, SI;
        coordinates default to q1 … qn."""
    def with_parameters(self, **values: Quantity) -> "Model":
        """A new model with parameters set: numbers SI, strings with units."""
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def coordinates(self) -> list[str]: ...
    @property
    def dof(self) -> int:
        """Degrees of freedom n."""
    @property
    def parameters(self) -> dict[str, float]:
        """name → value in SI units."""
    @property
    def is_damped(self) -> bool: ...
    @property
    def inputs(self) -> list[str]:
        """Names of the base-motion inputs."""
    def modes(self, count: Optional[int] = None, shapes: bool = True,
              sparse: Optional[bool] = None,
              above_hz: Optional[float] = None) -> "Modes":
        """Natural frequencies and mass-normalised shapes (``beatlab modes``);
        the sparse path (automatic past 5000 coordinates) needs ``count``."""
    def sensitivities(self, parameters: Optional[Names] = None,
                      count: Optional[int] = None,
                      sparse: Optional[bool] = None) -> dict[str, Any]:
        """Exact derivatives of λ, ω, f (P × N arrays) and T_b (P) per SI unit
        of each parameter (``beatlab modes --sensitivity``); NaN where none exists."""
    def simulate(self, x0: Optional[ArrayLike] = None, v0: Optional[ArrayLike] = None,
                 duration: Optional[Quantity] = None, dt: Optional[Quantity] = None,
                 method: Optional[str] = None, nonlinear: bool = False,
                 forces: Optional[Names] = None,
                 bases: Optional[Names] = None, window: str = "hann",
                 mode: Optional[int] = None, rtol: Optional[float] = None,
                 atol: Optional[float] = None) -> "Simulation":
        """Time response (``beatlab simulate``): x0 in m or rad (default 0.01
        on the first coordinate, 0 elsewhere), duration and
        dt in s (defaults: the model's, at least 10 s and four beat periods
        of modes 1–2 when longer, at most 200 s; and 1 ms); method "exact" | "rk45" | "verlet" |
        "newmark"."""
    def sweep(self, name: str, values: ArrayLike, count: Optional[int] = None,
              sparse: Optional[bool] = None) -> "Sweep":
        """The modes at each value (SI, strictly monotone) of one parameter."""
    def map(self, x: str, xs: ArrayLike, y: str, ys: ArrayLike,
            quantity: str = "beat-period",
            rows: Optional[Sequence[int]] = None,
            units: Optional[str] = None) -> F64:
        """``quantity`` over xs × ys, shape (len(ys), len(xs)) (or the rows
        ``rows``); "beat-period" in s (inf where ω1 = ω2), "omega1",
        "omega2", "separation" in rad/s, "frequency1", "frequency2",
        "beat-frequency" in Hz, "zeta1", "zeta2", "damped-beat-period";
        ``units`` "hz" | "rad/s" | "rpm" | "cpm" for a frequency quantity."""
    def tolerances(self, tolerances: Mapping[str, Union[str, float]],
                   distribution: str = "normal", samples: int = 100000,
                   seed: int = 0, limits: Sequence[str] = (),
                   keep_samples: bool = False,
                   sampled: Optional[ArrayLike] = None) -> dict:
        """Tolerances propagated (``beatlab tune --tolerance``): first order,
        Monte Carlo, worst case, limits; the CLI's JSON as a dict
        (``keep_samples``: plus "parameter_samples", "quantity_samples")."""
    def tolerance_samples(self, tolerances: Mapping[str, Union[str, float]],
                          start: int, stop: int, distribution: str = "normal",
                          seed: int = 0) -> F64:
        """The quantities (f_i Hz, T_b s) of samples start:stop, shape
        (stop − start, q): rows start:stop of the whole run, bit for bit."""
    def frf(self, input: str, outputs: Names, freq_hz: ArrayLike,
            kind: str = "receptance") -> "Frf":
        """H(f) from ``input`` (coordinate: force; base input: motion) to each
        output; kind "receptance" | "mobility" | "accelerance"."""
    def tune(self, vary: Sequence[str], targets: Sequence[str],
             starts: Optional[int] = None,
             seed: Optional[int] = None,
             ends: Optional[Dict[str, Any]] = None) -> Dict[str, Any]:
        """``vary`` ("NAME=LO:HI") solved for ``targets`` ("beat-period=0.4s",
        "frequency1=3Hz", "ratio21=2", "separation>=0.5Hz", "avoid=5.5:6Hz",
        "frf-peak[x1->x2]<=2e-4 m/N" (damped models), "transfer[x1->x2]=0.95",
        "…@w=2"): the ``beatlab tune --json`` dict, frequencies and the
        solution curve as float64 arrays; status "met" or "unmet".
        ``ends``: the joined ``tune_ends`` of every start, merged instead of
        solving (``beatlab.distributed.tune``)."""
    def tune_ends(self, vary: Sequence[str], targets: Sequence[str], start: int,
                  stop: int, starts: Optional[int] = None,
                  seed: Optional[int] = None) -> Dict[str, List[Any]]:
        """The Levenberg–Marquardt ends of starts start:stop of the multistart
        ``tune`` runs with the same arguments (lists "start",
        "log_parameters", "stop", "iterations", "evaluations", "failed")."""

    def tune_absorber(self, absorber: Names, input: str, output: str,
                      criterion: str = "hinf",
                      vary: Optional[Dict[str, Tuple[float, float]]] = None) -> Dict[str, Any]:
        """``beatlab tune --absorber``: each absorber's connecting spring and
        damper (or the parameters of ``vary``, {name: (lo, hi)} in SI) tuned
        to the H∞ ("hinf": equal peaks) or H2 ("h2": least variance) optimum
        from ``input`` to ``output``. A dict as the CLI's JSON (parameters,
        absorbers' f and ζ before/after, peaks, variance, closed forms,
        solver) with ``frf_before``/``frf_after``: {"freq_hz": F64, "H": complex}."""

class Modes:
    eigenvalues: F64
    """λ = ω², rad²/s², ascending."""
    omega: F64
    """ω, rad/s."""
    frequency_hz: F64
    """f, Hz."""
    shapes: Optional[F64]
    """n × count, columns mass-normalised (φᵀMφ = 1)."""
    beat_period: float
    """T_b = 2π/|ω₂ − ω₁|, s; inf when degenerate."""
    damping_ratio: Optional[F64]
    """ζ of the damped modes (damped models)."""
    path: str
    """"dense" or "sparse"."""
    def to_dict(self) -> dict[str, Any]:
        """Exactly ``beatlab modes --json``."""
    def _repr_html_(self) -> str: ...

class Simulation:
    t: F64
    """Sample times, s, (N,)."""
    x: F64
    """Displacements, m or rad, (n, N)."""
    v: F64
    """Velocities, (n, N)."""
    a: F64
    """Accelerations, (n, N)."""
    T: F64
    """Kinetic energy, J, (N,)."""
    U: F64
    """Potential energy, J, (N,)."""
    E: F64
    """T + U, J, (N,)."""
    coordinate_energy: F64 | None
    """The energy at each coordinate, ½ v_i (M v)_i + ½ x_i (K x)_i, J, (n, N):
    its rows sum to E; None for a nonlinear run."""
    spectrum_hz: F64
    """Spectrum bins, Hz."""
    spectrum: F64
    """Amplitude spectra of x, (n, bins)."""
    summary: dict[str, Any]
    """Exactly ``summary.json`` of ``beatlab simulate``."""
    def _repr_html_(self) -> str: ...

class Sweep:
    values: F64
    """The parameter's values, SI."""
    omega: F64
    """ω, rad/s, (len, modes)."""
    frequency_hz: F64
    """f, Hz, (len, modes)."""
    beat_period: F64
    """T_b, s, (len,); inf where degenerate."""
    damping_ratio: Optional[F64]
    """ζ, (len, n), damped models."""
    parameter: str
    def to_dict(self) -> dict[str, Any]:
        """Exactly ``beatlab sweep --json``."""
    def _repr_html_(self) -> str: ...

class Frf:
    freq_hz: F64
    """Frequencies, Hz, (N,)."""
    H: npt.NDArray[np.complex128]
    """H, (len(outputs), N)."""
    summary: dict[str, Any]
    """Exactly ``summary.json`` of ``beatlab frf``."""
    def _repr_html_(self) -> str: ...

import os
