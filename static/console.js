// askhelp console: operator input (keyboard, gamepad) and session controls.
// The viser page shows the frame and HUD; this script talks to the FastAPI server,
// which checks the driving token and refuses input unless help is requested.
(function () {
  "use strict";
  const cfg = window.ASKHELP || {};
  // The page's inline head script has already pointed viser at its server (?websocket=).
  const params = new URLSearchParams(window.location.search);
  const token = params.get("token") || "";
  const REPEAT_MS = 250; // a held key or stick repeats one action every 250 ms
  const KEYS = {
    ArrowUp: "move_forward", KeyW: "move_forward",
    ArrowLeft: "turn_left", KeyA: "turn_left",
    ArrowRight: "turn_right", KeyD: "turn_right",
    Space: "stop", Enter: "stop",
  };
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
    </div>
    <label class="askhelp-row">autonomous rate
      <input id="askhelp-rate" type="range" min="0.5" max="15" step="0.5" value="4">
      <span id="askhelp-rate-value">4</span>/s
    </label>
    <div class="askhelp-row"><a id="askhelp-csv" href="/api/episodes.csv" download>Download episodes CSV</a></div>
    <div id="askhelp-summary"></div>`;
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
    mode.textContent = {
      help: "HELP REQUESTED: you drive",
      autonomous: "ROBOT DRIVING: input is ignored",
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
      if (msg.type === "ignored") { note("input ignored: the robot is driving"); return; }
      if (msg.type === "error") { note(msg.detail); return; }
      if (msg.type === "ack") return;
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
  });
  panel.addEventListener("change", (ev) => {
    if (ev.target.id === "askhelp-rate") {
      panel.querySelector("#askhelp-rate-value").textContent = ev.target.value;
      call("PUT", "/api/session/step-rate", { hz: parseFloat(ev.target.value) });
    }
  });

  function send(action) {
    if (!state.help_requested) { note("input ignored: the robot is driving"); return; }
    if (socket && socket.readyState === 1) socket.send(JSON.stringify({ type: "action", action }));
  }

  // -- keyboard: one action per press, repeating while held ------------------------------
  const held = {};
  window.addEventListener("keydown", (ev) => {
    const action = KEYS[ev.code];
    if (!action) return;
    ev.preventDefault();
    if (ev.repeat || held[ev.code]) return;
    send(action);
    held[ev.code] = setInterval(() => send(action), REPEAT_MS);
  }, true);
  window.addEventListener("keyup", (ev) => {
    if (held[ev.code]) { clearInterval(held[ev.code]); delete held[ev.code]; }
  }, true);
  window.addEventListener("blur", () => { for (const k in held) { clearInterval(held[k]); delete held[k]; } });

  // -- gamepad (standard mapping): d-pad / left stick, button 0 for stop ---------------------
  const padLast = {};
  function padAction(pad) {
    const b = (i) => pad.buttons[i] && pad.buttons[i].pressed;
    const ax = pad.axes[0] || 0, ay = pad.axes[1] || 0;
    if (b(0)) return "stop";
    if (b(12) || ay < -0.5) return "move_forward";
    if (b(14) || ax < -0.5) return "turn_left";
    if (b(15) || ax > 0.5) return "turn_right";
    return null;
  }
  function pollPads() {
    const pads = navigator.getGamepads ? navigator.getGamepads() : [];
    for (const pad of pads) {
      if (!pad) continue;
      const action = padAction(pad);
      const last = padLast[pad.index] || { action: null, at: 0 };
      const now = performance.now();
      if (action && (action !== last.action || now - last.at >= REPEAT_MS)) {
        send(action);
        padLast[pad.index] = { action, at: now };
      } else if (!action) {
        padLast[pad.index] = { action: null, at: 0 };
      }
    }
  }
  setInterval(pollPads, 30);
})();
