"""Drive the operator console from a script: start a real console on 127.0.0.1, start its
session over the REST API, watch its state on the WebSocket and answer every help request
with an action, as an operator's page does; then download the per-episode CSV.

The scripted operator's hands are the shortest-path expert (``app/expert``), fed the pose the
console's state reports, the same stand-in for a person the headless runs use. Swap in your
own policy in ``decide``. Actions go over the WebSocket ``/ws`` as
``{"type": "action", "action": "move_forward", "frame": N}``: ``frame`` names the view the
operator acted on, so an input the robot has moved on from by itself is refused as stale
instead of steering it somewhere else. Every message is answered (``ack``, ``stale``,
``ignored`` or ``error``), and an ``ack`` comes only once the step is in the recording. The
state (a JSON object without ``type``) is pushed whenever it changes. The routes are listed
in the docs' "HTTP API".

On loopback the console needs no token; bound elsewhere it prints a driving token, sent as
the ``x-askhelp-token`` header (REST) or ``?token=`` (WebSocket).

    python examples/scripted_operator.py --episodes 2 --out runs/scripted-operator
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
from websockets.sync.client import connect

REPO = Path(__file__).resolve().parent.parent
SMALL_FLAT = REPO / "scenarios" / "examples" / "small-flat.yaml"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def console(args: argparse.Namespace, db: Path):
    """A console process on 127.0.0.1 and a free port, stopped (SIGTERM) on the way out."""
    port = free_port()
    cmd = [sys.executable, "-m", "app.cli", "console", "--host", "127.0.0.1", "--port", str(port),
           "--viser-port", "0", "--db", str(db), "--scenario", str(args.scenario), "--episodes", str(args.episodes),
           "--agent", args.agent, "--gate", args.gate, "--step-rate", str(args.step_rate)]
    log = open(db.with_suffix(".out"), "w")
    proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, cwd=REPO)
    http = httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=10)
    try:
        deadline = time.time() + 120
        while True:  # up once /api/health answers
            with contextlib.suppress(httpx.HTTPError):
                if http.get("/api/health").status_code == 200:
                    break
            if proc.poll() is not None or time.time() > deadline:
                raise RuntimeError("the console did not start:\n" + db.with_suffix(".out").read_text())
            time.sleep(0.2)
        yield http, port
    finally:
        http.close()
        proc.terminate()
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        log.close()


class Operator:
    """Picks the action for a help request from the state the console reports."""

    def __init__(self, scenario: Path) -> None:
        from app.scenarios.bundled import pooled_episodes

        self.episodes = {e.episode_id: e for e in pooled_episodes(scenario)}
        self.experts: dict = {}

    def decide(self, state: dict) -> str:
        from app.expert import ShortestPathExpert
        from app.scenarios.navgrid import navgrid_for
        from app.sim.config import SimConfig

        episode_id = state["episode_id"]
        if episode_id not in self.experts:
            ep, cfg = self.episodes[episode_id], SimConfig()
            grid = navgrid_for(ep.scene, ep.scene_key, cfg.agent_radius_m, cfg.grid_resolution_m)
            self.experts[episode_id] = ShortestPathExpert(grid, ep.goal, cfg)
        action = self.experts[episode_id].act(tuple(state["position"]), math.radians(state["heading_deg"]))
        return action.name.lower()


def operate(port: int, operator: Operator, timeout_s: float) -> dict:
    """Answers help requests until the session has finished; counts what came of each input."""
    answers: dict[str, int] = {}
    deadline = time.time() + timeout_s
    with connect(f"ws://127.0.0.1:{port}/ws", open_timeout=10) as ws:
        while time.time() < deadline:
            state = json.loads(ws.recv(timeout=10))
            if "type" in state:
                continue  # a late answer to an earlier input
            if state.get("fleet_status") in ("finished", "stopped"):
                return answers
            if not (state.get("help_requested") and state.get("status") == "running" and "position" in state):
                continue
            ws.send(json.dumps({"type": "action", "action": operator.decide(state), "frame": state["frame_seq"]}))
            while True:  # pushed states may come before the answer
                reply = json.loads(ws.recv(timeout=30))
                if "type" in reply:
                    answers[reply["type"]] = answers.get(reply["type"], 0) + 1
                    break
    raise TimeoutError(f"the session did not finish in {timeout_s} s; answers so far {answers}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", type=Path, default=SMALL_FLAT)
    ap.add_argument("--episodes", type=int, default=2)
    ap.add_argument("--agent", default="nav", help="who drives between requests: nav (the shipped policy), expert, random")
    ap.add_argument("--gate", default="random:0.3", help="when the robot asks (random:0.3: at three steps in ten)")
    ap.add_argument("--step-rate", type=float, default=15.0, help="the robot's autonomous steps per second")
    ap.add_argument("--timeout", type=float, default=600.0)
    ap.add_argument("--out", type=Path, default=Path("runs/scripted-operator"))
    args = ap.parse_args()

    args.out.mkdir(parents=True, exist_ok=True)
    with console(args, args.out / "console.db") as (http, port):
        print("health:", http.get("/api/health").json())
        http.post("/api/session/start").raise_for_status()
        answers = operate(port, Operator(args.scenario), args.timeout)
        csv = http.get("/api/episodes.csv")
        csv.raise_for_status()
    (args.out / "episodes.csv").write_text(csv.text)
    rows = csv.text.strip().splitlines()
    print(f"answers to the operator's inputs: {answers}")
    print(f"{len(rows) - 1} episode(s) recorded; the CSV is in {args.out / 'episodes.csv'}, "
          f"the recording in {args.out / 'console.db'}")


if __name__ == "__main__":
    main()
