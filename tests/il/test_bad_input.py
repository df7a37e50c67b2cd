"""Bad-input sweep of :mod:`ilcourse.il`: every row is a call with one invalid argument and
must raise ``ValueError``/``TypeError`` whose message names that argument."""

import numpy as np
import pytest
from il_toy import LineWorld, line_expert

from ilcourse.il import (
    CoordinateBins,
    GaussianBumps,
    behaviour_cloning,
    beta_schedule,
    dagger,
    dataset,
    disagreement,
    empirical_occupancy,
    expert_demonstrations,
    failure_rate,
    featurise,
    fit_logistic,
    fit_policy,
    gail,
    logistic_loss,
    occupancy_matching_optimum,
    occupancy_measure,
    regularised_q,
    rollout,
    soft_policy_step,
)
from ilcourse.mdp import GridWorld, Trajectory, sample_trajectories, value_iteration

NAN, INF = float("nan"), float("inf")
WORLD = GridWorld(size=3)
MDP = WORLD.mdp
S, A = MDP.n_states, MDP.n_actions
UNIFORM = np.full((S, A), 1.0 / A)
LOG_U = np.log(UNIFORM)
EXPERT = value_iteration(MDP).policy.argmax(axis=1)
DEMOS = sample_trajectories(MDP, EXPERT, 4, 5, np.random.default_rng(0))
ENV = LineWorld()
LINE_DEMOS = expert_demonstrations(ENV, line_expert, 2, seed=0, horizon=6)
CLONED = behaviour_cloning(LINE_DEMOS).policy
TAB_CLONED = behaviour_cloning(DEMOS, n_states=S, n_actions=A).policy
X, Y = dataset(LINE_DEMOS)
BINS = CoordinateBins([2.0], [0.5])
DESIGN = np.eye(4)
POS, NEG = np.full(4, 0.25), np.full(4, 0.25)


def nan_at(arr, idx=0):
    out = np.array(arr, dtype=float)
    out.flat[idx] = NAN
    return out


def _row(call, name, id):
    return pytest.param(call, name, id=id)


ROWS = [
    # behaviour cloning
    _row(lambda: behaviour_cloning([]), "demonstrations", "bc-empty"),
    _row(lambda: behaviour_cloning(LINE_DEMOS[0]), "demonstrations", "bc-lone-trajectory"),
    _row(
        lambda: behaviour_cloning([d.state_only() for d in DEMOS]),
        "demonstrations",
        "bc-no-actions",
    ),
    _row(lambda: behaviour_cloning(LINE_DEMOS, regularisation=NAN), "regularisation", "bc-reg-nan"),
    _row(
        lambda: behaviour_cloning(LINE_DEMOS, regularisation=-1.0), "regularisation", "bc-reg-neg"
    ),
    _row(lambda: behaviour_cloning(LINE_DEMOS, n_iter=0), "n_iter", "bc-max-iter-zero"),
    _row(lambda: behaviour_cloning(LINE_DEMOS, n_iter=2.5), "n_iter", "bc-max-iter-float"),
    _row(lambda: behaviour_cloning(LINE_DEMOS, n_actions=True), "n_actions", "bc-n-act-bool"),
    _row(lambda: behaviour_cloning(DEMOS, n_states=1.5), "n_states", "bc-n-states-float"),
    _row(lambda: behaviour_cloning(DEMOS, n_states=2), "n_states", "bc-n-states-small"),
    _row(
        lambda: behaviour_cloning(LINE_DEMOS, standardise="no"), "standardise", "bc-standardise-str"
    ),
    _row(lambda: behaviour_cloning(LINE_DEMOS, features=3), "features", "bc-features-int"),
    _row(lambda: fit_policy(nan_at(X), Y), "X", "fit-X-nan"),
    _row(lambda: fit_policy(X, Y[:-1]), "Y", "fit-Y-length"),
    _row(lambda: fit_policy(X, Y + 0.5), "Y", "fit-Y-float-actions"),
    _row(lambda: fit_policy(X[:0], Y[:0]), "X", "fit-empty"),
    _row(
        lambda: dataset([Trajectory(states=np.zeros((3, 1)))]),
        "demonstrations",
        "dataset-no-actions",
    ),
    _row(lambda: dataset("demos"), "demonstrations", "dataset-str"),
    # the cloned policy
    _row(lambda: CLONED.predict(np.array([[NAN]])), "obs", "lp-predict-nan"),
    _row(lambda: CLONED.predict(np.array([[INF]])), "obs", "lp-predict-inf"),
    _row(lambda: CLONED.probabilities(np.array([[NAN]])), "obs", "lp-proba-nan"),
    _row(lambda: CLONED.predict(np.zeros((2, 3))), "obs", "lp-predict-shape"),
    _row(lambda: CLONED.sample(np.array([[0.0]]), 0), "rng", "lp-sample-rng-int"),
    _row(lambda: TAB_CLONED.predict(np.array([1.5])), "obs", "lp-tab-float-state"),
    _row(lambda: TAB_CLONED.predict(np.array([S])), "obs", "lp-tab-state-range"),
    _row(lambda: featurise(np.array([[NAN]]), None, tabular=False), "obs", "feat-nan"),
    _row(
        lambda: featurise(np.array([0.5]), None, tabular=True, n_states=S), "obs", "feat-tab-float"
    ),
    _row(
        lambda: featurise(np.array([0]), None, tabular=True, n_states=0),
        "n_states",
        "feat-n-states-zero",
    ),
    # features
    _row(lambda: CoordinateBins([2.0], [1e-15]), "widths", "bins-width-tiny"),
    _row(lambda: CoordinateBins([1e300], [1.0]), "ranges", "bins-range-huge"),
    _row(lambda: CoordinateBins([NAN], [1.0]), "ranges", "bins-range-nan"),
    _row(lambda: CoordinateBins([2.0], [-1.0]), "widths", "bins-width-neg"),
    _row(lambda: CoordinateBins([2.0], [0.5, 0.5]), "widths", "bins-width-shape"),
    _row(lambda: BINS.bin_index(np.array([[NAN]])), "X", "bins-index-nan"),
    _row(lambda: BINS(np.array([[NAN]])), "X", "bins-call-nan"),
    _row(lambda: BINS.bin_index(np.zeros((2, 2))), "X", "bins-index-shape"),
    _row(lambda: GaussianBumps([0.0], [1.0], 0, 0.1), "n", "bumps-n-zero"),
    _row(lambda: GaussianBumps([0.0], [1.0], 2.5, 0.1), "n", "bumps-n-float"),
    _row(lambda: GaussianBumps([0.0], [1.0], 3, NAN), "width", "bumps-width-nan"),
    _row(lambda: GaussianBumps([0.0], [INF], 3, 0.1), "high", "bumps-high-inf"),
    _row(lambda: GaussianBumps([0.0], [1.0], 3, 0.1)(np.array([[NAN]])), "X", "bumps-call-nan"),
    # DAgger and episodes
    _row(lambda: beta_schedule(NAN, 3), "beta", "beta-nan"),
    _row(lambda: beta_schedule(0.5, 0), "n_iter", "beta-n-zero"),
    _row(lambda: beta_schedule(0.5, 2.0), "n_iter", "beta-n-float"),
    _row(lambda: beta_schedule([1.0, NAN], 2), "beta", "beta-list-nan"),
    _row(lambda: dagger(ENV, line_expert, n_iter=0), "n_iter", "dagger-n-zero"),
    _row(lambda: dagger(ENV, line_expert, n_iter=True), "n_iter", "dagger-n-bool"),
    _row(
        lambda: dagger(ENV, line_expert, n_iter=1, episodes_per_iteration=0),
        "episodes_per_iteration",
        "dagger-episodes-zero",
    ),
    _row(lambda: dagger(ENV, line_expert, n_iter=1, beta=NAN), "beta", "dagger-beta-nan"),
    _row(
        lambda: dagger(ENV, line_expert, n_iter=1, labels_per_iteration=0),
        "labels_per_iteration",
        "dagger-labels-zero",
    ),
    _row(
        lambda: dagger(ENV, line_expert, n_iter=1, horizon=1.5),
        "horizon",
        "dagger-horizon-float",
    ),
    _row(
        lambda: dagger(ENV, line_expert, n_iter=1, regularisation=NAN),
        "regularisation",
        "dagger-reg-nan",
    ),
    _row(
        lambda: dagger(ENV, line_expert, n_iter=1, eval_episodes=-1),
        "eval_episodes",
        "dagger-eval-neg",
    ),
    _row(
        lambda: dagger(ENV, line_expert, n_iter=1, eval_seed=1.5),
        "eval_seed",
        "dagger-eval-seed-float",
    ),
    _row(lambda: dagger(ENV, line_expert, n_iter=1, seed=1.5), "seed", "dagger-seed-float"),
    _row(lambda: dagger(ENV, line_expert, n_iter=1, seed=-1), "seed", "dagger-seed-neg"),
    _row(lambda: dagger(ENV, 3, n_iter=1), "oracle", "dagger-oracle-int"),
    _row(lambda: expert_demonstrations(ENV, line_expert, 0, seed=0), "n_episodes", "ed-n-zero"),
    _row(lambda: expert_demonstrations(ENV, line_expert, 1, seed=1.5), "seed", "ed-seed-float"),
    _row(lambda: expert_demonstrations(ENV, line_expert, 1, seed="a"), "seed", "ed-seed-str"),
    _row(lambda: rollout(ENV, line_expert, seed=-1), "seed", "rollout-seed-neg"),
    _row(lambda: rollout(ENV, line_expert, seed=0, horizon=0), "horizon", "rollout-h-zero"),
    _row(lambda: rollout(ENV, line_expert, seed=0, horizon=True), "horizon", "rollout-h-bool"),
    _row(lambda: rollout(ENV, lambda o: 0.5, seed=0, horizon=3), "action", "rollout-float-action"),
    # metrics
    _row(lambda: disagreement(np.array([0, 1]), np.array([0])), "labels", "dis-shape"),
    _row(lambda: disagreement(np.array([]), np.array([])), "predicted", "dis-empty"),
    _row(lambda: disagreement(np.array([0.0, NAN]), np.array([0, 1])), "predicted", "dis-nan"),
    _row(lambda: failure_rate(np.array([3, 4]), np.array([0])), "horizons", "fail-h-zero"),
    _row(lambda: failure_rate(np.array([3.5]), np.array([5])), "lengths", "fail-float-len"),
    _row(lambda: failure_rate(np.array([-1]), np.array([5])), "lengths", "fail-neg-len"),
    # GAIL
    _row(lambda: gail(MDP, DEMOS, n_iter=0), "n_iter", "gail-n-zero"),
    _row(lambda: gail(MDP, DEMOS, learning_rate=NAN), "learning_rate", "gail-lr-nan"),
    _row(lambda: gail(MDP, DEMOS, entropy=0.0), "entropy", "gail-entropy-zero"),
    _row(lambda: gail(MDP, DEMOS, discriminator="bogus"), "discriminator", "gail-disc"),
    _row(
        lambda: gail(MDP, DEMOS, discriminator_steps=1.5), "discriminator_steps", "gail-steps-float"
    ),
    _row(lambda: gail(MDP, DEMOS, l2=-1.0), "l2", "gail-l2-neg"),
    _row(lambda: gail(MDP, DEMOS, tol=NAN), "tol", "gail-tol-nan"),
    _row(lambda: gail(MDP, DEMOS, init=nan_at(UNIFORM)), "init", "gail-init-nan"),
    _row(lambda: gail(MDP, DEMOS, rho_expert=np.ones(3)), "rho_expert", "gail-rho-shape"),
    _row(lambda: gail(WORLD, DEMOS), "mdp", "gail-world"),
    _row(lambda: occupancy_measure(MDP, nan_at(UNIFORM)), "policy", "om-policy-nan"),
    _row(lambda: occupancy_measure(MDP.replace(discount=1.0), UNIFORM), "discount", "om-singular"),
    _row(lambda: occupancy_measure(WORLD, UNIFORM), "mdp", "om-world"),
    _row(lambda: empirical_occupancy(MDP, []), "demonstrations", "eo-empty"),
    _row(lambda: logistic_loss(np.ones(3), DESIGN, POS, NEG), "weights", "ll-weights-shape"),
    _row(lambda: logistic_loss(nan_at(np.ones(4)), DESIGN, POS, NEG), "weights", "ll-weights-nan"),
    _row(lambda: logistic_loss(np.ones(4), DESIGN, POS, NEG, l2=-1.0), "l2", "ll-l2-neg"),
    _row(lambda: logistic_loss(np.ones(4), DESIGN, nan_at(POS), NEG), "positive", "ll-pos-nan"),
    _row(lambda: fit_logistic(np.ones(4), DESIGN, POS, NEG, steps=0), "steps", "fl-steps-zero"),
    _row(lambda: fit_logistic(np.ones(4), DESIGN, POS, NEG[:2]), "negative", "fl-neg-shape"),
    _row(
        lambda: occupancy_matching_optimum(MDP, np.ones(3), entropy=0.1),
        "rho_expert",
        "omo-rho-shape",
    ),
    _row(
        lambda: occupancy_matching_optimum(MDP, np.full((S, A), 1 / (S * A)), entropy=NAN),
        "entropy",
        "omo-entropy-nan",
    ),
    _row(
        lambda: occupancy_matching_optimum(
            MDP, np.full((S, A), 1 / (S * A)), entropy=0.1, solver="NOPE"
        ),
        "solver",
        "omo-solver",
    ),
    _row(lambda: regularised_q(MDP, LOG_U, np.zeros((S, A)), NAN), "temperature", "rq-temp-nan"),
    _row(
        lambda: regularised_q(MDP, LOG_U, np.zeros((S, A + 1)), 0.1), "reward_sa", "rq-reward-shape"
    ),
    _row(
        lambda: regularised_q(MDP, LOG_U[:2], np.zeros((S, A)), 0.1),
        "log_policy",
        "rq-log-policy-shape",
    ),
    _row(
        lambda: soft_policy_step(MDP, LOG_U, np.zeros((S, A)), temperature=0.1, step=NAN),
        "step",
        "sps-step-nan",
    ),
    _row(
        lambda: soft_policy_step(MDP, LOG_U, np.zeros((S, A)), temperature=-1.0, step=0.5),
        "temperature",
        "sps-temp-neg",
    ),
    _row(
        lambda: soft_policy_step(MDP, LOG_U, nan_at(np.zeros((S, A))), temperature=0.1, step=0.5),
        "reward_sa",
        "sps-reward-nan",
    ),
]


@pytest.mark.parametrize("call, name", ROWS)
def test_bad_input_raises_named_error(call, name, expect_named_error):
    expect_named_error(call, name)


def test_coordinate_bins_put_far_values_in_the_outermost_bin():
    """A finite value beyond the box, however far, is valid: it falls in the outermost bin
    on its side (1e300 once overflowed the int cast and landed in the first bin)."""
    bins = CoordinateBins([2.0, 1.0], [0.5, 0.5])  # 8 and 4 bins
    far = np.array([[1e300, -1e300], [-1e300, 1e300], [1.9, -0.9]])
    np.testing.assert_array_equal(bins.bin_index(far), [[7, 0], [0, 3], [7, 0]])
