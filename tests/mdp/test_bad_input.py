"""Bad-input sweep of :mod:`ilcourse.mdp`: every row is a call with one invalid argument and
must raise ``ValueError``/``TypeError`` whose message names that argument."""

import numpy as np
import pytest

from ilcourse.mdp import (
    ContinuousGridWorld,
    GridWorld,
    MacrocellGridWorld,
    ObjectWorld,
    TabularMDP,
    Trajectory,
    WallGridWorld,
    as_policy,
    detour_world,
    empirical_visitation,
    feature_expectations,
    grid_transitions,
    overhead_map,
    policy_evaluation,
    policy_transition_matrix,
    policy_value,
    q_from_v,
    sample_trajectories,
    soft_value_iteration,
    solve_discounted,
    state_visitation,
    value_iteration,
)

NAN, INF = float("nan"), float("inf")
WORLD = GridWorld(size=3)
MDP = WORLD.mdp
S, A = MDP.n_states, MDP.n_actions
UNIFORM = np.full((S, A), 1.0 / A)
R = MDP.reward
DEMOS = [Trajectory(states=np.array([0, 1, 2]), actions=np.array([1, 1]))]
CONT = ContinuousGridWorld(n_basis=4, n_cells=4, samples_per_cell=4)
RNG = np.random.default_rng(0)


def nan_at(arr, idx=0):
    out = np.array(arr, dtype=float)
    out.flat[idx] = NAN
    return out


def _row(call, name, id):
    return pytest.param(call, name, id=id)


ROWS = [
    # the model
    _row(
        lambda: TabularMDP(
            transitions=nan_at(MDP.dense_transitions()), reward=R, discount=0.9, initial=MDP.initial
        ),
        "transitions",
        "T-nan",
    ),
    _row(
        lambda: TabularMDP(
            transitions=MDP.dense_transitions(), reward=R[:4], discount=0.9, initial=MDP.initial
        ),
        "reward",
        "R-shape",
    ),
    _row(
        lambda: TabularMDP(
            transitions=MDP.dense_transitions(), reward=nan_at(R), discount=0.9, initial=MDP.initial
        ),
        "reward",
        "R-nan",
    ),
    _row(lambda: MDP.replace(discount=NAN), "discount", "discount-nan"),
    _row(lambda: MDP.replace(discount=1.5), "discount", "discount-big"),
    _row(lambda: MDP.replace(discount=True), "discount", "discount-bool"),
    _row(lambda: MDP.replace(discount="0.9"), "discount", "discount-str"),
    _row(lambda: MDP.replace(initial=np.ones(S)), "initial", "initial-sum"),
    _row(lambda: MDP.replace(initial=np.ones(3) / 3), "initial", "initial-shape"),
    _row(lambda: MDP.replace(features=nan_at(MDP.features)), "features", "features-nan"),
    _row(lambda: MDP.replace(features=np.ones(S + 1)), "features", "features-shape"),
    _row(lambda: MDP.replace(terminal=np.ones(2, bool)), "terminal", "terminal-shape"),
    _row(lambda: MDP.transition_probabilities(1.5, 0), "state", "tp-state-float"),
    _row(lambda: MDP.transition_probabilities(S, 0), "state", "tp-state-range"),
    _row(lambda: MDP.transition_probabilities(0, 1.0), "action", "tp-action-float"),
    _row(lambda: MDP.transition_probabilities(0, -1), "action", "tp-action-neg"),
    _row(lambda: MDP.expected_next(np.ones(S + 1)), "values", "expected-next-shape"),
    _row(lambda: MDP.expected_next(nan_at(np.ones(S))), "values", "expected-next-nan"),
    _row(lambda: MDP.push_forward(np.ones(3)), "weights", "push-forward-shape"),
    _row(lambda: MDP.log_expected_exp(np.ones(2)), "z", "log-expected-exp-shape"),
    _row(lambda: MDP.resolve_reward(np.ones(2)), "reward", "resolve-shape"),
    _row(lambda: MDP.resolve_reward(nan_at(R)), "reward", "resolve-nan"),
    # policies and linear systems
    _row(lambda: as_policy(WORLD, UNIFORM), "mdp", "as-policy-world"),
    _row(lambda: as_policy(MDP, np.ones((S, A + 1)) / (A + 1)), "policy", "as-policy-shape"),
    _row(lambda: as_policy(MDP, nan_at(UNIFORM)), "policy", "as-policy-nan"),
    _row(lambda: as_policy(MDP, np.ones((S, A))), "policy", "as-policy-sum"),
    _row(lambda: as_policy(MDP, np.full(S, 1.5)), "policy", "as-policy-float-actions"),
    _row(lambda: as_policy(MDP, np.full(S, A)), "policy", "as-policy-action-range"),
    _row(lambda: policy_transition_matrix(WORLD, UNIFORM), "mdp", "ptm-world"),
    _row(lambda: policy_transition_matrix(MDP, nan_at(UNIFORM)), "policy", "ptm-nan"),
    _row(
        lambda: solve_discounted(MDP.replace(discount=1.0), UNIFORM, R),
        "discount",
        "solve-singular",
    ),
    _row(lambda: solve_discounted(MDP, UNIFORM, np.ones(S + 1)), "rhs", "solve-rhs-shape"),
    _row(lambda: solve_discounted(MDP, UNIFORM, nan_at(R)), "rhs", "solve-rhs-nan"),
    _row(lambda: solve_discounted(WORLD, UNIFORM, R), "mdp", "solve-world"),
    # planning
    _row(lambda: policy_evaluation(WORLD, UNIFORM), "mdp", "pe-world"),
    _row(lambda: policy_evaluation(MDP, UNIFORM, nan_at(R)), "reward", "pe-reward-nan"),
    _row(lambda: policy_evaluation(MDP.replace(discount=1.0), UNIFORM), "discount", "pe-singular"),
    _row(lambda: policy_value(MDP, UNIFORM, horizon=1.5), "horizon", "pv-horizon-float"),
    _row(lambda: policy_value(MDP, UNIFORM, horizon=True), "horizon", "pv-horizon-bool"),
    _row(lambda: policy_value(MDP, UNIFORM, horizon=0), "horizon", "pv-horizon-zero"),
    _row(lambda: q_from_v(MDP, np.ones(S + 1)), "V", "qv-shape"),
    _row(lambda: q_from_v(MDP, nan_at(np.ones(S))), "V", "qv-nan"),
    _row(lambda: value_iteration(WORLD), "mdp", "vi-world"),
    _row(lambda: value_iteration(MDP, tol=NAN), "tol", "vi-tol-nan"),
    _row(lambda: value_iteration(MDP, tol=-1.0), "tol", "vi-tol-neg"),
    _row(lambda: value_iteration(MDP, n_iter=0), "n_iter", "vi-max-iter-zero"),
    _row(lambda: value_iteration(MDP, n_iter=True), "n_iter", "vi-max-iter-bool"),
    _row(lambda: value_iteration(MDP, n_iter=10.5), "n_iter", "vi-max-iter-float"),
    _row(lambda: value_iteration(MDP, np.full(S, INF)), "reward", "vi-reward-inf"),
    _row(lambda: soft_value_iteration(MDP, horizon=2.5), "horizon", "svi-horizon-float"),
    _row(lambda: soft_value_iteration(MDP, horizon=-1), "horizon", "svi-horizon-neg"),
    _row(lambda: soft_value_iteration(MDP, tol=INF), "tol", "svi-tol-inf"),
    _row(lambda: soft_value_iteration(MDP, init=np.ones(2)), "init", "svi-init-shape"),
    _row(lambda: soft_value_iteration(MDP, init=nan_at(np.ones(S))), "init", "svi-init-nan"),
    # rollouts and visitation
    _row(lambda: Trajectory(states=np.array([0.5, 1.0])), "states", "traj-float-states"),
    _row(lambda: Trajectory(states=np.array([0, -1])), "states", "traj-neg-states"),
    _row(
        lambda: Trajectory(states=np.array([0, 1]), actions=np.array([0.5])),
        "actions",
        "traj-float-actions",
    ),
    _row(
        lambda: Trajectory(states=np.array([0, 1]), actions=np.array([0, 1, 2])),
        "actions",
        "traj-actions-length",
    ),
    _row(
        lambda: Trajectory(states=np.array([0, 1]), rewards=np.array([NAN, 0.0])),
        "rewards",
        "traj-rewards-nan",
    ),
    _row(lambda: Trajectory(states=np.array([0, S])).check(MDP), "state", "traj-check-range"),
    _row(lambda: empirical_visitation(MDP, []), "trajectories", "ev-empty"),
    _row(lambda: empirical_visitation(WORLD, DEMOS), "mdp", "ev-world"),
    _row(lambda: empirical_visitation(MDP, DEMOS, horizon=0), "horizon", "ev-horizon-zero"),
    _row(lambda: empirical_visitation(MDP, DEMOS, horizon=2.0), "horizon", "ev-horizon-float"),
    _row(
        lambda: feature_expectations(MDP, policy=UNIFORM, horizon=NAN), "horizon", "fe-horizon-nan"
    ),
    _row(
        lambda: feature_expectations(MDP, trajectories=DEMOS[0]),
        "trajectories",
        "fe-lone-trajectory",
    ),
    _row(lambda: feature_expectations(MDP, policy=nan_at(UNIFORM)), "policy", "fe-policy-nan"),
    _row(lambda: sample_trajectories(MDP, UNIFORM, 0, 5, RNG), "n", "sample-n-zero"),
    _row(lambda: sample_trajectories(MDP, UNIFORM, 1.5, 5, RNG), "n", "sample-n-float"),
    _row(lambda: sample_trajectories(MDP, UNIFORM, True, 5, RNG), "n", "sample-n-bool"),
    _row(lambda: sample_trajectories(MDP, UNIFORM, 2, 0, RNG), "horizon", "sample-h-zero"),
    _row(lambda: sample_trajectories(MDP, UNIFORM, 2, 5, 0), "rng", "sample-rng-int"),
    _row(lambda: sample_trajectories(WORLD, UNIFORM, 2, 5, RNG), "mdp", "sample-world"),
    _row(lambda: state_visitation(MDP, UNIFORM, horizon=-1), "horizon", "sv-horizon-neg"),
    _row(lambda: state_visitation(MDP.replace(discount=1.0), UNIFORM), "discount", "sv-singular"),
    # worlds
    _row(lambda: grid_transitions(2.5, 4, 0.1), "size", "gt-size-float"),
    _row(lambda: grid_transitions(3, 4, NAN), "noise", "gt-noise-nan"),
    _row(lambda: grid_transitions(3, 4, 1.5), "noise", "gt-noise-big"),
    _row(lambda: GridWorld(size=0), "size", "grid-size-zero"),
    _row(lambda: GridWorld(size=3.0), "size", "grid-size-float"),
    _row(lambda: GridWorld(size=True), "size", "grid-size-bool"),
    _row(lambda: GridWorld(size=3, noise=NAN), "noise", "grid-noise-nan"),
    _row(lambda: GridWorld(size=3, noise=-0.1), "noise", "grid-noise-neg"),
    _row(lambda: GridWorld(size=3, discount=INF), "discount", "grid-discount-inf"),
    _row(lambda: GridWorld(size=3, goal=(1.7, 2.9)), "goal", "grid-goal-float"),
    _row(lambda: GridWorld(size=3, goal=(3, 0)), "goal", "grid-goal-range"),
    _row(lambda: GridWorld(size=3, goal=5), "goal", "grid-goal-int"),
    _row(lambda: WORLD.state(1.5, 0.5), "row", "grid-state-float"),
    _row(lambda: WORLD.state(3, 0), "row", "grid-state-range"),
    _row(lambda: WORLD.state(0, -1), "col", "grid-state-col-neg"),
    _row(lambda: WORLD.cell(9), "state", "grid-cell-range"),
    _row(lambda: WORLD.cell(1.0), "state", "grid-cell-float"),
    _row(lambda: WallGridWorld(size=4, walls=((9, 9),)), "walls", "walls-range"),
    _row(lambda: WallGridWorld(size=4, walls=((1.5, 0),)), "walls", "walls-float"),
    _row(lambda: WallGridWorld(size=4).state(0.5, 0), "row", "walls-state-float"),
    _row(lambda: MacrocellGridWorld(size=8, macro=3), "macro", "macro-not-divisor"),
    _row(lambda: MacrocellGridWorld(size=8, macro=0), "macro", "macro-zero"),
    _row(
        lambda: MacrocellGridWorld(size=8, macro=4, sparsity=NAN), "sparsity", "macro-sparsity-nan"
    ),
    _row(lambda: MacrocellGridWorld(size=8, macro=4, seed=1.5), "seed", "macro-seed-float"),
    _row(lambda: MacrocellGridWorld(size=8, macro=4, seed=-1), "seed", "macro-seed-neg"),
    _row(lambda: detour_world(size=1.5), "size", "detour-size-float"),
    _row(lambda: detour_world(size=8, seed=1.5), "seed", "detour-seed-float"),
    _row(lambda: detour_world(size=8, noise=NAN), "noise", "detour-noise-nan"),
    _row(lambda: ObjectWorld(size=6, n_objects=-1), "n_objects", "object-n-neg"),
    _row(lambda: ObjectWorld(size=6, n_objects=3, n_colours=0), "n_colours", "object-col-zero"),
    _row(
        lambda: ObjectWorld(size=6, n_objects=3, feature_set="bogus"),
        "feature_set",
        "object-feature-set",
    ),
    _row(lambda: ObjectWorld(size=6, n_objects=3, seed=True), "seed", "object-seed-bool"),
    _row(lambda: ObjectWorld(size=6.0, n_objects=3), "size", "object-size-float"),
    _row(lambda: ContinuousGridWorld(step=NAN), "step", "cont-step-nan"),
    _row(lambda: ContinuousGridWorld(n_basis=0), "n_basis", "cont-n-basis-zero"),
    _row(lambda: ContinuousGridWorld(basis_width=-1.0), "basis_width", "cont-width-neg"),
    _row(lambda: ContinuousGridWorld(n_cells=2.5), "n_cells", "cont-n-cells-float"),
    _row(lambda: ContinuousGridWorld(samples_per_cell=0), "samples_per_cell", "cont-samples-zero"),
    _row(lambda: ContinuousGridWorld(seed=1.5), "seed", "cont-seed-float"),
    _row(lambda: ContinuousGridWorld(goal=NAN), "goal", "cont-goal-nan"),
    _row(lambda: CONT.cell_of(np.array([[1.5, 0.5]])), "x", "cont-cell-of-outside"),
    _row(lambda: CONT.cell_of(np.array([[-0.1, 0.5]])), "x", "cont-cell-of-negative"),
    _row(lambda: CONT.cell_of(np.array([[NAN, 0.5]])), "x", "cont-cell-of-nan"),
    _row(lambda: CONT.basis(np.ones(3)), "x", "cont-basis-shape"),
    _row(lambda: CONT.true_reward(np.array([[NAN, 0.5]])), "x", "cont-reward-nan"),
    _row(
        lambda: CONT.move(np.array([[0.5, 0.5]]), np.array([0.5]), RNG),
        "actions",
        "cont-move-float-action",
    ),
    _row(lambda: CONT.move(np.array([[0.5, 0.5]]), np.array([0]), 0), "rng", "cont-move-rng"),
    _row(lambda: CONT.rollouts(lambda x: np.zeros(len(x), int), 0, 5, RNG), "n", "cont-rollouts-n"),
    _row(
        lambda: CONT.rollouts(lambda x: np.zeros(len(x), int), 2, 1.5, RNG),
        "horizon",
        "cont-rollouts-h",
    ),
    _row(lambda: CONT.feature_expectations(np.ones((2, 3))), "xs", "cont-fe-shape"),
    _row(lambda: overhead_map(size=1.5, rng=RNG), "size", "overhead-size-float"),
    _row(lambda: overhead_map(size=10, rng=1), "rng", "overhead-rng-int"),
]


@pytest.mark.parametrize("call, name", ROWS)
def test_bad_input_raises_named_error(call, name, expect_named_error):
    expect_named_error(call, name)
