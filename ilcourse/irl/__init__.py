"""Inverse reinforcement learning: one module per method, one contract for all.

The contract
============

Every method has the entry point ::

    method(world, expert, *, <keyword-only hyper-parameters>) -> IRLResult

* ``world`` is what the method knows of the environment.  For most methods it
  is a :class:`~ilcourse.mdp.TabularMDP` (dynamics, features, discount, start
  distribution).  The method **never reads** ``world.reward``:
  ``tests/irl/test_contract.py`` runs every method twice with different
  rewards and requires identical results.
* ``expert`` is what the method is given of the expert: a list of
  :class:`~ilcourse.mdp.Trajectory` (``demonstrations``) for every method but
  LP IRL, which is given the expert's policy.
* The hyper-parameters are keyword-only and share one vocabulary:

  ==================  ===================================================================
  keyword             meaning (the same in every method that takes it)
  ==================  ===================================================================
  ``n_iter``          the largest number of iterations (rounds, LPs, gradient steps);
                      an ``int >= 1``
  ``learning_rate``   the step size of the method's update: Adam's step (MaxEnt), the
                      first step of the line search (HYBRID-IRL), ``alpha_1`` of the
                      subgradient schedule ``alpha_t = learning_rate / sqrt(t)`` (MMP,
                      relative-entropy IRL); a finite number ``> 0``
  ``init``            the starting point of the iteration: weights ``(K,)`` for the
                      gradient methods, the policy ``pi_0`` for the margin methods
                      (``None``: the method's documented default)
  ``rng``             a ``numpy.random.Generator``, required (no default) by every
                      method that samples; the only source of randomness
  ``horizon``         the number of *visited states* counted in every feature count
                      (``horizon - 1`` actions); ``None`` for the discounted
                      infinite-horizon problem where a method allows it
  ``tol``             the stopping tolerance of the method's own convergence test
  ``mu_expert``       (margin methods, MWAL) the expert's exact feature expectations
                      ``(K,)`` to use in place of the demonstrations' estimate
  ``solver``          the cvxpy solver of the methods that solve convex programs
  ==================  ===================================================================

  Every number is validated with :mod:`ilcourse.mdp.validation`: a bad value
  raises ``TypeError``/``ValueError`` naming the argument; NaN and infinity are
  refused wherever a finite number is required.

The result
==========

:class:`IRLResult` (frozen): ``method``, ``weights`` ``(K,)``, ``reward`` ``(S,)``
``= features @ weights``, ``policy`` (``(S, A)`` or ``(H, S, A)``), ``history``
and ``info``.  Standard keys, with one meaning each:

* ``info["n_iter"]`` (every method): the number of iterations the run took.
* ``info["converged"]`` (every method): ``True`` when the run ended by the
  method's own stopping rule (``tol`` met, or an exact one-shot solve),
  ``False`` when it used up ``n_iter`` (methods without a stopping rule -- MWAL,
  MMP, relative-entropy IRL, the sampled LP -- always run ``n_iter``).
* ``info["mu_expert"]`` (every method that matches feature expectations):
  the expert's feature expectations ``(K,)``, ``E[sum_t gamma^t phi(s_t)]``
  estimated from the demonstrations (or given as ``mu_expert=``).
* ``info["mu_learned"]`` (same methods, where the method computes it): the
  feature expectations ``(K,)`` of what the method returns (the mixture for the
  margin methods and MWAL, the model's expected counts for MaxEnt and
  relative-entropy IRL).
* ``history[key]``: an array whose first axis is indexed by iteration, of
  length ``info["n_iter"]``; entry ``t`` is recorded at iteration ``t`` (for a
  gradient method: at the iterate the iteration starts from).  Common keys:
  ``"objective"`` (the method's objective), ``"weights"`` ``(n_iter, K)``
  (the reward weights, in the sign convention of ``IRLResult.weights``).

:class:`IRLResult` checks the standard keys on construction.

The methods
===========

What each method is given follows the lecture's Table 1: an IRL method is an
*active* learner (demonstrations and the environment, optionally its
dynamics); none is interactive (no oracle is queried).

=========================  ==============================  =========================================
method                     given (lecture Table 1)         signature
=========================  ==============================  =========================================
:func:`lp_irl`             the expert's **policy** and     ``lp_irl(mdp, expert_policy, *,``
                           the dynamics (Ng & Russell      ``l1_penalty, r_max, solver)``
                           2000, Sec. 3)
:func:`lp_irl_sampled`     demonstrations and a            ``lp_irl_sampled(world, demonstrations,``
                           **simulator** of a continuous   ``*, rng, n_iter, n_rollouts, horizon,``
                           world (no model: it plans on    ``bound, solver)``
                           the world's sampled
                           discretisation)
:func:`max_margin`,        demonstrations and the          ``max_margin(mdp, demonstrations, *,``
:func:`projection`         dynamics                        ``n_iter, tol, horizon, init,``
                                                           ``mu_expert, plan_tol, solver)``
:func:`mwal`               demonstrations and the          ``mwal(mdp, demonstrations, *, n_iter,``
                           dynamics                        ``mu_expert)``
:func:`mmp`                one demonstrated path on each   ``mmp(mdps, demonstrations, *, n_iter,``
                           of **several maps**, and their  ``learning_rate, init, regulariser,``
                           dynamics                        ``loss_scale, min_cost)``
:func:`hybrid_irl`         demonstrations with actions     ``hybrid_irl(mdp, demonstrations, *,``
                           and the dynamics                ``n_iter, learning_rate, tol, init,``
                                                           ``temperature, natural, damping)``
:func:`maxent_irl`,        demonstrations (states          ``maxent_irl(mdp, demonstrations, *,``
:func:`causal_maxent_irl`  suffice) and the dynamics       ``horizon, n_iter, learning_rate, tol,``
                                                           ``init, l2)``
:func:`relent_irl`         demonstrations, baseline        ``relent_irl(features, demonstrations,``
                           samples from the environment    ``*, discount, baseline,``
                           and the policy that drew them;  ``baseline_policy, horizon, n_iter,``
                           **no transition model**         ``learning_rate, epsilon, delta)``
:func:`bayesian_irl`       demonstrations with actions     ``bayesian_irl(mdp, demonstrations, *,``
                           and the dynamics (a posterior   ``n_iter, rng, init, tol, confidence,``
                           over rewards, Ramachandran &    ``r_max, grid_step, burn_in, prior,``
                           Amir 2007)                      ``prior_scale)``
:func:`airl`               demonstrations and the          ``airl(mdp, demonstrations, *, n_iter,``
                           dynamics (adversarial IRL, Fu   ``learning_rate, tol, init,``
                           et al. 2018; beyond the         ``discriminator_steps, l2)``
                           lecture)
=========================  ==============================  =========================================

The exceptions, and why they still follow the vocabulary:

* **LP IRL** (:func:`lp_irl`) is given the expert's deterministic policy, not
  demonstrations: Ng & Russell's finite-state LP characterises the rewards for
  which a *known* policy is optimal.  It is one exact LP (``n_iter = 1``).
* **The sampled LP** (:func:`lp_irl_sampled`) works on a continuous world: its
  first argument is a :class:`ContinuousGridWorld` (a simulator and basis
  functions), its demonstrations hold observations ``(L, 2)``, and it samples
  rollouts from the required ``rng``.
* **MMP** (:func:`mmp`) learns one cost from several maps: its first argument
  is a list of MDPs and its demonstrations are one path per map.  Its
  ``weights`` are the negated cost weights, so ``reward`` is a reward as
  everywhere else.
* **Relative-entropy IRL** (:func:`relent_irl`) is model-free: its first
  argument is only the state features ``(S, K)`` (no MDP, so no transitions
  can be read), the discount is a keyword, and the environment enters through
  the baseline trajectories and the policy that sampled them.
* **Bayesian IRL** (:func:`bayesian_irl`) samples a Markov chain over rewards:
  it takes the required ``rng``, its ``weights`` are the posterior mean, and
  its ``history`` is the chain itself (``samples`` ``(n_iter, K)``); it has no
  stopping rule (``converged`` is always ``False``).
* :func:`hybrid_irl` matches policies, not feature expectations: it has no
  ``mu_expert``; its ``info["state_frequencies"]`` ``(S,)`` and
  ``info["expert_policy"]`` ``(S, A)`` are the counted expert it matches.

Every method (and behaviour cloning as the non-IRL baseline) runs on one benchmark
suite, :mod:`ilcourse.irl.comparison` (imported on its own, not re-exported here).

Results are judged with :mod:`ilcourse.irl.metrics` only: expected value
difference, value ratio, policy agreement, reward correlation (Pearson, or
Spearman with ``rank=True``).  The value measures judge the greedy policy the
learned reward induces, or with ``policy="returned"`` the result's own
``policy`` (the mixtures of apprenticeship learning and MWAL).
"""

from .airl import airl, airl_design, transition_occupancy
from .apprenticeship import max_margin, projection, soft_margin_weights
from .bayesian import bayesian_irl
from .lp import l1_collapse_threshold, lp_irl, lp_irl_sampled
from .maxent import causal_maxent_irl, maxent_irl
from .metrics import (
    expected_value_difference,
    induced_policy,
    policy_agreement,
    policy_value_difference,
    reward_correlation,
    value_ratio,
)
from .mmp import mmp
from .mwal import mwal
from .policy_matching import hybrid_irl
from .relent import relent_irl
from .result import IRLResult

__all__ = ["IRLResult"]
__all__ += ["lp_irl", "lp_irl_sampled", "l1_collapse_threshold"]
__all__ += ["max_margin", "projection", "soft_margin_weights"]
__all__ += ["mwal"]
__all__ += ["mmp"]
__all__ += ["hybrid_irl"]
__all__ += ["maxent_irl", "causal_maxent_irl"]
__all__ += ["relent_irl"]
__all__ += [
    "expected_value_difference",
    "induced_policy",
    "policy_agreement",
    "policy_value_difference",
    "reward_correlation",
    "value_ratio",
]
__all__ += ["bayesian_irl"]
__all__ += ["airl", "airl_design", "transition_occupancy"]
