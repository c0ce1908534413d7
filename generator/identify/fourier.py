"""The finite Fourier series of an exciting trajectory (Swevers, Ganseman,
Tukel, De Schutter, Van Brussel 1997), per joint

    q_j(t)   = q0_j + sum_l  a_jl/(w l) sin(w l t) - b_jl/(w l) cos(w l t)
    dq_j(t)  =        sum_l  a_jl cos(w l t) + b_jl sin(w l t)
    ddq_j(t) =        sum_l -a_jl w l sin(w l t) + b_jl w l cos(w l t)

with w = 2 pi / T: periodic and band-limited to L harmonics. The C block
``<robot>_fourier_traj`` evaluates the same series (t taken modulo T);
:mod:`.excitation` chooses the coefficients.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Most harmonics per joint of one trajectory (the size of the C block's coefficient tables).
MAX_HARMONICS = 16


@dataclass(frozen=True)
class FourierTrajectory:
    """One period of a finite Fourier series per joint.

    Attributes:
        period: T (s).
        q0: offsets, (n,).
        a, b: coefficients, (n, L) each (rad/s or m/s).
    """

    period: float
    q0: np.ndarray
    a: np.ndarray
    b: np.ndarray

    @property
    def harmonics(self) -> int:
        return self.a.shape[1]

    def evaluate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q, dq, ddq), each (len(t), n); t (s) is taken modulo the period, as in C."""
        t = np.mod(np.asarray(t, float), self.period)[:, None, None]
        w = 2.0 * np.pi / self.period
        wl = w * np.arange(1, self.harmonics + 1)[None, None, :]
        s, c = np.sin(wl * t), np.cos(wl * t)
        a, b = self.a[None], self.b[None]
        q = self.q0[None] + np.sum(a / wl * s - b / wl * c, axis=2)
        dq = np.sum(a * c + b * s, axis=2)
        ddq = np.sum(-a * wl * s + b * wl * c, axis=2)
        return q, dq, ddq
