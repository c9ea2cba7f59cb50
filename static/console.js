// askhelp console: operator input (keyboard, gamepad) and session controls.
// The viser page shows the frame and HUD; this script talks to the FastAPI server,
// which checks the driving token and refuses input unless help is requested.
(function () {
  "use strict";
  const cfg = window.ASKHELP || {};
  // The page's inline head script has already pointed viser at its server (?websocket=).
  const params = new URLSearchParams(window.location.search);
  const token = params.get("token") || "";
  // The key map and the step-rate bounds are the server's (app/console/keymap.py and
  // app/console/settings.py), served in window.ASKHELP: the side panel's key table and
  // the API's limits come from the same definitions.
  const KEYMAP = cfg.keymap;
  const RATE = cfg.stepRate;
  const REPEAT_MS = KEYMAP.repeatMs; // a held key or stick repeats its action this often
  const KEYS = {};
  for (const binding of KEYMAP.bindings) for (const code of binding.keys) KEYS[code] = binding.action;
  const HAND_BACK = "hand_back";
  for (const code of KEYMAP.handBack.keys) KEYS[code] = HAND_BACK;
  let takeoverSince = null; // when the open takeover began, by this page's clock
  let state = {};
  let socket = null;

  // -- panel ------------------------------------------------------------------
  const panel = document.createElement("div");
  panel.id = "askhelp-panel";
  panel.innerHTML = `
    <div id="askhelp-mode" data-mode="idle">connecting…</div>
    <div id="askhelp-note"></div>
    <div id="askhelp-error" hidden></div>
    <div class="askhelp-row">
      <button id="askhelp-start">Start</button>
      <button id="askhelp-pause">Pause</button>
      <button id="askhelp-resume">Resume</button>
      <button id="askhelp-skip">Next episode</button>
      <button id="askhelp-handback">Hand back (R)</button>
    </div>
    <label class="askhelp-row">autonomous rate
      <input id="askhelp-rate" type="range">
      <span id="askhelp-rate-value"></span>/s
    </label>
    <div class="askhelp-row"><a id="askhelp-csv" href="/api/episodes.csv" download>Download episodes CSV</a></div>
    <div id="askhelp-summary"></div>`;
  const rateInput = panel.querySelector("#askhelp-rate");
  // min and max before the value: a range input clamps its value to the bounds it has then.
  Object.assign(rateInput, { min: RATE.min, max: RATE.max, step: RATE.step, value: RATE.default });
  panel.querySelector("#askhelp-rate-value").textContent = RATE.default;
  document.addEventListener("DOMContentLoaded", () => document.body.appendChild(panel));

  function note(text) {
    const el = panel.querySelector("#askhelp-note");
    el.textContent = text;
    clearTimeout(note.t);
    note.t = setTimeout(() => { el.textContent = ""; }, 1500);
  }

  function render() {
    const mode = panel.querySelector("#askhelp-mode");
    const m = state.status === "running" ? (state.help_requested ? "help" : "autonomous") : (state.status || "idle");
    mode.dataset.mode = m;
    const take = state.takeover || {};
    const sustained = take.mode && take.mode !== "per-step";
    if (take.open && takeoverSince === null) takeoverSince = performance.now();
    if (!take.open) takeoverSince = null;
    const held = takeoverSince === null ? "" : ` · ${((performance.now() - takeoverSince) / 1000).toFixed(0)} s`;
    const ended = take.last_released_by ? ` (last takeover ended by the ${take.last_released_by})` : "";
    mode.textContent = {
      help: sustained ? `HELP REQUESTED — you drive · R hands back${held}` : "HELP REQUESTED: you drive",
      autonomous: "ROBOT DRIVING: input is ignored" + (sustained ? ended : ""),
      paused: "PAUSED", idle: "READY: press Start", finished: "SESSION FINISHED", stopped: "SESSION STOPPED",
    }[m] || m;
    document.body.dataset.askhelpMode = m;
    // A failed session loop stays on screen (unlike a note): the session cannot go on.
    const error = panel.querySelector("#askhelp-error");
    error.hidden = !state.error;
    error.textContent = state.error ? `session stopped by an error: ${state.error}` : "";
    if (state.may_drive === false) {
      panel.querySelector("#askhelp-note").textContent = "watching only: open the link with the token to drive";
    }
    const last = state.last_episode;
    panel.querySelector("#askhelp-summary").textContent = last
      ? `last episode ${last.episode_id}: ${last.success ? "success" : "failure"}, SPL ${(+last.spl).toFixed(2)}, ` +
        `${last.steps} steps (${last.human_steps} yours)` : "";
    const rate = panel.querySelector("#askhelp-rate");
    if (state.step_rate_hz && document.activeElement !== rate) {
      rate.value = state.step_rate_hz;
      panel.querySelector("#askhelp-rate-value").textContent = state.step_rate_hz;
    }
    if (token) panel.querySelector("#askhelp-csv").href = "/api/episodes.csv?token=" + encodeURIComponent(token);
  }

  // -- server ---------------------------------------------------------------------
  function connect() {
    const proto = window.location.protocol === "https:" ? "wss" : "ws";
    socket = new WebSocket(`${proto}://${window.location.host}/ws` + (token ? `?token=${encodeURIComponent(token)}` : ""));
    socket.onmessage = (ev) => {
      const msg = JSON.parse(ev.data);
      if (msg.type === "ignored") { note(msg.detail || "input ignored: the robot is driving"); return; }
      if (msg.type === "error") { note(msg.detail); return; }
      if (msg.type === "ack") return;
      if (msg.type === "handed_back") { note("control handed back to the robot"); return; }
      state = msg;
      window.askhelpState = state;
      render();
    };
    socket.onclose = () => setTimeout(connect, 1000);
  }
  connect();

  async function call(method, path, body) {
    const headers = { "content-type": "application/json" };
    if (token) headers["x-askhelp-token"] = token;
    const res = await fetch(path, { method, headers, body: body ? JSON.stringify(body) : undefined });
    if (!res.ok) note((await res.json().catch(() => ({}))).detail || res.statusText);
  }
  panel.addEventListener("click", (ev) => {
    const id = ev.target && ev.target.id;
    if (id === "askhelp-start") call("POST", "/api/session/start");
    if (id === "askhelp-pause") call("POST", "/api/session/pause");
    if (id === "askhelp-resume") call("POST", "/api/session/resume");
    if (id === "askhelp-skip") call("POST", "/api/session/skip");
    if (id === "askhelp-handback") send(HAND_BACK);
  });
  panel.addEventListener("change", (ev) => {
    if (ev.target.id === "askhelp-rate") {
      panel.querySelector("#askhelp-rate-value").textContent = ev.target.value;
      call("PUT", "/api/session/step-rate", { hz: parseFloat(ev.target.value) });
    }
  });

  function send(action) {
    if (action === HAND_BACK) {
      if (!(state.takeover && state.takeover.open)) { note("nothing to hand back: no takeover is open"); return; }
      if (socket && socket.readyState === 1) socket.send(JSON.stringify({ type: "hand_back" }));
      return;
    }
    if (!state.help_requested) { note("input ignored: the robot is driving"); return; }
    if (socket && socket.readyState === 1) socket.send(JSON.stringify({ type: "action", action }));
  }
  // The takeover's running time, between the server's pushes.
  setInterval(() => { if (takeoverSince !== null) render(); }, 500);

  // -- keyboard: one action per press, repeating while held ------------------------------
  const held = {};
  window.addEventListener("keydown", (ev) => {
    const action = KEYS[ev.code];
    if (!action) return;
    ev.preventDefault();
    if (ev.repeat || held[ev.code]) return;
    send(action);
    if (action === HAND_BACK) return; // once per press: handing back twice means nothing
    held[ev.code] = setInterval(() => send(action), REPEAT_MS);
  }, true);
  window.addEventListener("keyup", (ev) => {
    if (held[ev.code]) { clearInterval(held[ev.code]); delete held[ev.code]; }
  }, true);
  window.addEventListener("blur", () => { for (const k in held) { clearInterval(held[k]); delete held[k]; } });

  // -- gamepad (standard mapping): the served buttons and left-stick directions ----------------
  const padLast = {};
  function padAction(pad) {
    if (KEYMAP.handBack.buttons.some((i) => pad.buttons[i] && pad.buttons[i].pressed)) return HAND_BACK;
    // Bindings come in precedence order: the first one given wins.
    for (const binding of KEYMAP.bindings) {
      if (binding.buttons.some((i) => pad.buttons[i] && pad.buttons[i].pressed)) return binding.action;
      const stick = binding.stick;
      if (stick && stick.direction * (pad.axes[stick.axis] || 0) > KEYMAP.stickThreshold) return binding.action;
    }
    return null;
  }
  function pollPads() {
    const pads = navigator.getGamepads ? navigator.getGamepads() : [];
    for (const pad of pads) {
      if (!pad) continue;
      const action = padAction(pad);
      const last = padLast[pad.index] || { action: null, at: 0 };
      const now = performance.now();
      const repeats = action !== HAND_BACK;
      if (action && (action !== last.action || (repeats && now - last.at >= REPEAT_MS))) {
        send(action);
        padLast[pad.index] = { action, at: now };
      } else if (!action) {
        padLast[pad.index] = { action: null, at: 0 };
      }
    }
  }
  setInterval(pollPads, 30);
})();
