"""Every numbered chapter ends the same way: key takeaways, then exercises.

The landing page promises it ("Exercises close each chapter"); this test holds every
chapter of the numbered parts of ``_toc.yml`` to it, notebooks and MyST pages alike.
"""

import json
import re
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
TOC = yaml.safe_load((ROOT / "_toc.yml").read_text())

#: The chapters of the numbered parts (the appendix is not numbered and has no exercises).
CHAPTERS = [
    chapter["file"] for part in TOC["parts"] if part.get("numbered") for chapter in part["chapters"]
]

HEADING = re.compile(r"^(#{1,6})[ \t]+(.+?)[ \t]*$", re.M)
EXERCISE = re.compile(r"^[ \t]*(?:`{3,}|:{3,})\{exercise(?:-start)?\}", re.M)


def markdown_of(entry: str) -> str:
    """The page's markdown: a MyST file's text, or a notebook's markdown cells joined."""
    md = ROOT / f"{entry}.md"
    if md.exists():
        return md.read_text(encoding="utf-8")
    nb = json.loads((ROOT / f"{entry}.ipynb").read_text(encoding="utf-8"))
    return "\n\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")


FENCE = re.compile(r"^[ \t]*(`{3,}|~{3,})(.*)$")


def sections(text: str) -> list[str]:
    """The titles of the level-2 headings, in order, outside code blocks.

    The body of a directive fence (```` ```{exercise} ````) is markdown and is read; the
    body of a code fence (```` ```python ````) is skipped.
    """
    titles, closing = [], None
    for line in text.splitlines():
        fence = FENCE.match(line)
        if closing is not None:
            if fence and fence.group(1).startswith(closing) and not fence.group(2).strip():
                closing = None
            continue
        if fence and not fence.group(2).strip().startswith("{") and fence.group(2).strip():
            closing = fence.group(1)
            continue
        heading = HEADING.match(line)
        if heading and len(heading.group(1)) == 2:
            titles.append(heading.group(2))
    return titles


def test_the_numbered_parts_have_chapters():
    assert len(CHAPTERS) >= 18, CHAPTERS


@pytest.mark.parametrize("entry", CHAPTERS)
def test_chapter_ends_with_key_takeaways_then_exercises(entry):
    text = markdown_of(entry)
    titles = sections(text)
    assert titles[-2:] == ["Key takeaways", "Exercises"], (
        f"{entry}: the last sections are {titles[-2:]}, not Key takeaways then Exercises"
    )
    exercises = text[text.rindex("## Exercises") :]
    assert EXERCISE.search(exercises), f"{entry}: the Exercises section has no exercise"


def test_sections_reads_level_two_headings_outside_code_fences():
    text = (
        "# T\n## A\n```python\n## not a heading\n```\n### sub\n"
        "````{exercise-start}\n:label: x\n````\n## B\n"
    )
    assert sections(text) == ["A", "B"]
