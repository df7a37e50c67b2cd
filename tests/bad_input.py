"""What every bad-input table (``tests/*/test_bad_input.py``) builds its rows from.

Each row is a call that must raise a ``ValueError``/``TypeError`` naming one argument; the
``expect_named_error`` fixture of ``tests/conftest.py`` checks it.
"""

import numpy as np
import pytest

NAN, INF = float("nan"), float("inf")


def nan_at(arr, idx=0):
    """A float copy of ``arr`` with a NaN at flat index ``idx``."""
    out = np.array(arr, dtype=float)
    out.flat[idx] = NAN
    return out


def row(call, name, id):
    """One row: ``call()`` must raise an error that names the argument ``name``."""
    return pytest.param(call, name, id=id)
