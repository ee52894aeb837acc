"""The report page: inline CSS, navigation, run information, the case tables and the plot
sections (render_report writes it with atomic_file.atomic_write)."""

from html import escape

from . import html_tables

CSS = """
body { font-family: sans-serif; font-size: 14px; margin: 0 2em 3em 2em; color: #222; }
header { border-bottom: 2px solid #444; margin-bottom: 1em; }
nav { position: sticky; top: 0; background: #fff; padding: 0.4em 0; border-bottom: 1px solid #ccc; }
nav a { margin-right: 1em; }
h2 { margin-top: 1.6em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.4em 0 0.8em 0; }
th, td { border: 1px solid #ccc; padding: 2px 6px; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
th.reported { background: #f8f8f8; color: #555; }
table.kv th { width: 12em; }
td.ok { background: #e6f4e6; }
td.miss { background: #fbe3e3; }
td.nc { background: #eeeeee; color: #555; }
td.nr { background: #f0f0f0; }
.notrun { color: #666; font-weight: bold; }
p.judged { margin: 0.2em 0; font-size: 1.1em; }
tr.detail td { background: #fffaf0; }
.pass { color: #1a7f1a; font-weight: bold; }
.fail { color: #c0392b; font-weight: bold; }
.big { font-size: 1.4em; margin-right: 1em; }
.columns { display: flex; gap: 3em; flex-wrap: wrap; }
pre { background: #f6f6f6; padding: 0.5em; overflow-x: auto; max-height: 20em; font-size: 12px; }
p.note { color: #666; font-style: italic; }
img { max-width: 100%; border: 1px solid #eee; }
div.wide { overflow-x: auto; }
details { margin: 0.2em 0 0.6em 0; }
"""


def _plot_section(section):
    parts = [f'<section id="{section.anchor}"><h2>{escape(section.title)}</h2>']
    parts.append(f"<p>{escape(section.shows)}</p>")
    if section.image:
        parts.append(f'<img src="{escape(section.image)}" alt="{escape(section.title)}">')
    for caption, image in section.figures:
        parts.append(f'<figure><img src="{escape(image)}" alt="{escape(caption)}">'
                     f"<figcaption>{escape(caption)}</figcaption></figure>")
    parts.append(section.html)
    if section.table:
        header, rows = section.table
        head = "".join(f"<th>{escape(h)}</th>" for h in header)
        body = "".join(
            "<tr>" + "".join(f"<td>{escape(html_tables.value_text(v))}</td>" for v in row) + "</tr>"
            for row in rows
        )
        parts.append(f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>")
    if section.note:
        parts.append(f'<p class="note">{escape(section.note)}</p>')
    parts.append("</section>")
    return "".join(parts)


def page(results, plot_sections, implementation_names):
    links = ['<a href="#summary">summary</a>', '<a href="#cases">cases</a>']
    links += [f'<a href="#{s.anchor}">{escape(s.title.split(":")[0])}</a>' for s in plot_sections]
    cases = "".join(html_tables.case_section(i, c) for i, c in enumerate(results.cases))
    date = results.machine.get("date_utc") or ""
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>locoid suite report {escape(str(date))}</title><style>{CSS}</style></head><body>"
        f"<header><h1>locoid suite report</h1></header><nav>{''.join(links)}</nav>"
        f'<section id="summary"><h2>Summary</h2>{html_tables.run_info(results)}'
        f"{html_tables.overview(results, implementation_names)}{html_tables.baseline(results)}"
        "</section>"
        f'<section id="cases"><h2>Cases</h2>{cases}</section>'
        f"{''.join(_plot_section(s) for s in plot_sections)}"
        "</body></html>\n"
    )
