"""Controls that ``ilcourse.display.live`` marks are frozen and labelled in the static book.

The MDP chapter's temperature control is made with ``live()`` (it carries the
``ilcourse-live`` class, ``ilcourse.display.LIVE_CLASS``): in the static page it must be
inert, say that it is live in JupyterLab only, and hide the figure it drew at build time
(the small multiples above it show the settings instead).  And no chapter shows a control
that ``live()`` did not mark: an unmarked slider would move in the static page while its
figure stays put.
"""

import json
import re

import pytest
from test_pages import HTML, open_page
from test_reading import NOTEBOOK_PAGES

from ilcourse.display import LIVE_CLASS

pytestmark = pytest.mark.browser


def test_live_control_is_inert_labelled_and_its_output_hidden(browser):
    page, errors, _ = open_page(browser, "book/mdps.html")
    page.wait_for_selector(f".{LIVE_CLASS} .widget-slider", timeout=10000)
    page.wait_for_function(
        f"() => document.querySelector('.{LIVE_CLASS}').inert === true", timeout=5000
    )
    live = page.locator(f".{LIVE_CLASS}").first
    label = live.evaluate("e => getComputedStyle(e, '::before').content")
    assert "Live in JupyterLab only" in label
    outputs = live.locator(".widget-output")
    assert outputs.count() >= 1 and not outputs.first.is_visible(), (
        "the figure the control drew at build time is still shown"
    )
    assert live.locator(".widget-slider").first.is_visible(), "the control itself stays visible"
    assert errors == []
    page.close()


STATE = re.compile(
    r'<script type="application/vnd.jupyter.widget-state\+json">(.*?)</script>', re.S
)
VIEW = re.compile(r'<script type="application/vnd.jupyter.widget-view\+json">(.*?)</script>', re.S)


def widget_views(html: str) -> list[tuple[str, list[str]]]:
    """``(model name, DOM classes)`` of every widget view a built page displays."""
    views = [json.loads(v)["model_id"] for v in VIEW.findall(html)]
    if not views:
        return []
    state = json.loads(STATE.search(html).group(1))["state"]
    return [
        (state[m]["model_name"], list(state[m]["state"].get("_dom_classes", []))) for m in views
    ]


def test_every_control_in_the_book_is_marked_live():
    views = {rel: widget_views((HTML / rel).read_text(encoding="utf-8")) for rel in NOTEBOOK_PAGES}
    assert sum(len(v) for v in views.values()) >= 10, "fewer widget views than the chapters show"
    unmarked = {
        rel: [name for name, classes in v if LIVE_CLASS not in classes] for rel, v in views.items()
    }
    assert {rel: names for rel, names in unmarked.items() if names} == {}, (
        "controls not made with ilcourse.display.live()"
    )


def test_widget_views_reads_a_page_without_and_with_an_unmarked_view():
    assert widget_views("<p>no widgets</p>") == []
    state = {"state": {"m1": {"model_name": "VBoxModel", "state": {"_dom_classes": []}}}}
    html = (
        f'<script type="application/vnd.jupyter.widget-state+json">{json.dumps(state)}</script>'
        '<script type="application/vnd.jupyter.widget-view+json">{"model_id": "m1"}</script>'
    )
    assert widget_views(html) == [("VBoxModel", [])]
