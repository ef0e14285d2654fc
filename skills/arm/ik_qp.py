"""One differential-IK step of mink's quadratic program, handed to DAQP directly.

``mink.solve_ik`` stacks the tasks' weighted residuals into the QP objective and the
limits' inequalities into its constraints, then passes the problem through qpsolvers,
which checks it and builds DAQP's arrays. An arm solve takes a few such steps (150 when
the target is out of reach), and that wrapping cost about a third of each.
:func:`ik_velocity` does the same arithmetic in the same order and calls DAQP with the
arrays qpsolvers would build, so its velocity is bit-identical to ``mink.solve_ik``'s
(tests/test_arm_ik_qp.py); it leaves out ``solve_ik``'s check of the configuration
against the joint limits, which only logs a warning (the IK's seed is clipped to the
limits and the configuration limit keeps every step within them).
"""

from collections.abc import Sequence
from ctypes import c_int

import daqp
import mink
import numpy as np

NO_LOWER_BOUND: float = -1e30
"""DAQP's lower bound of a one-sided inequality, as qpsolvers sets it."""


def ik_velocity(
    configuration: mink.Configuration,
    tasks: Sequence[mink.Task],
    dt: float,
    damping: float,
    limits: Sequence[mink.Limit],
) -> np.ndarray:
    """The velocity ``mink.solve_ik(configuration, tasks, dt, "daqp", damping,
    limits=limits)`` returns.

    Args:
        configuration: The robot configuration (updated to the current joints).
        tasks: Tasks with a weighted residual (frame and posture tasks).
        dt: Integration step, (virtual) seconds.
        damping: Levenberg-Marquardt damping on every joint.
        limits: The limits; at least one must be active (a configuration limit is).

    Returns:
        Joint velocities, shape (nv,), per (virtual) second.

    Raises:
        ValueError: If a task has no weighted residual or no limit is active.
        mink.NoSolutionFound: If DAQP finds no solution.
    """
    jacobians, errors, mu = [], [], 0.0
    for task in tasks:
        residual = task.compute_qp_residual(configuration)
        if residual is None:
            raise ValueError(f"{type(task).__name__} has no weighted residual")
        jacobian, error, task_mu = residual
        jacobians.append(jacobian)
        errors.append(error)
        mu += task_mu
    stacked = np.vstack(jacobians)
    hessian = stacked.T @ stacked
    gradient = -(np.concatenate(errors) @ stacked)
    hessian.flat[:: configuration.model.nv + 1] += damping + mu
    rows, bounds = [], []
    for limit in limits:
        inequality = limit.compute_qp_inequalities(configuration, dt)
        if not inequality.inactive:
            rows.append(inequality.G)
            bounds.append(inequality.h)
    if not rows:
        raise ValueError("no limit is active")
    upper = np.hstack(bounds)
    step, _, exitflag, _ = daqp.solve(
        hessian,
        gradient,
        np.vstack(rows),
        upper,
        np.full(upper.size, NO_LOWER_BOUND),
        np.zeros(upper.size, dtype=c_int),
        primal_start=None,
    )
    if exitflag <= 0:
        raise mink.NoSolutionFound("daqp")
    return step / dt
