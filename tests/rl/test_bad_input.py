"""Bad-input sweep of :mod:`ilcourse.rl`: every row is a call with one invalid argument and
must raise ``ValueError``/``TypeError`` whose message names that argument."""

import numpy as np
import pytest

from ilcourse.mdp import GridWorld
from ilcourse.rl import (
    CARTPOLE_FEATURES,
    EpisodeBatch,
    FeatureMap,
    LinearGaussian,
    LinearQ,
    LinearSoftmax,
    LinearValue,
    Sampler,
    TabularSoftmax,
    actor_critic_mc,
    actor_critic_td,
    cartpole_linear,
    cartpole_quadratic,
    evaluate,
    gradient_estimate,
    mc_policy_gradient,
    policy_gradient,
    scores,
    step_weights,
    tabular_values,
    td_errors,
)
from ilcourse.sim import CartPole

NAN, INF = float("nan"), float("inf")
WORLD = GridWorld(size=3)
MDP = WORLD.mdp
S, A = MDP.n_states, MDP.n_actions
UNIFORM = np.full((S, A), 1.0 / A)
PI = TabularSoftmax(S, A)
RNG = np.random.default_rng(0)
BATCH = Sampler(MDP, 3, 4).sample(PI, np.random.default_rng(1))
KW = dict(n_iter=2, batch_size=2, max_steps=3, learning_rate=0.1, rng=RNG)
AC = dict(KW, critic_learning_rate=0.1)
GAUSS = LinearGaussian(np.eye(S), 1)
OBS4 = np.zeros((2, 4))


def nan_at(arr, idx=0):
    out = np.array(arr, dtype=float)
    out.flat[idx] = NAN
    return out


def _row(call, name, id):
    return pytest.param(call, name, id=id)


def _with(kw, **changes):
    return dict(kw, **changes)


ROWS = [
    # policies
    _row(lambda: TabularSoftmax(0, A), "n_states", "ts-n-states-zero"),
    _row(lambda: TabularSoftmax(S, 2.0), "n_actions", "ts-n-actions-float"),
    _row(lambda: TabularSoftmax(S, True), "n_actions", "ts-n-actions-bool"),
    _row(lambda: TabularSoftmax(S, A, params=np.ones(3)), "params", "ts-params-shape"),
    _row(lambda: TabularSoftmax(S, A, params=nan_at(np.ones(S * A))), "params", "ts-params-nan"),
    _row(lambda: PI.set_params(np.full(S * A, INF)), "params", "ts-set-params-inf"),
    _row(lambda: PI.log_prob(np.array([0.5]), np.array([0])), "obs", "ts-logp-float-obs"),
    _row(lambda: PI.log_prob(np.array([S]), np.array([0])), "obs", "ts-logp-obs-range"),
    _row(lambda: PI.log_prob(np.array([0]), np.array([1.5])), "actions", "ts-logp-float-act"),
    _row(lambda: PI.log_prob(np.array([0]), np.array([A])), "actions", "ts-logp-act-range"),
    _row(lambda: PI.grad_log_prob(np.array([0]), np.array([-1])), "actions", "ts-grad-act-neg"),
    _row(lambda: PI.sample(np.array([0]), 0), "rng", "ts-sample-rng-int"),
    _row(lambda: PI.greedy(np.array([1.5])), "obs", "ts-greedy-float-obs"),
    _row(lambda: PI.controller(rng=5), "rng", "ts-controller-rng"),
    _row(lambda: LinearSoftmax(np.eye(S), 0), "n_actions", "ls-n-actions-zero"),
    _row(lambda: LinearSoftmax(nan_at(np.eye(S)), A), "features", "ls-features-nan"),
    _row(lambda: LinearSoftmax(np.eye(S), A, params=np.ones(2)), "params", "ls-params-shape"),
    _row(
        lambda: LinearSoftmax(CARTPOLE_FEATURES, 2).greedy(nan_at(OBS4)), "obs", "ls-greedy-nan-obs"
    ),
    _row(
        lambda: LinearSoftmax(CARTPOLE_FEATURES, 2).sample(nan_at(OBS4), RNG),
        "obs",
        "ls-sample-nan-obs",
    ),
    _row(
        lambda: LinearSoftmax(CARTPOLE_FEATURES, 2).greedy(np.zeros((2, 3))),
        "obs",
        "ls-greedy-obs-shape",
    ),
    _row(lambda: LinearGaussian(np.eye(S), 0), "action_dim", "lg-dim-zero"),
    _row(lambda: LinearGaussian(np.eye(S), 1.5), "action_dim", "lg-dim-float"),
    _row(lambda: LinearGaussian(np.eye(S), 1, log_std=NAN), "log_std", "lg-log-std-nan"),
    _row(lambda: LinearGaussian(np.eye(S), 1, params=np.ones(3)), "params", "lg-params-shape"),
    _row(lambda: GAUSS.mean(np.array([0.5])), "obs", "lg-mean-float-obs"),
    _row(lambda: GAUSS.log_prob(np.array([0]), np.array([[NAN]])), "actions", "lg-logp-nan-act"),
    _row(lambda: GAUSS.log_prob(np.array([0]), np.ones((1, 2))), "actions", "lg-logp-act-shape"),
    _row(lambda: GAUSS.sample(np.array([0]), None), "rng", "lg-sample-rng-none"),
    _row(lambda: FeatureMap(lambda o: o, 0), "n_features", "fm-n-zero"),
    _row(lambda: FeatureMap(lambda o: o, 2.5), "n_features", "fm-n-float"),
    _row(lambda: FeatureMap(3), "features", "fm-not-callable"),
    _row(lambda: FeatureMap(lambda o: o, 4)(nan_at(OBS4)), "obs", "fm-nan-obs"),
    _row(lambda: cartpole_linear(nan_at(OBS4)), "obs", "cp-linear-nan"),
    _row(lambda: cartpole_quadratic(np.zeros((2, 5))), "obs", "cp-quadratic-shape"),
    # critics
    _row(lambda: tabular_values(MDP.replace(discount=1.0), UNIFORM), "discount", "tv-singular"),
    _row(lambda: tabular_values(WORLD, UNIFORM), "mdp", "tv-world"),
    _row(lambda: tabular_values(MDP, nan_at(UNIFORM)), "policy", "tv-policy-nan"),
    _row(
        lambda: td_errors(np.ones(3), np.ones(4), NAN, terminated=True),
        "discount",
        "td-discount-nan",
    ),
    _row(
        lambda: td_errors(np.ones(3), np.ones(2), 0.9, terminated=True), "values", "td-values-shape"
    ),
    _row(
        lambda: td_errors(nan_at(np.ones(3)), np.ones(4), 0.9, terminated=True),
        "rewards",
        "td-rewards-nan",
    ),
    _row(
        lambda: td_errors(np.ones(3), np.ones(4), 0.9, terminated="yes"),
        "terminated",
        "td-terminated-str",
    ),
    _row(
        lambda: LinearValue(np.eye(S)).fit(np.array([0]), np.array([NAN])), "targets", "lv-fit-nan"
    ),
    _row(
        lambda: LinearValue(np.eye(S)).fit(np.array([0]), np.array([1.0]), ridge=-1.0),
        "ridge",
        "lv-ridge-neg",
    ),
    _row(
        lambda: LinearValue(np.eye(S)).fit(np.array([0, 1]), np.array([1.0])),
        "targets",
        "lv-fit-shape",
    ),
    _row(lambda: LinearValue(np.eye(S))(np.array([1.5])), "obs", "lv-float-obs"),
    _row(lambda: LinearQ(np.eye(S), 0), "n_actions", "lq-n-actions-zero"),
    _row(
        lambda: LinearQ(np.eye(S), A).grad(np.array([0]), np.array([0.5])),
        "actions",
        "lq-grad-float-act",
    ),
    _row(
        lambda: LinearQ(np.eye(S), A).grad(np.array([0]), np.array([A])),
        "actions",
        "lq-grad-act-range",
    ),
    # batches and estimators
    _row(lambda: Sampler(MDP, 0, 4), "batch_size", "sampler-batch-zero"),
    _row(lambda: Sampler(MDP, 2, 1.5), "max_steps", "sampler-steps-float"),
    _row(lambda: Sampler(WORLD, 2, 4), "env", "sampler-world"),
    _row(lambda: Sampler(MDP, 2, 4).sample(PI, 0), "rng", "sampler-rng-int"),
    _row(
        lambda: Sampler(MDP, 2, 4).sample(TabularSoftmax(S + 1, A), RNG),
        "policy",
        "sampler-policy-size",
    ),
    _row(lambda: BATCH.returns(NAN), "discount", "batch-returns-nan"),
    _row(lambda: BATCH.reward_to_go(1.5), "discount", "batch-rtg-big"),
    _row(
        lambda: EpisodeBatch(
            obs=np.zeros((2, 3)),
            actions=np.zeros((2, 3), int),
            rewards=np.zeros((2, 4)),
            mask=np.ones((2, 3), bool),
            terminated=np.zeros(2, bool),
        ),
        "rewards",
        "batch-shape",
    ),
    _row(
        lambda: EpisodeBatch(
            obs=np.zeros((2, 3)),
            actions=np.zeros((2, 3), int),
            rewards=np.full((2, 3), NAN),
            mask=np.ones((2, 3), bool),
            terminated=np.zeros(2, bool),
        ),
        "rewards",
        "batch-rewards-nan",
    ),
    _row(lambda: step_weights(BATCH, NAN), "discount", "sw-discount-nan"),
    _row(lambda: step_weights(BATCH, 0.9, estimator="bogus"), "estimator", "sw-estimator"),
    _row(lambda: step_weights(BATCH, 0.9, baseline=np.ones(2)), "baseline", "sw-baseline-shape"),
    _row(lambda: gradient_estimate(PI, BATCH, -0.1), "discount", "ge-discount-neg"),
    _row(lambda: gradient_estimate(PI, BATCH, 0.9, estimator=3), "estimator", "ge-estimator-int"),
    _row(lambda: scores(PI, "batch"), "batch", "scores-batch-str"),
    # algorithms
    _row(
        lambda: mc_policy_gradient(MDP, PI, **_with(KW, learning_rate=NAN)),
        "learning_rate",
        "mcpg-lr-nan",
    ),
    _row(
        lambda: mc_policy_gradient(MDP, PI, **_with(KW, learning_rate=0.0)),
        "learning_rate",
        "mcpg-lr-zero",
    ),
    _row(
        lambda: mc_policy_gradient(MDP, PI, **_with(KW, n_iter=True)),
        "n_iter",
        "mcpg-n-bool",
    ),
    _row(
        lambda: mc_policy_gradient(MDP, PI, **_with(KW, batch_size=1.5)),
        "batch_size",
        "mcpg-batch-float",
    ),
    _row(
        lambda: mc_policy_gradient(MDP, PI, **_with(KW, max_steps=0)),
        "max_steps",
        "mcpg-steps-zero",
    ),
    _row(lambda: mc_policy_gradient(MDP, PI, **_with(KW, rng=0)), "rng", "mcpg-rng-int"),
    _row(
        lambda: mc_policy_gradient(MDP, PI, **_with(KW, discount=NAN)),
        "discount",
        "mcpg-discount-nan",
    ),
    _row(lambda: mc_policy_gradient(WORLD, PI, **KW), "env", "mcpg-world"),
    _row(lambda: mc_policy_gradient(MDP, "policy", **KW), "policy", "mcpg-policy-str"),
    _row(
        lambda: policy_gradient(MDP, PI, **_with(KW, learning_rate=INF)),
        "learning_rate",
        "pg-lr-inf",
    ),
    _row(
        lambda: policy_gradient(MDP, PI, baseline="bogus", **KW), "baseline", "pg-baseline-unknown"
    ),
    _row(
        lambda: policy_gradient(MDP, PI, **_with(KW, discount=2.0)), "discount", "pg-discount-big"
    ),
    _row(
        lambda: actor_critic_mc(MDP, PI, **_with(AC, learning_rate=NAN)),
        "learning_rate",
        "acmc-lr-nan",
    ),
    _row(
        lambda: actor_critic_mc(MDP, PI, **_with(AC, critic_learning_rate=NAN)),
        "critic_learning_rate",
        "acmc-critic-lr-nan",
    ),
    _row(
        lambda: actor_critic_mc(MDP, PI, **_with(AC, critic_learning_rate=-1.0)),
        "critic_learning_rate",
        "acmc-critic-lr-neg",
    ),
    _row(
        lambda: actor_critic_td(MDP, PI, **_with(AC, learning_rate=-0.1)),
        "learning_rate",
        "actd-lr-neg",
    ),
    _row(
        lambda: actor_critic_td(MDP, PI, **_with(AC, q_learning_rate=NAN)),
        "q_learning_rate",
        "actd-q-lr-nan",
    ),
    _row(lambda: actor_critic_td(MDP, PI, **_with(AC, n_iter=0)), "n_iter", "actd-n-zero"),
    _row(
        lambda: actor_critic_td(MDP, PI, **_with(AC, callback=3)), "callback", "actd-callback-int"
    ),
    # evaluation
    _row(lambda: evaluate(CartPole(), lambda o: 0, 0, seed=0), "n_episodes", "eval-n-zero"),
    _row(lambda: evaluate(CartPole(), lambda o: 0, 1.5, seed=0), "n_episodes", "eval-n-float"),
    _row(lambda: evaluate(CartPole(), lambda o: 0, 1, seed=1.5), "seed", "eval-seed-float"),
    _row(lambda: evaluate(CartPole(), lambda o: 0, 1, seed=-1), "seed", "eval-seed-neg"),
    _row(
        lambda: evaluate(CartPole(), lambda o: 0, 1, seed=0, horizon=0),
        "horizon",
        "eval-horizon-zero",
    ),
    _row(lambda: evaluate(CartPole(), 3, 1, seed=0), "policy", "eval-policy-int"),
]


@pytest.mark.parametrize("call, name", ROWS)
def test_bad_input_raises_named_error(call, name, expect_named_error):
    expect_named_error(call, name)
