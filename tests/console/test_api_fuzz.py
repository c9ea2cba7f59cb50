"""Hardened inputs: schemathesis, driven by the real server's own OpenAPI document,
sends positive and negative cases to every route and runs every one of its checks
(no 5xx, status codes, content types and bodies as documented, invalid data refused,
valid data accepted, auth not ignored); a bad WebSocket message costs only its sender
an error message.

The cases are drawn with hypothesis ``derandomize`` and the test dependencies are pinned
(``constraints.txt``), so every machine draws the same cases.
"""

from __future__ import annotations

import hashlib
import json
from collections import Counter

import pytest
import schemathesis
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis.errors import Unsatisfiable
from schemathesis import GenerationMode
from schemathesis.checks import CHECKS, load_all_checks
from schemathesis.generation.feedback import NO_FEEDBACK

from tests.console_harness import EXAMPLE, console

PROTOCOL = f"""
format: askhelp-study/1
name: fuzzstudy
scenario: {EXAMPLE}
episodes: 1
conditions: [{{name: a, gate: always, agent: expert}}]
order: fixed
"""

EXAMPLES_PER_MODE = 100
"""Per route and generation mode; schemathesis stops early on routes with few distinct
inputs, and the whole document still gives well over a thousand cases."""
MIN_CASES = 1000


@pytest.fixture(scope="module")
def fuzz_console(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("fuzz")
    studies = tmp / "studies"
    studies.mkdir()
    (studies / "fuzzstudy.yaml").write_text(PROTOCOL)
    with console(tmp, gate="always", agent="expert", episodes=3, step_rate=30,
                 extra=["--studies", str(studies)]) as c:
        c.post("/api/session/start")
        yield c


@pytest.fixture(autouse=True)
def _no_project_constants(monkeypatch):
    """Hypothesis draws about one value in twenty from the literals of the project's own
    modules already imported (``providers._get_local_constants``), so with an editable
    install the cases would change with every edit anywhere in ``app/`` and with which
    test modules pytest happened to import first. Empty here: the cases come from the
    document and the seed alone. (Hypothesis is pinned in ``constraints.txt``; if a new
    version moves this function, the test fails here rather than drifting silently.)"""
    from hypothesis.internal.conjecture import providers

    monkeypatch.setattr(providers, "_get_local_constants", lambda: providers.Constants())
    providers.CONSTANTS_CACHE.cache.clear()
    yield
    providers.CONSTANTS_CACHE.cache.clear()


def _all_checks() -> list:
    load_all_checks()
    return list(CHECKS.get_all())


def fuzz(url: str, headers: dict[str, str] | None = None, per_mode: int = EXAMPLES_PER_MODE) -> tuple[Counter, str]:
    """Every operation of the document at ``url``, positive then negative cases, every
    check; returns the status codes seen and a digest of every case sent (the same on
    every machine; the status codes need not be, since some answers depend on where the
    live session happens to be when the request lands). A failed check raises with
    schemathesis's own account of it."""
    schema = schemathesis.openapi.from_url(f"{url}/openapi.json")
    checks = _all_checks()
    codes: Counter = Counter()
    digest = hashlib.sha256()
    for result in schema.get_all_operations():
        operation = result.ok()
        for mode in (GenerationMode.POSITIVE, GenerationMode.NEGATIVE):
            @settings(max_examples=per_mode, derandomize=True, database=None, deadline=None,
                      phases=[Phase.explicit, Phase.generate], suppress_health_check=list(HealthCheck))
            # No feedback: cases come from the document and the seed alone, not from
            # constants schemathesis gathers at run time, so every machine draws the same.
            @given(case=operation.as_strategy(generation_mode=mode, feedback=NO_FEEDBACK))
            def one(case) -> None:
                sent_headers = {k: v for k, v in (case.headers or {}).items()
                                if not k.lower().startswith("x-schemathesis")}  # its per-run case ids
                digest.update(json.dumps([case.method, case.formatted_path, case.path_parameters, case.query,
                                          sent_headers, case.body], sort_keys=True,
                                         default=lambda o: type(o).__name__).encode())  # no addresses
                response = case.call(base_url=url, headers=headers, timeout=15)
                codes[response.status_code] += 1
                case.validate_response(response, checks=checks, headers=headers,
                                       transport_kwargs={"base_url": url, "headers": headers, "timeout": 15})

            try:
                one()
            except Unsatisfiable:
                # A route that takes no input has no invalid input to draw.
                assert mode is GenerationMode.NEGATIVE, operation.label
    return codes, digest.hexdigest()[:16]


@pytest.mark.slow
def test_schemathesis_finds_no_failure_on_the_console_api(fuzz_console, capsys):
    c = fuzz_console
    codes, cases = fuzz(c.url)
    total = sum(codes.values())
    server_errors = sum(n for code, n in codes.items() if code >= 500)
    with capsys.disabled():  # in the suite's output: the same count and digest on every machine
        print(f"\nschemathesis: {total} cases (digest {cases}), {server_errors} 5xx, "
              f"status codes {dict(sorted(codes.items()))}")
    assert server_errors == 0
    assert total >= MIN_CASES, total
    assert c.http.get("/api/health").status_code == 200  # and the server is still up
    assert {200, 404, 422} <= set(codes), codes  # the fuzz reached real handlers, not only the router


@pytest.mark.slow
def test_schemathesis_with_the_driving_token(tmp_path):
    """Bound off loopback the drive routes declare the token (APIKeyHeader): schemathesis
    checks that a request without it is refused and one with it is not."""
    token = "fuzz-token-0123456789"
    with console(tmp_path, gate="always", agent="expert", episodes=1, token=token, host="127.0.0.1") as c:
        spec = c.http.get("/openapi.json").json()
        assert "x-askhelp-token" in json.dumps(spec.get("components", {}).get("securitySchemes", {}))
        codes, _ = fuzz(c.url, headers={"x-askhelp-token": token}, per_mode=10)
        assert codes and not any(code >= 500 for code in codes)


def test_bad_websocket_messages_get_an_error_and_hurt_no_one_else(fuzz_console):
    from websockets.sync.client import connect

    c = fuzz_console
    url = f"ws://127.0.0.1:{c.port}/ws"
    with connect(url, max_size=2**22) as bad, connect(url) as good:
        json.loads(good.recv())  # the state push
        json.loads(bad.recv())
        replies = []
        for msg in ["not json", "[1, 2]", json.dumps({"type": "dance"}), "x" * 10_000, b"\x00\x01binary",
                    json.dumps({"type": "action", "action": "fly"}), "[" * 5000 + "]" * 5000]:
            bad.send(msg)
            while True:
                reply = json.loads(bad.recv(timeout=10))
                if reply.get("type") in ("error", "ignored"):
                    replies.append(reply)
                    break
        assert len(replies) == 7 and all(r["detail"] for r in replies)
        # the other client is still served, and so is the sender
        assert c.http.get("/api/health").status_code == 200
        good.send(json.dumps({"type": "action", "action": "turn_left"}))
        while True:
            reply = json.loads(good.recv(timeout=10))
            if reply.get("type") in ("ack", "ignored", "error"):
                break
        assert reply["type"] in ("ack", "ignored")


def test_oversized_websocket_frame_closes_only_its_sender(fuzz_console):
    """Frames past the server's ``ws_max_size`` are refused by uvicorn itself (close
    1009) before any of it is buffered for the app; other clients go on."""
    from websockets.exceptions import ConnectionClosed
    from websockets.sync.client import connect

    c = fuzz_console
    url = f"ws://127.0.0.1:{c.port}/ws"
    with connect(url, max_size=2**22) as big, connect(url) as other:
        json.loads(big.recv())
        json.loads(other.recv())
        big.send("x" * 1_000_000)
        with pytest.raises(ConnectionClosed) as closed:
            for _ in range(100):
                big.recv(timeout=10)
        assert closed.value.rcvd is not None and closed.value.rcvd.code == 1009
        other.send(json.dumps({"type": "dance"}))
        while json.loads(other.recv(timeout=10)).get("type") != "error":
            pass
    assert c.http.get("/api/health").status_code == 200
