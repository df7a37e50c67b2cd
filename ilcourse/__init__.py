"""ilcourse: the algorithms behind the imitation-learning course book.

Sub-packages (the repository's ``CONTRIBUTING.md`` describes how they fit):

* :mod:`ilcourse.mdp` -- tabular MDPs on sparse transitions, every world of the
  book, planning, rollouts, visitation, and the shared argument checks
  (:mod:`ilcourse.mdp.validation`);
* :mod:`ilcourse.sim` -- pymunk simulators (cart-pole, golf) with the Gymnasium
  API, the one episode loop, and a golf course as a tabular MDP;
* :mod:`ilcourse.rl` -- policy gradient (Algorithms 1 and 2) and actor-critic
  (Algorithms 3 and 4);
* :mod:`ilcourse.il` -- behaviour cloning, DAgger and GAIL;
* :mod:`ilcourse.irl` -- one module per inverse-RL method on one contract, the
  shared result type and the metrics every chapter judges with;
* :mod:`ilcourse.exercises` -- the chapters' self-checks;
* :mod:`ilcourse.teaching` -- the instructor tools: student edition, exercise
  catalogue, sandboxed grader;
* :mod:`ilcourse.display` and :mod:`ilcourse.plot` -- rounded tables, static
  small multiples and the plotting helpers the chapters share.

Data flows one way: ``mdp`` and ``sim`` describe environments; ``rl``, ``il``
and ``irl`` learn from them; the chapters only consume results.
"""

__version__ = "0.3.0"
