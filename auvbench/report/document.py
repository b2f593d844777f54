"""The report: results/report.md (text: findings, claims, tables; committed) and results/report.html (the same
with every figure embedded; self-contained).

The report is a list of blocks rendered to both formats: ("h1"|"h2"|"h3", text), ("p", markdown text),
("list", [markdown text]), ("table", DataFrame), ("toc", [(title, anchor)]), ("figure", (path, caption)) and
("image", (path, caption)). Text may use `code`, **bold** and [links](target); the HTML renders them (no
markdown is left in it). Figures (numbered) are the committed key figures under results/figures/
(auvbench.report.front), shown in both; images are every other figure, in the HTML only, each run of them a
collapsed gallery at a smaller size: the repository page shows report.md without broken links, and
report.html stays a few MB.
"""

from __future__ import annotations

import html as _html
import re
from pathlib import Path
from typing import Any

from auvbench._version import __version__
from auvbench.config.labels import method_label, register_folder
from auvbench.core.io import atomic_write_text
from auvbench.report.captions import case_messages
from auvbench.report.cases import plot_cases
from auvbench.report.claims import HELD, NOT_HELD, TIE, claims
from auvbench.report.findings import findings
from auvbench.report.front import FOLDER, front_blocks, key_figures, screen_png, write_key_figures
from auvbench.report.learned import LEARNED_TITLE, learned_blocks
from auvbench.report.realism import TITLE as REALISM
from auvbench.report.realism import realism_blocks, realistic_cases
from auvbench.report.remus import TITLE as REMUS
from auvbench.report.remus import remus_blocks, remus_cases
from auvbench.report.suite import SUITE_TITLE, draw_missing_suite_figures, suite_blocks
from auvbench.report.tables import merged, metrics_table, stored_metrics, window_note
from auvbench.report.tuning import tuning_blocks
from auvbench.report.verdicts import COLUMNS, IV_FAILED, VERDICT_COLOURS, verdict_grid

EVIDENCE = "The evidence in figures"
GALLERY_PX = 720  # the width of a gallery figure in report.html
HTML_BUDGET_MB = 3.0  # report.html stays below this (figures at screen resolution, galleries smaller)


def slug(title: str) -> str:
    """The anchor of a heading, as GitHub makes it (lowercase, punctuation dropped, spaces to hyphens)."""
    return re.sub(r"[^a-z0-9 _-]", "", title.lower()).replace(" ", "-")


def _provenance(out: Path, case: str):
    """Per method: config hash, model variants (docs/model.md), window and step, peak inputs (a DataFrame)."""
    import pandas as pd

    _, methods, by_key = stored_metrics(out)
    rows = []
    for m in methods:
        r = by_key.get((case, m))
        if r is None:
            continue
        peaks = "-" if r.get("diverged") else f"{r['peak_X']:.1f} / {r['peak_M']:.1f} / {r['peak_N']:.1f}"
        rows.append(
            {
                "method": method_label(m),
                "config hash": r["config_hash"][:12],
                "frame": r["frame"],
                "sgn": r["sgn"],
                "window (s)": f"[{r['window_start']:g}, {r['window_end']:g}]",
                "dt (s)": f"{r['dt']:g}",
                "peak X / M / N (N, N m)": peaks,
                "status": f"failed at {r['t_diverged']:.2f} s" if r.get("diverged") else "finished",
            }
        )
    return pd.DataFrame(rows)


def _claims_table(rows):
    import pandas as pd

    return pd.DataFrame(
        [
            {"verdict": r["verdict"], "claim": r["claim"], "evidence": r["evidence"], "judged by": r["judged"]}
            for r in rows
        ]
    )


def _grid_table(grid):
    import pandas as pd

    labels, cells = grid
    return pd.DataFrame([{"claim: IV has the": lab, **dict(zip(COLUMNS, row, strict=True))} for lab, row in
                         zip(labels, cells, strict=True)])  # fmt: skip


def _referenced(blocks, figures) -> list[tuple[str, Any]]:
    """The blocks with each image that is a key figure's source replaced by a link to that figure (one copy
    of it on the page)."""
    copies = {source: name for name, _, _, source in figures if source}
    link = f"[{EVIDENCE}](#{slug(EVIDENCE)})"
    return [
        ("p", f"The figure: [`{FOLDER}/{copies[v[0]]}`]({FOLDER}/{copies[v[0]]}), in {link}.")
        if kind == "image" and v[0] in copies
        else (kind, v)
        for kind, v in blocks
    ]


def report_blocks(out: Path, figures=None, grid=None) -> list[tuple[str, Any]]:
    """The report as a list of blocks (see the module's docstring): screen one (the verdict grid and the win
    rates), the findings, the key figures, then the evidence. ``figures``: :func:`key_figures`, ``grid``:
    :func:`verdict_grid` (each read when not given)."""
    from auvbench.report.figures import FIGURES

    register_folder(out)
    realistic = {c for c, _ in realistic_cases(out)} | {c for cs in remus_cases(out).values() for c in cs}
    cases = [c for c in stored_metrics(out)[0] if c not in realistic]  # realistic ones: in their own sections
    checked = claims(out)
    counts = {v: sum(r["verdict"] == v for r in checked) for v in (HELD, NOT_HELD, TIE)}
    tuning = tuning_blocks(out)
    realism = realism_blocks(out)
    remus = remus_blocks(out)
    suite = suite_blocks(out)
    learned = learned_blocks(out)
    grid = verdict_grid(out) if grid is None else grid
    figures = key_figures(out, grid) if figures is None else figures
    listed = [(f"{FOLDER}/{name}", caption) for name, _, caption, _ in figures]
    front, rest = listed[:2], listed[2:]
    sections = ["Findings"] + ([EVIDENCE] if rest else []) + ["The paper's claims, checked"]
    sections += ["How the ranking depends on tuning"] if tuning else []
    sections += ([REALISM] if realism else []) + ([REMUS] if remus else []) + ([SUITE_TITLE] if suite else [])
    sections += ([LEARNED_TITLE] if learned else []) + cases
    blocks: list[tuple[str, Any]] = [
        ("h1", "auvbench report: the NDO-ABSC comparison study, reproduced"),
        *front_blocks(grid, front),
        (
            "p",
            f"Generated by auvbench {__version__} from the stored results under `{out}/` (`auvbench report`). "
            "Every number below is read from those files; the paper's values are its Tables 2-3. The key "
            f"figures are in `{FOLDER}/`; every figure is in report.html (each section's in a collapsed gallery) "
            "and under each case's `figures/` folder.",
        ),
        ("toc", [(s, slug(s)) for s in sections]),
        ("h2", "Findings"),
        ("list", findings(out)),
        *([("h2", EVIDENCE), *[("figure", f) for f in rest]] if rest else []),
        ("h2", "The paper's claims, checked"),
        (
            "p",
            "Where the claim that IV has the smallest error was judged (the grid of the first screen as a table; "
            "each column's verdicts are the ones its section gives):",
        ),
        ("table", _grid_table(grid)),
        (
            "p",
            f"{counts[HELD]} held, {counts[NOT_HELD]} did not hold, {counts[TIE]} are ties, of {len(checked)}. "
            "A claim about an order of methods is judged pair by pair: over the paired Monte Carlo draws of "
            "the case where a study was run (one method better when its win rate's 95 % interval lies above "
            "one half), else on the nominal values with a relative tolerance; a reversed pair makes it NOT "
            "HELD, an undecided one a TIE. So one question can get three answers in this report, and the verdict "
            "is the paired draws' where a study exists: the nominal tables answer it for one draw, the tuning "
            "section for other gains. A percentage beside two nominal values is the first's difference from "
            "the second relative to the smaller, signed as the deviations from the paper are: + means the "
            "first's error is the larger.",
        ),
        ("table", _claims_table(checked)),
    ]
    blocks += _referenced(tuning + realism + remus + suite + learned, figures)
    table = metrics_table(out, paper=True)
    for case in cases:
        blocks.append(("h2", case))
        blocks.append(("h3", "Metrics beside the paper (ours (paper, deviation))"))
        blocks.append(("table", merged(table[table["case"] == case])))
        blocks.append(("p", window_note(out, {case})))
        blocks.append(("h3", "Configuration and variants"))
        blocks.append(("table", _provenance(out, case)))
        blocks.append(("h3", "Figures"))
        blocks.append(("p", f"Embedded in report.html; as PNG files in `{case}/figures/`."))
        messages = case_messages(out, case)
        for name, (what, f1, f2) in FIGURES.items():
            path = Path(case) / "figures" / f"{name}.png"
            paper_fig = f1 if case == "case1" else f2 if case == "case2" else "-"
            caption = f"{what[0].upper()}{what[1:]}: {messages[name]}"
            caption += f" (paper's Fig. {paper_fig})" if paper_fig != "-" else ""
            blocks.append(("image", (path.as_posix(), caption)))
    return blocks


EMPTY = ("-", "—", "·", "", "nan", "NaN", "None")


def clean_table(df):
    """A table as the report shows it: an undefined cell (NaN, None) as "—", and a column with nothing in
    any row (every cell "-", "—", "·" or undefined) left out, but never the first (the rows' names)."""
    import pandas as pd

    cells = df.astype(object).where(pd.notna(df), "—")
    empty = [c for c in cells.columns[1:] if all(str(v).strip() in EMPTY for v in cells[c])]
    return cells.drop(columns=empty)


def to_markdown(blocks) -> str:
    out, number = [], 0
    for kind, value in blocks:
        if kind in ("h1", "h2", "h3"):
            out.append("#" * int(kind[1]) + " " + value)
        elif kind == "p":
            out.append(value)
        elif kind == "list":
            out.append("\n".join(f"- {item}" for item in value))
        elif kind == "toc":
            out.append("Contents: " + " · ".join(f"[{title}](#{anchor})" for title, anchor in value))
        elif kind == "table":
            cells = clean_table(value).map(lambda v: v.replace("|", "\\|") if isinstance(v, str) else v)
            out.append(cells.to_markdown(index=False))  # a | inside a cell would end it
        elif kind == "figure":
            number += 1
            path, caption = value
            out.append(f"![Figure {number}]({path})\n\n**Figure {number}.** {caption}")
        # images are in the HTML only (the PNG files they come from are not committed)
    return "\n\n".join(out) + "\n"


def inline_html(text: str) -> str:
    """Markdown inline text as HTML: escaped, with `code`, **bold** and [links](target)."""
    s = _html.escape(text, quote=False)
    s = re.sub(r"`([^`]+)`", r"<code>\1</code>", s)
    s = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", s)
    return re.sub(r"\[([^\]]+)\]\(([^)\s]+)\)", r'<a href="\2">\1</a>', s)


_STYLE = (
    "body{font-family:system-ui,sans-serif;max-width:72rem;margin:2rem auto;padding:0 1rem;line-height:1.45}"
    "table.t{border-collapse:collapse;font-size:.85rem;margin:.5rem 0}table.t td,table.t th{border:1px solid #ccc;"
    "padding:.2rem .5rem;vertical-align:top}img{width:100%;height:auto}figure{margin:1.5rem 0}"
    "figcaption{font-style:italic;font-size:.9rem}code{background:#f3f3f3;padding:0 .2rem}"
    "nav a{margin-right:1rem}details{margin:1rem 0}summary{cursor:pointer;font-weight:bold}"
    "details img{max-width:45rem}"
)
_VERDICT_CLASS = {HELD: "held", NOT_HELD: "not-held", TIE: "tie", IV_FAILED: "failed"}
_STYLE += "".join(  # a verdict's cell in the colours of the grid figure
    f"td.{cls}{{background:{VERDICT_COLOURS[v][0]};color:{VERDICT_COLOURS[v][1]};font-weight:bold}}"
    for v, cls in _VERDICT_CLASS.items()
)


def _table_html(df) -> str:
    text = clean_table(df).to_html(index=False, border=0, classes="t", escape=True)
    for verdict, cls in _VERDICT_CLASS.items():
        text = text.replace(f"<td>{verdict}</td>", f'<td class="{cls}">{verdict}</td>')
    return text


def _figure_html(data: bytes, caption: str, number: str) -> str:
    import base64

    src = base64.b64encode(data).decode()
    return (
        f'<figure><img alt="{_html.escape(caption)}" src="data:image/png;base64,{src}">'
        f"<figcaption>{number} {inline_html(caption)}</figcaption></figure>"
    )


def to_html(blocks, root: Path) -> str:
    """The blocks as one self-contained page: key figures embedded as they are, each run of other images a
    collapsed gallery of smaller ones; figures and images numbered in one sequence."""
    from auvbench.core.errors import ResultsError
    from auvbench.core.io import read_bytes

    body, gallery, number, ids = [], [], 0, {}

    def close_gallery() -> None:
        if gallery:
            body.append(f"<details><summary>{len(gallery)} figures</summary>{''.join(gallery)}</details>")
            gallery.clear()

    for kind, value in blocks:
        if kind != "image":
            close_gallery()
        if kind in ("h1", "h2", "h3"):
            ids[slug(value)] = ids.get(slug(value), 0) + 1  # a repeated heading: -2, -3, ... (ids stay unique)
            anchor = slug(value) + (f"-{ids[slug(value)]}" if ids[slug(value)] > 1 else "")
            body.append(f'<{kind} id="{anchor}">{_html.escape(value)}</{kind}>')
        elif kind == "p":
            body.append(f"<p>{inline_html(value)}</p>")
        elif kind == "list":
            body.append("<ul>" + "".join(f"<li>{inline_html(i)}</li>" for i in value) + "</ul>")
        elif kind == "toc":
            body.append("<nav>" + "".join(f'<a href="#{a}">{_html.escape(t)}</a>' for t, a in value) + "</nav>")
        elif kind == "table":
            body.append(_table_html(value))
        elif kind in ("figure", "image"):
            number += 1
            path, caption = value
            data = read_bytes(root / path, "RESULT_MB", ResultsError)
            if kind == "figure":
                body.append(_figure_html(data, caption, f"<strong>Figure {number}.</strong>"))
            else:
                gallery.append(_figure_html(screen_png(data, GALLERY_PX), caption, f"Figure {number}."))
    close_gallery()
    return (
        f"<!doctype html><html><head><meta charset='utf-8'><title>auvbench report</title><style>{_STYLE}"
        f"</style></head><body>{''.join(body)}</body></html>\n"
    )


def size_note(path: Path) -> str:
    """'2.6 MB', and for report.html a warning when it has outgrown its budget."""
    mb = Path(path).stat().st_size / 1e6
    over = Path(path).suffix == ".html" and mb > HTML_BUDGET_MB
    return f"{mb:.1f} MB" + (f"; over its {HTML_BUDGET_MB:g} MB budget: fewer or smaller figures" if over else "")


def write_report(out: Path) -> list[Path]:
    """results/report.md (text and the key figures), results/report.html (every figure embedded) and the key
    figures under results/figures/, drawing missing PNGs first."""
    from auvbench.report.figures import FIGURES

    register_folder(out)  # the labels of the methods its runs and method files name
    grid = verdict_grid(out)  # every stored record read and checked before anything is drawn or written
    figures = key_figures(out, grid)
    blocks = report_blocks(out, figures, grid)
    cases, _, _ = stored_metrics(out)
    missing = [c for c in cases if not all((Path(out) / c / "figures" / f"{n}.png").is_file() for n in FIGURES)]
    if missing:
        plot_cases(out, missing)
    draw_missing_suite_figures(out)
    write_key_figures(out, figures)
    md, html_path = Path(out) / "report.md", Path(out) / "report.html"
    atomic_write_text(md, to_markdown(blocks))
    atomic_write_text(html_path, to_html(blocks, Path(out)))
    return [md, html_path]
