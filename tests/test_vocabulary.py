"""One name per idea across the whole package, not only the IRL contract.

CONTRIBUTING.md: ``n_iter`` and ``learning_rate`` mean the same in every function that takes
them.  This test reads the signature of every public function and class of every
``ilcourse`` module and rejects the names they replaced.
"""

import importlib
import inspect
import pkgutil
import re

import ilcourse

#: Names for an iteration count or a step size that the vocabulary replaced.
RETIRED = {"n_iterations", "iterations", "max_iter", "n_rounds", "lr", "step_size"}
#: A step size of a part (``critic_lr``) is spelled out as well (``critic_learning_rate``).
RETIRED_PATTERN = re.compile(r"(?:^|_)lr$")


def public_callables():
    """``(qualified name, callable)`` of every public function and class in ``ilcourse``."""
    found = {}
    for info in pkgutil.walk_packages(ilcourse.__path__, "ilcourse."):
        if info.name.rsplit(".", 1)[-1].startswith("_"):
            continue
        module = importlib.import_module(info.name)
        for name, obj in vars(module).items():
            if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
                continue
            if inspect.isfunction(obj) or inspect.isclass(obj):
                found[f"{module.__name__}.{name}"] = obj
    return found


def parameter_names(obj) -> set[str]:
    try:
        return set(inspect.signature(obj).parameters)
    except (TypeError, ValueError):  # a class whose signature cannot be read
        return set()


def retired(names: set[str]) -> set[str]:
    return {n for n in names if n in RETIRED or RETIRED_PATTERN.search(n)}


def test_the_walk_reaches_every_sub_package():
    names = public_callables()
    for expected in (
        "ilcourse.rl.policy_gradient.policy_gradient",
        "ilcourse.rl.actor_critic.actor_critic_td",
        "ilcourse.il.dagger.dagger",
        "ilcourse.irl.maxent.maxent_irl",
        "ilcourse.mdp.planning.value_iteration",
    ):
        assert expected in names, expected


def test_no_public_signature_uses_a_retired_name():
    offenders = {
        qualified: sorted(retired(parameter_names(obj)))
        for qualified, obj in public_callables().items()
        if retired(parameter_names(obj))
    }
    assert offenders == {}


def test_retired_catches_the_old_spellings():
    assert retired({"n_iterations", "critic_lr", "q_lr", "lr"}) == {
        "n_iterations",
        "critic_lr",
        "q_lr",
        "lr",
    }
    assert retired({"n_iter", "learning_rate", "critic_learning_rate", "flr_rate"}) == set()
