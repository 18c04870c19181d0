// wheelrail explore: the page. Controls are built from the deck schema (/api/schema);
// every change posts the deck overrides to /api/response (the CLI's `response --json`)
// and /api/growth-map, and redraws. Timings of each redraw (change -> drawn) are kept in
// window.wheelrail.timings for the browser test.
"use strict";
(function () {
  // The curated controls (issue 15 §2); every other deck key is under "All deck keys".
  // scale: displayed value = deck value × scale. signed: magnitude slider + sign toggle.
  const CONTROLS = [
    { key: "contact.conformity", label: "K, conformity factor", min: 2, max: 100, step: 0.5, unit: "–" },
    { key: "contact.load_n", label: "P0, normal load", min: 5, max: 200, step: 0.5, unit: "kN", scale: 1e-3 },
    { key: "contact.speed_m_s", label: "V, speed", min: 5, max: 100, step: 0.1, unit: "m/s" },
    { key: "contact.friction", label: "μ, coefficient of friction", min: 0.05, max: 1, step: 0.01, unit: "–" },
    { key: "contact.creepage_longitudinal", label: "ξx0, steady longitudinal creepage", min: 0, max: 5, step: 0.01, unit: "×10⁻³", scale: 1e3, signed: true },
    { key: "contact.creepage_lateral", label: "ξy0, steady lateral creepage", min: 0, max: 5, step: 0.01, unit: "×10⁻³", scale: 1e3, signed: true },
    { key: "support.pad", label: "rail pads", choice: true },
    { key: "contact.hertz_compliance_factor", label: "κH, Hertz compliance factor", min: 0.5, max: 3, step: 0.05, unit: "–" },
    { key: "contact.load_term", label: "high-spin load term", choice: true },
    { key: "ripple.displacement_m", label: "Δ, ripple normal displacement", min: 0, max: 20, step: 0.1, unit: "µm", scale: 1e6 },
    { key: "ripple.rotation_rad", label: "ψ, ripple transverse rotation", min: -2, max: 2, step: 0.01, unit: "mrad", scale: 1e3 },
  ];
  const SINGLE_Q = ["p_n", "qx_n", "qy_n", "w2_m", "w3_m", "phi_rad", "r_theta_m", "w_w"];
  const TWO_Q = ["pa_n", "pb_n", "qxa_n", "qya_n", "qxb_n", "qyb_n", "w2_m", "w3_m", "phi_rad", "w_w"];
  const NAMES = {
    p_n: "P′", qx_n: "Q′x", qy_n: "Q′y", w2_m: "w2", w3_m: "w3", phi_rad: "φ", r_theta_m: "rθ", w_w: "W′",
    pa_n: "P′A", pb_n: "P′B", qxa_n: "Q′xA", qya_n: "Q′yA", qxb_n: "Q′xB", qyb_n: "Q′yB",
  };
  const W_TERMS = [
    ["w_term_qx0_xix", "−V Qx0 ξ′x"], ["w_term_qx_xix0", "−V Q′x ξx0"],
    ["w_term_qy0_xiy", "−V Qy0 ξ′y"], ["w_term_qy_xiy0", "−V Q′y ξy0"],
    ["w_term_mz0_xis", "−V Mz0 ξ′s"], ["w_term_mz_xis0", "−V M′z ξs0"],
  ];
  const MAP_KS = "20:100:81";
  const MAP_POINTS = 500;
  const REF_FREQ = { start: 20, stop: 2500, n: 500 };

  const W = (window.wheelrail = {
    timings: { fig2: [], map: [] }, plots: {}, ready: { fig2: false, map: false },
    lastResponse: null, lastMap: null, lastRequest: null, error: "",
  });
  let schema = null;
  const reference = {}; // key -> reference value
  const state = { model: "high-spin", set: {}, freq: Object.assign({}, REF_FREQ) };
  const inputs = {}; // key -> {set(value)} to refresh the control from state

  const $ = (id) => document.getElementById(id);
  const fmt = (v) => (v == null || !isFinite(v) ? "–" : Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-2 && v !== 0) ? v.toExponential(3) : v.toPrecision(4));

  const tickFmt = (u, ticks) => ticks.map((v) => (v == null ? "" : Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-2 && v !== 0) ? v.toExponential(0) : String(+v.toPrecision(3))));

  function value(key) { return key in state.set ? state.set[key] : reference[key]; }
  function param(key) { return schema.params.find((p) => p.key === key); }

  function setValue(key, v) {
    if (v === reference[key] || (typeof v === "number" && typeof reference[key] === "number" && Math.abs(v - reference[key]) <= 1e-12 * Math.abs(reference[key]))) delete state.set[key];
    else state.set[key] = v;
    changed(key);
  }

  // ---- controls
  function el(tag, attrs, text) {
    const e = document.createElement(tag);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text != null) e.textContent = text;
    return e;
  }

  function buildModelControl(parent) {
    const wrap = el("div", { class: "ctl" });
    const id = "ctl-model";
    wrap.appendChild(el("label", { for: id, class: "lab" }, "contact model"));
    const sel = el("select", { id });
    for (const m of schema.models) sel.appendChild(el("option", { value: m }, m));
    sel.value = state.model;
    sel.addEventListener("change", () => { state.model = sel.value; changed("model"); });
    wrap.appendChild(sel);
    parent.appendChild(wrap);
    inputs.model = { set: () => { sel.value = state.model; } };
  }

  function buildControl(parent, c) {
    const p = param(c.key);
    if (!p) return; // a key this deck does not have
    const scale = c.scale || 1;
    const id = "ctl-" + c.key.replace(/\./g, "-");
    const wrap = el("div", { class: "ctl" });
    const unit = c.unit || (p.unit === "-" ? "–" : p.unit);
    wrap.appendChild(el("label", { for: id, class: "lab" }, c.label + (c.choice ? "" : " (" + unit + ")")));
    const row = el("div", { class: "row" });
    if (c.choice) {
      const sel = el("select", { id });
      for (const ch of p.kind.choices) sel.appendChild(el("option", { value: ch }, ch));
      sel.addEventListener("change", () => setValue(c.key, sel.value));
      row.appendChild(sel);
      inputs[c.key] = { set: () => { sel.value = value(c.key); } };
    } else {
      const range = el("input", { type: "range", id, min: c.min, max: c.max, step: c.step, "aria-label": c.label + " slider (" + unit + ")" });
      const num = el("input", { type: "number", id: id + "-num", step: "any", "aria-label": c.label + " value (" + unit + ")" });
      let sign = null;
      if (c.signed) {
        sign = el("button", { type: "button", id: id + "-sign", "aria-label": c.label + " sign", "aria-pressed": "false" }, "+");
      }
      const current = () => {
        const mag = parseFloat(num.value) / scale;
        return c.signed && sign.textContent === "−" ? -Math.abs(mag) : mag;
      };
      range.addEventListener("input", () => { num.value = range.value; setValue(c.key, current()); });
      num.addEventListener("change", () => {
        const v = num.value.trim() === "" ? NaN : parseFloat(num.value);
        range.value = v;
        // a value the deck refuses is sent as it is: the server answers with the CLI's message
        setValue(c.key, c.signed ? current() : v / scale);
      });
      if (sign) {
        sign.addEventListener("click", () => {
          sign.textContent = sign.textContent === "+" ? "−" : "+";
          sign.setAttribute("aria-pressed", sign.textContent === "−" ? "true" : "false");
          setValue(c.key, current());
        });
        row.appendChild(sign);
      }
      row.appendChild(range);
      row.appendChild(num);
      row.appendChild(el("span", { class: "unit" }, unit));
      inputs[c.key] = {
        set: () => {
          const v = value(c.key);
          const shown = c.signed ? Math.abs(v) * scale : v * scale;
          const t = +shown.toPrecision(6);
          range.value = t; num.value = t;
          if (sign) { sign.textContent = v < 0 ? "−" : "+"; sign.setAttribute("aria-pressed", v < 0 ? "true" : "false"); }
        },
      };
    }
    wrap.appendChild(row);
    wrap.appendChild(el("div", { class: "doc" }, p.doc + "; " + p.range));
    parent.appendChild(wrap);
  }

  function buildGeneric(parent, p) {
    const id = "ctl-" + p.key.replace(/\./g, "-");
    const wrap = el("div", { class: "ctl" });
    wrap.appendChild(el("label", { for: id, class: "lab" }, p.key + " (" + (p.unit === "-" ? "–" : p.unit) + ")"));
    let input;
    if (p.kind.type === "choice") {
      input = el("select", { id });
      for (const ch of p.kind.choices) input.appendChild(el("option", { value: ch }, ch));
      input.addEventListener("change", () => setValue(p.key, input.value));
    } else {
      input = el("input", { type: "text", id, inputmode: "decimal", title: p.range });
      input.addEventListener("change", () => {
        const t = input.value.trim();
        const n = Number(t);
        setValue(p.key, t !== "" && isFinite(n) ? n : t);
      });
    }
    wrap.appendChild(input);
    wrap.appendChild(el("div", { class: "doc" }, p.doc + "; " + p.range));
    parent.appendChild(wrap);
    inputs[p.key] = { set: () => { input.value = value(p.key); } };
  }

  function buildControls() {
    const main = $("main-controls");
    buildModelControl(main);
    for (const c of CONTROLS) buildControl(main, c);
    const curated = new Set(CONTROLS.map((c) => c.key));
    const more = $("more-controls");
    for (const p of schema.params) if (!curated.has(p.key) && !p.key.startsWith("frequency.")) buildGeneric(more, p);
    for (const [k, id] of [["start", "f-start"], ["stop", "f-stop"], ["n", "f-n"]]) {
      const inp = $(id);
      inp.addEventListener("change", () => { state.freq[k] = parseFloat(inp.value); changed("freq"); });
      inputs["freq." + k] = { set: () => { inp.value = state.freq[k]; } };
    }
    $("reset").addEventListener("click", () => {
      state.set = {}; state.model = "high-spin"; state.freq = Object.assign({}, REF_FREQ);
      refreshInputs(); changed("reset");
    });
    $("download").addEventListener("click", download);
  }

  function refreshInputs() { for (const k in inputs) inputs[k].set(); }

  // ---- URL state: ?model=…&freq=START:STOP:N&KEY=VALUE…
  function readUrl() {
    const q = new URLSearchParams(location.search);
    for (const [k, v] of q) {
      if (k === "model") state.model = v;
      // a measurement knob, not a view: the redraws' transfer, "f64" (default) or "json"
      else if (k === "encoding" && (v === "json" || v === "f64")) transfer = v;
      else if (k === "freq") {
        const p = v.split(":").map(Number);
        if (p.length === 3 && p.every(isFinite)) state.freq = { start: p[0], stop: p[1], n: p[2] };
      } else if (param(k)) {
        const n = Number(v);
        state.set[k] = param(k).kind.type === "choice" || v.trim() === "" || !isFinite(n) ? v : n;
      }
    }
  }
  function writeUrl() {
    const q = new URLSearchParams();
    if (state.model !== "high-spin") q.set("model", state.model);
    const f = freqSpec();
    if (f !== REF_FREQ.start + ":" + REF_FREQ.stop + ":" + REF_FREQ.n) q.set("freq", f);
    for (const k of Object.keys(state.set).sort()) q.set(k, String(state.set[k]));
    const s = q.toString();
    history.replaceState(null, "", s ? "?" + s : location.pathname);
  }
  function freqSpec() { return state.freq.start + ":" + state.freq.stop + ":" + state.freq.n; }

  // ---- requests: latest wins; one in flight per kind
  // `t` (optional) receives the split of the request: head_ms (request sent -> answer's
  // headers), body_ms (request sent -> whole answer received), parse_ms (answer -> object), server_ms (the server's own time, from its
  // Server-Timing header) and bytes (the answer's size).
  // A body with "encoding": "f64" is answered as binary64 columns (decodeF64), errors as JSON.
  async function post(cmd, body, t) {
    const t0 = performance.now();
    const r = await fetch("/api/" + cmd, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
    const th = performance.now();
    const binary = r.ok && (r.headers.get("Content-Type") || "").startsWith(F64_TYPE);
    let j, t1, bytes;
    if (binary) {
      const buf = await r.arrayBuffer();
      t1 = performance.now();
      j = decodeF64(buf); bytes = buf.byteLength;
    } else {
      const text = await r.text();
      t1 = performance.now();
      j = JSON.parse(text); bytes = text.length;
    }
    if (t) {
      t.head_ms = th - t0; t.body_ms = t1 - t0; t.parse_ms = performance.now() - t1; t.bytes = bytes;
      t.server_ms = serverMs(r); t.encoding = binary ? "f64" : "json";
    }
    if (!r.ok) throw new Error(j.error || "HTTP " + r.status);
    return j;
  }
  // The API's "f64" encoding (crates/wheelrail-io outputs::f64_columns): u32 LE header
  // length H, H bytes of JSON header, zero padding to a multiple of 8, then little-endian
  // float64 values; the header is the answer with each array of floats replaced by
  // {"$f64": OFFSET, "shape": [...]}. Decoded to the same nested arrays as the JSON answer,
  // holding the same float64 values (bit for bit).
  const F64_TYPE = "application/x-wheelrail-f64";
  let transfer = "f64"; // `?encoding=json` in the URL: the JSON answers (to compare timings)
  const LITTLE = new Uint8Array(new Float64Array([1]).buffer)[7] === 0x3f;
  function decodeF64(buf) {
    const dv = new DataView(buf);
    const h = dv.getUint32(0, true);
    const head = JSON.parse(new TextDecoder().decode(new Uint8Array(buf, 4, h)));
    const start = Math.ceil((4 + h) / 8) * 8, n = (buf.byteLength - start) / 8;
    let vals;
    if (LITTLE) vals = new Float64Array(buf, start, n);
    else { vals = new Float64Array(n); for (let i = 0; i < n; i++) vals[i] = dv.getFloat64(start + 8 * i, true); }
    function nest(shape, d, o) {
      const len = shape[d], a = new Array(len);
      if (d === shape.length - 1) { for (let i = 0; i < len; i++) a[i] = vals[o + i]; return a; }
      let w = 1;
      for (let k = d + 1; k < shape.length; k++) w *= shape[k];
      for (let i = 0; i < len; i++) a[i] = nest(shape, d + 1, o + i * w);
      return a;
    }
    function build(v) {
      if (Array.isArray(v)) return v.map(build);
      if (v !== null && typeof v === "object") {
        if ("$f64" in v) return nest(v.shape, 0, v["$f64"]);
        const o = {};
        for (const k of Object.keys(v)) o[k] = build(v[k]);
        return o;
      }
      return v;
    }
    return build(head);
  }
  function serverMs(r) {
    const m = /dur=([0-9.]+)/.exec(r.headers.get("Server-Timing") || "");
    return m ? Number(m[1]) : null;
  }
  const jobs = {
    fig2: { busy: false, again: false, t0: 0, run: runFig2 },
    map: { busy: false, again: false, t0: 0, run: runMap, key: null },
  };
  W.busy = () => jobs.fig2.busy || jobs.map.busy;
  async function schedule(kind, t0) {
    const j = jobs[kind];
    if (j.busy) { j.again = true; j.t0 = Math.min(j.t0 || t0, t0); return; }
    j.busy = true; j.t0 = t0;
    try {
      do {
        j.again = false;
        const start = j.t0;
        await j.run(start);
      } while (j.again);
    } finally { j.busy = false; }
  }
  function showError(msg) { W.error = msg; $("error").textContent = msg ? "error: " + msg : ""; }

  function changed(what) {
    const t0 = performance.now();
    schedule("fig2", t0); // first: the request leaves before the URL and the map are touched
    writeUrl();
    const mk = mapKey();
    if (mk !== jobs.map.key) schedule("map", t0); else drawMap(); // K alone moves the marker
  }

  function responseRequest() { return { model: state.model, set: Object.assign({}, state.set), freq: freqSpec() }; }

  async function runFig2(t0) {
    const req = responseRequest();
    let resp;
    try {
      const tf = performance.now();
      // the CLI's JSON, top-level keys the page draws only, as binary64 columns (the same numbers)
      const split = {};
      resp = await post("response", Object.assign({ fields: ["model", "frequency_hz", "response", "units", "verdict"], encoding: transfer }, req), split);
      const tr = performance.now();
      showError("");
      W.lastResponse = resp; W.lastRequest = req;
      drawFig2(resp);
      await Promise.resolve(); // uPlot commits its redraw in a microtask
      const t1 = performance.now();
      W.timings.fig2.push(Object.assign({ total_ms: t1 - t0, wait_ms: tf - t0, fetch_ms: tr - tf, draw_ms: t1 - tr, points: resp.frequency_hz.length }, split));
      W.ready.fig2 = true;
      $("status").textContent = "response redrawn in " + (t1 - t0).toFixed(1) + " ms (" + resp.frequency_hz.length + " frequencies)";
      post("deck-toml", { set: req.set }).then((d) => { $("deck-toml").textContent = d.toml; W.toml = d.toml; }, () => {});
    } catch (e) {
      showError(e.message);
    }
  }

  function mapModel() { return state.model === "low-spin" || state.model === "two-point" ? state.model : "high-spin"; }
  function mapRequest() {
    const set = Object.assign({}, state.set);
    delete set["contact.conformity"];
    return { model: mapModel(), set, freq: state.freq.start + ":" + state.freq.stop + ":" + Math.min(MAP_POINTS, state.freq.n), ks: MAP_KS };
  }
  function mapKey() { return JSON.stringify(mapRequest()); }

  async function runMap(t0) {
    const req = mapRequest();
    const key = JSON.stringify(req);
    try {
      const tf = performance.now();
      const split = {};
      const m = await post("growth-map", Object.assign({ encoding: transfer }, req), split);
      const tr = performance.now();
      W.lastMap = m; jobs.map.key = key;
      drawMap();
      const t1 = performance.now();
      W.timings.map.push(Object.assign({ total_ms: t1 - t0, fetch_ms: tr - tf, draw_ms: t1 - tr, points: m.frequency_hz.length * m.conformity.length }, split));
      W.ready.map = true;
    } catch (e) {
      showError(e.message);
    }
  }

  // ---- Fig 2 panels (uPlot): amplitude (log) and phase (deg) over log frequency
  let plotModelKind = null;
  function plotWidth() { return Math.max(380, Math.floor(($("fig2").clientWidth - 16) / 2)); }
  function fig2Plot(q, unit) {
    const name = NAMES[q] || q;
    const u = unit === "-" ? "–" : unit;
    const opts = {
      title: name + " (" + u + ")", width: plotWidth(), height: 210,
      scales: { x: { time: false, distr: 3, range: (u, lo, hi) => [lo, hi] }, y: { distr: 3 }, ph: { range: [-180, 180] } },
      axes: [
        { label: "frequency (Hz)", values: tickFmt },
        { scale: "y", label: "|" + name + "| (" + u + ")", size: 70, values: tickFmt },
        { scale: "ph", side: 1, label: "phase (°)", grid: { show: false }, values: (s, t) => t.map((v) => v.toFixed(0)) },
      ],
      series: [
        { label: "f (Hz)", value: (s, v) => fmt(v) },
        { label: "|" + name + "| (" + u + ")", scale: "y", stroke: "#1d3557", width: 1.5, value: (s, v) => fmt(v) },
        { label: "phase (°)", scale: "ph", stroke: "#e76f51", dash: [4, 3], value: (s, v) => (v == null ? "–" : v.toFixed(1)) },
      ],
    };
    const div = el("div", { class: "plot", id: "plot-" + q, role: "img", "aria-label": name + " amplitude and phase over frequency" });
    $("fig2").appendChild(div);
    return new uPlot(opts, [[1, 2], [1, 1], [0, 0]], div);
  }

  function wPlot() {
    const series = [{ label: "f (Hz)", value: (s, v) => fmt(v) }];
    const colors = ["#264653", "#2a9d8f", "#e9c46a", "#f4a261", "#e76f51", "#6d597a"];
    W_TERMS.forEach(([k, lab], i) => series.push({ label: lab + " (W)", stroke: colors[i], width: 1.3, value: (s, v) => fmt(v) }));
    series.push({ label: "Re W′ (W)", stroke: "#000", width: 2, value: (s, v) => fmt(v) });
    const div = el("div", { class: "plot", id: "plot-wterms", role: "img", "aria-label": "the six W′ terms over frequency" });
    $("wterms").appendChild(div);
    return new uPlot({
      width: Math.max(600, $("wterms").clientWidth - 4), height: 260, scales: { x: { time: false, distr: 3, range: (u, lo, hi) => [lo, hi] } },
      axes: [{ label: "frequency (Hz)", values: tickFmt }, { label: "Re of the term (W)", size: 70, values: tickFmt }],
      series,
    }, [[1, 2]].concat(series.slice(1).map(() => [0, 0])), div);
  }

  function drawFig2(resp) {
    const two = resp.model === "two-point";
    const qs = (two ? TWO_Q : SINGLE_Q).filter((q) => q in resp.response);
    if (plotModelKind !== resp.model) {
      for (const k in W.plots) W.plots[k].destroy();
      W.plots = {};
      $("fig2").textContent = ""; $("wterms").textContent = "";
      for (const q of qs) W.plots[q] = fig2Plot(q, resp.units[q]);
      if (!two) W.plots.wterms = wPlot();
      plotModelKind = resp.model;
    }
    const f = resp.frequency_hz;
    for (const q of qs) {
      const z = resp.response[q];
      const amp = new Array(z.length), ph = new Array(z.length);
      for (let i = 0; i < z.length; i++) {
        const a = Math.hypot(z[i][0], z[i][1]);
        amp[i] = a > 0 ? a : null;
        ph[i] = a > 0 ? (Math.atan2(z[i][1], z[i][0]) * 180) / Math.PI : null;
      }
      W.plots[q].setData([f, amp, ph]);
    }
    if (!two) {
      const d = [f];
      for (const [k] of W_TERMS) d.push(resp.response[k].map((c) => c[0]));
      d.push(resp.response.w_w.map((c) => c[0]));
      W.plots.wterms.setData(d);
    }
    drawVerdict(resp);
  }

  // ---- verdict strip
  const VCOL = { grows: "#c1121f", decays: "#457b9d", translates: "#bbbbbb" };
  let vCursor = -1;
  function logX(f, f0, f1, x0, w) { return x0 + (w * Math.log(f / f0)) / Math.log(f1 / f0); }
  function drawVerdict(resp) {
    resp = resp || W.lastResponse;
    if (!resp) return;
    const c = $("verdict"), g = c.getContext("2d");
    const f = resp.frequency_hz, v = resp.verdict, n = f.length;
    const x0 = 60, w = c.width - 80;
    g.clearRect(0, 0, c.width, c.height);
    for (let i = 0; i < n; i++) {
      const fa = i === 0 ? f[0] : Math.sqrt(f[i - 1] * f[i]);
      const fb = i === n - 1 ? f[n - 1] : Math.sqrt(f[i] * f[i + 1]);
      g.fillStyle = VCOL[v[i]] || "#000";
      const xa = logX(fa, f[0], f[n - 1], x0, w), xb = logX(fb, f[0], f[n - 1], x0, w);
      g.fillRect(xa, 4, Math.max(1, xb - xa), 20);
    }
    g.fillStyle = "#000"; g.font = "11px sans-serif";
    g.fillText("verdict", 4, 18);
    for (const t of [20, 50, 100, 200, 500, 1000, 2000, 5000]) {
      if (t < f[0] || t > f[n - 1]) continue;
      const x = logX(t, f[0], f[n - 1], x0, w);
      g.fillRect(x, 24, 1, 4); g.fillText(String(t), x - 8, 38);
    }
    g.fillText("Hz", x0 + w + 4, 38);
    g.fillStyle = VCOL.grows; g.fillText("grows", x0 + w - 150, 44);
    g.fillStyle = VCOL.decays; g.fillText("decays", x0 + w - 110, 44);
    g.fillStyle = "#777"; g.fillText("translates", x0 + w - 66, 44);
    if (vCursor >= 0 && vCursor < n) {
      const x = logX(f[vCursor], f[0], f[n - 1], x0, w);
      g.fillStyle = "#000"; g.fillRect(x, 2, 1, 24);
      $("verdict-readout").textContent = "f = " + fmt(f[vCursor]) + " Hz: " + v[vCursor] + " (Re W′ = " + fmt(resp.response.w_w[vCursor][0]) + " W)";
    }
  }
  function verdictIndexAt(px) {
    const r = W.lastResponse; if (!r) return -1;
    const f = r.frequency_hz, c = $("verdict"), x0 = 60, w = c.width - 80;
    const ff = f[0] * Math.pow(f[f.length - 1] / f[0], (px - x0) / w);
    let best = 0;
    for (let i = 1; i < f.length; i++) if (Math.abs(Math.log(f[i] / ff)) < Math.abs(Math.log(f[best] / ff))) best = i;
    return best;
  }

  // ---- growth map: Re W′ over f × K, diverging colours on a signed log scale, zero contour
  const MAP = { x0: 64, y0: 14, w: 760, h: 340 };
  let mapCursor = null; // [i, j]
  function colour(z, z0) {
    const s = Math.sign(z) * Math.log10(1 + Math.abs(z) / z0) / Math.log10(1 + 1e4);
    const t = Math.max(-1, Math.min(1, s));
    // blue (> 0, decays) — white — red (< 0, grows)
    if (t >= 0) return [255 - 200 * t, 255 - 130 * t, 255 - 40 * t];
    return [255 + 62 * t, 255 + 230 * t, 255 + 220 * t];
  }
  let mapBase = null; // { data, canvas }: the map without the overlays, drawn once per map
  function drawMap() {
    const m = W.lastMap;
    const c = $("map");
    if (!m) { c.getContext("2d").clearRect(0, 0, c.width, c.height); return; }
    if (!mapBase || mapBase.data !== m) {
      const base = document.createElement("canvas");
      base.width = c.width; base.height = c.height;
      drawMapBase(base, m);
      mapBase = { data: m, canvas: base };
    }
    const g = c.getContext("2d");
    g.clearRect(0, 0, c.width, c.height);
    g.drawImage(mapBase.canvas, 0, 0);
    const f = m.frequency_hz, ks = m.conformity, z = m.re_w_w;
    const nf = f.length, nk = ks.length;
    const X = (i) => MAP.x0 + ((i + 0.5) * MAP.w) / nf;
    const Y = (j) => MAP.y0 + MAP.h - ((j + 0.5) * MAP.h) / nk;
    const ky = (k) => MAP.y0 + MAP.h - (MAP.h * (k - ks[0])) / (ks[nk - 1] - ks[0]);
    // the current K
    const kNow = value("contact.conformity");
    if (kNow >= ks[0] && kNow <= ks[nk - 1]) {
      g.setLineDash([6, 4]); g.strokeStyle = "#000"; g.lineWidth = 1; g.beginPath(); g.moveTo(MAP.x0, ky(kNow)); g.lineTo(MAP.x0 + MAP.w, ky(kNow)); g.stroke(); g.setLineDash([]);
    }
    if (mapCursor) {
      const [i, j] = mapCursor;
      g.strokeStyle = "#333"; g.strokeRect(X(i) - 3, Y(j) - 3, 6, 6);
      $("map-readout").textContent = "f = " + fmt(f[i]) + " Hz, K = " + fmt(ks[j]) + ": Re W′ = " + fmt(z[j][i]) + " W (" + (z[j][i] < 0 ? "grows" : "decays") + ")";
    }
  }
  function drawMapBase(c, m) {
    const g = c.getContext("2d");
    const f = m.frequency_hz, ks = m.conformity, z = m.re_w_w;
    const nf = f.length, nk = ks.length;
    let zmax = 0;
    for (const row of z) for (const v of row) zmax = Math.max(zmax, Math.abs(v));
    const z0 = zmax / 1e4 || 1;
    const img = g.createImageData(nf, nk);
    for (let j = 0; j < nk; j++) {
      const row = z[j], y = nk - 1 - j;
      for (let i = 0; i < nf; i++) {
        const [r, gg, b] = colour(row[i], z0);
        const o = 4 * (y * nf + i);
        img.data[o] = r; img.data[o + 1] = gg; img.data[o + 2] = b; img.data[o + 3] = 255;
      }
    }
    const off = document.createElement("canvas");
    off.width = nf; off.height = nk;
    off.getContext("2d").putImageData(img, 0, 0);
    g.imageSmoothingEnabled = false;
    // the grid is log-spaced in f when the deck's spacing is log: cells map to equal widths
    g.drawImage(off, MAP.x0, MAP.y0, MAP.w, MAP.h);
    const X = (i) => MAP.x0 + ((i + 0.5) * MAP.w) / nf;
    const Y = (j) => MAP.y0 + MAP.h - ((j + 0.5) * MAP.h) / nk;
    // zero contour by marching squares on the cell centres
    g.strokeStyle = "#000"; g.lineWidth = 1.5; g.beginPath();
    for (let j = 0; j + 1 < nk; j++) {
      for (let i = 0; i + 1 < nf; i++) {
        const a = z[j][i], b = z[j][i + 1], cc = z[j + 1][i + 1], d = z[j + 1][i];
        const neg = (a < 0) + (b < 0) + (cc < 0) + (d < 0);
        if (neg === 0 || neg === 4) continue; // no zero crossing in this cell (most of them)
        const pts = [];
        const edge = (za, zb, xa, ya, xb, yb) => {
          if ((za < 0) !== (zb < 0)) { const t = za / (za - zb); pts.push([xa + t * (xb - xa), ya + t * (yb - ya)]); }
        };
        edge(a, b, X(i), Y(j), X(i + 1), Y(j));
        edge(b, cc, X(i + 1), Y(j), X(i + 1), Y(j + 1));
        edge(cc, d, X(i + 1), Y(j + 1), X(i), Y(j + 1));
        edge(d, a, X(i), Y(j + 1), X(i), Y(j));
        for (let p = 0; p + 1 < pts.length; p += 2) { g.moveTo(pts[p][0], pts[p][1]); g.lineTo(pts[p + 1][0], pts[p + 1][1]); }
      }
    }
    g.stroke();
    // axes
    g.fillStyle = "#000"; g.font = "11px sans-serif"; g.strokeStyle = "#000"; g.lineWidth = 1;
    g.strokeRect(MAP.x0, MAP.y0, MAP.w, MAP.h);
    const logSpaced = nf > 2 && Math.abs(f[1] / f[0] - f[nf - 1] / f[nf - 2]) < 1e-6;
    const fx = (t) => logSpaced ? MAP.x0 + (MAP.w * Math.log(t / f[0])) / Math.log(f[nf - 1] / f[0]) : MAP.x0 + (MAP.w * (t - f[0])) / (f[nf - 1] - f[0]);
    for (const t of [20, 50, 100, 200, 500, 1000, 2000, 5000, 10000]) {
      if (t < f[0] || t > f[nf - 1]) continue;
      const x = fx(t); g.fillRect(x, MAP.y0 + MAP.h, 1, 5); g.fillText(String(t), x - 10, MAP.y0 + MAP.h + 17);
    }
    g.fillText("frequency (Hz)", MAP.x0 + MAP.w / 2 - 36, MAP.y0 + MAP.h + 32);
    const ky = (k) => MAP.y0 + MAP.h - (MAP.h * (k - ks[0])) / (ks[nk - 1] - ks[0]);
    for (let k = Math.ceil(ks[0] / 10) * 10; k <= ks[nk - 1]; k += 10) { const y = ky(k); g.fillRect(MAP.x0 - 5, y, 5, 1); g.fillText(String(k), MAP.x0 - 26, y + 4); }
    g.save(); g.translate(14, MAP.y0 + MAP.h / 2 + 20); g.rotate(-Math.PI / 2); g.fillText("K (–)", 0, 0); g.restore();
    g.fillStyle = "#c1121f"; g.fillText("red: Re W′ < 0 (grows)", MAP.x0 + MAP.w - 290, MAP.y0 + MAP.h + 32);
    g.fillStyle = "#1d3557"; g.fillText("blue: Re W′ > 0 (decays)", MAP.x0 + MAP.w - 150, MAP.y0 + MAP.h + 32);
  }
  function mapCellAt(px, py) {
    const m = W.lastMap; if (!m) return null;
    const nf = m.frequency_hz.length, nk = m.conformity.length;
    const i = Math.floor(((px - MAP.x0) / MAP.w) * nf), j = Math.floor(((MAP.y0 + MAP.h - py) / MAP.h) * nk);
    return i >= 0 && i < nf && j >= 0 && j < nk ? [i, j] : null;
  }
  function canvasXY(c, e) {
    const r = c.getBoundingClientRect();
    return [((e.clientX - r.left) * c.width) / r.width, ((e.clientY - r.top) * c.height) / r.height];
  }
  function wireCanvases() {
    const mc = $("map"), vc = $("verdict");
    mc.addEventListener("mousemove", (e) => { const [x, y] = canvasXY(mc, e); const cell = mapCellAt(x, y); if (cell) { mapCursor = cell; drawMap(); } });
    mc.addEventListener("keydown", (e) => {
      const m = W.lastMap; if (!m) return;
      const c = mapCursor || [0, 0], nf = m.frequency_hz.length, nk = m.conformity.length;
      const d = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] }[e.key];
      if (!d) return;
      e.preventDefault();
      mapCursor = [Math.max(0, Math.min(nf - 1, c[0] + d[0] * (e.shiftKey ? 10 : 1))), Math.max(0, Math.min(nk - 1, c[1] + d[1]))];
      drawMap();
    });
    vc.addEventListener("mousemove", (e) => { vCursor = verdictIndexAt(canvasXY(vc, e)[0]); drawVerdict(); });
    vc.addEventListener("keydown", (e) => {
      const r = W.lastResponse; if (!r) return;
      const d = { ArrowLeft: -1, ArrowRight: 1 }[e.key]; if (!d) return;
      e.preventDefault();
      vCursor = Math.max(0, Math.min(r.frequency_hz.length - 1, (vCursor < 0 ? 0 : vCursor) + d * (e.shiftKey ? 10 : 1)));
      drawVerdict();
    });
  }

  function download() {
    const text = W.toml || "";
    const a = el("a", { download: "wheelrail-deck.toml", href: URL.createObjectURL(new Blob([text], { type: "application/toml" })) });
    document.body.appendChild(a); a.click(); a.remove();
  }

  async function start() {
    schema = await (await fetch("/api/schema")).json();
    for (const p of schema.params) reference[p.key] = p.reference;
    readUrl();
    buildControls();
    refreshInputs();
    wireCanvases();
    changed("start");
  }
  start().catch((e) => showError("cannot start: " + e.message));
})();
