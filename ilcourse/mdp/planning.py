"""Planning in a :class:`~ilcourse.mdp.TabularMDP`: hard and soft Bellman backups.

All backups use the state-reward convention of :mod:`ilcourse.mdp.core`:
``Q(s, a) = R(s) + gamma * sum_s' T(s'|s, a) V(s')``, with nothing after a
terminal state.  Every backup is one sparse product with the MDP's transitions
(:meth:`~ilcourse.mdp.TabularMDP.expected_next`), so its cost grows with the
number of non-zero transitions.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import validation
from .core import TabularMDP, solve_discounted


class Solution(NamedTuple):
    """What a planner returns.

    ``V`` is ``(S,)`` (or ``(H, S)`` for a finite horizon), ``Q`` is ``(S, A)``
    (or ``(H, S, A)``), and ``policy`` is ``(S, A)`` (or ``(H, S, A)``).
    """

    V: np.ndarray
    Q: np.ndarray
    policy: np.ndarray


def _check_discounted(mdp: TabularMDP) -> None:
    validation.tabular_mdp(mdp)
    if mdp.discount >= 1.0 and not mdp.terminal.any():
        raise ValueError(
            "an infinite-horizon problem needs discount < 1 (or terminal states); "
            f"got discount {mdp.discount}: pass a horizon instead"
        )


def policy_evaluation(mdp: TabularMDP, policy, reward=None) -> np.ndarray:
    """Exact value of a stationary policy by one linear solve.

    Solves ``(I - gamma P_pi) V = R`` (Sutton & Barto, Eq. 4.4, in matrix form).

    Args:
        mdp: the MDP; its reward is used unless ``reward`` is given.
        policy: ``(S,)`` actions or ``(S, A)`` probabilities.
        reward: optional ``(S,)`` reward to evaluate instead of ``mdp.reward``.

    Returns:
        ``V``, shape ``(S,)``.
    """
    _check_discounted(mdp)
    R = mdp.resolve_reward(reward)
    return solve_discounted(mdp, policy, R)


def q_from_v(mdp: TabularMDP, V: np.ndarray, reward=None) -> np.ndarray:
    """``(S, A)``: ``Q(s, a) = R(s) + gamma sum_s' T(s'|s, a) V(s')``."""
    validation.tabular_mdp(mdp)
    R = mdp.resolve_reward(reward)
    V = validation.float_array(V, "V", shape=(mdp.n_states,))
    return R[:, None] + mdp.discount * mdp.expected_next(V)


def value_iteration(
    mdp: TabularMDP, reward=None, *, tol: float = 1e-10, n_iter: int = 100_000
) -> Solution:
    """Optimal values by value iteration, with a greedy deterministic policy.

    Iterates ``V <- max_a [R + gamma T V]`` until the sup-norm change is below
    ``tol * (1 - gamma) / gamma`` (so the returned ``V`` is within ``tol`` of
    ``V*``).  Ties in the greedy policy go to the lowest action index.

    Returns:
        :class:`Solution` with ``V`` ``(S,)``, ``Q`` ``(S, A)`` and a one-hot
        ``policy`` ``(S, A)``.
    """
    _check_discounted(mdp)
    R = mdp.resolve_reward(reward)
    tol = validation.nonnegative(tol, "tol")
    n_iter = validation.positive_int(n_iter, "n_iter")
    gamma = mdp.discount
    threshold = tol * (1 - gamma) / gamma if 0 < gamma < 1 else tol
    V = np.zeros(mdp.n_states)
    for _ in range(n_iter):
        Q = R[:, None] + gamma * mdp.expected_next(V)
        V_new = Q.max(axis=1)
        if np.max(np.abs(V_new - V)) <= threshold:
            V = V_new
            break
        V = V_new
    else:
        raise RuntimeError(f"value iteration did not converge in {n_iter} iterations")
    Q = R[:, None] + gamma * mdp.expected_next(V)
    policy = np.eye(mdp.n_actions)[Q.argmax(axis=1)]
    return Solution(V, Q, policy)


def _soft_backup(
    mdp: TabularMDP, R: np.ndarray, V_next: np.ndarray, pi_out: np.ndarray, Q_out: np.ndarray | None
) -> np.ndarray:
    """One soft Bellman backup in place; returns ``V`` ``(S,)``.

    Writes ``pi = softmax_a Q`` to ``pi_out`` ``(S, A)`` and, unless ``Q_out`` is
    ``None``, ``Q = R + gamma T V_next`` to ``Q_out`` ``(S, A)``; returns
    ``V = log sum_a exp Q``.  ``R(s)`` is the same for every action, so the
    softmax and the log-sum-exp are taken of ``C = gamma T V_next`` and share
    one pass of exponentials (shifted by the per-state maximum, so nothing
    overflows), written into the caller's arrays: ``scipy.special.softmax``
    followed by ``scipy.special.logsumexp`` computes the same with two passes
    and several temporaries, which made the 50-step backward pass of
    ``benchmarks/maxent_speed.py`` about twice as slow.  A terminal state gets
    ``Q = V = R`` and a uniform policy.
    """
    # work on the action-major (A, S) memory behind the (S, A) views: every
    # reduction and broadcast then runs along the contiguous state axis
    C = mdp.expected_next(mdp.discount * V_next).T  # (A, S)
    if Q_out is not None:
        np.add(C, R, out=Q_out.T)
    m = C.max(axis=0)
    e = np.subtract(C, m, out=pi_out.T)
    np.exp(e, out=e)
    total = e.sum(axis=0)
    e /= total
    V = np.log(total)
    V += R
    V += m
    term = mdp._terminal_states
    if term.size:
        # A terminal state has no choice to make: its value is its reward.
        if Q_out is not None:
            Q_out[term] = R[term, None]
        pi_out[term] = 1.0 / mdp.n_actions
        V[term] = R[term]
    return V


def soft_value_iteration(
    mdp: TabularMDP,
    reward=None,
    horizon: int | None = None,
    *,
    tol: float = 1e-10,
    n_iter: int = 100_000,
    init: np.ndarray | None = None,
) -> Solution:
    """Soft (maximum-causal-entropy) value iteration, in log space.

    The soft Bellman backup (Ziebart 2010, Ch. 6; Ziebart et al. 2008, Alg. 1
    for deterministic MDPs)::

        Q(s, a) = R(s) + gamma * sum_s' T(s'|s, a) V(s')
        V(s)    = log sum_a exp Q(s, a)           (a log-sum-exp, never exp then log)
        pi(a|s) = exp(Q(s, a) - V(s))

    *Discounted* (``horizon=None``): iterate to the fixed point; needs
    ``discount < 1``.  *Finite horizon* ``H``: the agent visits ``H`` states
    ``s_0 .. s_{H-1}`` and chooses ``H - 1`` actions; ``V_{H-1}(s) = R(s)``
    and the policy is time-indexed, ``(H, S, A)``, its last slice uniform
    (the action in the final state has no effect).  The discount also applies
    in the finite-horizon case.  A terminal state gets ``V = R`` and a uniform
    policy.

    The log-sum-exp keeps rewards of magnitude ``1e3`` finite, and a
    zero-probability transition contributes exactly nothing.

    Args:
        mdp: the MDP; its reward is used unless ``reward`` is given.
        reward: optional ``(S,)`` reward.
        horizon: ``H`` visited states, or ``None`` for the discounted fixed point.
        tol, n_iter: stopping rule of the discounted iteration (sup-norm change).
        init: ``(S,)`` starting values of the discounted iteration (zeros when
            ``None``), e.g. the fixed point of a nearby reward.

    Returns:
        :class:`Solution`; ``V`` ``(S,)`` or ``(H, S)``, ``Q`` and ``policy``
        ``(S, A)`` or ``(H, S, A)``.
    """
    validation.tabular_mdp(mdp)
    R = mdp.resolve_reward(reward)
    if horizon is None:
        _check_discounted(mdp)
        tol = validation.nonnegative(tol, "tol")
        n_iter = validation.positive_int(n_iter, "n_iter")
        if init is not None:
            init = validation.float_array(init, "init", shape=(mdp.n_states,))
    else:
        horizon = validation.positive_int(horizon, "horizon")
    return Solution(*_soft_iteration(mdp, R, horizon, tol, n_iter, init, with_q=True))


def _soft_iteration(
    mdp: TabularMDP,
    R: np.ndarray,
    H: int | None,
    tol: float = 1e-10,
    n_iter: int = 100_000,
    init: np.ndarray | None = None,
    with_q: bool = True,
):
    """:func:`soft_value_iteration` for checked arguments: ``(V, Q, policy)``, with
    ``Q = None`` unless ``with_q`` (MaxEnt IRL's causal pass needs no ``Q``)."""
    S, A = mdp.n_states, mdp.n_actions
    if H is None:
        V = np.zeros(S) if init is None else init
        Q = np.empty((A, S)).T if with_q else None
        policy = np.empty((A, S)).T
        for _ in range(n_iter):
            V_new = _soft_backup(mdp, R, V, policy, Q)
            if np.max(np.abs(V_new - V)) <= tol:
                V = V_new
                break
            V = V_new
        else:
            raise RuntimeError(f"soft value iteration did not converge in {n_iter} iterations")
        V = _soft_backup(mdp, R, V, policy, Q)
        return V, Q, policy

    Vs = np.empty((H, S))
    # action-major memory, (H, S, A) views: the reductions over actions stay fast
    Qs = np.empty((H, A, S)).transpose(0, 2, 1) if with_q else None
    policy = np.empty((H, A, S)).transpose(0, 2, 1)
    if with_q:
        Qs[H - 1] = R[:, None]
    Vs[H - 1] = R
    policy[H - 1] = 1.0 / A
    for t in range(H - 2, -1, -1):
        Vs[t] = _soft_backup(mdp, R, Vs[t + 1], policy[t], None if Qs is None else Qs[t])
    return Vs, Qs, policy


def policy_value(mdp: TabularMDP, policy, reward=None, horizon: int | None = None) -> float:
    """Expected return from the initial distribution: ``sum_s p0(s) V^pi(s)``.

    Discounted (``horizon=None``) by :func:`policy_evaluation`; for a finite
    horizon, the expected (discounted) reward summed over the ``H`` visited
    states, via :func:`~ilcourse.mdp.state_visitation`.
    """
    from .rollouts import state_visitation

    validation.tabular_mdp(mdp)
    R = mdp.resolve_reward(reward)
    if horizon is None and np.asarray(policy).ndim < 3:
        return float(mdp.initial @ policy_evaluation(mdp, policy, R))
    d = state_visitation(mdp, policy, horizon=horizon)
    return float(d @ R)
