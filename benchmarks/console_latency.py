"""Console latency in a real headless Chromium against the real servers.

- key press -> the new frame shown: the page's <img> gets a new blob URL (a
  MutationObserver timestamps it), measured from the moment the key is pressed, over
  N trials while help is requested (the expert agent, the ``always`` gate), with a
  seeded random mix of forward / left / right presses. Measured twice: at an
  operator's pace (each press ``--gap-ms`` after the previous frame appeared; 250 ms
  is the page's own repeat interval for a held key), and back to back (the next press
  the instant the frame appears, so no view can have been rendered ahead);
- the same paced measurement with every operator aid on (the goal-bearing dial drawn on
  each frame, the chime, the tab title, notifications) and with every aid off, side by
  side: two consoles under two protocols that differ only in ``operator_aids``, one page
  each, the trials interleaved (on, off, off, on, ...) with the same seeded key on both, so
  the robots take the same path and the machine's load falls on both alike; medians, their
  ratio with a bootstrap 95 % interval over the pairs, and the median paired difference;
- frames per second shown while the robot drives (``never`` gate, 15 steps/s asked).

Writes ``benchmarks/results/console_latency.json``.
Run: ``python benchmarks/console_latency.py [--trials 60]``.

With ``--robots N`` (N >= 2) it measures a fleet instead, in one run: ``askhelp console``
under a protocol with N robots, robot 1 asking at every step (the expert, ``always``)
while the other N - 1 drive themselves (``never``, at the console's 4 steps/s, episode
after episode); key press -> new frame of the large view (the driven robot), paced as
above; the frames per second each driving robot's tile shows meanwhile; and, in the
same run, the single-robot paced measurement beside it; with ``--baseline REV`` the
fleet and the single-robot console of that git revision too (a worktree of it, removed
afterwards), each interleaved with this version's, so "not worse than before" is
measured, not remembered. With ``--operators M`` that many named operators' pages
(``?operator=op1`` ...), each on one of robots 1 to M (which ask at every step), press in
turn, and each one's latency is reported beside the pooled one. ``--beside CMD`` runs a
shell command (``training``: the gate's PPO) during the fleet measurement. The fleet's
p50 and p95 over the single robot's, with bootstrap intervals, close the results.
Writes ``benchmarks/results/console_latency_fleet.json`` (``--out`` another file).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import shlex
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from playwright.sync_api import TimeoutError as PlaywrightTimeout

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from app.studies.aids import OperatorAids  # noqa: E402
from benchmarks.worktree import checkout  # noqa: E402
from tests.console_harness import EXAMPLE, REPO, browser, console, open_console_page  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "console_latency.json"
FLEET_RESULTS = RESULTS.with_name("console_latency_fleet.json")

OBSERVER = """
window.__frames = [];
const seen = new WeakSet();
const watch = (img) => new MutationObserver(() => window.__frames.push(performance.now()))
    .observe(img, {attributes: true, attributeFilter: ['src']});
for (const img of document.querySelectorAll('img[src^="blob:"]')) watch(img);
"""


WARM_UP = 3
"""Presses before the measured ones: the first renders of a scene are slower."""
KEYS = ["KeyW", "KeyA", "KeyD"]  # never stop: that would end the episode


def _help_page(b, c):
    """The console's page, once help is requested and the frame observer is in place."""
    page = open_console_page(b, c)
    c.post("/api/session/start")
    c.wait_for(lambda s: s.get("help_requested"), what="help")
    page.wait_for_function("window.askhelpState.help_requested === true")
    page.evaluate(OBSERVER)
    return page


def _press(page, key: str) -> float | None:
    """Milliseconds from the key press to the next frame shown; None when the step was taken
    but showed nothing new (a step straight into a wall leaves the view as it was, and viser
    sends no unchanged image)."""
    n = page.evaluate("window.__frames.length")
    steps = page.evaluate("window.askhelpState.steps")
    t0 = page.evaluate("performance.now()")
    page.keyboard.press(key)
    page.wait_for_function(f"window.__frames.length > {n} || window.askhelpState.steps > {steps}", timeout=10000)
    try:  # the state may arrive first; the frame follows within a few ms, unless the view is unchanged
        page.wait_for_function(f"window.__frames.length > {n}", timeout=1000)
    except PlaywrightTimeout:
        return None
    return page.evaluate(f"window.__frames[{n}]") - t0


def _paced_presses(page, rng, trials: int, gap_ms: int) -> list[float]:
    """Key-to-frame latencies of ``trials`` seeded presses after the warm-up ones, each
    ``gap_ms`` after the previous frame (presses that showed no new frame left out)."""
    out = []
    for k in range(trials + WARM_UP):
        lat = _press(page, rng.choice(KEYS))
        if k >= WARM_UP and lat is not None:
            out.append(lat)
        if gap_ms:
            page.wait_for_timeout(gap_ms)
    return out


def key_to_frame(trials: int, tmp: Path, gap_ms: int, seed: int = 0, repo: Path = REPO) -> list[float]:
    import random

    rng = random.Random(seed)
    with console(tmp, gate="always", episodes=50, repo=repo) as c, browser() as b:
        return _paced_presses(_help_page(b, c), rng, trials, gap_ms)


def _protocol(tmp: Path, name: str, aids: OperatorAids) -> Path:
    """A one-participant protocol whose only condition is the expert with the ``always`` gate, on
    the episode the plain measurement starts with (so the seeded keys take the same path, clear
    of the walls: a blocked step shows no new frame)."""
    path = tmp / f"{name}.yaml"
    path.write_text(f"format: askhelp-study/1\nname: {name}\nscenario: {EXAMPLE}\nepisodes: [small-flat/002]\n"
                    f"conditions:\n  - {{name: {name}, gate: always, agent: expert}}\norder: fixed\n"
                    f"participants: [p1]\noperator_aids: {aids.model_dump_json()}\n")
    return path


AIDS = {"aids_on": OperatorAids(**{n: True for n in OperatorAids.model_fields}), "aids_off": OperatorAids.none()}


def one_aid(name: str) -> dict[str, OperatorAids]:
    """The pair that differs in one aid only (``--aid NAME``), the others at their defaults."""
    if name not in OperatorAids.model_fields:
        raise SystemExit(f"--aid: unknown aid {name!r} (known: {', '.join(OperatorAids.model_fields)})")
    return {"aids_on": OperatorAids(**{name: True}), "aids_off": OperatorAids(**{name: False})}


def key_to_frame_aids_on_vs_off(trials: int, tmp: Path, gap_ms: int, seed: int = 0,
                                pair: dict[str, OperatorAids] | None = None) -> dict[str, list[float]]:
    """Paced key-to-frame latency with every aid on and every aid off (or ``pair``'s two),
    interleaved trial by trial, in two rounds of ``trials / 2`` pairs: the second starts the
    two consoles in the other order, so that neither configuration always has the first
    process and page."""
    pair = pair or AIDS
    out: dict[str, list[float]] = {name: [] for name in pair}
    for first in pair:
        names = [first] + [n for n in pair if n != first]
        for name, lat in _aids_round(names, trials // 2, tmp, gap_ms, seed, pair).items():
            out[name] += lat
    return out


def _aids_round(names: list[str], trials: int, tmp: Path, gap_ms: int, seed: int,
                aids: dict[str, OperatorAids]) -> dict[str, list[float]]:
    import random

    rng = random.Random(seed)
    out: dict[str, list[float]] = {name: [] for name in names}
    with contextlib.ExitStack() as stack:
        b = stack.enter_context(browser())
        pages = {}
        for name in names:
            path = _protocol(tmp, name.replace("_", "-"), aids[name])
            c = stack.enter_context(console(tmp, scenario=None, extra=["--protocol", str(path), "--participant", "p1"]))
            pages[name] = _help_page(b, c)
        assert pages["aids_on"].evaluate("window.askhelpState.operator_aids") == aids["aids_on"].model_dump()
        assert pages["aids_off"].evaluate("window.askhelpState.operator_aids") == aids["aids_off"].model_dump()
        for k in range(trials + WARM_UP):
            key = rng.choice(KEYS)  # the same key on both: the two robots take the same path
            pair = {}
            for name in (names if k % 2 == 0 else names[::-1]):
                page = pages[name]
                page.bring_to_front()
                pair[name] = _press(page, key)
                if gap_ms:
                    page.wait_for_timeout(gap_ms)
            if k >= WARM_UP and None not in pair.values():  # a blocked step is blocked on both
                for name, lat in pair.items():
                    out[name].append(lat)
    return out


def _paired(on: list[float], off: list[float], seed: int = 0, resamples: int = 2000) -> dict:
    """The ratios of the medians and of the 95th percentiles (on / off), each with a bootstrap
    95 % interval that resamples the trial pairs, and the median of the paired differences: on a shared machine the load
    drifts, and a pair (adjacent in time, the same key) sees the same load."""
    import numpy as np

    a, b = np.asarray(on), np.asarray(off)
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(a), size=(resamples, len(a)))
    ratios = np.median(a[idx], axis=1) / np.median(b[idx], axis=1)
    tails = np.percentile(a[idx], 95, axis=1) / np.percentile(b[idx], 95, axis=1)
    return {"p50_ratio_on_over_off": round(float(np.median(a) / np.median(b)), 3),
            "p50_ratio_95ci": [round(float(q), 3) for q in np.percentile(ratios, [2.5, 97.5])],
            "p95_ratio_on_over_off": round(float(np.percentile(a, 95) / np.percentile(b, 95)), 3),
            "p95_ratio_95ci": [round(float(q), 3) for q in np.percentile(tails, [2.5, 97.5])],
            "paired_difference_p50_ms": round(float(np.median(a - b)), 1)}


def _stats(lat: list[float]) -> dict:
    """p50, p95 (the order statistic), the slowest and the count; p50 and p95 each with a
    95 % interval: a percentile bootstrap over the trials (scipy, 10,000 resamples, seed 0)."""
    import numpy as np
    from scipy.stats import bootstrap

    s = sorted(lat)
    out = {"p50": round(statistics.median(s), 1), "p95": round(s[max(0, int(0.95 * len(s)) - 1)], 1),
           "max": round(s[-1], 1), "trials": len(s)}
    if len(s) >= 2:
        for name, q in (("p50", 50), ("p95", 95)):
            res = bootstrap((np.asarray(s),), lambda a, axis=-1, q=q: np.percentile(a, q, axis=axis,
                                                                                  method="inverted_cdf"),
                            n_resamples=10_000, method="percentile", vectorized=True, random_state=0)
            out[f"{name}_ci95"] = [round(float(res.confidence_interval.low), 1),
                                   round(float(res.confidence_interval.high), 1)]
    return out


def _ratio(now: list[float], old: list[float]) -> dict:
    """This version's p50 and p95 over the older one's, each with its 95 % interval: a
    percentile bootstrap (scipy, 10,000 resamples, seed 0) resampling each version's
    trials apart, since the two are separate runs and not paired press by press. "No
    worse" reads as an interval that reaches 1 or below."""
    import numpy as np
    from scipy.stats import bootstrap

    out = {}
    for name, q in (("p50", 50), ("p95", 95)):
        def stat(a, b, axis=-1, q=q):
            return np.percentile(a, q, axis=axis) / np.percentile(b, q, axis=axis)

        res = bootstrap((np.asarray(now), np.asarray(old)), stat, n_resamples=10_000, method="percentile",
                        vectorized=True, random_state=0)
        out[name] = round(float(stat(np.asarray(now), np.asarray(old))), 3)
        out[f"{name}_ci95"] = [round(float(res.confidence_interval.low), 3),
                               round(float(res.confidence_interval.high), 3)]
    return out


def driving_fps(seconds: float, tmp: Path) -> float:
    with console(tmp, gate="never", step_rate=15, episodes=50) as c, browser() as b:
        page = open_console_page(b, c)
        page.evaluate(OBSERVER)
        c.post("/api/session/start")
        page.wait_for_timeout(1000)
        n0 = page.evaluate("window.__frames.length")
        t0 = time.time()
        page.wait_for_timeout(int(seconds * 1000))
        n1 = page.evaluate("window.__frames.length")
        return (n1 - n0) / (time.time() - t0)


# -- a fleet ---------------------------------------------------------------------------------

FLEET_OBSERVER = """
window.__frames = [];
window.__tiles = {};
const large = document.querySelector('img[data-askhelp-view="large"]');
new MutationObserver(() => window.__frames.push(performance.now()))
    .observe(large, {attributes: true, attributeFilter: ['src']});
// The tiles come in one strip (each robot's tile a 192-pixel column), which the tiles' boxes
// show: a tile shows a new frame when the boxes take a new strip and its column differs from
// the one before (sampled at 24x18). The boxes', not viser's hidden image: what is shown.
const boxes = [...document.querySelectorAll('.askhelp-tile-view[data-askhelp-tile]')];
const strip = {get src() { return (boxes[0].style.backgroundImage.match(/url\("(.*)"\)/) || [])[1] || ''; }};
const canvas = document.createElement('canvas');
canvas.width = boxes.length * 24; canvas.height = 18;
const g = canvas.getContext('2d', {willReadFrequently: true});
const last = {};
let seen = '';
for (const b of boxes) window.__tiles[b.dataset.askhelpTile] = [];
new MutationObserver(() => {
  const at = performance.now(), img = new Image();
  img.onload = () => {
    g.drawImage(img, 0, 0, canvas.width, canvas.height);
    const d = g.getImageData(0, 0, canvas.width, canvas.height).data;
    boxes.forEach((b, i) => {
      let h = 0;
      for (let y = 0; y < 18; y++) for (let x = i * 24; x < i * 24 + 24; x++) {
        const o = (y * canvas.width + x) * 4;
        h = (h * 31 + d[o] + d[o + 1] * 7 + d[o + 2] * 13) | 0;
      }
      const k = b.dataset.askhelpTile;
      if (last[k] !== h) { last[k] = h; window.__tiles[k].push(at); }
    });
  };
  if (!strip.src || strip.src === seen) return;
  seen = strip.src;
  img.src = strip.src;
}).observe(boxes[0], {attributes: true, attributeFilter: ['style']});
"""


def _fleet_protocol(tmp: Path, robots: int, asking: int = 1) -> Path:
    """Robots 1 to ``asking`` ask at every step; the others drive themselves: one condition
    per robot and as many blocks as fit, so that round-robin dealing gives robot k the k-th
    condition of every block, and the drivers have episodes for minutes."""
    conditions = "".join(f"  - {{name: {name}, gate: {gate}, agent: expert}}\n"
                         for name, gate in [(f"asks{k}", "always") for k in range(1, asking + 1)]
                         + [(f"drives{k}", "never") for k in range(asking + 1, robots + 1)])
    path = tmp / "fleet.yaml"
    path.write_text(f"format: askhelp-study/1\nname: fleet-latency\nscenario: {EXAMPLE}\n"
                    f"episodes: [small-flat/002]\nconditions:\n{conditions}blocks: 20\norder: fixed\n"
                    f"robots: {robots}\n")
    return path


@contextlib.contextmanager
def beside(command: str | None, tmp: Path):
    """``command`` (a shell command line, such as a training run) running meanwhile, in its
    own process group, stopped afterwards; its output goes to a file in ``tmp``."""
    if not command:
        yield None
        return
    import os
    import signal

    out = open(tmp / "beside.out", "w")
    proc = subprocess.Popen(command, shell=True, cwd=tmp, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        time.sleep(BESIDE_WARM_S)  # past its start-up, into its steady work
        if proc.poll() is not None:
            raise RuntimeError(f"the job beside ended early ({proc.returncode}):\n" + (tmp / "beside.out").read_text())
        yield proc
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGTERM)
        proc.wait(30)
        out.close()


def tree_cpu_s(root: int) -> float:
    """CPU seconds (user + system) used so far by ``root`` and every live process below it,
    whatever session they moved to: what the job beside has taken from the machine."""
    parent: dict[int, int] = {}
    used: dict[int, float] = {}
    tick = os.sysconf("SC_CLK_TCK")
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rpartition(")")[2].split()
        except OSError:
            continue
        pid = int(stat.parent.name)
        parent[pid], used[pid] = int(fields[1]), (int(fields[11]) + int(fields[12])) / tick
    below, total = [root], 0.0
    while below:
        pid = below.pop()
        total += used.get(pid, 0.0)
        below += [child for child, ppid in parent.items() if ppid == pid]
    return total


BESIDE_WARM_S = 20.0
TRAINING_BESIDE = "askhelp train gate --total-steps 10000000 --workers 1 --out gate.pt --work-dir gate-run"
"""The training job ``--beside training`` runs: the gate's PPO (one rollout worker, the learner
beside it), as a researcher would train while a room of operators works."""


def fleet_key_to_frame(robots: int, trials: int, tmp: Path, gap_ms: int, seed: int = 0, repo: Path = REPO,
                       operators: int = 1, beside_command: str | None = None) -> dict:
    """Paced key-to-frame latency of each operator's driven robot while the other robots
    drive, and each driving robot's tile frames per second over the same time (``repo``:
    the checkout whose console runs). With ``operators`` > 1 that many pages, each a named
    operator on an asking robot of its own, press in turn."""
    import random

    rng = random.Random(seed)
    names = ["operator"] if operators == 1 else [f"op{k}" for k in range(1, operators + 1)]
    with beside(beside_command, tmp) as job, \
            console(tmp, scenario=None, extra=["--protocol", str(_fleet_protocol(tmp, robots, operators)),
                                               "--participant", "p1"], repo=repo) as c, browser() as b:
        pages = {}
        for name in names:
            page = b.new_page(viewport={"width": 1280, "height": 800})
            page.goto(c.url + ("/" if operators == 1 else f"/?operator={name}"))
            page.wait_for_function(f"document.querySelectorAll('[data-askhelp-tile]').length === {robots} && "
                                   "document.querySelector('img[data-askhelp-strip]') !== null", timeout=30000)
            pages[name] = page
        c.post("/api/session/start")
        c.wait_for(lambda s: sum(1 for t in s["robots"] if t.get("driven_by") or t.get("driven")) >= operators
                   and all(t["help_requested"] for t in s["robots"][:operators]), what="every operator on a robot")
        for page in pages.values():
            page.wait_for_function("window.askhelpState.driven !== null && window.askhelpState.help_requested")
            page.evaluate(FLEET_OBSERVER)
        first = next(iter(pages.values()))
        t0 = first.evaluate("performance.now()")
        job_cpu0 = tree_cpu_s(job.pid) if job else 0.0
        out: dict[str, list[float]] = {name: [] for name in names}
        for k in range(trials + WARM_UP):
            for name, page in pages.items():
                if operators > 1:
                    page.bring_to_front()
                lat = _press(page, rng.choice(KEYS))
                if k >= WARM_UP and lat is not None:
                    out[name].append(lat)
                if gap_ms:
                    page.wait_for_timeout(gap_ms)
        t1 = first.evaluate("performance.now()")
        job_cores = (tree_cpu_s(job.pid) - job_cpu0) / ((t1 - t0) / 1000) if job else None
        tiles = first.evaluate("window.__tiles")
        driven = {first.evaluate("window.askhelpState.driven")}
        st = c.state()
        assert all(r["status"] == "running" for r in st["robots"]), st["robots"]
    asking = {str(k) for k in range(1, operators + 1)} | {str(d) for d in driven}
    fps = {k: round(len([t for t in v if t0 <= t <= t1]) / ((t1 - t0) / 1000), 2) for k, v in tiles.items()
           if k not in asking}
    res = {"latencies": [x for v in out.values() for x in v], "tile_frames_per_s_while_driving": fps,
           "seconds": round((t1 - t0) / 1000, 1)}
    if job_cores is not None:  # evidence the job beside kept working: the cores it used meanwhile
        res["beside_cores_used"] = round(job_cores, 2)
    if operators > 1:
        res["per_operator_key_to_frame_ms"] = {name: _stats(v) for name, v in out.items()}
    return res


def fleet_side_by_side(robots: int, trials: int, tmp: Path, gap_ms: int, baseline: Path | None,
                       operators: int = 1, beside_command: str | None = None) -> dict:
    """The fleet's paced latency of this version and, with ``baseline``, of an older
    checkout, in interleaved halves (this, older, older, this)."""
    if baseline is None:
        run = fleet_key_to_frame(robots, trials, tmp, gap_ms, operators=operators, beside_command=beside_command)
        lat = run.pop("latencies")
        return {"fleet": {"key_to_frame_ms": {**_stats(lat), "gap_ms": gap_ms}, **run}, "_fleet_latencies": lat}
    half = max(1, trials // 2)
    runs: dict[str, list[dict]] = {"now": [], "old": []}
    for k, (repo, into) in enumerate([(REPO, "now"), (baseline, "old"), (baseline, "old"), (REPO, "now")]):
        runs[into].append(fleet_key_to_frame(robots, half, tmp, gap_ms, seed=k // 2, repo=repo, operators=operators,
                                             beside_command=beside_command))

    def merged(parts: list[dict]) -> dict:
        lat = [x for p in parts for x in p["latencies"]]
        fps = {k: round(statistics.mean(p["tile_frames_per_s_while_driving"][k] for p in parts), 2)
               for k in parts[0]["tile_frames_per_s_while_driving"]}
        res = {"key_to_frame_ms": {**_stats(lat), "gap_ms": gap_ms}, "tile_frames_per_s_while_driving": fps,
               "seconds": round(sum(p["seconds"] for p in parts), 1)}
        if "beside_cores_used" in parts[0]:
            res["beside_cores_used"] = round(statistics.mean(p["beside_cores_used"] for p in parts), 2)
        return res

    now, old = merged(runs["now"]), merged(runs["old"])
    return {"fleet": now, "fleet_baseline": old,
            "fleet_ratio_now_over_baseline": _ratio([x for p in runs["now"] for x in p["latencies"]],
                                                    [x for p in runs["old"] for x in p["latencies"]]),
            "_fleet_latencies": [x for p in runs["now"] for x in p["latencies"]]}


def single_robot_side_by_side(trials: int, tmp: Path, gap_ms: int, baseline: Path | None) -> tuple[dict, list]:
    """The single-robot paced latency of this version and, with ``baseline``, of an older
    checkout, in interleaved halves (this, older, older, this) so that the machine's load
    falls on both alike; and this version's latencies."""
    if baseline is None:
        now = key_to_frame(trials, tmp, gap_ms)
        return {"single_robot_key_to_frame_ms": {**_stats(now), "gap_ms": gap_ms}}, now
    half = max(1, trials // 2)
    now: list[float] = []
    old: list[float] = []
    for k, (repo, into) in enumerate([(REPO, now), (baseline, old), (baseline, old), (REPO, now)]):
        into += key_to_frame(half, tmp, gap_ms, seed=k // 2, repo=repo)
    a, b = _stats(now), _stats(old)
    return {"single_robot_key_to_frame_ms": {**a, "gap_ms": gap_ms},
            "single_robot_baseline_key_to_frame_ms": {**b, "gap_ms": gap_ms},
            "single_robot_ratio_now_over_baseline": _ratio(now, old)}, now


def fleet_main(args) -> None:
    command = TRAINING_BESIDE if args.beside == "training" else args.beside
    with tempfile.TemporaryDirectory() as d, contextlib.ExitStack() as stack:
        baseline = stack.enter_context(checkout(args.baseline)) if args.baseline else None
        fleet = fleet_side_by_side(args.robots, args.trials, Path(d), args.gap_ms, baseline, args.operators, command)
        single, single_now = single_robot_side_by_side(args.trials, Path(d), args.gap_ms, baseline)
    fleet_now = fleet.pop("_fleet_latencies")
    extra = (f" --operators {args.operators}" if args.operators != 1 else "") + (
        f" --trials {args.trials}" if args.trials != 60 else "") + (
        f" --gap-ms {args.gap_ms}" if args.gap_ms != 250 else "") + (
        f" --beside {shlex.quote(args.beside)}" if args.beside else "") + (
        f" --baseline {args.baseline}" if args.baseline else "") + (
        f" --out {_shown(args.out)}" if args.out else "")
    res = {"command": f"python benchmarks/console_latency.py --robots {args.robots}" + extra,
           "robots": args.robots, "operators": args.operators, "step_rate_hz": 4.0,
           "beside": command, **fleet, **single,
           # the fleet's latency over one robot's, measured in the same run (unpaired: the two
           # are separate consoles, so each side's trials are resampled apart)
           "fleet_over_single_robot": _ratio(fleet_now, single_now)}
    if args.baseline:
        res["baseline"] = {"rev": args.baseline, "commit": subprocess.run(
            ["git", "-C", str(REPO), "rev-parse", args.baseline], capture_output=True, text=True, check=True).stdout.strip()}
    out = args.out or FLEET_RESULTS
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))


def _shown(path: Path) -> str:
    """A path as a command line in a results file names it: relative to the checkout."""
    try:
        return str(path.resolve().relative_to(REPO))
    except ValueError:
        return path.name


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=60)
    ap.add_argument("--gap-ms", type=int, default=250, help="operator pace: ms from a frame to the next press")
    ap.add_argument("--aids-trials", type=int, default=300,
                    help="trials per configuration for aids on against off (a few-percent difference needs many)")
    ap.add_argument("--robots", type=int, default=1, help="N >= 2: measure a fleet of N robots (see above)")
    ap.add_argument("--operators", type=int, default=1,
                    help="with --robots: M named operators' pages, each on an asking robot of its own, pressing in turn")
    ap.add_argument("--beside", default=None, metavar="CMD",
                    help="with --robots: run this shell command during the fleet measurement ('training': "
                         f"{TRAINING_BESIDE})")
    ap.add_argument("--baseline", default=None, metavar="REV",
                    help="with --robots: also measure this git revision's fleet and single-robot console, side by "
                         "side")
    ap.add_argument("--aid", default=None, metavar="NAME",
                    help="measure only NAME on against NAME off (the other aids at their defaults), "
                         "into results/console_latency_aid-NAME.json")
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()
    if args.aid is not None:
        aid_main(args)
        return
    if args.robots > 1 or args.operators > 1:
        if args.operators > args.robots:
            ap.error("--operators: at most one per robot")
        fleet_main(args)
        return
    args.out = args.out or RESULTS
    with tempfile.TemporaryDirectory() as d:
        paced = key_to_frame(args.trials, Path(d), args.gap_ms)
        back_to_back = key_to_frame(args.trials, Path(d), 0)
        aids = key_to_frame_aids_on_vs_off(args.aids_trials, Path(d), args.gap_ms)
        fps = driving_fps(8.0, Path(d))
    extra = (f" --trials {args.trials}" if args.trials != 60 else "") + (
        f" --gap-ms {args.gap_ms}" if args.gap_ms != 250 else "") + (
        f" --aids-trials {args.aids_trials}" if args.aids_trials != 300 else "")
    res = {"command": "python benchmarks/console_latency.py" + extra,
           "key_to_frame_ms": {**_stats(paced), "gap_ms": args.gap_ms},
           "key_to_frame_back_to_back_ms": _stats(back_to_back),
           "key_to_frame_aids_on_vs_off_ms": {
               "aids_on": _stats(aids["aids_on"]), "aids_off": _stats(aids["aids_off"]),
               **_paired(aids["aids_on"], aids["aids_off"]),
               "gap_ms": args.gap_ms, "aids": list(OperatorAids.model_fields),
               "order": "interleaved: on, off, off, on, ... (the same key on both); two rounds, the consoles "
                        "started in the other order in the second",
           },
           "frames_per_s_while_driving": round(fps, 2), "asked_step_rate_hz": 15}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))


def aid_main(args: argparse.Namespace) -> None:
    """One aid's cost, paced, on against off, paired trial by trial."""
    pair = one_aid(args.aid)
    out = args.out or RESULTS.with_name(f"console_latency_aid-{args.aid}.json")
    with tempfile.TemporaryDirectory() as d:
        lat = key_to_frame_aids_on_vs_off(args.aids_trials, Path(d), args.gap_ms, pair=pair)
    res = {"command": f"python benchmarks/console_latency.py --aid {args.aid}"
                      + (f" --aids-trials {args.aids_trials}" if args.aids_trials != 300 else "")
                      + (f" --gap-ms {args.gap_ms}" if args.gap_ms != 250 else ""),
           f"key_to_frame_{args.aid}_on_vs_off_ms": {
               "on": _stats(lat["aids_on"]), "off": _stats(lat["aids_off"]),
               **_paired(lat["aids_on"], lat["aids_off"]), "gap_ms": args.gap_ms,
               "aids_on": pair["aids_on"].model_dump(), "aids_off": pair["aids_off"].model_dump(),
               "order": "interleaved: on, off, off, on, ... (the same key on both); two rounds, the consoles "
                        "started in the other order in the second"}}
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
