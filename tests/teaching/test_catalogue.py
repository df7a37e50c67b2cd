"""The exercise catalogue of the instructor guide, built from the book's notebooks."""

import json
from pathlib import Path

from ilcourse.exercises import list_checks
from ilcourse.teaching.catalogue import _inline, catalogue, catalogue_html

ROOT = Path(__file__).resolve().parents[2]


def test_catalogue_lists_every_exercise_of_every_chapter():
    entries = catalogue(ROOT)
    labels = [e.label for e in entries]
    assert len(labels) == len(set(labels)), "exercise labels are unique"
    for page in {e.page for e in entries}:
        text = (ROOT / f"{page}.ipynb").read_text()
        assert text.count("{exercise-start}") == sum(e.page == page for e in entries)
    assert {n for e in entries for n, _ in e.checks} == set(list_checks())
    assert all(e.title and "$" not in e.title for e in entries)


def test_catalogue_html_escapes_and_marks_code():
    assert _inline("``f(x) -> y`` for <b>") == "<code>f(x) -&gt; y</code> for &lt;b&gt;"
    entries = catalogue(ROOT)
    page = catalogue_html(entries)
    assert page.count("<tr><td>") == len(entries)
    assert all(e.label in page for e in entries)
    assert "none: graded by reading" in page


def test_a_chapter_with_a_new_exercise_appears_without_other_changes(tmp_path):
    (tmp_path / "book").mkdir()
    (tmp_path / "_toc.yml").write_text("format: jb-book\nroot: book/demo\n")
    cells = [
        {"cell_type": "markdown", "metadata": {}, "source": "# Demo chapter"},
        {
            "cell_type": "markdown",
            "metadata": {},
            "source": "````{exercise-start}\n:label: ex-demo-1\n````\n\n**Square it.** Write f.",
        },
        {"cell_type": "markdown", "metadata": {}, "source": "````{exercise-end}\n````"},
        {
            "cell_type": "markdown",
            "metadata": {},
            "source": "````{solution-start} ex-demo-1\n:class: dropdown\n````",
        },
        {
            "cell_type": "code",
            "metadata": {},
            "outputs": [],
            "execution_count": None,
            "source": 'def f(mdp, policy):\n    ...\n\nprint(check("mdps.policy_evaluation", f))',
        },
        {"cell_type": "markdown", "metadata": {}, "source": "````{solution-end}\n````"},
    ]
    nb = {"cells": cells, "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
    (tmp_path / "book" / "demo.ipynb").write_text(json.dumps(nb))
    [entry] = catalogue(tmp_path)
    assert (entry.chapter, entry.label, entry.title) == ("Demo chapter", "ex-demo-1", "Square it")
    assert [name for name, _ in entry.checks] == ["mdps.policy_evaluation"]


def test_an_exercise_whose_text_is_in_the_next_cell_gets_its_title(tmp_path):
    (tmp_path / "book").mkdir()
    (tmp_path / "_toc.yml").write_text("format: jb-book\nroot: book/demo\n")
    cells = [
        {"cell_type": "markdown", "metadata": {}, "source": "# Demo chapter"},
        {
            "cell_type": "markdown",
            "metadata": {},
            "source": "## Exercises\n\n````{exercise-start}\n:label: ex-demo-1\n````",
        },
        {"cell_type": "markdown", "metadata": {}, "source": "**Cube it.** Write g."},
        {"cell_type": "markdown", "metadata": {}, "source": "````{exercise-end}\n````"},
    ]
    nb = {"cells": cells, "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
    (tmp_path / "book" / "demo.ipynb").write_text(json.dumps(nb))
    [entry] = catalogue(tmp_path)
    assert (entry.label, entry.title) == ("ex-demo-1", "Cube it")
