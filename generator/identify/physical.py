"""Physical consistency of identified inertial parameters (issue 13).

Pseudo-inertia. The ten standard parameters of a link in its joint frame
(:mod:`generator.derive.dynamics.regressor`),

    pi = [m, mx, my, mz, xx, xy, xz, yy, yz, zz]       (kg, kg m, kg m^2)

(the first moment h = m c, the inertia I about the frame origin) are the
entries of the 4x4 pseudo-inertia matrix of the thesis' trace form (I-52)

    J = [[Sigma, h], [h^T, m]],      Sigma = tr(I)/2 * 1 - I = integral of r r^T dm,

a linear, invertible map (I = tr(Sigma) 1 - Sigma). The parameters are those
of a body with a non-negative mass density only if J is positive
semidefinite; J positive semidefinite is the same as m >= 0 and, with
m > 0, the triangle inequalities of the principal moments of the inertia
at the centre of mass, I_a + I_b >= I_c (Wensing, Kim and Slotine,
"Linear matrix inequalities for physically consistent inertial parameter
identification", IEEE RA-L 2018). A thin rod (the thesis' diag(0, I, I))
is on the boundary: J is singular, each inequality an equality.

Log-Cholesky parametrisation (Rucker and Wensing, "Smooth parameterization
of rigid-body inertia", IEEE RA-L 2022). Every positive definite J is
U U^T for exactly one upper triangular U with positive diagonal; writing

    U = e^alpha [[e^d1, s12, s13, t1],
                 [0,    e^d2, s23, t2],
                 [0,    0,    e^d3, t3],
                 [0,    0,    0,    1 ]]

with theta = (alpha, d1, d2, d3, s12, s23, s13, t1, t2, t3) in R^10 (the
order of Pinocchio's ``LogCholeskyParameters``) makes the map theta -> J a
smooth bijection of R^10 onto the positive definite matrices: every theta
is a physically consistent link (m = e^(2 alpha) > 0, the centre of mass
is c = (t1, t2, t3), and the triangle inequalities hold strictly), and an
unconstrained solver can search over theta. The inverse is the Cholesky
factorisation of J taken from the bottom right corner (J = U U^T with U
upper triangular is the ordinary Cholesky factorisation of P J P, P the
exchange matrix).

The consistent estimate minimises, over theta (and the drive and friction
parameters, bounded: ia, fv, fc >= 0, fo free),

    || sqrt(w) (W pi(theta) - tau) ||^2 + lambda sum_k s_k^2 (pi_k(theta) - pi0_k)^2

with W the regressor stacked over the samples, s_k the norm of the weighted
column k (so lambda is dimensionless and the term does not depend on the
units of pi_k; floored at 1e-3 of the largest, for columns the data never
sees) and pi0 a prior: the term fixes the directions the data cannot see
(the unidentifiable and absorbed combinations) and is negligible in the
others for small lambda. SciPy's trust-region reflective least squares
solves it with the analytic Jacobian: dJ/dtheta_k = dU U^T + U dU^T, and pi
is linear in J.

Where the unconstrained optimum is inconsistent, the constrained one lies
on the boundary of the cone (a singular J, e.g. a rod), which theta reaches
only at infinity: the search then creeps (on the thesis arm, 200 samples:
within 0.7 % of the unconstrained residual after 200 evaluations, 0.66 %
after 500, 0.64 % after 10000) and stops at ``max_evaluations`` with
``success`` False; the estimate is consistent at every step. Measured there,
the analytic Jacobian takes 3.5 times less time than SciPy's finite
differences along the same path (0.20 s against 0.71 s for 200 evaluations).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

#: standard parameters per link (the regressor's LINK_PARAMETERS)
LINK_SIZE = 10
#: relative tolerance of the consistency conditions (see :func:`consistency`)
RTOL = 1e-9
#: (row, column) of xx, xy, xz, yy, yz, zz in pi[4:10]
_INERTIA_ENTRIES = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))
#: the strictly upper entries of U's 3x3 block, in theta's order s12, s23, s13
_OFF_DIAGONAL = ((0, 1), (1, 2), (0, 2))
#: non-inertial parameters that cannot be negative (rotor inertia, viscous, Coulomb)
NONNEGATIVE = ("ia", "fv", "fc")


def inertia_matrix(pi_link: Sequence[float]) -> np.ndarray:
    """The 3x3 inertia about the frame origin (kg m^2) from pi_link[4:10]."""
    pi_link = np.asarray(pi_link, float)
    inertia = np.zeros((3, 3))
    for value, (a, b) in zip(pi_link[4:10], _INERTIA_ENTRIES):
        inertia[a, b] = inertia[b, a] = value
    return inertia


def pseudo_inertia(pi_link: Sequence[float]) -> np.ndarray:
    """J of one link, (4, 4): [[tr(I)/2 1 - I, m c], [(m c)^T, m]] (kg, kg m, kg m^2).

    Args:
        pi_link: [m, mx, my, mz, xx, xy, xz, yy, yz, zz] in the link's frame.
    """
    pi_link = np.asarray(pi_link, float)
    if pi_link.shape != (LINK_SIZE,):
        raise ValueError(f"one link has {LINK_SIZE} standard parameters, got shape {pi_link.shape}")
    inertia = inertia_matrix(pi_link)
    j = np.empty((4, 4))
    j[:3, :3] = np.trace(inertia) / 2.0 * np.eye(3) - inertia
    j[:3, 3] = j[3, :3] = pi_link[1:4]
    j[3, 3] = pi_link[0]
    return j


def link_parameters(j: np.ndarray) -> np.ndarray:
    """pi_link (10,) of a pseudo-inertia J (the inverse of :func:`pseudo_inertia`;
    linear, so it maps derivatives of J too). Only J's upper triangle is read
    where J is symmetric."""
    j = np.asarray(j, float)
    sigma = (j[:3, :3] + j[:3, :3].T) / 2.0
    inertia = np.trace(sigma) * np.eye(3) - sigma
    return np.array([j[3, 3], *j[:3, 3]] + [inertia[a, b] for a, b in _INERTIA_ENTRIES])


# ------------------------------------------------------------------ consistency


@dataclass(frozen=True)
class LinkReport:
    """The consistency conditions of one link.

    Attributes:
        link: 1-based link (joint) number.
        mass: m (kg).
        min_eigenvalue: smallest eigenvalue of J (kg m^2 for the inertial
            block; J mixes units, the sign is what matters).
        triangle: I_a + I_b - I_c of the principal moments at the centre of
            mass, the three margins (kg m^2), smallest first.
        violations: the failed conditions: ``"mass"`` (m not > 0),
            ``"pseudo-inertia"`` (J not positive semidefinite), ``"triangle"``.
    """

    link: int
    mass: float
    min_eigenvalue: float
    triangle: tuple[float, float, float]
    violations: tuple[str, ...]

    @property
    def consistent(self) -> bool:
        return not self.violations

    def describe(self) -> str:
        """One line, e.g. ``link 2: mass -1.37 kg; triangle (...)``."""
        if self.consistent:
            return f"link {self.link}: consistent"
        return f"link {self.link}: {', '.join(self.violations)} violated (m = {self.mass:.6g} kg, " \
               f"min eig J = {self.min_eigenvalue:.3g}, triangle margins {', '.join(f'{t:.3g}' for t in self.triangle)})"


def inertia_at_centre_of_mass(pi_link: Sequence[float]) -> np.ndarray:
    """I_c = I_o - m (c^T c 1 - c c^T), c = h / m (kg m^2); I_o itself when m <= 0."""
    pi_link = np.asarray(pi_link, float)
    m, h = float(pi_link[0]), pi_link[1:4]
    inertia = inertia_matrix(pi_link)
    if m <= 0.0:
        return inertia
    return inertia - (float(h @ h) * np.eye(3) - np.outer(h, h)) / m


def link_report(pi_link: Sequence[float], link: int, *, rtol: float = RTOL) -> LinkReport:
    """The conditions of one link, each with a tolerance relative to its scale:
    J's smallest eigenvalue against ``-rtol`` times its largest magnitude, the
    triangle margins against ``-rtol`` times tr(I_c); the mass must be > 0."""
    pi_link = np.asarray(pi_link, float)
    eigenvalues = np.linalg.eigvalsh(pseudo_inertia(pi_link))
    scale = float(np.max(np.abs(eigenvalues)))
    principal = np.linalg.eigvalsh(inertia_at_centre_of_mass(pi_link))
    total = float(np.sum(principal))
    margins = tuple(sorted(float(total - 2.0 * moment) for moment in principal))
    violations = []
    if not pi_link[0] > 0.0:
        violations.append("mass")
    if eigenvalues[0] < -rtol * scale:
        violations.append("pseudo-inertia")
    if margins[0] < -rtol * max(abs(total), np.finfo(float).tiny):
        violations.append("triangle")
    return LinkReport(link, float(pi_link[0]), float(eigenvalues[0]), margins, tuple(violations))  # type: ignore[arg-type]


def consistency(pi: Sequence[float], links: int | None = None, *, rtol: float = RTOL) -> tuple[LinkReport, ...]:
    """Per link, the consistency report of the standard parameters ``pi``
    (10 per link first; anything after the rigid columns is ignored).

    Args:
        pi: the regressor's parameter vector, (>= 10 links,).
        links: how many links (default: len(pi) // 10).
        rtol: relative tolerance (see :func:`link_report`).
    """
    pi = np.asarray(pi, float)
    count = len(pi) // LINK_SIZE if links is None else links
    return tuple(link_report(pi[LINK_SIZE * i:LINK_SIZE * (i + 1)], i + 1, rtol=rtol) for i in range(count))


# ------------------------------------------------------------------ log-Cholesky


def _upper_factor(theta: np.ndarray) -> np.ndarray:
    alpha, d, s, t = theta[0], theta[1:4], theta[4:7], theta[7:10]
    u = np.zeros((4, 4))
    u[np.arange(3), np.arange(3)] = np.exp(d)
    for value, (a, b) in zip(s, _OFF_DIAGONAL):
        u[a, b] = value
    u[:3, 3] = t
    u[3, 3] = 1.0
    return np.exp(alpha) * u


def log_cholesky_pseudo_inertia(theta: Sequence[float]) -> np.ndarray:
    """J = U U^T of theta = (alpha, d1, d2, d3, s12, s23, s13, t1, t2, t3), (4, 4),
    positive definite for every finite theta (module docstring)."""
    u = _upper_factor(np.asarray(theta, float))
    return u @ u.T


def log_cholesky_parameters(pi_link: Sequence[float]) -> np.ndarray:
    """theta (10,) of a link whose J is positive definite (the inverse map).

    Raises:
        ValueError: J is not positive definite (no theta gives it).
    """
    j = pseudo_inertia(pi_link)
    flip = j[::-1, ::-1]
    try:
        lower = np.linalg.cholesky(flip)
    except np.linalg.LinAlgError:
        raise ValueError("the pseudo-inertia is not positive definite: no log-Cholesky parameters") from None
    u = lower[::-1, ::-1]  # upper triangular, J = U U^T
    alpha = np.log(u[3, 3])
    v = u / u[3, 3]
    return np.array([alpha, *np.log(np.diag(v)[:3])] + [v[a, b] for a, b in _OFF_DIAGONAL] + list(v[:3, 3]))


def log_cholesky_jacobian(theta: Sequence[float]) -> np.ndarray:
    """d pi_link / d theta, (10, 10): column k is link_parameters(dJ/dtheta_k)
    with dJ = dU U^T + U dU^T."""
    theta = np.asarray(theta, float)
    u = _upper_factor(theta)
    scale = np.exp(theta[0])
    columns = []
    for k in range(LINK_SIZE):
        du = np.zeros((4, 4))
        if k == 0:
            du = u
        elif k <= 3:
            du[k - 1, k - 1] = scale * np.exp(theta[k])
        elif k <= 6:
            a, b = _OFF_DIAGONAL[k - 4]
            du[a, b] = scale
        else:
            du[k - 7, 3] = scale
        dj = du @ u.T + u @ du.T
        columns.append(link_parameters(dj))
    return np.array(columns).T


def nearest_definite(pi_link: Sequence[float], floor: float = 1e-4) -> np.ndarray:
    """pi_link with J's eigenvalues raised to at least ``floor`` times the
    largest one (the closest positive definite J in the Frobenius norm, up to
    the floor): a starting point for the search."""
    j = pseudo_inertia(pi_link)
    values, vectors = np.linalg.eigh(j)
    largest = max(float(np.max(np.abs(values))), np.finfo(float).tiny)
    values = np.maximum(values, floor * largest)
    return link_parameters((vectors * values) @ vectors.T)


# ------------------------------------------------------------------ estimation


@dataclass(frozen=True)
class ConsistentEstimate:
    """A physically consistent least-squares estimate.

    Attributes:
        pi: the standard parameters, (columns,), in the regressor's order.
        theta: the solver's variables: 10 log-Cholesky parameters per link,
            then the non-inertial parameters as they are.
        cost: sum of squared weighted torque residuals ||sqrt(w) (W pi - tau)||^2 (N^2 m^2).
        objective: cost plus the prior term.
        links: :func:`consistency` of ``pi``.
        iterations: the solver's function evaluations.
        success: whether SciPy reports convergence.
        message: SciPy's message.
    """

    pi: np.ndarray
    theta: np.ndarray
    cost: float
    objective: float
    links: tuple[LinkReport, ...]
    iterations: int
    success: bool
    message: str


def _kind(name: str) -> str:
    return name.rstrip("0123456789")


def parameters_of(x: np.ndarray, links: int) -> np.ndarray:
    """pi from the solver's variables (see :class:`ConsistentEstimate`)."""
    blocks = [link_parameters(log_cholesky_pseudo_inertia(x[LINK_SIZE * i:LINK_SIZE * (i + 1)]))
              for i in range(links)]
    return np.concatenate(blocks + [x[LINK_SIZE * links:]])


def anchored_least_squares(w: np.ndarray, tau: np.ndarray, prior_pi: np.ndarray,
                           weights: np.ndarray | None = None) -> np.ndarray:
    """The unconstrained (ordinary) least-squares estimate nearest the prior:
    pi0 + the minimum-norm solution for pi - pi0 (the limit of the
    regularised problem without the consistency constraint)."""
    root = np.ones(len(tau)) if weights is None else np.sqrt(np.asarray(weights, float))
    ww = w * root[:, None]
    correction = np.linalg.lstsq(ww, root * (tau - w @ prior_pi), rcond=None)[0]
    return prior_pi + correction


def consistent_estimate(w: np.ndarray, tau: np.ndarray, names: Sequence[str], links: int,
                        prior_pi: Sequence[float], *, regularisation: float = 1e-6,
                        weights: Sequence[float] | None = None, analytic_jacobian: bool = True,
                        max_evaluations: int = 500) -> ConsistentEstimate:
    """Least squares over the log-Cholesky parameters (module docstring).

    Args:
        w: the standard regressor stacked over the samples, (rows, columns).
        tau: the measured torques stacked the same way, (rows,) (N m or N).
        names: the columns' parameter names (``m1``, ..., ``ia1``, ``fv1``, ...).
        links: how many leading 10-column blocks are rigid links.
        prior_pi: pi0, (columns,): the prior (e.g. CAD values); links whose J
            is not positive definite are moved to the nearest definite one
            for the start, the prior term still pulls towards pi0.
        regularisation: lambda, dimensionless (module docstring).
        weights: per row, e.g. 1 / noise variance (default 1).
        analytic_jacobian: False lets SciPy take finite differences.
        max_evaluations: bound on the solver's function evaluations.

    Raises:
        ValueError: inconsistent shapes, or non-finite input.
    """
    w = np.asarray(w, float)
    tau = np.asarray(tau, float).ravel()
    prior = np.asarray(prior_pi, float).ravel()
    columns = w.shape[1]
    if w.ndim != 2 or w.shape[0] != tau.size or prior.size != columns or len(names) != columns \
            or not 0 <= links * LINK_SIZE <= columns:
        raise ValueError(f"W {w.shape}, tau {tau.shape}, prior {prior.shape}, {len(names)} names and "
                         f"{links} links do not fit together")
    if not (np.all(np.isfinite(w)) and np.all(np.isfinite(tau)) and np.all(np.isfinite(prior))):
        raise ValueError("W, tau and the prior must be finite")
    if not (np.isfinite(regularisation) and regularisation >= 0.0):
        raise ValueError("the regularisation must be a non-negative number")
    root = np.ones(tau.size) if weights is None else np.sqrt(np.asarray(weights, float).ravel())
    if root.size != tau.size or not np.all(np.isfinite(root)):
        raise ValueError("weights: one finite non-negative number per row")
    ww, tw = w * root[:, None], tau * root
    norms = np.linalg.norm(ww, axis=0)
    # ||W pi - tau||^2 = ||R pi - Q^T tau||^2 + (||tau||^2 - ||Q^T tau||^2) with W = Q R:
    # the search then works on columns x columns, whatever the number of samples
    rows_w, rows_t, rest = ww, tw, 0.0
    if ww.shape[0] > columns:
        q, rows_w = np.linalg.qr(ww)
        rows_t = q.T @ tw
        rest = max(float(tw @ tw - rows_t @ rows_t), 0.0)
    prior_scale = np.sqrt(regularisation) * np.maximum(norms, 1e-3 * max(float(norms.max(initial=0.0)), 1e-300))
    rigid = LINK_SIZE * links
    extra = [_kind(n) for n in names[rigid:]]
    lower = np.array([-np.inf] * rigid + [0.0 if k in NONNEGATIVE else -np.inf for k in extra])

    start = anchored_least_squares(w, tau, prior, None if weights is None else root**2)
    x0 = np.concatenate([log_cholesky_parameters(nearest_definite(start[LINK_SIZE * i:LINK_SIZE * (i + 1)]))
                         for i in range(links)] + [np.maximum(start[rigid:], lower[rigid:])])

    def residual(x: np.ndarray) -> np.ndarray:
        pi = parameters_of(x, links)
        return np.concatenate([rows_w @ pi - rows_t, prior_scale * (pi - prior)])

    def jacobian(x: np.ndarray) -> np.ndarray:
        dpi = np.eye(columns)
        for i in range(links):
            block = slice(LINK_SIZE * i, LINK_SIZE * (i + 1))
            dpi[block, block] = log_cholesky_jacobian(x[block])
        return np.vstack([rows_w @ dpi, prior_scale[:, None] * dpi])

    result = least_squares(residual, x0, jac=jacobian if analytic_jacobian else "2-point",
                           bounds=(lower, np.full(columns, np.inf)), method="trf",
                           max_nfev=max_evaluations, xtol=1e-9, ftol=1e-9, gtol=1e-10)
    pi = parameters_of(result.x, links)
    cost = float(np.sum((ww @ pi - tw) ** 2))
    return ConsistentEstimate(pi=pi, theta=result.x, cost=cost, objective=float(2.0 * result.cost) + rest,
                              links=consistency(pi, links), iterations=int(result.nfev),
                              success=bool(result.success), message=str(result.message))
