# Type stubs of the chatter module (the binding in python/src).
from typing import Any, Sequence, Union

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

def kappa_hat(r: Reals, *, precision: str = "double", digits: int | None = None, threads: int = 0) -> Threshold: ...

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

def return_number(
    kappa: Reals, r: Real, *, precision: str = "double,quad", max_impacts: int = 10000, threads: int = 0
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
