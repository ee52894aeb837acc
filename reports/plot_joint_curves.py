"""Joint-angle curves, captured (true) against synthesized by the identified model, for the few
joints a locomotion case lists in plots.locomotion.joint_curves."""

from .plot_common import PlotSection, absent, entry_title, locomotion, panel_grid, save_figure

ANCHOR, TITLE = "joint-curves", "Joint angles: captured against synthesized"
SHOWS = (
    "Per locomotion case and implementation (one row each), a few joints' rotation, captured "
    "(black) against synthesized by the identified model (colour), in degrees over time: an "
    "exp-map component (x, y, z) or the rotation angle of the joint."
)
MAX_ROWS, MAX_CURVES = 4, 6


def render(results, out_dir, colors):
    entries = locomotion(results, "joint_curves")
    entries = [e for e in entries if e[2].joint_curves]
    if not entries:
        return absent(ANCHOR, TITLE, SHOWS,
                      "no implementation result has plots.locomotion.joint_curves")
    notes = []
    if len(entries) > MAX_ROWS:
        notes.append(f"The first {MAX_ROWS} of {len(entries)} locomotion results are shown.")
        entries = entries[:MAX_ROWS]
    columns = min(MAX_CURVES, max(len(loco.joint_curves) for _, _, loco in entries))
    if any(len(loco.joint_curves) > MAX_CURVES for _, _, loco in entries):
        notes.append(f"At most {MAX_CURVES} curves per result are shown.")
    fig, axes = panel_grid(len(entries) * columns, columns, 2.2, 1.5)
    for row, (case, impl, loco) in enumerate(entries):
        dt = loco.frame_time_s
        curves = loco.joint_curves[:columns]
        for col in range(columns):
            ax = axes[row * columns + col]
            if col >= len(curves):
                ax.set_visible(False)
                continue
            curve = curves[col]
            frames = range(len(curve.captured_deg))
            t = [k * dt for k in frames] if dt else list(frames)
            ax.plot(t, curve.captured_deg, color="black", lw=1.2, label="captured")
            ax.plot(t, curve.model_deg, color=colors(impl.implementation), lw=1.2,
                    ls="--", label="model")
            ax.set_title(f"{curve.joint} {curve.component}"
                         + (f"\n{entry_title(case, impl, 28)}" if col == 0 else "\n"))
            ax.set_xlabel("time (s)" if dt else "frame")
            if col == 0:
                ax.set_ylabel("degrees")
                ax.legend(loc="best")
    return PlotSection(ANCHOR, TITLE, SHOWS, save_figure(fig, out_dir, "plot-joint-curves.png"),
                       " ".join(notes))
