"""Hardened inputs: a schema-driven fuzz of the real server's HTTP API (from its own
OpenAPI document) must never see a 5xx, and a bad WebSocket message must cost only
its sender an error message."""

from __future__ import annotations

import json
from urllib.parse import quote

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.console_harness import EXAMPLE, console

PROTOCOL = f"""
format: askhelp-study/1
name: fuzzstudy
scenario: {EXAMPLE}
episodes: 1
conditions: [{{name: a, gate: always, agent: expert}}]
order: fixed
"""

N_REQUESTS = 600

json_values = st.recursive(
    st.none() | st.booleans() | st.integers(-2**40, 2**40) | st.floats(allow_nan=False, allow_infinity=False)
    | st.text(max_size=40),
    lambda children: st.lists(children, max_size=5) | st.dictionaries(st.text(max_size=10), children, max_size=5),
    max_leaves=20)
weird_text = st.one_of(st.text(max_size=60), st.sampled_from(["", "0", "-1", "../../etc/passwd", "%00", "é∂ƒ©",
                                                               "a" * 5000, "NaN", "1e309", "null", "'; DROP TABLE"]))
numbers = st.one_of(st.integers(-10**12, 10**12), st.sampled_from(["NaN", "Infinity", "-0", "1e999", "0x10"]))


def _schema_body(schema: dict, components: dict):
    """Bodies shaped like the route's schema, with values at and beyond its edges."""
    if "$ref" in schema:
        schema = components[schema["$ref"].split("/")[-1]]
    props = schema.get("properties", {})

    def field(p: dict):
        if "enum" in p or "const" in p:
            return st.sampled_from(p.get("enum", [p.get("const")])) | weird_text
        t = p.get("type")
        if t == "number":
            return st.floats() | st.integers() | weird_text
        if t == "integer":
            return st.integers() | weird_text
        if t == "string":
            return weird_text
        return json_values

    return st.fixed_dictionaries({k: field(v) for k, v in props.items()},
                                 optional={"extra": json_values})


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


def test_fuzzed_http_api_never_answers_5xx(fuzz_console):
    c = fuzz_console
    spec = c.http.get("/openapi.json").json()
    components = spec.get("components", {}).get("schemas", {})
    ops = [(m.upper(), path, op) for path, item in spec["paths"].items() for m, op in item.items()]
    assert len(ops) >= 15, [o[:2] for o in ops]
    sid = c.state()["session_id"]
    sent: list[tuple[str, str, int]] = []

    @settings(max_examples=N_REQUESTS, deadline=None, derandomize=True, database=None,
              suppress_health_check=list(HealthCheck))
    @given(st.data())
    def one_request(data):
        method, template, op = data.draw(st.sampled_from(ops))
        if data.draw(st.integers(0, 9)) == 0:  # now and then, a method the route does not take
            method = data.draw(st.sampled_from(["GET", "POST", "PUT", "DELETE", "PATCH"]))
        path = template
        for p in op.get("parameters", []):
            if p["in"] == "path":
                value = data.draw(st.one_of(st.just(sid), st.integers(-5, 50).map(str), numbers.map(str), weird_text))
                path = path.replace("{" + p["name"] + "}", quote(str(value), safe="") or "x")
        query = {p["name"]: data.draw(st.one_of(weird_text, numbers.map(str), st.booleans().map(str)))
                 for p in op.get("parameters", []) if p["in"] == "query" and data.draw(st.booleans())}
        if data.draw(st.booleans()):
            query[data.draw(st.text(min_size=1, max_size=8))] = data.draw(weird_text)
        kind = data.draw(st.sampled_from(["schema", "json", "raw", "none"]))
        content = None
        headers = {"content-type": data.draw(st.sampled_from(["application/json", "text/plain", "application/x-www-"
                                                              "form-urlencoded", "multipart/form-data"]))}
        body_schema = op.get("requestBody", {}).get("content", {}).get("application/json", {}).get("schema")
        if kind == "schema" and body_schema:
            body = data.draw(_schema_body(body_schema, components))
            content = json.dumps(body, allow_nan=True).encode()  # NaN / Infinity as bare tokens too
        elif kind == "json":
            content = json.dumps(data.draw(json_values)).encode()
        elif kind == "raw":
            content = data.draw(st.binary(max_size=300))
        if data.draw(st.integers(0, 4)) == 0:
            headers["x-askhelp-token"] = data.draw(st.text(st.characters(min_codepoint=32, max_codepoint=126),
                                                           max_size=80))
        r = c.http.request(method, path, params=query, content=content, headers=headers)
        sent.append((method, path, r.status_code))
        assert r.status_code < 500, (method, path, query, content, r.status_code, r.text[:500])

    one_request()
    assert len(sent) >= 500
    assert c.http.get("/api/health").status_code == 200  # and the server is still up
    codes = {code for _, _, code in sent}
    assert {200, 404, 422} <= codes, codes  # the fuzz reached real handlers, not only the router


def test_bad_websocket_messages_get_an_error_and_hurt_no_one_else(fuzz_console):
    from websockets.sync.client import connect

    c = fuzz_console
    url = f"ws://127.0.0.1:{c.port}/ws"
    with connect(url, max_size=2**22) as bad, connect(url) as good:
        json.loads(good.recv())  # the state push
        json.loads(bad.recv())
        replies = []
        for msg in ["not json", "[1, 2]", json.dumps({"type": "dance"}), "x" * 100_000, b"\x00\x01binary",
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
