// The interactive lesson's page: chapters, their controls, the image ilumina
// draws, the GL calls behind it, and the inspector's breakdown of a pixel.
"use strict";

const $ = (id) => document.getElementById(id);
const state = { lang: "en", data: null, chapter: null, values: {}, inflight: false, again: false, pixel: null };

function fmt(v) {
  return v === null || v === undefined ? "—" : (Math.abs(v) < 5e-5 ? 0 : v).toFixed(4);
}
function triple(v) {
  return v ? "(" + v.slice(0, 3).map(fmt).join(", ") + ")" : "—";
}
function el(tag, props, ...children) {
  const e = document.createElement(tag);
  Object.assign(e, props || {});
  for (const c of children) e.append(c);
  return e;
}

async function getJSON(url) {
  const r = await fetch(url);
  const body = await r.json();
  if (!r.ok) throw new Error(body.error || r.statusText);
  return body;
}

async function loadChapters() {
  state.data = await getJSON("/api/chapters?lang=" + state.lang);
  const ui = state.data.ui;
  document.documentElement.lang = state.lang;
  $("title").textContent = ui.title;
  $("subtitle").textContent = ui.subtitle;
  $("language").textContent = ui.language;
  $("code-title").textContent = ui.code;
  $("shapes-title").textContent = ui.shapes;
  $("shapes").textContent = state.data.shapes;
  $("explain-title").textContent = ui.explain;
  $("full-title").textContent = ui.full_text;
  $("spec-title").textContent = ui.spec;
  const nav = $("chapters");
  nav.replaceChildren();
  state.data.chapters.forEach((c, i) => {
    const b = el("button", { type: "button", textContent: (i + 1) + ". " + c.title });
    b.dataset.chapter = c.id;
    b.onclick = () => { location.hash = c.id; };
    nav.append(b);
  });
  showChapter(location.hash.slice(1) || state.data.chapters[0].id, false);
}

function showChapter(id, reset) {
  const c = state.data.chapters.find((x) => x.id === id) || state.data.chapters[0];
  if (!state.chapter || state.chapter.id !== c.id || reset !== false) {
    state.values = {};
    for (const p of c.params) state.values[p.name] = p.default;
    state.pixel = null;
  }
  state.chapter = c;
  for (const b of $("chapters").children) b.classList.toggle("current", b.dataset.chapter === c.id);
  $("chapter-title").textContent = c.title;
  $("chapter-body").innerHTML = c.body;
  $("spec").hidden = !c.spec;
  $("spec-text").textContent = c.spec || "";
  buildControls(c);
  $("breakdown").replaceChildren(el("p", { textContent: state.data.ui.click }));
  $("full-text").textContent = "";
  $("marker").hidden = true;
  render();
}

function buildControls(c) {
  const form = $("controls");
  form.replaceChildren();
  for (const p of c.params) {
    const id = "param-" + p.name;
    const label = el("label", { htmlFor: id, textContent: p.label });
    let input;
    if (p.kind === "slider") {
      input = el("input", { type: "range", id, min: p.low, max: p.high, step: p.step, value: state.values[p.name] });
      const out = el("output", { textContent: state.values[p.name] });
      label.append(out);
      input.oninput = () => { state.values[p.name] = Number(input.value); out.textContent = input.value; changed(); };
    } else if (p.kind === "toggle") {
      input = el("input", { type: "checkbox", id, checked: state.values[p.name] });
      input.onchange = () => { state.values[p.name] = input.checked; changed(); };
      label.prepend(input);
      form.append(label);
      continue;
    } else {
      input = el("select", { id });
      for (const v of p.values) input.append(el("option", { value: v, textContent: v, selected: v === state.values[p.name] }));
      input.onchange = () => { state.values[p.name] = input.value; changed(); };
    }
    input.name = p.name;
    form.append(label, input);
  }
}

function query() {
  const q = new URLSearchParams({ chapter: state.chapter.id });
  for (const [k, v] of Object.entries(state.values)) q.set(k, typeof v === "boolean" ? (v ? "1" : "0") : String(v));
  return q;
}

function changed() {
  render();
}

// One request at a time; a change made meanwhile is drawn when it returns.
async function render() {
  if (state.inflight) { state.again = true; return; }
  state.inflight = true;
  $("busy").hidden = false;
  $("status").textContent = state.data.ui.rendering;
  try {
    const q = query();
    let url = "/api/render?" + q;
    if (state.pixel) {
      q.set("x", state.pixel[0]); q.set("y", state.pixel[1]);
      url = "/api/explain?" + q;
    }
    const r = await getJSON(url);
    $("image").src = "data:image/png;base64," + r.png;
    $("code").textContent = r.code;
    $("status").textContent = state.data.ui.rendered.replace("%s", r.ms);
    $("error").hidden = true;
    if (r.explanation) showExplanation(r.explanation, r.text);
  } catch (e) {
    $("error").textContent = e.message;
    $("error").hidden = false;
    $("status").textContent = "";
  } finally {
    state.inflight = false;
    if (state.again) { state.again = false; render(); } else { $("busy").hidden = true; }
  }
}

function termsTable(t, ui) {
  const tb = el("table", { className: "terms" });
  const row = (name, value, note) => tb.append(el("tr", {}, el("th", { textContent: name }),
    el("td", { className: "num", textContent: value }), el("td", { textContent: note || "" })));
  row(ui.emission, triple(t.emission), "e_cm");
  row(ui.scene_ambient, triple(t.scene_ambient), "a_cs × a_cm");
  for (const L of t.lights) {
    const name = ui.light + " GL_LIGHT" + L.index;
    if (L.outside_cone) { row(name, "0", ui.outside); continue; }
    row(name, "", "n·VP = " + fmt(L.n_dot_vp) + ", n·ĥ = " + fmt(L.n_dot_h) + ", f = " + L.f);
    row("  " + ui.ambient, triple(L.ambient), "a_cm × a_cl");
    row("  " + ui.diffuse, triple(L.diffuse), "max(n·VP, 0) × d_cm × d_cl");
    row("  " + ui.specular, triple(L.specular), "f × (n·ĥ)^" + fmt(t.material.shininess) + " × s_cm × s_cl");
    row("  " + ui.attenuation + " × " + ui.spot, fmt(L.attenuation) + " × " + fmt(L.spot), "");
    row("  " + ui.adds, triple(L.primary), t.separate_specular ? "+ " + triple(L.secondary) : "");
  }
  row(ui.sum, triple(t.sum), "α " + fmt(t.sum[3]));
  row(ui.clamped, triple(t.clamped), "α " + fmt(t.clamped[3]));
  return tb;
}

function swatch(c, scale) {
  const s = el("span", { className: "swatch" });
  const v = c.slice(0, 3).map((x) => Math.round(scale ? x * 255 : x));
  s.style.background = "rgb(" + v.join(",") + ")";
  return s;
}

function showExplanation(e, text) {
  const ui = state.data.ui;
  const box = $("breakdown");
  box.replaceChildren();
  $("full-text").textContent = text;
  const head = el("p", {}, swatch(e.color, false),
    ui.pixel + " (" + state.pixel[0] + ", " + state.pixel[1] + ") = RGBA (" + e.color.join(", ") + ")");
  box.append(head);
  if (!e.written) { box.append(el("p", { textContent: ui.nothing })); return; }
  const p = e.primitive;
  let who = ui.written_by + " " + (ui.writers[e.writer] || e.writer);
  if (p) who += ": " + p.mode + " #" + p.index + ", " + (p.face === "front" ? ui.front : ui.back) + ", "
    + (ui.shading[p.shading] || p.shading)
    + (p.provoking !== null ? " (" + ui.vertex + " " + p.provoking + ")" : "");
  box.append(el("p", { textContent: who }));
  const f = e.fragment;
  const steps = el("ul");
  if (e.vertices.length > 1) {
    const parts = e.vertices.map((v) => fmt(v.weight) + " × " + triple(v.color));
    steps.append(el("li", { textContent: ui.interpolated + ": " + parts.join(" + ") + " = " + triple(f.interpolated) }));
  }
  if (f.depth_test) steps.append(el("li", { textContent: ui.depth + " (" + f.depth_value + " / " + f.depth_stored + ")" }));
  if (f.blended) steps.append(el("li", { textContent: ui.blend + ": " + triple(f.blend_src) + " α " + fmt(f.blend_src[3])
    + " + " + triple(f.blend_dst) + " → " + triple(f.blend_result) }));
  steps.append(el("li", {}, swatch(f.written, false), "RGBA (" + f.written.join(", ") + ") = round(255 × …)"));
  box.append(steps);
  const shown = e.provoking_vertex ? [e.provoking_vertex] : e.vertices;  // GL_FLAT: the one colour that counts
  shown.forEach((v) => {
    const title = ui.vertex + " " + (v.index === null ? "(" + ui.clipped + ")" : v.index) + " — " + ui.weight + " " + fmt(v.weight);
    box.append(el("h4", {}, swatch(v.color, true), title));
    if (!v.lit) { if (v.index !== null) box.append(el("p", { textContent: ui.unlit + " " + triple(v.input_color) })); return; }
    const back = p && p.face === "back" && v.back;
    box.append(el("p", { textContent: (back ? ui.back : ui.front) + ": n = " + triple(v.normal_used) }));
    box.append(termsTable(back ? v.back : v.front, ui));
  });
}

$("frame").addEventListener("click", (ev) => {
  const r = $("image").getBoundingClientRect();
  const x = Math.floor((ev.clientX - r.left) * 512 / r.width), y = Math.floor((ev.clientY - r.top) * 512 / r.height);
  if (x < 0 || y < 0 || x >= 512 || y >= 512) return;
  state.pixel = [x, y];
  const m = $("marker");
  m.style.left = (x * r.width / 512) + "px";
  m.style.top = (y * r.height / 512) + "px";
  m.hidden = false;
  render();
});
$("language").onclick = () => { state.lang = state.lang === "en" ? "es" : "en"; loadChapters(); };
window.addEventListener("hashchange", () => showChapter(location.hash.slice(1), true));
loadChapters().catch((e) => { $("error").textContent = e.message; $("error").hidden = false; });
