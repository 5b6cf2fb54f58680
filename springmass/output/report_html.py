"""``report.html``: one self-contained page of a batch output folder, as bytes.

Plain HTML with its style inline: no script, no font, nothing fetched from a network, so
the page reads the same offline, from a copy of the folder, years later. Every text from
the files (titles, names, warnings, values) is escaped (``html.escape``); every link and
image is a path relative to the page, one safe component per folder, each escaped. The
page depends only on what it is given: the same folder gives the same bytes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from html import escape
from urllib.parse import quote

from ..scenario.values import unit_name

STYLE = """
body { font-family: system-ui, sans-serif; margin: 0 auto; max-width: 1100px;
       padding: 0 1.5em 3em; color: #1a1a1a; line-height: 1.45; }
h1 { border-bottom: 2px solid #1f77b4; padding-bottom: .3em; }
h2 { margin-top: 2.5em; border-bottom: 1px solid #ccc; padding-bottom: .2em; }
h3 { margin: 1.4em 0 .4em; font-size: 1.05em; }
table { border-collapse: collapse; margin: .4em 0 1em; font-size: .92em; }
th, td { border: 1px solid #d0d0d0; padding: .25em .6em; text-align: right; }
th { background: #f2f4f7; } td.text, th.text { text-align: left; }
figure { margin: 1em 0; } figure img { max-width: 100%; height: auto;
         border: 1px solid #e2e2e2; } figcaption { font-size: .85em; color: #555; }
.warn { background: #fff6e0; border-left: 4px solid #e6a700; padding: .3em .8em; }
.error { background: #fdecea; border-left: 4px solid #d62728; padding: .3em .8em; }
.meta { color: #555; font-size: .9em; } code { font-size: .92em; }
td.nowrap { white-space: nowrap; } a { color: #1f5fa0; }
"""


@dataclass
class Entry:
    """One scenario of the folder.

    Attributes
    ----------
    name, source : str
    summary : dict or None
        Its ``summary.json`` (``None`` when missing or unreadable).
    figures, tables : list of str
        Relative paths (``name/file``) of its images (PNG, GIF) and data files (CSV, JSON).
    error : str or None
        Why the scenario failed in the batch.
    problems : list of str
        What the report could not read.
    """

    name: str
    source: str
    summary: dict | None
    figures: list[str] = field(default_factory=list)
    tables: list[str] = field(default_factory=list)
    error: str | None = None
    problems: list[str] = field(default_factory=list)


def _href(path: str) -> str:
    return escape(quote(path, safe="/"), quote=True)


def _number(value) -> str:
    if value is None:
        return "&ndash;"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return escape(str(value))
    if isinstance(value, float) and not math.isfinite(value):
        return escape(str(value))
    return escape(f"{value:.6g}")


def _value(value) -> str:
    """A value of a ``system:`` section: a number, a vector, a matrix or a mapping."""
    if isinstance(value, list) and value and all(isinstance(r, list) for r in value):
        rows = "".join(
            "<tr>" + "".join(f"<td>{_number(v)}</td>" for v in row) + "</tr>" for row in value
        )
        return f"<table>{rows}</table>"
    if isinstance(value, list):
        return "[" + ", ".join(_number(v) for v in value) + "]"
    if isinstance(value, dict):
        return "; ".join(f"{escape(str(k))}: {_value(v)}" for k, v in value.items())
    return _number(value)


def _table(header: list[str], rows: list[list], text_columns: int = 0) -> str:
    head = "".join(
        f'<th class="text">{escape(h)}</th>' if i < text_columns else f"<th>{escape(h)}</th>"
        for i, h in enumerate(header)
    )
    body = "".join(
        "<tr>"
        + "".join(
            f'<td class="text">{escape(str(v))}</td>'
            if i < text_columns
            else f"<td>{_number(v)}</td>"
            for i, v in enumerate(row)
        )
        + "</tr>"
        for row in rows
    )
    return f"<table><tr>{head}</tr>{body}</table>"


def _system(summary: dict) -> str:
    system = summary.get("system")
    if not isinstance(system, dict):
        return f"<p>{_number(summary.get('n_dof', '?'))} degrees of freedom</p>"
    if isinstance(system.get("chain"), dict):
        system, kind = system["chain"], "chain (wall - k1/c1 - m1 - k2/c2 - m2 ...)"
    elif isinstance(system.get("mass"), list):
        kind = "matrices"
    else:
        kind = "one degree of freedom"
    rows = "".join(
        f'<tr><th class="text">{escape(str(key))}</th><td class="text">{_value(value)}</td>'
        f'<td class="text">{escape(unit_name(str(key)) or "")}</td></tr>'
        for key, value in system.items()
    )
    return (
        f"<p>{escape(kind)}, {_number(summary.get('n_dof', '?'))} degrees of freedom</p>"
        f"<table>{rows}</table>"
    )


def _modes(summary: dict) -> str:
    omega = summary.get("natural_frequencies") or []
    zeta = summary.get("damping_ratios") or []
    damped = summary.get("damped_frequencies") or []
    regimes = summary.get("regimes") or []
    rows = []
    for k, w in enumerate(omega):
        hz = w / (2 * math.pi) if isinstance(w, (int, float)) else ""
        rows.append(
            [
                k + 1,
                w,
                hz,
                zeta[k] if k < len(zeta) else "",
                damped[k] if k < len(damped) else "",
                regimes[k] if k < len(regimes) else "",
            ]
        )
    header = ["mode", "ω_n [rad/s]", "f_n [Hz]", "ζ [-]", "ω_d [rad/s]", "regime"]
    return _table(header, rows) if rows else "<p>no modes</p>"


def _resonances(summary: dict) -> str:
    parts = []
    res = [r for r in summary.get("resonances") or [] if isinstance(r, dict)]
    if res:
        keys = ["dof", "omega", "ratio", "amplitude", "bandwidth", "q"]
        header = ["DOF", "ω [rad/s]", "ω/ω_ref [-]", "amplitude [m]", "bandwidth [rad/s]", "Q [-]"]
        parts.append(_table(header, [[r.get(k, "") for k in keys] for r in res]))
    anti = [a for a in summary.get("antiresonances") or [] if isinstance(a, dict)]
    if anti:
        keys = ["dof", "omega", "ratio", "amplitude"]
        parts.append("<h3>Anti-resonances</h3>")
        header = ["DOF", "ω [rad/s]", "ω/ω_ref [-]", "amplitude [m]"]
        parts.append(_table(header, [[a.get(k, "") for k in keys] for a in anti]))
    return "".join(parts)


def _analyses(summary: dict) -> list[str]:
    kinds = [("integrator", "simulation"), ("sweep", "sweep"), ("spectrum", "spectrum")]
    return [label for key, label in kinds if key in summary] + (
        ["study"] if "study" in summary else []
    )


def _warnings(summary: dict) -> list[str]:
    found = [str(w) for w in summary.get("warnings") or []]
    study = summary.get("study")
    members = study.get("members") if isinstance(study, dict) else None
    for member in members if isinstance(members, list) else []:
        if isinstance(member, dict):
            values = member.get("values")
            label = (
                ", ".join(f"{k}={v}" for k, v in values.items()) if isinstance(values, dict) else ""
            )
            found += [f"study member {label}: {w}" for w in member.get("warnings") or []]
    return found


def _run(summary: dict) -> str:
    if "integrator" not in summary:
        return ""
    items = [
        ("integrator", summary.get("integrator"), ""),
        ("step", summary.get("step"), "s"),
        ("duration", summary.get("duration"), "s"),
        ("initial states", summary.get("initial_states"), ""),
        (
            "max error (vs " + str(summary.get("reference", "?")) + ")",
            summary.get("max_error"),
            "m",
        ),
    ]
    text = "; ".join(f"{escape(k)} <b>{_number(v)}</b> {escape(u)}".rstrip() for k, v, u in items)
    return f"<p>{text}</p>"


def _scenario(entry: Entry) -> str:
    s = entry.summary or {}
    title = str(s.get("title") or entry.name)
    parts = [
        f'<h2 id="{_href("s-" + entry.name)}">{escape(title)}</h2>',
        f'<p class="meta"><code>{escape(entry.name)}</code> from <code>'
        f"{escape(entry.source)}</code></p>",
    ]
    if entry.error:
        parts.append(f'<p class="error">failed in the batch: {escape(entry.error)}</p>')
    parts += [f'<p class="error">{escape(p)}</p>' for p in entry.problems]
    if entry.summary is not None:
        parts += ["<h3>System</h3>", _system(s), "<h3>Modes</h3>", _modes(s), _run(s)]
        resonances = _resonances(s)
        if resonances:
            parts += ["<h3>Resonances</h3>", resonances]
        warnings = _warnings(s)
        if warnings:
            parts.append("<h3>Warnings</h3>")
            parts += [f'<p class="warn">{escape(w)}</p>' for w in warnings]
    if entry.figures:
        parts.append("<h3>Figures</h3>")
        for path in entry.figures:
            name = path.rsplit("/", 1)[-1]
            parts.append(
                f'<figure><img src="{_href(path)}" alt="{escape(name, quote=True)} of '
                f'{escape(entry.name, quote=True)}"><figcaption>{escape(name)}</figcaption>'
                "</figure>"
            )
    if entry.tables:
        links = ", ".join(
            f'<a href="{_href(p)}">{escape(p.rsplit("/", 1)[-1])}</a>' for p in entry.tables
        )
        parts.append(f"<h3>Data files</h3><p>{links}</p>")
    return "<section>" + "\n".join(parts) + "</section>\n"


def report_html(entries: list[Entry], version: str) -> bytes:
    """The page of ``entries`` (in their order) of a folder written by springmass
    ``version``; nothing of the folder's own name or place, so that a copy of the folder
    gives the same page."""
    rows = []
    for e in entries:
        s = e.summary or {}
        count = len(_warnings(s))
        status = "failed" if e.error or e.problems else (f"{count} warnings" if count else "ok")
        link = f'<a href="#{_href("s-" + e.name)}">{escape(e.name)}</a>'
        rows.append(
            f'<tr><td class="text">{link}</td><td class="text">{escape(str(s.get("title") or ""))}'
            f"</td><td>{_number(s.get('n_dof', ''))}</td>"
            f'<td class="text">{escape(", ".join(_analyses(s)))}</td>'
            f'<td class="text nowrap">{escape(status)}</td></tr>'
        )
    index = (
        '<table><tr><th class="text">scenario</th><th class="text">title</th><th>DOF</th>'
        '<th class="text">analyses</th><th class="text">status</th></tr>'
        + "".join(rows)
        + "</table>"
    )
    page = (
        "<!DOCTYPE html>\n"
        '<html lang="en"><head><meta charset="utf-8">'
        '<meta name="viewport" content="width=device-width, initial-scale=1">'
        f"<title>springmass report</title><style>{STYLE}</style></head>\n"
        "<body><h1>springmass report</h1>"
        f'<p class="meta">{len(entries)} scenarios, written by springmass '
        f"{escape(version)}; every figure and table is a file beside this page.</p>"
        f"<nav><h2>Scenarios</h2>{index}</nav>\n"
        + "".join(_scenario(e) for e in entries)
        + "</body></html>\n"
    )
    return page.encode("utf-8")
