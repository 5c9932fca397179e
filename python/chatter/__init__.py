"""chatter: the exact nonsmooth dynamics of the harmonically excited bouncing ball.

The impact maps P and P^-1 of the ball on a sinusoidally vibrating table (kappa: the table's
acceleration ratio, r: the coefficient of restitution), their orbits through accumulation points
and the analyses of chattering, from the C++ library through a thin pybind11 binding.

Arguments are read as the command line reads its options: a float is its exact double value, a
decimal string is parsed in the computation's precision ('0.8' is the quad nearest 0.8 in quad),
and a bad argument raises ValueError with the CLI's message. Results beyond double come back as
mpmath.mpf at the precision's bits (decimal strings where mpmath is missing), never as floats.
With precision='auto' orbit, return_number and kappa_hat are proven on balls: their parameters
are decimals (a str as typed, a float its exact binary value in full) and their results the
CLI's decimal strings, every digit shown proven (ProvenOrbit, ProvenReturnNumbers,
ProvenThreshold).

    >>> import chatter
    >>> P = chatter.ImpactMap(kappa=1.8, r=0.8)
    >>> step = P.forward(0.0, 1.0)
    >>> orbit = chatter.orbit(1.8, 0.8, 0.0, 1.0, n=1000)
    >>> chatter.kappa_hat(0.8).kappa_hat[:8]
    '1.223468'
"""

from ._chatter import (
    ChatteringRegion,
    Crossings,
    Diagram,
    DiscontinuitySets,
    ImpactMap,
    LambdaMap,
    Manifold,
    Orbit,
    PeriodOneBifurcations,
    PeriodOneOrbits,
    PeriodicOrbit,
    ProvenOrbit,
    ProvenReturnNumbers,
    ProvenThreshold,
    ReturnNumbers,
    Simulation,
    StepResult,
    Threshold,
    bifurcation,
    discontinuity,
    icr,
    kappa_hat,
    lambda_map,
    manifold,
    orbit,
    periodic,
    return_number,
    simulate,
)

__all__ = [
    "ChatteringRegion",
    "Crossings",
    "Diagram",
    "DiscontinuitySets",
    "ImpactMap",
    "LambdaMap",
    "Manifold",
    "Orbit",
    "PeriodOneBifurcations",
    "PeriodOneOrbits",
    "PeriodicOrbit",
    "ProvenOrbit",
    "ProvenReturnNumbers",
    "ProvenThreshold",
    "ReturnNumbers",
    "Simulation",
    "StepResult",
    "Threshold",
    "bifurcation",
    "discontinuity",
    "icr",
    "kappa_hat",
    "lambda_map",
    "manifold",
    "orbit",
    "periodic",
    "return_number",
    "simulate",
]
