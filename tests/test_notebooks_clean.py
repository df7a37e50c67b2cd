"""Notebooks are committed without outputs or execution counts."""

import json
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def tracked_notebooks():
    out = subprocess.run(
        ["git", "ls-files", "*.ipynb"], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.split()
    return out


def test_there_are_notebooks():
    assert tracked_notebooks(), "no notebook is tracked by git"


@pytest.mark.parametrize("path", tracked_notebooks())
def test_notebook_is_stripped(path):
    nb = json.loads((ROOT / path).read_text())
    for i, cell in enumerate(nb["cells"]):
        if cell["cell_type"] == "code":
            assert not cell.get("outputs"), f"{path}: cell {i} has outputs"
            assert cell.get("execution_count") is None, f"{path}: cell {i} has an execution count"


#: The book's code column fits 88 characters (black's width), also in a folded cell.
MAX_CODE_LINE = 88


@pytest.mark.parametrize("path", tracked_notebooks())
def test_notebook_code_lines_fit_the_column(path):
    nb = json.loads((ROOT / path).read_text())
    long = [
        (i, len(line))
        for i, cell in enumerate(nb["cells"])
        if cell["cell_type"] == "code"
        for line in "".join(cell["source"]).splitlines()
        if len(line) > MAX_CODE_LINE
    ]
    assert long == [], f"{path}: (cell, length) of code lines over {MAX_CODE_LINE}: {long}"
