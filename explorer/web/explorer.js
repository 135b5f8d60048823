// The design explorer's page: sliders and fields for a model's parameters; every edit
// asks the Rust core (WebAssembly, explorer/src/lab.rs) again and redraws. A refusal of
// the core is shown beside its field and nothing is plotted from it.
"use strict";

(function () {
  const bytes = Uint8Array.from(atob(EXPLORER_WASM_BASE64), (c) => c.charCodeAt(0));
  wasm_bindgen.initSync({ module: bytes });
  const core = wasm_bindgen;
  const call = (name, ...args) => JSON.parse(core[name](...args));

  const catalogue = call("catalogue");
  const $ = (id) => document.getElementById(id);
  const state = { model: null, values: {}, plots: {} };
  const CLASSES = ["A", "B", "C", "D", "E", "F", "G", "H"];

  for (const m of catalogue.models) {
    $("model").add(new Option(m.name, m.name));
  }
  for (const c of CLASSES) {
    $("class").add(new Option("ISO " + c, c, c === "C", c === "C"));
  }

  function offer() {
    return catalogue.models.find((m) => m.name === state.model);
  }

  // A slider's position (0..1000) and value: logarithmic where the range is positive.
  function toSlider(p, v) {
    if (p.min > 0) return (1000 * Math.log(v / p.min)) / Math.log(p.max / p.min);
    return (1000 * (v - p.min)) / (p.max - p.min);
  }
  function fromSlider(p, s) {
    if (p.min > 0) return p.min * Math.pow(p.max / p.min, s / 1000);
    return p.min + ((p.max - p.min) * s) / 1000;
  }
  function tidy(v) {
    return Number(v.toPrecision(4));
  }

  function buildParameters() {
    const aside = $("parameters");
    aside.innerHTML = "";
    state.values = {};
    for (const p of offer().parameters) {
      state.values[p.name] = p.start;
      const row = document.createElement("div");
      row.className = "parameter";
      row.innerHTML =
        `<label for="slider-${p.name}"><b>${p.name}</b> <span>${p.unit}</span></label>` +
        `<input type="range" id="slider-${p.name}" min="0" max="1000" step="1" list="paper-${p.name}">` +
        `<input type="number" id="field-${p.name}" step="any" title="${p.description.replace(/"/g, "&quot;")}">` +
        (p.paper ? `<span class="paper" id="paper-note-${p.name}">${p.paper.source}: ${p.paper.value}</span>` +
          `<datalist id="paper-${p.name}"><option value="${toSlider(p, p.paper.value)}"></option></datalist>` : "") +
        `<p class="error" id="error-${p.name}"></p>`;
      aside.appendChild(row);
      const slider = row.querySelector("input[type=range]");
      const field = row.querySelector("input[type=number]");
      slider.value = toSlider(p, p.start);
      field.value = p.start;
      slider.addEventListener("input", () => {
        const v = tidy(fromSlider(p, Number(slider.value)));
        field.value = v;
        edit(p.name, v);
      });
      field.addEventListener("change", () => {
        const text = field.value.trim();
        const v = text === "" ? NaN : Number(text);
        if (!Number.isFinite(v)) {
          showError(p.name, `${p.name}: "${field.value}" is not a number`);
          return;
        }
        if (v >= p.min && v <= p.max) slider.value = toSlider(p, v);
        edit(p.name, v);
      });
    }
  }

  function clearErrors() {
    document.querySelectorAll(".error").forEach((e) => (e.textContent = ""));
  }
  function showError(parameter, message) {
    const slot = (parameter && $("error-" + parameter)) || $("error");
    slot.textContent = message;
  }

  // Every result or the first refusal: nothing is drawn unless all succeed.
  function compute() {
    const model = state.model;
    const params = JSON.stringify(state.values);
    const results = {};
    const asks = [
      ["analysis", () => call("analyze", model, params)],
      ["gain", () => call("frequency_response", model, params, 0.1, 50, 300)],
      ["response", () => call("response", model, params, $("kind").value)],
    ];
    // The rig has no road: its plate 1 is driven by the valve.
    if (!offer().rig) {
      asks.push(["road", () => call("random_road", model, params, $("class").value, Number($("speed").value))]);
    }
    if (offer().rig) {
      const others = Object.fromEntries(Object.entries(state.values).filter(([k]) => k !== "Ms"));
      asks.push(["table1", () => call("table1", JSON.stringify(others), $("experiment").value)]);
    } else {
      const [x, y] = carpetAxes();
      asks.push(["carpet", () => call("carpet", model, params, x, y, $("class").value, Number($("speed").value))]);
    }
    for (const [key, ask] of asks) {
      const r = ask();
      if (r.error !== undefined) return { error: r };
      results[key] = r;
    }
    return results;
  }

  function carpetAxes() {
    const names = offer().parameters.map((p) => p.name);
    const ks = names.find((n) => n.startsWith("Ks"));
    const bs = names.find((n) => n.startsWith("Bs"));
    return [ks, bs];
  }

  function edit(name, value) {
    state.values[name] = value;
    redraw();
  }

  function redraw() {
    const started = performance.now();
    clearErrors();
    const results = compute();
    if (results.error) {
      showError(results.error.parameter, results.error.error);
    } else {
      drawResponse(results.response);
      drawGain(results.gain);
      drawModes(results.analysis);
      $("road-card").classList.toggle("hidden", !results.road);
      if (results.road) drawRoad(results.road);
      $("carpet-card").classList.toggle("hidden", !results.carpet);
      $("table1-card").classList.toggle("hidden", !results.table1);
      if (results.carpet) drawCarpet(results.carpet);
      if (results.table1) drawTable1(results.table1);
    }
    const ms = performance.now() - started;
    $("timing").dataset.ms = String(ms);
    $("timing").textContent = `redrawn in ${ms.toFixed(1)} ms`;
  }

  const COLOURS = ["#222", "#c47f00", "#d0287a", "#2a6fdb", "#3a9a3a", "#777"];

  function plot(key, target, data, series, options = {}) {
    const element = $(target);
    if (state.plots[key]) state.plots[key].destroy();
    const opts = {
      width: 440, height: 240,
      series: [{}, ...series.map((s, i) => ({ label: s.label, stroke: s.colour || COLOURS[i % COLOURS.length], width: 1.5, scale: s.scale || "y" }))],
      axes: options.axes || [{}, {}],
      scales: options.scales || { x: { time: false } },
      legend: { live: false },
    };
    state.plots[key] = new uPlot(opts, data, element);
    element.dataset.series = JSON.stringify(data.slice(1).map((d) => d.filter((_, i) => i % 25 === 0)));
  }

  function drawResponse(r) {
    const scaled = r.series.map((s) => ({ label: `${s.label} (${s.name})`, values: s.values, force: s.label === "tire force" }));
    const data = [r.time, ...scaled.map((s) => s.values)];
    plot("response", "response-plot", data, scaled.map((s) => ({ label: s.label, scale: s.force ? "N" : "y" })), {
      scales: { x: { time: false }, y: {}, N: {} },
      axes: [{ label: "time [s]" }, { label: "m", scale: "y" }, { side: 1, scale: "N", label: "N", grid: { show: false } }],
    });
  }

  // Decades as 1e-3, 0.01, ..., 100, 1e3: uPlot's default shows small ones as 0.
  function logLabels(u, values) {
    return values.map((v) => (v == null ? "" : v >= 0.01 && v < 1000 ? String(Number(v.toPrecision(1))) : v.toExponential(0)));
  }

  function drawGain(g) {
    const wanted = offer().gains;
    const functions = wanted.map((name) => g.transfer_functions.find((t) => t.name === name)).filter(Boolean);
    const data = [g.frequencies, ...functions.map((t) => t.magnitude)];
    plot("gain", "gain-plot", data, functions.map((t, i) => ({ label: `|${t.name}|`, scale: i === 0 ? "y" : "acc" })), {
      scales: { x: { time: false, distr: 3 }, y: { distr: 3 }, acc: { distr: 3 } },
      axes: [{ label: "frequency [Hz]" }, { scale: "y", values: logLabels, size: 60 },
        { side: 1, scale: "acc", grid: { show: false }, values: logLabels, size: 60 }],
    });
  }

  // The mode's shape as the shares of its kinetic energy by motion (largest first).
  function shape(m) {
    if (m.participation) {
      return Object.entries(m.participation).sort((a, b) => b[1] - a[1]).filter(([, v]) => v >= 0.01)
        .map(([k, v]) => `${k} ${v.toFixed(2)}`).join(", ");
    }
    if (m.body_participation !== undefined) {
      const body = m.body_participation;
      return `body ${body.toFixed(2)}, wheel ${(1 - body).toFixed(2)}`;
    }
    return "";
  }

  function drawModes(a) {
    const body = $("modes").tBodies[0];
    body.innerHTML = "";
    for (const m of a.modes) {
      const row = body.insertRow();
      row.dataset.mode = m.name;
      const cells = [m.name, m.natural_frequency_hz, m.damping_ratio, shape(m)];
      cells.forEach((v, i) => {
        const cell = row.insertCell();
        if (typeof v === "number") {
          cell.dataset.value = String(v);
          cell.textContent = v.toFixed(4);
        } else cell.textContent = v;
        cell.className = ["name", "frequency", "damping", "shape"][i];
      });
    }
  }

  function drawRoad(r) {
    const body = $("rms").tBodies[0];
    body.innerHTML = "";
    const rows = [["Wk comfort (" + r.comfort.output + ")", r.comfort.rms, "m/s2", "comfort"]];
    for (const [name, value] of Object.entries(r.rms)) rows.push([name, value, "", name]);
    for (const [label, value, unit, key] of rows) {
      const row = body.insertRow();
      row.dataset.key = key;
      row.insertCell().textContent = label;
      const cell = row.insertCell();
      cell.dataset.value = String(value);
      cell.textContent = value.toPrecision(5) + (unit ? " " + unit : "");
    }
  }

  function drawCarpet(c) {
    const canvas = $("carpet");
    const g = canvas.getContext("2d");
    g.clearRect(0, 0, canvas.width, canvas.height);
    const flat = c.comfort.flat();
    const lo = Math.min(...flat), hi = Math.max(...flat);
    const [left, top, w, h] = [70, 10, 330, 240];
    const cw = w / c.xs.length, ch = h / c.ys.length;
    c.comfort.forEach((row, j) => row.forEach((v, i) => {
      const t = hi > lo ? (v - lo) / (hi - lo) : 0;
      g.fillStyle = `rgb(${Math.round(40 + 200 * t)}, ${Math.round(200 - 120 * t)}, ${Math.round(220 - 170 * t)})`;
      const y = top + h - (j + 1) * ch;
      g.fillRect(left + i * cw, y, cw, ch);
      g.fillStyle = "#111";
      g.font = "10px sans-serif";
      g.fillText(v.toFixed(3), left + i * cw + 4, y + ch / 2);
    }));
    g.strokeStyle = "#000";
    g.lineWidth = 2;
    g.strokeRect(left + 2 * cw, top + h - 3 * ch, cw, ch);
    g.fillStyle = "#222";
    g.fillText(`${c.x} (x): ${c.xs[0].toPrecision(3)} .. ${c.xs[4].toPrecision(3)}`, left, top + h + 18);
    g.save();
    g.translate(14, top + h);
    g.rotate(-Math.PI / 2);
    g.fillText(`${c.y} (y): ${c.ys[0].toPrecision(3)} .. ${c.ys[4].toPrecision(3)}`, 0, 0);
    g.restore();
    canvas.dataset.comfort = JSON.stringify(c.comfort);
    $("carpet-note").textContent = `The framed cell is the design; half to twice ${c.x} and ${c.y}. RMS ${c.tire} from ${Math.min(...c.tire_force.flat()).toFixed(0)} to ${Math.max(...c.tire_force.flat()).toFixed(0)} N.`;
  }

  function drawTable1(t) {
    const runs = t.runs;
    const data = [t.time, ...runs.map((r) => r.body.map((v) => 1e3 * v)), runs[0].plate.map((v) => 1e3 * v)];
    plot("table1", "table1-plot", data, [...runs.map((r, i) => ({ label: `Ms ${r.Ms} kg`, colour: COLOURS[i] })), { label: "plate 1 (road)", colour: "#2a6fdb" }], {
      axes: [{ label: "time [s]" }, { label: "mm" }],
    });
    const body = $("table1").tBodies[0];
    body.innerHTML = "";
    for (const r of runs) {
      const row = body.insertRow();
      row.dataset.ms = String(r.Ms);
      row.insertCell().textContent = `${r.experiment}, Ms = ${r.Ms} kg`;
      const peak = row.insertCell();
      peak.dataset.value = String(r.peak);
      peak.textContent = (1e3 * r.peak).toFixed(3);
      row.insertCell().textContent = (1e3 * r.undershoot).toFixed(3);
    }
    $("table1-note").textContent = `Experiment ${t.experiment}: the valve open ${t.width} % of each ${t.period} s at 0.4 MPa (paper 2, Table 1).`;
  }

  function choose(model) {
    state.model = model;
    $("summary").textContent = offer().summary;
    buildParameters();
    redraw();
  }

  $("model").addEventListener("change", () => choose($("model").value));
  for (const id of ["kind", "class", "speed", "experiment"]) $(id).addEventListener("change", redraw);
  choose(catalogue.models[0].name);
  document.body.dataset.ready = "true";
})();
