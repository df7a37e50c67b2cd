"""The catalogue of the book's exercises, for the instructor guide.

Built from the notebooks themselves (the gated exercise and solution markers
and the ``check`` calls in the solutions) and from the registered self-checks,
so it always describes the book as it is: a new chapter's exercises appear in
it with nothing more to do.
"""

from __future__ import annotations

import html
import json
import re
from dataclasses import dataclass
from pathlib import Path

from ..exercises import list_checks
from ..exercises._registry import _CHECKS
from .notebook import EXERCISE_START, book_notebooks, cell_source, find_exercises

_LABEL = re.compile(r"^[ \t]*:label:[ \t]*(?P<label>\S+)", re.M)
_BOLD = re.compile(r"\*\*(?P<title>[^*]+?)\*\*")


@dataclass(frozen=True)
class Entry:
    """One exercise of the book.

    Attributes:
        chapter: the notebook's title (its first ``#`` heading).
        page: the toc entry, e.g. ``"book/mdps"``.
        label: the exercise label, e.g. ``"ex-mdps-1"``.
        title: the exercise's bold lead-in, or else its first sentence (shortened).
        checks: ``(name, what it checks)`` for each self-check its solution calls.
    """

    chapter: str
    page: str
    label: str
    title: str
    checks: tuple[tuple[str, str], ...]


def _title(cells) -> str:
    for cell in cells:
        if cell.get("cell_type") == "markdown":
            for line in cell_source(cell).splitlines():
                if line.startswith("# "):
                    return line[2:].strip()
    return ""


def _exercise_titles(cells) -> dict[str, str]:
    titles = {}
    markdown = [cell_source(c) for c in cells if c.get("cell_type") == "markdown"]
    for k, src in enumerate(markdown):
        if EXERCISE_START.search(src) and (m := _LABEL.search(src)):
            text = src[m.end() :].split("````", 1)[-1].strip()
            if not text and k + 1 < len(markdown):  # the exercise's text in the next cell
                text = markdown[k + 1].strip()
            bold = _BOLD.match(text)
            if bold:
                titles[m["label"]] = bold["title"].strip().rstrip(".")
            else:  # no bold lead-in: the first sentence, shortened
                first = " ".join(text.split(". ", 1)[0].split("$", 1)[0].split())
                titles[m["label"]] = (
                    first if len(first) <= 90 else first[:87].rsplit(" ", 1)[0] + " ..."
                )
    return titles


def _describe(name: str) -> str:
    doc = (_CHECKS[name].__doc__ or "").strip()
    return " ".join(doc.split("\n\n", 1)[0].split())


def catalogue(root) -> list[Entry]:
    """Every exercise of the book at ``root``, in reading order."""
    list_checks()  # import every chapter's checks
    entries = []
    for page, path in book_notebooks(root).items():
        cells = json.loads(Path(path).read_text(encoding="utf-8"))["cells"]
        titles = _exercise_titles(cells)
        solved = {ex.label: ex for ex in find_exercises(cells, where=page)}
        for label, title in titles.items():
            calls = solved[label].checks if label in solved else ()
            entries.append(
                Entry(
                    _title(cells),
                    page,
                    label,
                    title,
                    tuple((c.name, _describe(c.name)) for c in calls),
                )
            )
    return entries


_CODE = re.compile(r"``(.+?)``|`(.+?)`")


def _inline(text: str) -> str:
    """Escape ``text`` for HTML, turning reST ````code```` and Markdown `code` into ``<code>``."""
    out, last = [], 0
    for m in _CODE.finditer(text):
        out.append(html.escape(text[last : m.start()]))
        out.append(f"<code>{html.escape(m[1] or m[2])}</code>")
        last = m.end()
    return "".join(out) + html.escape(text[last:])


def catalogue_html(entries: list[Entry]) -> str:
    """An HTML table of ``entries``: chapter, exercise, self-checks and what they check."""
    rows = []
    for e in entries:
        if e.checks:
            checks = "<br>".join(
                f"<code>{html.escape(n)}</code>: {_inline(d)}" for n, d in e.checks
            )
        else:
            checks = "none: graded by reading (a derivation, an experiment or an explanation)"
        rows.append(
            f"<tr><td>{html.escape(e.chapter)}</td><td><code>{html.escape(e.label)}</code> "
            f"{_inline(e.title)}</td><td>{checks}</td></tr>"
        )
    style = (
        "<style>table.ilc-exercises{table-layout:fixed;width:100%}"
        "table.ilc-exercises code{white-space:normal;overflow-wrap:anywhere}</style>"
    )
    return (
        style + '<table class="table ilc-exercises"><colgroup><col style="width:22%">'
        '<col style="width:30%"><col style="width:48%"></colgroup><thead><tr>'
        "<th>Chapter</th><th>Exercise</th>"
        "<th>Self-checks, and what the student's function must do</th></tr></thead><tbody>"
        + "".join(rows)
        + "</tbody></table>"
    )
