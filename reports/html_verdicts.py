"""The verdicts of the report: per case and implementation one of passed, missed, errored or not
run (never a pass without a run), and the headline that names every judged implementation with
its four counts (docs/results_schema.md, summary.implementations)."""

from html import escape

VERDICT_TEXT = {
    "passed": '<span class="pass">PASS</span>',
    "missed": '<span class="fail">FAIL</span> <small>missed</small>',
    "errored": '<span class="fail">ERROR</span>',
    "not_run": '<span class="notrun">NOT RUN</span>',
}


def case_verdict(case):
    """The judged implementations' verdict on the case: PASS, FAIL, ERROR or NOT RUN (no judged
    implementation ran it: it passed for nobody)."""
    if case.verdict == "not_run":
        return f'{VERDICT_TEXT["not_run"]} <small>by a judged implementation</small>'
    return VERDICT_TEXT[case.verdict].replace(" <small>missed</small>", "")


def impl_verdict(impl):
    """PASS, FAIL (a missed threshold) or ERROR (a run or the case gave no model: impl.end),
    marked as a comparison when the implementation was not judged (--judge)."""
    text = VERDICT_TEXT[impl.verdict]
    if impl.verdict == "errored":
        text += f" <small>{escape(impl.end)}</small>"
    return text if impl.judged else f"{text} <small>(comparison)</small>"


def not_run_verdict(not_run):
    """NOT RUN with its reason (short on the cell, whole in the tooltip)."""
    short = not_run.reason.split(" (")[0]
    text = (f'<span class="notrun" title="{escape(not_run.reason)}">NOT RUN</span> '
            f"<small>{escape(short)}</small>")
    return text if not_run.judged else f"{text} <small>(comparison)</small>"


def _counts_row(counts):
    role = "judged" if counts.judged else "comparison"
    cells = "".join(
        f'<td class="{css if value else ""}">{value}</td>'
        for value, css in ((counts.passed, "ok"), (counts.missed, "miss"),
                           (counts.errored, "miss"), (counts.not_run, "nr")))
    return (f"<tr><th>{escape(counts.name)}</th><td>{role}</td>{cells}"
            f"<td>{counts.passed + counts.missed + counts.errored}</td></tr>")


def headline(summary):
    """The case counts, then a line per judged implementation with its counts, whole; the
    comparisons' counts in a table below. A file older than version 4 has no per-implementation
    counts: the case counts alone."""
    failed_class = "fail" if summary.failed else "pass"
    judged = [c for c in summary.implementations if c.judged]
    # With per-implementation counts, say what a case's count means: a case passes only when every
    # judged implementation that ran it passed.
    by = ((" <small>by every judged implementation that ran them</small>",
           " <small>by at least one judged implementation</small>",
           " <small>by any judged implementation</small>") if judged else ("", "", ""))
    parts = ['<div class="summary">'
             f'<span class="big">{summary.cases} cases</span> '
             f'<span class="big pass">{summary.passed} passed{by[0]}</span> '
             f'<span class="big {failed_class}">{summary.failed} failed{by[1]}</span>']
    if summary.not_run:
        parts.append(f'<span class="big notrun">{summary.not_run} not run{by[2]}</span>')
    parts.append("</div>")
    for c in judged:
        state = "fail" if c.missed or c.errored or c.passed + c.missed + c.errored == 0 else "pass"
        nothing = (' <span class="fail">ran no case: nothing was judged</span>'
                   if c.passed + c.missed + c.errored == 0 else "")
        parts.append(
            f'<p class="judged"><b>{escape(c.name)}</b> (judged): '
            f'<span class="{state}">{c.passed} passed, {c.missed} missed, {c.errored} errored'
            f"</span>, {c.not_run} not run{nothing}</p>")
    if summary.implementations:
        ordered = judged + [c for c in summary.implementations if not c.judged]
        rows = "".join(_counts_row(c) for c in ordered)
        parts.append("<table><thead><tr><th>implementation</th><th>role</th><th>passed</th>"
                     "<th>missed</th><th>errored</th><th>not run</th><th>ran</th></tr></thead>"
                     f"<tbody>{rows}</tbody></table>")
    return "".join(parts)
