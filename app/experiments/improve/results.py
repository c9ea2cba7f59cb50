"""What a run leaves in ``--out``: ``improve.{csv,json,png}``, the evaluation episodes the
table's intervals are drawn from, and each finished round's weights and cards
(``OUT/rounds/round-K/``).

Everything here is written atomically and only when it differs from the copy already
there, with paths below the working directory written relative to it, so the results
can be committed and read on another machine: ``--restore-from`` continues a run from
them (app.experiments.improve_restore), and :func:`rewrite_results` rebuilds the table
from them with nothing run."""

from __future__ import annotations

import csv
import io
import json
import shutil
from pathlib import Path

from app.executors.files import fingerprint
from app.experiments.improve.table import CSV_FIELDS, EVAL_KEPT, recorded_episodes, table_rows
from app.tools.atomic import atomic_write, save_atomic, write_text_atomic
from policies.resources import shown_path

BUNDLE = "rounds"
"""The folder below ``--out`` that holds each finished round's weights and cards, from
which ``--restore-from`` continues the run elsewhere (app.experiments.improve_restore)."""

ROUND_FILES = ("nav.pt", "nav.json", "gate.pt", "gate.json")
"""What a round writes that a later round reads: its fine-tune and its re-fitted gate."""


def portable(x):
    """Paths below the working directory written relative to it (the committed files
    name ``runs/improve/...``, not this machine's folders)."""
    if isinstance(x, dict):
        return {k: portable(v) for k, v in x.items()}
    if isinstance(x, list):
        return [portable(v) for v in x]
    if isinstance(x, str) and x.startswith("/"):
        return shown_path(Path(x))
    return x


def bundle_episodes(rounds: dict, work: Path, bundle: Path) -> None:
    """Copy each finished round's evaluation episodes (:data:`EVAL_KEPT`) from the work
    folder into the results' ``bundle``, each only when it is the run its round recorded,
    so that the table's intervals can be computed again where the work folder is not."""
    for key, rd in rounds.items():
        for name in EVAL_KEPT:
            stage = name.replace("-", "_")
            source = work / f"round-{key}" / "eval" / name
            if recorded_episodes([source], rd.get(stage, {})) is None:
                continue
            dest = bundle / f"round-{key}" / "eval" / name / "episodes.csv"
            text = portable_csv(source / "episodes.csv")
            if dest.exists() and dest.read_text() == text:
                continue
            dest.parent.mkdir(parents=True, exist_ok=True)
            write_text_atomic(dest, text)


def portable_csv(path: Path) -> str:
    """A per-episode file as the results keep it: the checkpoints its ``agent`` and
    ``gate`` specs name (``nav:/…/nav.pt``, ``learned:/…/gate.pt:greedy:ask=0.9``) written
    as :func:`portable` writes paths, not as this machine's folders."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(rows[0])
    for row in rows[1:]:
        writer.writerow([":".join(portable(part) for part in cell.split(":")) if ":/" in cell else cell
                         for cell in row])
    return out.getvalue()


def round_fingerprints(folder: Path) -> dict[str, str]:
    """SHA-1 of each of a finished round's files, recorded in its state, so that a copy
    of them (the bundle, a restore) can be told from a stale or foreign one."""
    return {name: fingerprint(folder / name) for name in ROUND_FILES if (folder / name).exists()}


def bundle_round(folder: Path, files: dict[str, str], dest: Path) -> None:
    """Copy a finished round's files (``files``: name -> SHA-1) from its work ``folder``
    into ``dest``, each only when the copy there is not already that file."""
    for name, sha in files.items():
        target = dest / name
        if fingerprint(target) == sha:
            continue
        dest.mkdir(parents=True, exist_ok=True)
        tmp = target.with_name(f".{name}.tmp")
        shutil.copyfile(folder / name, tmp)
        tmp.replace(target)


def rewrite_results(out: Path) -> list[dict]:
    """Rewrite ``out/improve.{csv,json,png}`` from ``out/improve.json``'s recorded rounds,
    running nothing: the table as :meth:`Improve.rows` builds it now (with the intervals
    the recorded figures allow, and those of the per-episode files where the run's work
    folder or the results' copies of them are here; the work folder's are copied into the
    results first). The recorded command, settings and rounds stay as they are."""
    doc = json.loads((out / "improve.json").read_text())
    rounds = doc["rounds"]
    work = Path(doc["settings"]["work_dir"])
    bundle_episodes(rounds, work, out / BUNDLE)
    rows = table_rows(rounds, max(int(k) for k in rounds), work, out / BUNDLE)
    write_table(out, rows)
    write_text_atomic(out / "improve.json", json.dumps(portable({**doc, "rows": rows}), indent=2) + "\n")
    if rows:
        plot_rounds(out / "improve.png", rows)
    return rows


def write_table(out: Path, rows: list[dict]) -> None:
    """``out/improve.csv``: the rows under :data:`CSV_FIELDS`, floats to four places."""
    out.mkdir(parents=True, exist_ok=True)
    with atomic_write(out / "improve.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS)
        w.writeheader()
        for row in rows:
            w.writerow({k: (round(v, 4) if isinstance(v, float) else v) for k, v in row.items()})


def plot_rounds(path: Path, rows: list[dict]) -> None:
    """``improve.png``: success by round (val alone, train alone, val with the gate), and
    the gate's interaction rate and operator time on val at its deploy-chosen point."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rounds = [r["round"] for r in rows]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4), dpi=110)
    a.plot(rounds, [r["val_autonomous_success"] for r in rows], "o-", color="tab:red", label="val, autonomous")
    a.plot(rounds, [r["train_autonomous_success"] for r in rows], "s--", color="tab:gray", label="train, autonomous")
    a.plot(rounds, [r["val_gate_success"] for r in rows], "^-", color="tab:blue", label="val, with the gate's help")
    a.set_xlabel("round")
    a.set_ylabel("success")
    a.set_ylim(0, 1.02)
    a.set_xticks(rounds)
    a.grid(alpha=0.3)
    a.legend(fontsize=8, loc="lower right")
    a.set_title("The nav policy learns from the help it got")
    b.plot(rounds, [r["val_gate_interaction_rate"] for r in rows], "o-", color="tab:blue", label="interaction rate")
    b.set_xlabel("round")
    b.set_ylabel("interaction rate (val)")
    b.set_xticks(rounds)
    b.grid(alpha=0.3)
    b2 = b.twinx()
    b2.plot(rounds, [r["val_gate_operator_s"] for r in rows], "s--", color="tab:purple", label="operator s / episode")
    b2.set_ylabel("operator seconds per episode (val)")
    b.set_ylim(0, max(0.05, max(r["val_gate_interaction_rate"] for r in rows) * 1.25))
    b2.set_ylim(0, max(1.0, max(r["val_gate_operator_s"] for r in rows) * 1.25))
    lines = b.get_lines() + b2.get_lines()
    b.legend(lines, [ln.get_label() for ln in lines], fontsize=8, loc="upper right")
    b.set_title("The re-fitted gate at its deploy-chosen point")
    fig.tight_layout()
    save_atomic(path, lambda f: fig.savefig(f, format="png"))
    plt.close(fig)
