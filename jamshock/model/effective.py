"""The effective particle of Fig. 4b: delta(s) in the travelling frame (s = v_S t - x, from ahead
of the front to behind it) obeys delta'' = -W'(delta)/2 - nu delta' (theory.effective_force),
starting at the maximum of W at delta0 and settling in its minimum at delta_S."""

import numpy as np
from scipy.integrate import solve_ivp

from .theory import effective_force, viscous_rate


def trajectory(delta0, v_s, eps, mass, damping, alpha=2.5, radius=0.5, length=200.0, kick=1e-4):
    """(s, delta(s), delta'(s)) leaving delta0 along the unstable direction of the maximum."""
    nu = viscous_rate(damping, mass, v_s, radius)
    # unstable eigenvalue of the linearisation at delta0: lambda^2 + nu lambda - W''(delta0)/2 = 0
    h = 1e-9 * delta0
    slope = (effective_force(delta0 + h, delta0, v_s, eps, mass, alpha, radius)
             - effective_force(delta0 - h, delta0, v_s, eps, mass, alpha, radius)) / (2 * h)
    lam = 0.5 * (-nu + np.sqrt(nu * nu + 4.0 * max(slope, 0.0)))
    start = [delta0 * (1 + kick), delta0 * kick * lam]

    def rhs(_, y):
        return [y[1], effective_force(y[0], delta0, v_s, eps, mass, alpha, radius) - nu * y[1]]

    sol = solve_ivp(rhs, (0.0, length), start, max_step=length / 4000, rtol=1e-9, atol=1e-14 * delta0)
    return sol.t, sol.y[0], sol.y[1]
