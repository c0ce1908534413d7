"""The rigid-body dynamics in base parameters, for the specialised kernels.

tau = Y(q, dq, ddq) pi is linear in the standard parameters pi (mass, first
moment, inertia about the joint frame's origin, per link: :mod:`.regressor`).
Some columns of Y are combinations of earlier ones, Y_D = Y_I beta (the base
parameters, :mod:`generator.identify.base`), so

    tau = Y_I (pi_I + beta pi_D) = Y pi'   with pi'_I = pi_I + beta pi_D, pi'_D = 0.

The recursions run with pi' in place of pi give the same tau, M (its columns
are tau at unit accelerations) and bias, with fewer non-zero link parameters:
the mass of a link whose joint is the last one moving it, its first moment
along the joint axis and the inertia about that axis minus another are
absorbed by the links before it (Khalil and Kleinfinger's regrouping; the
PUMA 560 has 20 non-zero link parameters in pi' against 34 in pi, the Panda
43 against 69). The link wrenches are then not the physical ones; tau, M and
bias are.

pi' is numeric: found at the default parameters from the regressor stacked
over seeded states (rank-revealing QR for the split, least squares for
beta), and checked on other seeded states before use. It serves the
specialised kernels, whose parameters are folded in anyway.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import sympy as sp

from ..numeric import lambdify_matrix
from .crba import Composite
from .regressor import Regressor

#: the regrouped torques must equal the standard ones to this (relative to the largest torque)
AGREEMENT = 1e-12


def _states(n: int, count: int, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
    return (rng.uniform(-np.pi, np.pi, (count, n)), rng.uniform(-2.0, 2.0, (count, n)),
            rng.uniform(-5.0, 5.0, (count, n)))


def regrouped_values(reg: Regressor, symbols: Sequence[Sequence[sp.Symbol]], p: np.ndarray,
                     *, seed: int = 0) -> np.ndarray | None:
    """pi' of the rigid-body columns (10 per link) at the parameters ``p``, or
    None when the regrouping does not reproduce the torques to AGREEMENT.

    Args:
        reg: the regressor (its rigid columns and standard values are used).
        symbols: (q, dq, ddq, p), the regressor's arguments.
        p: the robot's parameter values.
    """
    from ...identify.base import split_columns  # the identification's own column split

    n = reg.matrix.shape[0]
    rigid = reg.rigid
    y_of = lambdify_matrix(list(symbols), rigid)
    pi = np.asarray(lambdify_matrix([symbols[3]], sp.Matrix(reg.values[:rigid.shape[1], 0]))(p), float).ravel()
    rng = np.random.default_rng(seed)
    count = max(40, 4 * rigid.shape[1] // n + 1)
    q, dq, ddq = _states(n, count, rng)
    w = np.vstack([y_of(*state, p) for state in zip(q, dq, ddq)])
    independent, dependent, _ = split_columns(w)
    values = np.zeros_like(pi)
    values[independent] = pi[independent]
    if dependent:
        beta = np.linalg.lstsq(w[:, independent], w[:, dependent], rcond=None)[0]
        beta[np.abs(beta) < 1e-12 * max(1.0, float(np.abs(beta).max()))] = 0.0
        values[independent] += beta @ pi[dependent]
    values[np.abs(values) < 1e-13 * max(float(np.abs(pi).max()), 1e-300)] = 0.0
    q, dq, ddq = _states(n, 20, rng)
    for state in zip(q, dq, ddq):
        y = y_of(*state, p)
        standard, regrouped = y @ pi, y @ values
        if np.max(np.abs(standard - regrouped)) > AGREEMENT * max(1.0, float(np.max(np.abs(standard)))):
            return None
    return values


def link_bodies(values: Sequence[sp.Expr]) -> tuple[Composite, ...]:
    """Per link, (mass, first moment, inertia about the origin) from its ten
    parameters [m, mx, my, mz, xx, xy, xz, yy, yz, zz] (:data:`.regressor.LINK_PARAMETERS`)."""
    bodies = []
    for k in range(0, len(values), 10):
        m, mx, my, mz, xx, xy, xz, yy, yz, zz = values[k:k + 10]
        bodies.append(Composite(m, sp.Matrix([mx, my, mz]),
                                sp.Matrix([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])))
    return tuple(bodies)
