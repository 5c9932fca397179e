# Type stubs of the chatter module (the binding in python/src).
from typing import Any, Literal, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

# A real argument: a float (its exact double), an int, a decimal string read in the precision,
# an mpmath.mpf (its exact binary value).
Real = Union[float, int, str, Any]
# Scalars or arrays of them that broadcast together.
Reals = Union[Real, Sequence[Real], npt.NDArray[Any]]
# float in double; mpmath.mpf (or a decimal str without mpmath) beyond it.
Number = Any
Column = Union[Number, npt.NDArray[Any]]
# precision='auto': decimal str with only the proven digits, one or an object array of them.
Texts = Union[str, npt.NDArray[np.object_]]

class StepResult:
    """One step of P or P^-1 for each state."""

    @property
    def tau(self) -> Column: ...
    @property
    def w(self) -> Column: ...
    @property
    def flight_time(self) -> Column: ...
    @property
    def event(self) -> Union[str, npt.NDArray[np.str_]]: ...

class ImpactMap:
    """The impact maps P and P^-1 at (kappa, r) in one precision."""

    def __init__(self, kappa: Real, r: Real, precision: str = "double") -> None: ...
    def forward(self, tau: Reals, w: Reals) -> StepResult: ...
    def backward(self, tau: Reals, w: Reals) -> StepResult: ...
    @property
    def tau_d(self) -> Number | None: ...
    @property
    def tau_a(self) -> Number | None: ...
    @property
    def kappa(self) -> Number: ...
    @property
    def r(self) -> Number: ...
    @property
    def precision(self) -> str: ...

class Orbit:
    """An orbit as arrays, row 0 the start."""

    @property
    def tau(self) -> npt.NDArray[Any]: ...
    @property
    def w(self) -> npt.NDArray[Any]: ...
    @property
    def flight_time(self) -> npt.NDArray[Any]: ...
    @property
    def event(self) -> npt.NDArray[np.str_]: ...
    @property
    def tail_impacts(self) -> npt.NDArray[np.int64]: ...
    @property
    def steps(self) -> int: ...
    @property
    def last(self) -> str: ...
    def __len__(self) -> int: ...

class ProvenOrbit:
    """An orbit proven on balls (precision='auto') as the CLI's auto columns, decimal str."""

    @property
    def tau(self) -> npt.NDArray[np.object_]: ...
    @property
    def tau_radius(self) -> npt.NDArray[np.object_]: ...
    @property
    def w(self) -> npt.NDArray[np.object_]: ...
    @property
    def w_radius(self) -> npt.NDArray[np.object_]: ...
    @property
    def flight_time(self) -> npt.NDArray[np.object_]: ...
    @property
    def flight_time_radius(self) -> npt.NDArray[np.object_]: ...
    @property
    def event(self) -> npt.NDArray[np.str_]: ...
    @property
    def tail_impacts(self) -> npt.NDArray[np.int64]: ...
    @property
    def steps(self) -> int: ...
    @property
    def last(self) -> str: ...
    @property
    def digits(self) -> int: ...
    @property
    def proven(self) -> bool: ...
    @property
    def reason(self) -> str: ...
    def __len__(self) -> int: ...

@overload
def orbit(
    kappa: Real,
    r: Real,
    tau: Real = 0.0,
    w: Real = 1.0,
    *,
    n: int,
    zeno: str = "resolve",
    precision: Literal["auto"],
    inverse: bool = False,
    max_digits: int | None = None,
) -> ProvenOrbit: ...
@overload
def orbit(
    kappa: Real,
    r: Real,
    tau: Real = 0.0,
    w: Real = 1.0,
    *,
    n: int,
    zeno: str = "resolve",
    precision: str = "double",
    inverse: bool = False,
    max_digits: None = None,
) -> Orbit: ...

class Threshold:
    """kappa_hat(r) as the CLI's 'threshold' columns."""

    @property
    def r(self) -> Column: ...
    @property
    def kappa_hat(self) -> Union[str, npt.NDArray[np.object_]]: ...
    @property
    def digits(self) -> Union[int, npt.NDArray[np.int64]]: ...
    @property
    def below(self) -> Column: ...
    @property
    def above(self) -> Column: ...
    @property
    def evaluations(self) -> Union[int, npt.NDArray[np.int64]]: ...

class ProvenThreshold:
    """kappa_hat(r) enclosed on balls (precision='auto') as the CLI's auto columns."""

    @property
    def r(self) -> Texts: ...
    @property
    def kappa_hat(self) -> Texts: ...
    @property
    def digits(self) -> Union[int, npt.NDArray[np.int64]]: ...
    @property
    def below(self) -> Texts: ...
    @property
    def above(self) -> Texts: ...
    @property
    def evaluations(self) -> Union[int, npt.NDArray[np.int64]]: ...
    @property
    def proven(self) -> Union[bool, npt.NDArray[np.bool_]]: ...

@overload
def kappa_hat(
    r: Reals, *, precision: Literal["auto"], digits: int | None = None, threads: int = 0, max_digits: int | None = None
) -> ProvenThreshold: ...
@overload
def kappa_hat(
    r: Reals, *, precision: str = "double", digits: int | None = None, threads: int = 0, max_digits: None = None
) -> Threshold: ...

class ReturnNumbers:
    """The return number at each kappa as the CLI's 'return-number' LOW,HIGH columns."""

    @property
    def kappa(self) -> Column: ...
    @property
    def R(self) -> Union[int, npt.NDArray[np.int64]]: ...
    @property
    def status(self) -> Union[str, npt.NDArray[np.str_]]: ...
    @property
    def converged(self) -> Union[bool, npt.NDArray[np.bool_]]: ...
    @property
    def tau_inf(self) -> Column: ...
    @property
    def period(self) -> Union[int, npt.NDArray[np.int64]]: ...
    @property
    def R_high(self) -> Union[int, npt.NDArray[np.int64]]: ...
    @property
    def status_high(self) -> Union[str, npt.NDArray[np.str_]]: ...
    @property
    def agreed(self) -> Union[int, npt.NDArray[np.int64]]: ...

class ProvenReturnNumbers:
    """The return number proven on balls (precision='auto') as the CLI's auto columns."""

    @property
    def kappa(self) -> Texts: ...
    @property
    def R(self) -> Union[int, npt.NDArray[np.int64]]: ...
    @property
    def status(self) -> Union[str, npt.NDArray[np.str_]]: ...
    @property
    def proven(self) -> Union[bool, npt.NDArray[np.bool_]]: ...
    @property
    def digits(self) -> Union[int, npt.NDArray[np.int64]]: ...
    @property
    def tau_inf(self) -> Texts: ...
    @property
    def tau_inf_radius(self) -> Texts: ...
    @property
    def period(self) -> Union[int, npt.NDArray[np.int64]]: ...
    @property
    def impacts(self) -> Union[int, npt.NDArray[np.int64]]: ...
    @property
    def reason(self) -> Texts: ...

@overload
def return_number(
    kappa: Reals,
    r: Real,
    *,
    precision: Literal["auto"],
    max_impacts: int = 10000,
    threads: int = 0,
    max_digits: int | None = None,
) -> ProvenReturnNumbers: ...
@overload
def return_number(
    kappa: Reals,
    r: Real,
    *,
    precision: str = "double,quad",
    max_impacts: int = 10000,
    threads: int = 0,
    max_digits: None = None,
) -> ReturnNumbers: ...

class LambdaMap:
    """The lambda-map at r, as the CLI's 'lambda' columns."""

    r: float
    lambda_inf: float
    theta_inf: float
    lam: Union[float, npt.NDArray[np.float64], None]
    f: Union[float, npt.NDArray[np.float64], None]
    theta: Union[float, npt.NDArray[np.float64], None]
    kappa: float | None
    tau_d: float | None
    coefficient: float | None

def lambda_map(r: Real, *, lam: Reals | None = None, kappa: Real | None = None) -> LambdaMap: ...

class Simulation:
    """The motion in time as the CLI's 'simulate': time series, impacts table, counts, intervals."""

    @property
    def t(self) -> npt.NDArray[np.float64]: ...
    @property
    def gap(self) -> npt.NDArray[np.float64]: ...
    @property
    def velocity(self) -> npt.NDArray[np.float64]: ...
    @property
    def table(self) -> npt.NDArray[np.float64]: ...
    @property
    def ball(self) -> npt.NDArray[np.float64]: ...
    @property
    def impact_n(self) -> npt.NDArray[np.int64]: ...
    @property
    def impact_tau(self) -> npt.NDArray[np.float64]: ...
    @property
    def impact_w(self) -> npt.NDArray[np.float64]: ...
    @property
    def impact_event(self) -> npt.NDArray[np.str_]: ...
    @property
    def impact_detail(self) -> npt.NDArray[np.int64]: ...
    @property
    def steps(self) -> int: ...
    @property
    def impacts(self) -> int: ...
    @property
    def contact_phases(self) -> int: ...
    @property
    def accumulations(self) -> int | None: ...
    @property
    def last(self) -> str | None: ...
    @property
    def event_times(self) -> npt.NDArray[np.float64]: ...
    @property
    def intervals(self) -> list[tuple[float, int]]: ...

def simulate(
    kappa: Real,
    r: Real,
    t_end: Real,
    *,
    t0: Real = 0.0,
    x0: Real = 0.0,
    v0: Real = 0.0,
    method: str = "event",
    h: Real = 1e-4,
    zeno: str = "resolve",
    samples: int = 2000,
) -> Simulation: ...

class Diagram:
    """A brute-force bifurcation diagram: arrays shaped [kappa][ic][n]."""

    @property
    def kappa(self) -> npt.NDArray[np.float64]: ...
    @property
    def flight_time(self) -> npt.NDArray[np.float64]: ...
    @property
    def phase(self) -> npt.NDArray[np.float64]: ...
    @property
    def w(self) -> npt.NDArray[np.float64]: ...
    @property
    def event(self) -> npt.NDArray[np.str_]: ...
    @property
    def tau0(self) -> npt.NDArray[np.float64]: ...
    @property
    def w0(self) -> npt.NDArray[np.float64]: ...

def bifurcation(
    kappa: Union[str, tuple[Real, Real, int], Reals],
    r: Real,
    *,
    transient: int = 1000,
    record: int = 10,
    initial_conditions: int = 10,
    zeno: str = "resolve",
    seed: int = 1,
    w0_max: Real = 5.0,
    threads: int = 0,
) -> Diagram: ...
