"""``springmass report`` and ``batch --report``: the page of a batch folder, in a browser."""

from __future__ import annotations

import html
import json
import os
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import pytest
from cli_runner import invoke

from springmass.app.report import write_report

ONE = """\
title: "Under-damped <b>&</b> 'quoted' \\"title\\""
system: {mass: 1.0, stiffness: 4.0, damping: 0.4}
initial: {displacement: 0.1, velocity: 0.0}
simulation: {duration: 5.02, step: 0.05, integrator: rk4}
"""

TWO = """\
title: "Two masses on a chain"
system:
  chain: {masses: [1.0, 2.0], springs: [10.0, 5.0], dampers: [0.1, 0.1]}
forcing: {amplitude: [1.0, 0.0]}
sweep: {ratio: {start: 0.2, stop: 3.0, points: 200}}
"""

BROKEN = "system: {mass: -1.0, stiffness: 1.0}\nsimulation: {duration: 1.0, step: 0.1}\n"


class _Page(HTMLParser):
    """The images, links and scripts of a page."""

    def __init__(self):
        super().__init__()
        self.images, self.links, self.scripts = [], [], 0

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "img":
            self.images.append(attrs["src"])
        elif tag == "a":
            self.links.append(attrs["href"])
        elif tag == "script":
            self.scripts += 1


@pytest.fixture(scope="module")
def batch_out(tmp_path_factory):
    root = tmp_path_factory.mktemp("report")
    configs = root / "configs"
    configs.mkdir()
    for name, text in (("one", ONE), ("two", TWO), ("broken", BROKEN)):
        (configs / f"{name}.yaml").write_text(text)
    out = root / "out"
    result = invoke("batch", configs, "--out", out, "--jobs", "1", "--report")
    assert result.exit_code == 1, result.output  # the broken scenario fails
    assert f"wrote {out / 'report.html'}" in result.output
    return out


def _page(out: Path) -> tuple[str, _Page]:
    text = (out / "report.html").read_text(encoding="utf-8")
    page = _Page()
    page.feed(text)
    return text, page


def test_the_page_shows_every_scenario_its_tables_and_files(batch_out):
    text, page = _page(batch_out)
    index = json.loads((batch_out / "index.json").read_text())
    pngs = [f["path"] for s in index["scenarios"] for f in s["files"] if f["path"].endswith(".png")]
    csvs = [f["path"] for s in index["scenarios"] for f in s["files"] if f["path"].endswith(".csv")]
    assert sorted(page.images) == sorted(pngs) and pngs
    assert set(csvs) <= set(page.links)
    assert {"#s-one", "#s-two", "#s-broken"} <= set(page.links)
    for name in ("one", "two", "broken"):
        assert f'id="s-{name}"' in text
    # the system as written, the modes, the resonances, the warnings and the failure
    assert "chain (wall - k1/c1 - m1 - k2/c2 - m2 ...)" in text and "[1, 2]" in text
    summary = json.loads((batch_out / "two" / "summary.json").read_text())
    warned = json.loads((batch_out / "one" / "summary.json").read_text())["warnings"]
    assert summary["system"] == {
        "chain": {"masses": [1.0, 2.0], "springs": [10.0, 5.0], "dampers": [0.1, 0.1]}
    }
    for omega in summary["natural_frequencies"]:
        assert f"<td>{omega:.6g}</td>" in text
    for resonance in summary["resonances"]:
        assert f"<td>{resonance['omega']:.6g}</td>" in text
    assert warned and all(f'<p class="warn">{html.escape(w)}</p>' in text for w in warned)
    assert 'class="error">failed in the batch: ' in text and "[system -&gt; mass]" in text


def test_every_text_is_escaped_and_nothing_is_fetched(batch_out):
    text, page = _page(batch_out)
    title = "Under-damped &lt;b&gt;&amp;&lt;/b&gt; &#x27;quoted&#x27; &quot;title&quot;"
    assert f">{title}</h2>" in text and "<b>&</b>" not in text
    assert page.scripts == 0 and "http://" not in text and "https://" not in text
    assert all(not src.startswith(("/", "file:")) and ".." not in src for src in page.images)


def test_the_page_is_the_same_bytes_every_time(batch_out, tmp_path):
    first = (batch_out / "report.html").read_bytes()
    copy = tmp_path / "copy"
    shutil.copytree(batch_out, copy)
    write_report(copy)
    assert (copy / "report.html").read_bytes() == first
    assert invoke("report", batch_out).exit_code == 0
    assert (batch_out / "report.html").read_bytes() == first


def test_a_listed_file_outside_its_folder_is_not_linked(batch_out, tmp_path):
    copy = tmp_path / "copy"
    shutil.copytree(batch_out, copy)
    index = json.loads((copy / "index.json").read_text())
    index["scenarios"][0]["files"] += [{"path": "../secret.png"}, {"path": "one/../x.csv"}]
    (copy / "index.json").write_text(json.dumps(index))
    (tmp_path / "secret.png").write_bytes(b"")
    write_report(copy)
    _, page = _page(copy)
    assert not any(".." in p for p in page.images + page.links)


def test_a_folder_without_an_index_is_refused_in_one_line(tmp_path):
    result = invoke("report", tmp_path)
    assert result.exit_code == 2
    assert result.output.strip().splitlines() == [
        f"error: {tmp_path / 'index.json'}: not found; a report is of a batch output folder: "
        f"run `springmass batch CONFIGS --out {tmp_path}` first"
    ]
    (tmp_path / "index.json").write_text("{not json")
    result = invoke("report", tmp_path)
    assert result.output.strip() == f"error: {tmp_path / 'index.json'}: is not a JSON document"
    assert not (tmp_path / "report.html").exists()


def test_check_and_report_together_are_refused(tmp_path):
    result = invoke("batch", tmp_path, "--out", tmp_path / "out", "--check", "--report")
    assert result.exit_code == 2
    assert "error: --report: --check changes nothing in DIR" in result.output


# --------------------------------------------------------------------------- in a browser

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")

#: Put into a test copy of the page, first thing in <head>: every error event (a script
#: error, or a resource that fails to load, caught on its way down) and, once the page has
#: loaded, each image's state, written into the DOM that --dump-dom prints.
PROBE = """<script>
window.__errors = [];
window.addEventListener("error", function (e) {
  var t = e.target || {};
  window.__errors.push(String(e.message || t.src || t.href || "error"));
}, true);
window.addEventListener("load", function () {
  var images = Array.prototype.slice.call(document.images);
  var failed = images.filter(function (i) { return !(i.complete && i.naturalWidth > 0); });
  var pre = document.createElement("pre");
  pre.id = "probe";
  pre.textContent = JSON.stringify({images: images.length, errors: window.__errors,
    failed: failed.map(function (i) { return i.getAttribute("src"); })});
  document.body.appendChild(pre);
});
</script>"""


@pytest.mark.skipif(
    CHROMIUM is None,
    reason="no chromium on PATH (Debian: apt-get install chromium; .ci/run installs it)",
)
def test_in_headless_chromium_every_image_loads_and_nothing_errs(batch_out, tmp_path):
    text = (batch_out / "report.html").read_text(encoding="utf-8")
    probe = batch_out / "report.probe.html"  # beside the page: the same relative paths
    # and, so that the test shows it can fail, one image that cannot load and one
    # console error: exactly these two must be all that is reported
    canary = '<img src="no-such-figure.png"><script>console.error("canary");</script>'
    text = text.replace("<head>", "<head>" + PROBE, 1).replace("</body>", canary + "</body>")
    probe.write_text(text, encoding="utf-8")
    shot = tmp_path / "report.png"
    try:
        done = subprocess.run(
            [
                CHROMIUM,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                f"--user-data-dir={tmp_path / 'profile'}",
                "--enable-logging=stderr",
                "--v=0",
                "--virtual-time-budget=10000",
                "--window-size=1280,2400",
                f"--screenshot={shot}",
                "--dump-dom",
                probe.resolve().as_uri(),
            ],
            capture_output=True,
            text=True,
            timeout=120,
            env={**os.environ, "HOME": str(tmp_path)},
        )
    finally:
        probe.unlink()
    start = done.stdout.find('<pre id="probe">')
    assert start >= 0, done.stderr[-2000:]
    status = json.loads(
        done.stdout[start + len('<pre id="probe">') : done.stdout.index("</pre>", start)]
        .replace("&quot;", '"')
        .replace("&amp;", "&")
    )
    _, page = _page(batch_out)
    assert status["images"] == len(page.images) + 1
    assert status["failed"] == ["no-such-figure.png"]
    assert [e.rsplit("/", 1)[-1] for e in status["errors"]] == ["no-such-figure.png"]
    console = [line for line in done.stderr.splitlines() if ":CONSOLE" in line]
    assert len(console) == 1 and '"canary"' in console[0], console
    from PIL import Image

    with Image.open(shot) as im:
        assert im.size == (1280, 2400)
        lo, hi = im.convert("L").getextrema()
        assert lo < 100 and hi > 200  # text and images on a light page, not a blank


def test_each_figure_is_shown_once_its_svg_where_there_is_no_png():
    from springmass.app.report import shown_figures

    listed = ["a/x.png", "a/x.svg", "a/x.pdf", "a/y.svg", "a/y.pdf", "a/t.csv"]
    assert shown_figures(listed) == ["a/x.png", "a/y.svg"]
