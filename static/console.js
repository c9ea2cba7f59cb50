// askhelp console: operator input (keyboard, gamepad), session controls, and the aids
// that make a help request noticed (a chime, the tab's title and icon, a desktop
// notification; which are on comes with the state: the protocol's operator_aids).
// The viser page shows the frame and HUD; this script talks to the FastAPI server,
// which checks the page's right (its session cookie, where a token is needed) and refuses
// input unless help is requested, or when it acted on a view the robot has since left on
// its own (each action names the frame the page was last shown). With
// several robots it also lays out a tile per robot beside the large view (each its column
// of viser's strip of tiles) and moves the operator between robots (Tab,
// a gamepad shoulder button, a click on a tile).
(function () {
  "use strict";
  const cfg = window.ASKHELP || {};
  // The page's inline head script has already pointed viser at the console's /viser
  // (?websocket=). No token is read here: the first visit with ?token= traded it for an
  // HttpOnly session cookie, which the browser sends with this page's own requests.
  // The key map and the step-rate bounds are the server's (app/console/web/keymap.py and
  // app/console/settings.py), served in window.ASKHELP: the side panel's key table and
  // the API's limits come from the same definitions.
  const KEYMAP = cfg.keymap;
  const RATE = cfg.stepRate;
  const REPEAT_MS = KEYMAP.repeatMs; // a held key or stick repeats its action this often
  const KEYS = {};
  for (const binding of KEYMAP.bindings) for (const code of binding.keys) KEYS[code] = binding.action;
  const HAND_BACK = "hand_back";
  for (const code of KEYMAP.handBack.keys) KEYS[code] = HAND_BACK;
  const TAKE_NEXT = "take_next"; // a fleet only: the next robot in the help queue
  const TAKE_KEYS = new Set(KEYMAP.takeNext.keys);
  let takeoverSince = null; // when the open takeover began, by this page's clock
  let state = {};
  let socket = null;
  let serverSkew = 0; // this page's clock minus the server's, in seconds (from each push's sent_at)
  let onRobot = null; // the robot this page's input goes to, as it was last told (a push, or a Tab's answer)
  const isFleet = () => !!(state.robots && state.robots.length > 1);
  // Who this page's operator is: ?operator=NAME (none: the console's one operator). Every
  // page of one name is the same person; the name goes with the socket and the page's calls.
  const OPERATOR = new URLSearchParams(window.location.search).get("operator") || "";
  const asOperator = (path) => OPERATOR ? `${path}${path.includes("?") ? "&" : "?"}operator=${encodeURIComponent(OPERATOR)}` : path;
  let refusedOperator = false;

  // -- panel ------------------------------------------------------------------
  const panel = document.createElement("div");
  panel.id = "askhelp-panel";
  panel.innerHTML = `
    <div id="askhelp-mode" data-mode="idle">connecting…</div>
    <div id="askhelp-note"></div>
    <div id="askhelp-error" hidden></div>
    <div id="askhelp-stale" hidden></div>
    <div class="askhelp-row">
      <button id="askhelp-start">Start</button>
      <button id="askhelp-pause">Pause</button>
      <button id="askhelp-resume">Resume</button>
      <button id="askhelp-skip">Next episode</button>
      <button id="askhelp-handback">Hand back (R)</button>
      <button id="askhelp-mute" hidden></button>
      <button id="askhelp-keys-button" title="show the keys (?)">Keys (?)</button>
    </div>
    <label class="askhelp-row">autonomous rate
      <input id="askhelp-rate" type="range">
      <span id="askhelp-rate-value"></span>/s
    </label>
    <div class="askhelp-row">operator <b id="askhelp-operator"></b>
      <button id="askhelp-rename" title="join as another operator">change</button></div>
    <div class="askhelp-row"><a id="askhelp-csv" href="/api/episodes.csv" download>Download episodes CSV</a>
      <a id="askhelp-steps-csv" href="/api/steps.csv" download>steps CSV</a></div>
    <div id="askhelp-summary"></div>
    <div id="askhelp-target" hidden></div>`;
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
    const fleet = isFleet();
    const which = fleet ? ` robot ${+state.robot}` : "";
    const queue = state.queue || [];
    const next = fleet && queue.length ? ` · Tab: robot ${+queue[0]} asks` + (queue.length > 1 ? ` (+${queue.length - 1})` : "") : "";
    mode.textContent = ({
      help: sustained ? `HELP REQUESTED — you drive${which} · R hands back${held}` : `HELP REQUESTED: you drive${which}`,
      autonomous: (fleet ? `ROBOT ${+state.robot} DRIVING: input is ignored` : "ROBOT DRIVING: input is ignored") +
        (sustained ? ended : ""),
      paused: "PAUSED", idle: "READY: press Start", finished: "SESSION FINISHED", stopped: "SESSION STOPPED",
    }[m] || m) + (m === "help" || m === "autonomous" ? next : "");
    document.body.dataset.askhelpMode = m;
    // A failed session loop stays on screen (unlike a note): the session cannot go on.
    const error = panel.querySelector("#askhelp-error");
    error.hidden = !state.error;
    error.textContent = state.error ? `session stopped by an error: ${state.error}` : "";
    if (state.may_drive === false) {
      panel.querySelector("#askhelp-note").textContent = "watching only: open the driving link to drive";
    }
    const me = panel.querySelector("#askhelp-operator");
    const others = (state.operator_names || []).filter((n) => n !== state.operator);
    const who = (state.operator || "") + (others.length ? ` (also here: ${others.join(", ")})` : "");
    if (me.textContent !== who) me.textContent = who;
    const last = state.last_episode;
    panel.querySelector("#askhelp-summary").textContent = last
      ? `last episode ${last.episode_id}: ${last.success ? "success" : "failure"}, SPL ${(+last.spl).toFixed(2)}, ` +
        `${last.steps} steps (${last.human_steps} yours)` : "";
    renderTarget();
    const rate = panel.querySelector("#askhelp-rate");
    if (state.step_rate_hz && document.activeElement !== rate) {
      rate.value = state.step_rate_hz;
      panel.querySelector("#askhelp-rate-value").textContent = state.step_rate_hz;
    }
    // Written only when it changes: render() runs on every pushed state, just as a new
    // frame arrives, and a rewritten label makes the browser lay the panel out again.
    const mute = panel.querySelector("#askhelp-mute");
    const muteLabel = chime.muted ? "Sound: muted (M)" : "Sound: on (M)";
    if (mute.hidden !== !aid("sound")) mute.hidden = !aid("sound");
    if (mute.textContent !== muteLabel) mute.textContent = muteLabel;
    takeRow.hidden = !fleet;
    renderTiles();
    noticeRequest();
  }

  // An adaptive gate's success target (app/console/robot/success_target.py): the target, the
  // success so far with its interval, and whether the robot asks more or less than it began.
  function renderTarget() {
    const el = panel.querySelector("#askhelp-target");
    const c = state.calibration;
    const fmt = (x) => (typeof x === "number" ? x.toFixed(2) : "—");
    let text = "";
    if (c && typeof c.target === "number") {
      const so = c.episodes ? `success ${fmt(c.success)} [${fmt(c.success_lo)}, ${fmt(c.success_hi)}] over ` +
        `${+c.episodes} episode${c.episodes === 1 ? "" : "s"}` : "no episode finished yet";
      const next = typeof c.next_target === "number" && Math.abs(c.next_target - c.target) > 1e-9
        ? ` (${fmt(c.next_target)} from the next episode)` : "";
      text = `target ${fmt(c.target)}${next} · ${so} · asking ${c.asking}`;
    }
    if (el.hidden !== !text) el.hidden = !text;
    if (el.textContent !== text) el.textContent = text;
    el.dataset.target = c && typeof c.target === "number" ? String(c.target) : "";
  }

  // -- a fleet: a tile per robot, beside the large view -------------------------------------
  // Each tile is this script's box (its caption written with textContent only) showing
  // that robot's view: its column of viser's strip of every robot's tile, which viser makes
  // after the large view's image (app/console/web/viser_page.py).
  const tiles = document.createElement("div");
  tiles.id = "askhelp-tiles";
  tiles.hidden = true;
  document.addEventListener("DOMContentLoaded", () => document.body.appendChild(tiles));
  let tileKey = "";
  function renderTiles() {
    const robots = isFleet() ? state.robots : [];
    tiles.hidden = !robots.length;
    document.body.dataset.askhelpFleet = robots.length ? String(robots.length) : "";
    const key = robots.map((r) => `${+r.robot}:${r.session_id}`).join(",");
    const rebuilt = key !== tileKey;
    if (rebuilt) {
      tileKey = key;
      tiles.replaceChildren();
      for (const r of robots) {
        const tile = document.createElement("div");
        tile.className = "askhelp-tile";
        tile.dataset.robot = String(+r.robot);
        const view = document.createElement("div");
        view.className = "askhelp-tile-view";
        view.dataset.askhelpTile = String(+r.robot);
        const title = document.createElement("div");
        title.className = "askhelp-tile-title";
        const detail = document.createElement("div");
        detail.className = "askhelp-tile-detail";
        tile.append(view, title, detail);
        tiles.appendChild(tile);
      }
    }
    for (const r of robots) captionTile(r);
    // Placing reads the layout: only when the tiles were rebuilt or an image is not placed yet
    // (viser's new images are placed by the observer below, a resize or a scroll by theirs).
    if (rebuilt || document.querySelector('img[src^="blob:"]:not([data-askhelp-view]):not([data-askhelp-strip])')) {
      placeImages();
    }
  }
  function waitedSeconds(r) {
    if (!r.waiting || typeof r.waiting_since !== "number") return null;
    return Math.max(0, Date.now() / 1000 - serverSkew - r.waiting_since);
  }
  function captionTile(r) {
    const tile = tiles.querySelector(`.askhelp-tile[data-robot="${+r.robot}"]`);
    if (!tile) return;
    const waited = waitedSeconds(r);
    const status = r.status === "idle" ? "ready" : r.status !== "running" ? r.status
      : r.driven ? (r.help_requested ? "you drive" : "driving · yours")
      : r.driven_by ? (r.help_requested ? `${r.driven_by} drives` : `driving · ${r.driven_by}'s`)
      : waited !== null ? `asks · waiting ${waited.toFixed(0)} s` : r.help_requested ? "asks" : "driving";
    const distance = typeof r.distance_to_goal === "number" ? ` · ${r.distance_to_goal.toFixed(1)} m to goal` : "";
    const title = `robot ${+r.robot} · ${status}`;
    // A robot whose session broke (its process killed, say) says why on its tile: the others go on.
    const detail = r.error ? `stopped: ${r.error}` : `episode ${Math.max(1, +r.episode_number || 0)}/${+r.episodes_total || 0}${distance}`;
    const title_el = tile.querySelector(".askhelp-tile-title"), detail_el = tile.querySelector(".askhelp-tile-detail");
    if (title_el.textContent !== title) title_el.textContent = title;
    if (detail_el.textContent !== detail) detail_el.textContent = detail;
    const flags = { driven: String(!!r.driven), drivenBy: r.driven_by || "", waiting: String(!!r.waiting), mode: r.status === "running" ? r.mode : r.status };
    for (const [k, v] of Object.entries(flags)) if (tile.dataset[k] !== v) tile.dataset[k] = v;
  }
  function placeImages() {
    // viser's images in the order it made them: the large view, then (a fleet) the strip of
    // every robot's tile side by side, which each tile's box shows its own column of.
    const imgs = Array.from(document.querySelectorAll('img[src^="blob:"]'));
    if (!imgs.length) return;
    if (imgs[0].dataset.askhelpView !== "large") imgs[0].dataset.askhelpView = "large";
    if (!watched.has(imgs[0])) {
      watched.add(imgs[0]);
      new MutationObserver(releaseTiles).observe(imgs[0], { attributes: true, attributeFilter: ["src"] });
    }
    const strip = imgs[1];
    if (!strip) return;
    if (strip.dataset.askhelpStrip !== "1") strip.dataset.askhelpStrip = "1";
    if (!watched.has(strip)) {
      watched.add(strip);
      new MutationObserver(showStrip).observe(strip, { attributes: true, attributeFilter: ["src"] });
    }
    showStrip();
  }
  // Each tile's box shows its column of the strip: one image decoded per batch of tiles.
  // The operator's frame goes first: from an input until the large view's next frame (at
  // most TILE_HOLD_MS), a new strip waits, so its decoding and painting never delay the frame
  // the operator is waiting for; it is shown the moment that frame is.
  const watched = new WeakSet();
  const TILE_HOLD_MS = 200;
  let holdTilesUntil = 0, heldStrip = 0;
  function holdTiles() { holdTilesUntil = performance.now() + TILE_HOLD_MS; }
  function releaseTiles() {
    if (!holdTilesUntil) return;
    holdTilesUntil = 0;
    if (heldStrip) { clearTimeout(heldStrip); heldStrip = 0; setTimeout(showStrip, 0); }
  }
  function showStrip() {
    const wait = holdTilesUntil - performance.now();
    if (wait > 0) {
      if (!heldStrip) heldStrip = setTimeout(() => { heldStrip = 0; holdTilesUntil = 0; showStrip(); }, wait);
      return;
    }
    const strip = document.querySelector('img[data-askhelp-strip]');
    if (!strip || !strip.src) return;
    const boxes = Array.from(tiles.querySelectorAll(".askhelp-tile-view"));
    const n = boxes.length, url = `url("${strip.src}")`;
    boxes.forEach((box, i) => {
      if (box.style.backgroundImage !== url) box.style.backgroundImage = url;
      const size = `${n * 100}% 100%`, at = n > 1 ? `${(i * 100) / (n - 1)}% 0%` : "0% 0%";
      if (box.style.backgroundSize !== size) box.style.backgroundSize = size;
      if (box.style.backgroundPosition !== at) box.style.backgroundPosition = at;
    });
  }
  // viser may make or replace an image at any time: place it at once, before it is painted.
  const hasImage = (n) => n.nodeType === 1 && (n.tagName === "IMG" || !!n.querySelector("img"));
  new MutationObserver((records) => {
    if (isFleet() && records.some((rec) => Array.from(rec.addedNodes).some(hasImage))) placeImages();
  }).observe(document.documentElement, { subtree: true, childList: true });
  // A tile (or the view over it) takes that robot.
  document.addEventListener("click", (ev) => {
    const t = ev.target;
    if (!t || !t.closest) return;
    const img = t.dataset && t.dataset.askhelpTile;
    const tile = img ? null : t.closest("#askhelp-tiles .askhelp-tile");
    const robot = img || (tile && tile.dataset.robot);
    if (robot) take(parseInt(robot, 10));
  });
  // Waiting times tick between the server's pushes.
  setInterval(() => { if (isFleet()) for (const r of state.robots) captionTile(r); }, 500);

  function take(robot) {
    if (state.may_drive === false) { note("watching only: open the driving link to drive"); return; }
    if (socket && socket.readyState === 1) {
      socket.send(JSON.stringify(robot === undefined ? { type: "take" } : { type: "take", robot }));
    }
  }

  // -- noticing a help request: chime, tab title and icon, desktop notification --------------
  // Each runs only if the episode's operator aids have it on, and only on a page that may
  // drive: a watcher cannot answer.
  const CHIME_REPEAT_MS = 4000; // an unanswered request chimes again this often
  const QUIET_AFTER_ANSWER_MS = 3000; // a request this soon after the operator acted does not chime:
  // they are at the keys (per-step help asks again right after each answer)
  const HELP_TITLE = "(!) HELP REQUESTED · askhelp console";
  const HELP_ICON = "data:image/svg+xml," + encodeURIComponent(
    "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 32 32'><circle cx='16' cy='16' r='15' fill='rgb(40,110,255)'/>" +
    "<rect x='14' y='6' width='4' height='13' rx='2' fill='white'/><circle cx='16' cy='24.5' r='2.5' fill='white'/></svg>");
  // The operator's choices are kept in the browser; a page that may not store (a sandboxed
  // frame, some private modes) still works, it only forgets them.
  const stored = (key) => { try { return window.localStorage.getItem(key); } catch (e) { return null; } };
  const store = (key, value) => { try { window.localStorage.setItem(key, value); } catch (e) { /* forgotten */ } };
  const chime = { ctx: null, voices: [], repeat: null, muted: stored("askhelp-muted") === "1" };
  const request = { pending: false, answered: false, lastAnswer: -Infinity, calm: null, blink: null, notice: null,
                    waiting: 0 };

  function aid(name) { return !!(state.operator_aids && state.operator_aids[name]) && state.may_drive !== false; }

  function audio() {
    // Browsers let a page's audio start only after the person interacted with it: the
    // context is made on the first press or click and may play from then on. It is kept
    // suspended between chimes: a running context keeps an audio thread busy, which on a
    // loaded machine is time taken from the frames.
    const AC = window.AudioContext || window.webkitAudioContext;
    if (!AC) return null;
    if (!chime.ctx) {
      chime.ctx = new AC();
      chime.ctx.suspend().catch(() => {});
    }
    return chime.ctx;
  }
  function playChime() {
    const ctx = audio();
    if (!ctx || chime.muted) return;
    const go = () => { if (ctx.state === "running" && !chime.muted && request.pending) sound(ctx); };
    if (ctx.state === "running") go(); else ctx.resume().then(go, () => {});
  }
  function sound(ctx) {
    const t = ctx.currentTime;
    for (const [freq, at] of [[880, 0], [1320, 0.15]]) { // a rising two-tone, 0.45 s
      const osc = ctx.createOscillator(), gain = ctx.createGain();
      osc.type = "sine";
      osc.frequency.value = freq;
      gain.gain.setValueAtTime(0.0001, t + at);
      gain.gain.exponentialRampToValueAtTime(0.3, t + at + 0.02);
      gain.gain.exponentialRampToValueAtTime(0.0001, t + at + 0.3);
      osc.connect(gain).connect(ctx.destination);
      osc.onended = () => {
        chime.voices = chime.voices.filter((v) => v !== osc);
        if (!chime.voices.length && ctx.state === "running") ctx.suspend().catch(() => {});
      };
      osc.start(t + at);
      osc.stop(t + at + 0.32);
      chime.voices.push(osc);
    }
  }
  function silence() {
    clearInterval(chime.repeat);
    chime.repeat = null;
    for (const osc of chime.voices) { try { osc.stop(); } catch (e) { /* not started yet */ } }
    chime.voices = [];
  }

  function iconLink() {
    let link = document.querySelector("link[rel~='icon']");
    if (!link) { link = document.createElement("link"); link.rel = "icon"; document.head.appendChild(link); }
    return link;
  }
  function titleOn() {
    if (request.calm === null) request.calm = { title: document.title, icon: iconLink().href };
    document.title = HELP_TITLE;
    iconLink().href = HELP_ICON;
    // In a tab strip a changing title catches the eye where a steady one does not.
    clearInterval(request.blink);
    request.blink = setInterval(() => {
      document.title = document.hidden && document.title === HELP_TITLE ? request.calm.title : HELP_TITLE;
    }, 1000);
  }
  function titleOff() {
    clearInterval(request.blink);
    request.blink = null;
    if (request.calm === null) return;
    document.title = request.calm.title;
    iconLink().href = request.calm.icon;
    request.calm = null;
  }

  function askNotificationOnce() {
    // The browser's permission prompt, at most once per browser: after that the choice is the operator's.
    if (!aid("notification") || !("Notification" in window) || Notification.permission !== "default") return;
    if (stored("askhelp-notification-asked")) return;
    store("askhelp-notification-asked", "1");
    Notification.requestPermission().catch(() => {});
  }
  function notifyOn() {
    if (!("Notification" in window) || Notification.permission !== "granted") return;
    if (!document.hidden && document.hasFocus()) return; // the page itself is in front of the operator
    const n = new Notification("askhelp: help requested", {
      body: `The robot asks you to drive (episode ${+state.episode_number || 0} of ${+state.episodes_total || 0}).`,
      tag: "askhelp-help", requireInteraction: true });
    n.onclick = () => { window.focus(); n.close(); };
    request.notice = n;
  }
  function notifyOff() {
    if (request.notice) request.notice.close();
    request.notice = null;
  }

  function noticeRequest() {
    // With several robots a request is pending while the robot the operator is on asks or
    // any other waits; one more robot joining the queue chimes again.
    const waitingNow = (state.queue || []).length;
    const pending = (state.status === "running" && !!state.help_requested || waitingNow > 0) && state.may_drive !== false;
    const more = pending && request.pending && waitingNow > request.waiting;
    request.waiting = waitingNow;
    if (more && aid("sound") && performance.now() - request.lastAnswer > QUIET_AFTER_ANSWER_MS) playChime();
    if (pending === request.pending) return;
    request.pending = pending;
    if (pending) {
      request.answered = false;
      if (aid("sound") && performance.now() - request.lastAnswer > QUIET_AFTER_ANSWER_MS) {
        playChime();
        chime.repeat = setInterval(() => { if (!request.answered) playChime(); }, CHIME_REPEAT_MS);
      }
      if (aid("title")) titleOn();
      if (aid("notification")) notifyOn();
    } else {
      silence();
      titleOff();
      notifyOff();
    }
  }
  function answered() {
    request.answered = true;
    request.lastAnswer = performance.now();
    clearInterval(chime.repeat);
    chime.repeat = null;
  }
  function toggleMute() {
    chime.muted = !chime.muted;
    store("askhelp-muted", chime.muted ? "1" : "0");
    if (chime.muted) for (const osc of chime.voices) { try { osc.stop(); } catch (e) { /* not started */ } }
    note(chime.muted ? "help chime muted" : "help chime on");
    render();
  }
  // The first press or click anywhere unlocks the page's audio and asks for notifications (once).
  for (const type of ["pointerdown", "keydown"]) {
    window.addEventListener(type, () => { if (aid("sound")) audio(); askNotificationOnce(); }, true);
  }

  // -- the keys overlay (?) -------------------------------------------------------------------
  let takeRow = null;
  const overlay = document.createElement("div");
  overlay.id = "askhelp-keys";
  overlay.hidden = true;
  (function buildOverlay() {
    // Built from the served key map with textContent only: nothing is parsed as HTML.
    const add = (parent, tag, text, cls) => {
      const el = document.createElement(tag);
      if (text !== undefined) el.textContent = text;
      if (cls) el.className = cls;
      parent.appendChild(el);
      return el;
    };
    add(overlay, "h2", "Keys");
    add(overlay, "p", `While help is requested: one action per press; held keys repeat every ${REPEAT_MS} ms.`);
    const table = add(overlay, "table");
    const head = add(table, "tr");
    for (const h of ["", "keyboard", "gamepad"]) add(head, "th", h);
    const rows = KEYMAP.bindings.concat([KEYMAP.handBack, KEYMAP.takeNext]);
    for (const b of rows) {
      const tr = add(table, "tr");
      add(tr, "td", b.label);
      add(tr, "td", b.keyNames.join(" or "), "askhelp-key");
      add(tr, "td", b.gamepadNames.join(" / "));
      if (b === KEYMAP.takeNext) { tr.hidden = true; takeRow = tr; } // shown with several robots
    }
    const more = [["mute the help chime", KEYMAP.mute.keyNames.join(" or ")], ["show or hide these keys", KEYMAP.overlayKey]];
    for (const [label, keys] of more) {
      const tr = add(table, "tr");
      add(tr, "td", label);
      add(tr, "td", keys, "askhelp-key");
      add(tr, "td", "");
    }
    add(overlay, "p", `${KEYMAP.overlayKey} or Esc closes this.`, "askhelp-keys-foot");
  })();
  document.addEventListener("DOMContentLoaded", () => document.body.appendChild(overlay));
  function toggleKeys(show) {
    overlay.hidden = show === undefined ? !overlay.hidden : !show;
    document.body.dataset.askhelpKeys = overlay.hidden ? "hidden" : "shown";
  }

  // -- server ---------------------------------------------------------------------
  // An action refused as stale: why, for a few seconds, over the fresh frame (viser has
  // already drawn it; the page's state follows with its number).
  const STALE_NOTE_MS = 4000;
  function stale(msg) {
    const el = panel.querySelector("#askhelp-stale");
    el.textContent = msg.detail || "refused: the robot moved on its own since the view you acted on";
    el.hidden = false;
    document.body.dataset.askhelpStale = String(+msg.frame || 0);
    clearTimeout(stale.t);
    stale.t = setTimeout(() => { el.hidden = true; el.textContent = ""; delete document.body.dataset.askhelpStale; },
      STALE_NOTE_MS);
  }

  function connect() {
    // The same scheme and host as the page: wss:// behind an HTTPS reverse proxy.
    const proto = window.location.protocol === "https:" ? "wss" : "ws";
    socket = new WebSocket(`${proto}://${window.location.host}${asOperator("/ws")}`);
    let opened = false;
    socket.onopen = () => { opened = true; };
    socket.onmessage = (ev) => {
      const msg = JSON.parse(ev.data);
      if (msg.type === "refused") {  // this operator may not join (the protocol names others): said, not retried
        refusedOperator = true;
        panel.querySelector("#askhelp-mode").textContent = msg.detail;
        return;
      }
      if (msg.type === "ignored") { note(msg.detail || "input ignored: the robot is driving"); return; }
      if (msg.type === "error") { note(msg.detail); return; }
      if (msg.type === "stale") { stale(msg); return; }
      if (msg.type === "ack") return;
      if (msg.type === "handed_back") { note("control handed back to the robot"); return; }
      if (msg.type === "taken") { onRobot = +msg.robot; note(`you are on robot ${+msg.robot}`); return; }
      if (typeof msg.sent_at === "number") serverSkew = Date.now() / 1000 - msg.sent_at;
      state = msg;
      onRobot = typeof state.driven === "number" ? state.driven : state.robot;
      window.askhelpState = state;
      render();
      document.dispatchEvent(new CustomEvent("askhelp:state", { detail: state })); // questionnaire.js
    };
    socket.onclose = () => {
      if (refusedOperator) return;
      if (!opened) refused();
      setTimeout(connect, 1000);
    };
  }
  function refused() {
    // A handshake refused before it opened: most often a page without its right (no token).
    fetch("/api/state").then((res) => {
      if (res.status === 401) {
        panel.querySelector("#askhelp-mode").textContent = "this console needs its link with a token: open the link printed where it was started";
      }
    }, () => {});
  }
  connect();

  async function call(method, path, body) {
    const headers = { "content-type": "application/json" };
    const res = await fetch(path, { method, headers, body: body ? JSON.stringify(body) : undefined });
    if (!res.ok) note((await res.json().catch(() => ({}))).detail || res.statusText);
  }
  panel.addEventListener("click", (ev) => {
    const id = ev.target && ev.target.id;
    if (id === "askhelp-start") call("POST", "/api/session/start");
    if (id === "askhelp-pause") call("POST", "/api/session/pause");
    if (id === "askhelp-resume") call("POST", "/api/session/resume");
    if (id === "askhelp-skip") call("POST", asOperator("/api/session/skip"));
    if (id === "askhelp-rename") {
      const name = window.prompt("Join as operator (letters, digits, . _ -):", OPERATOR || state.operator || "");
      if (name !== null) {
        const p = new URLSearchParams(window.location.search);
        p.delete("websocket");
        if (name) p.set("operator", name); else p.delete("operator");
        window.location.search = p.toString();
      }
    }
    if (id === "askhelp-handback") send(HAND_BACK);
    if (id === "askhelp-mute") toggleMute();
    if (id === "askhelp-keys-button") toggleKeys();
  });
  panel.addEventListener("change", (ev) => {
    if (ev.target.id === "askhelp-rate") {
      panel.querySelector("#askhelp-rate-value").textContent = ev.target.value;
      call("PUT", "/api/session/step-rate", { hz: parseFloat(ev.target.value) });
    }
  });

  // The server decides whether an input counts, and says why not ("ignored"): the page's
  // state can be a push behind (just after Tab moved the operator to another robot), and
  // a key pressed then must reach the robot the operator is now on.
  function send(action) {
    if (!(socket && socket.readyState === 1)) { note("not connected: reconnecting"); return; }
    if (action === HAND_BACK) {
      socket.send(JSON.stringify({ type: "hand_back" }));
      return;
    }
    // The frame this page was last shown of the robot its input goes to: the server refuses
    // the action if that robot has moved on its own since (the page then says why).
    const shown = (state.robots || []).find((r) => r.robot === onRobot);
    const frame = shown ? shown.frame_seq : state.frame_seq;
    const msg = { type: "action", action };
    if (typeof frame === "number" && typeof onRobot === "number") { msg.frame = frame; msg.robot = onRobot; }
    if (isFleet()) holdTiles();
    socket.send(JSON.stringify(msg));
    if (state.help_requested) answered();
  }
  // The takeover's running time, between the server's pushes.
  setInterval(() => { if (takeoverSince !== null) render(); }, 500);

  // -- keyboard: one action per press, repeating while held ------------------------------
  const held = {};
  const MUTE = new Set(KEYMAP.mute.keys);
  window.addEventListener("keydown", (ev) => {
    // An open questionnaire (questionnaire.js) takes every key: the robots wait for it.
    if (document.body.dataset.askhelpQuestionnaire === "open") return;
    if (ev.key === KEYMAP.overlayKey) { ev.preventDefault(); if (!ev.repeat) toggleKeys(); return; }
    if (ev.key === "Escape" && !overlay.hidden) { toggleKeys(false); return; }
    if (MUTE.has(ev.code)) { ev.preventDefault(); if (!ev.repeat) toggleMute(); return; }
    if (TAKE_KEYS.has(ev.code) && isFleet()) { ev.preventDefault(); if (!ev.repeat) take(); return; }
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
    if (isFleet() && KEYMAP.takeNext.buttons.some((i) => pad.buttons[i] && pad.buttons[i].pressed)) return TAKE_NEXT;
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
      const repeats = action !== HAND_BACK && action !== TAKE_NEXT;
      if (action && (action !== last.action || (repeats && now - last.at >= REPEAT_MS))) {
        if (action === TAKE_NEXT) take(); else send(action);
        padLast[pad.index] = { action, at: now };
      } else if (!action) {
        padLast[pad.index] = { action: null, at: 0 };
      }
    }
  }
  setInterval(pollPads, 30);
})();
