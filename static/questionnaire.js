// askhelp console: the participant's questionnaire (NASA-TLX, SUS, a study's own items).
// When the state names an open questionnaire (a condition, a block or the session has
// ended), this draws it over the view and the next condition waits until it is answered.
// Every item is a group of radio buttons or a text box, so it is answered with the
// keyboard alone (Tab between items, arrows within one, Space or Enter to submit) or
// the mouse. Submitting sends every answer at once; the server records the page in one
// transaction and answers only after the commit, naming any item still missing, which
// the page marks and moves to. Everything is built with textContent: a study's wording
// is never parsed as HTML.
(function () {
  "use strict";
  let shownKey = null;
  let sending = false;
  const box = document.createElement("div");
  box.id = "askhelp-questionnaire";
  box.hidden = true;
  box.setAttribute("role", "dialog");
  box.setAttribute("aria-modal", "true");
  document.addEventListener("DOMContentLoaded", () => {
    document.body.appendChild(box);
    if (!box.hidden) focusFirst(); // built before the page was whole: focus it now
  });
  function focusFirst() {
    const first = box.querySelector("input, textarea");
    if (first) first.focus();
  }

  const add = (parent, tag, text, cls) => {
    const el = document.createElement(tag);
    if (text !== undefined && text !== null) el.textContent = String(text);
    if (cls) el.className = cls;
    parent.appendChild(el);
    return el;
  };

  function choices(item) {
    // [value, label] pairs of an item's radio buttons.
    if (item.type === "rating") {
      const out = [];
      for (let v = 0; v <= 100; v += 5) out.push([v, String(v)]);
      return out;
    }
    if (item.type === "likert") {
      const out = [];
      for (let v = 1; v <= item.scale; v++) out.push([v, String(v)]);
      return out;
    }
    return (item.options || []).map((o) => [o, o]);
  }

  function build(q) {
    box.textContent = "";
    const form = add(box, "form");
    form.noValidate = true;
    add(form, "h2", q.title);
    const what = q.after === "condition" ? `about the condition you just finished` :
      q.after === "block" ? `about the block you just finished` : `about the whole session`;
    add(form, "p", `Questionnaire ${+q.number} of ${+q.of}, ${what}. Answer every item marked * to go on.`,
      "askhelp-q-lead");
    q.items.forEach((item, k) => {
      const field = add(form, "fieldset", null, "askhelp-q-item");
      field.dataset.item = item.id;
      const legend = add(field, "legend", `${k + 1}. ${item.text}${item.optional ? "" : " *"}`);
      legend.id = `askhelp-q-${k}`;
      if (item.type === "text") {
        const ta = add(field, "textarea");
        ta.name = item.id;
        ta.maxLength = 2000;
        ta.rows = 3;
        ta.setAttribute("aria-labelledby", legend.id);
      } else {
        const row = add(field, "div", null, "askhelp-q-scale");
        row.setAttribute("role", "radiogroup");
        row.setAttribute("aria-labelledby", legend.id);
        if (item.low) add(row, "span", item.low, "askhelp-q-end");
        for (const [value, label] of choices(item)) {
          const lab = add(row, "label", null, "askhelp-q-choice");
          const input = add(lab, "input");
          input.type = "radio";
          input.name = item.id;
          input.value = String(value);
          add(lab, "span", label);
        }
        if (item.high) add(row, "span", item.high, "askhelp-q-end");
      }
      add(field, "div", "", "askhelp-q-problem");
    });
    const foot = add(form, "div", null, "askhelp-q-foot");
    const submit = add(foot, "button", "Submit answers");
    submit.type = "submit";
    add(foot, "span", "", "askhelp-q-status");
    form.addEventListener("submit", (ev) => { ev.preventDefault(); send(q, form); });
    focusFirst();
  }

  function answers(q, form) {
    const out = {};
    for (const item of q.items) {
      if (item.type === "text") {
        const v = form.querySelector(`textarea[name="${CSS.escape(item.id)}"]`).value;
        out[item.id] = v.trim() ? v : null;
        continue;
      }
      const picked = form.querySelector(`input[name="${CSS.escape(item.id)}"]:checked`);
      if (!picked) { out[item.id] = null; continue; }
      out[item.id] = item.type === "choice" ? picked.value : parseInt(picked.value, 10);
    }
    return out;
  }

  function mark(form, problems) {
    let first = null;
    for (const field of form.querySelectorAll(".askhelp-q-item")) {
      const why = problems[field.dataset.item];
      field.dataset.problem = why ? "true" : "false";
      field.querySelector(".askhelp-q-problem").textContent = why ? `needs an answer (${why})` : "";
      if (why && !first) first = field;
    }
    if (first) {
      first.scrollIntoView({ block: "center" });
      const input = first.querySelector("input, textarea");
      if (input) input.focus();
    }
    return first;
  }

  async function send(q, form) {
    if (sending) return;
    const status = form.querySelector(".askhelp-q-status");
    const given = answers(q, form);
    const missing = {};
    for (const item of q.items) if (!item.optional && given[item.id] === null) missing[item.id] = "required";
    if (mark(form, missing)) {
      const n = Object.keys(missing).length;
      status.textContent = `${n} item${n > 1 ? "s" : ""} still need${n > 1 ? "" : "s"} an answer`;
      return;
    }
    sending = true;
    status.textContent = "recording…";
    try {
      const res = await fetch("/api/questionnaire", {
        method: "POST", headers: { "content-type": "application/json" },
        body: JSON.stringify({ key: q.key, answers: given }),
      });
      const body = await res.json().catch(() => ({}));
      if (res.ok) {
        status.textContent = "recorded";
        box.dataset.recorded = q.key;
      } else if (res.status === 422 && body.problems) {
        mark(form, body.problems);
        status.textContent = body.detail || "some answers are missing";
      } else {
        status.textContent = (typeof body.detail === "string" && body.detail) || `not recorded (${res.status})`;
      }
    } catch (err) {
      status.textContent = "not recorded: the console cannot be reached; submit again";
    } finally {
      sending = false;
    }
  }

  function show(state) {
    const q = state && state.questionnaire;
    const open = !!(q && state.may_drive !== false);
    document.body.dataset.askhelpQuestionnaire = open ? "open" : "closed";
    box.hidden = !open;
    if (!open) { shownKey = null; return; }
    if (q.key !== shownKey) {
      shownKey = q.key;
      delete box.dataset.recorded;
      build(q);
    }
  }
  document.addEventListener("askhelp:state", (ev) => show(ev.detail));
  // This script may load after console.js has had its first push (it does not wait for
  // this one), and a state that does not change is not pushed again: read it now.
  if (window.askhelpState) show(window.askhelpState);
})();
