// standoff explorer: the page's logic. The numbers all come from the WebAssembly module
// (web/src/bindings.cpp, the C++ library); this file holds the controls, the animation and the
// plots. The page's scenario is a scenario file's tree (docs/scenario-files.md) that the
// controls edit; every change sends it to standoffModule.run, which parses it with the CLI's reader.
"use strict";

const DEG = Math.PI / 180;
const CURVE_POINTS = 81;
const COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"];

const explorer = {
  ready: false,
  runs: 0,            // completed runs (successful or not)
  computeMs: [],      // wall time of each standoffModule.run call, measured here
  scenario: null,     // the tree the controls edit
  startOnOrbit: false,
  result: null,       // the last successful run
  meta: null,
  error: "",
  policies: [],
  frame: 0,
};
window.explorer = explorer;

// ---- scenario tree helpers -------------------------------------------------------------------

const clone = (value) => JSON.parse(JSON.stringify(value));
// A number of the tree; the string "inf" (how JSON carries an infinite sigma) is Infinity, not
// the NaN that Number("inf") gives.
const numberOf = (value) => {
  if (typeof value !== "string") return value;
  const text = value.trim().toLowerCase();
  return text === "inf" || text === "+inf" || text === "infinity" ? Infinity : Number(value);
};
const format = (value, digits = 12) => {
  const x = numberOf(value);
  if (!Number.isFinite(x)) return String(x === Infinity ? "inf" : x);
  return Number(x.toPrecision(digits)).toString();
};

// What the page sends: the tree, with the aircraft started on the orbit when asked
// (θ₁ = 0, θᵢ = θ₁ + (i − 1) γ_des, the Sec. V.B start).
function scenarioToSend() {
  const tree = clone(explorer.scenario);
  if (explorer.startOnOrbit) {
    const gamma = numberOf(tree.policy.separation_deg);
    tree.aircraft.forEach((aircraft, i) => {
      delete aircraft.position_m;
      delete aircraft.heading_rad;
      let angle = i * gamma;
      while (angle > 360) angle -= 360;
      while (angle < -360) angle += 360;
      aircraft.start = { on_orbit: true, polar_angle_deg: angle };
    });
  }
  return tree;
}

// ---- controls ---------------------------------------------------------------------------------

const ui = { targetHeadingDeg: 0, windFromDeg: 0 };

function targetSpeed(s) { return Math.hypot(...s.target.velocity_mps); }
function setTargetVelocity(s, speed, headingDeg) {
  s.target.velocity_mps = [speed * Math.cos(headingDeg * DEG), speed * Math.sin(headingDeg * DEG)];
}
function windSpeed(s) { return Math.hypot(...s.wind.velocity_mps); }
function setWind(s, speed, fromDeg) {
  // Meteorological, as the reader's wind.from_deg: from compass φ the air moves towards φ + 180°.
  s.wind = speed === 0 && fromDeg === 0 ? { velocity_mps: [0, 0] } : { speed_mps: speed, from_deg: fromDeg };
}
function windVelocity(s) {
  if (s.wind.velocity_mps) return s.wind.velocity_mps;
  const phi = s.wind.from_deg * DEG;
  return [-s.wind.speed_mps * Math.sin(phi), -s.wind.speed_mps * Math.cos(phi)];
}
const allAircraft = (s, key) => s.aircraft[0][key];
const setAllAircraft = (s, key, value) => s.aircraft.forEach((a) => { a[key] = value; });
const sensorSigma = (s, key) => (s.sensor[key] === undefined ? Infinity : numberOf(s.sensor[key]));
const setSensorSigma = (s, key, value) => {
  if (Number.isFinite(value)) s.sensor[key] = value;
  else if (key === "elevation_sigma_deg") delete s.sensor[key];
  else s.sensor[key] = "inf";
};

// Slider rows: id, label, unit, range (log sliders map log10), get/set on the tree.
const CONTROL_GROUPS = [
  ["policy", [
    { id: "policy", label: "policy", type: "policy" },
    { id: "separation_deg", label: "γ_des", unit: "deg", min: -180, max: 180, step: 1,
      get: (s) => s.policy.separation_deg, set: (s, v) => { s.policy.separation_deg = v; } },
    { id: "standoff_m", label: "standoff r_des", unit: "m", min: 50, max: 1500, step: 5,
      get: (s) => s.policy.standoff_m, set: (s, v) => { s.policy.standoff_m = v; } },
    { id: "start", label: "start", type: "start" },
  ]],
  ["sensor", [
    { id: "range_sigma_m", label: "σ_R", unit: "m", min: 0.1, max: 10000, log: true, infinite: true,
      get: (s) => sensorSigma(s, "range_sigma_m"), set: (s, v) => setSensorSigma(s, "range_sigma_m", v) },
    { id: "bearing_sigma_deg", label: "σ_θ", unit: "deg", min: 0.01, max: 20, log: true, infinite: true,
      get: (s) => sensorSigma(s, "bearing_sigma_deg"), set: (s, v) => setSensorSigma(s, "bearing_sigma_deg", v) },
    { id: "sigma_hat_shown", type: "derived" },
    { id: "elevation_sigma_deg", label: "σ_ε (elevation)", unit: "deg", min: 0.01, max: 20, log: true, infinite: true,
      get: (s) => sensorSigma(s, "elevation_sigma_deg"), set: (s, v) => setSensorSigma(s, "elevation_sigma_deg", v) },
    { id: "max_range_m", label: "max slant range", unit: "m", min: 100, max: 20000, log: true, infinite: true,
      get: (s) => (s.sensor.max_range_m === undefined ? Infinity : s.sensor.max_range_m),
      set: (s, v) => { if (Number.isFinite(v)) s.sensor.max_range_m = v; else delete s.sensor.max_range_m; } },
    { id: "for_from_deg", label: "field of regard from", unit: "deg", min: -360, max: 360, step: 5,
      get: (s) => (s.sensor.field_of_regard_deg ? s.sensor.field_of_regard_deg[0] : -180),
      set: (s, v) => setFieldOfRegard(s, 0, v) },
    { id: "for_to_deg", label: "field of regard to", unit: "deg", min: -360, max: 360, step: 5,
      get: (s) => (s.sensor.field_of_regard_deg ? s.sensor.field_of_regard_deg[1] : 180),
      set: (s, v) => setFieldOfRegard(s, 1, v) },
    { id: "detection_probability", label: "P_d", unit: "", min: 0.01, max: 1, step: 0.01,
      get: (s) => (s.sensor.detection_probability === undefined ? 1 : s.sensor.detection_probability),
      set: (s, v) => { if (v === 1) delete s.sensor.detection_probability; else s.sensor.detection_probability = v; } },
  ]],
  ["target and wind", [
    { id: "target_speed_mps", label: "target speed", unit: "m/s", min: 0, max: 30, step: 0.5,
      get: (s) => targetSpeed(s), set: (s, v) => setTargetVelocity(s, v, ui.targetHeadingDeg) },
    { id: "target_heading_deg", label: "target heading", unit: "deg", min: -180, max: 180, step: 1,
      get: () => ui.targetHeadingDeg,
      set: (s, v) => { ui.targetHeadingDeg = v; setTargetVelocity(s, targetSpeed(s), v); } },
    { id: "target_model", label: "target model", type: "model" },
    { id: "target_altitude_m", label: "target altitude", unit: "m", min: 0, max: 3000, step: 10,
      get: (s) => s.target.altitude_m || 0, set: (s, v) => { s.target.altitude_m = v; } },
    { id: "wind_speed_mps", label: "wind speed", unit: "m/s", min: 0, max: 20, step: 0.5,
      get: (s) => windSpeed({ wind: { velocity_mps: windVelocity(s) } }),
      set: (s, v) => setWind(s, v, ui.windFromDeg) },
    { id: "wind_from_deg", label: "wind from (compass)", unit: "deg", min: -360, max: 360, step: 5,
      get: () => ui.windFromDeg,
      set: (s, v) => { ui.windFromDeg = v; setWind(s, windSpeed({ wind: { velocity_mps: windVelocity(s) } }), v); } },
  ]],
  ["aircraft (all)", [
    { id: "min_speed_mps", label: "min airspeed", unit: "m/s", min: 1, max: 60, step: 0.5,
      get: (s) => allAircraft(s, "speed_limits_mps")[0],
      set: (s, v) => s.aircraft.forEach((a) => { a.speed_limits_mps = [v, a.speed_limits_mps[1]]; }) },
    { id: "max_speed_mps", label: "max airspeed", unit: "m/s", min: 1, max: 60, step: 0.5,
      get: (s) => allAircraft(s, "speed_limits_mps")[1],
      set: (s, v) => s.aircraft.forEach((a) => { a.speed_limits_mps = [a.speed_limits_mps[0], v]; }) },
    { id: "nominal_speed_mps", label: "nominal airspeed", unit: "m/s", min: 1, max: 60, step: 0.5,
      get: (s) => allAircraft(s, "nominal_speed_mps"), set: (s, v) => setAllAircraft(s, "nominal_speed_mps", v) },
    { id: "turn_rate_limit_radps", label: "turn-rate limit", unit: "rad/s", min: 0.01, max: 1, step: 0.01,
      get: (s) => allAircraft(s, "turn_rate_limit_radps"), set: (s, v) => setAllAircraft(s, "turn_rate_limit_radps", v) },
    { id: "altitude_m", label: "altitude", unit: "m", min: 0, max: 3000, step: 10,
      get: (s) => allAircraft(s, "altitude_m") || 0, set: (s, v) => setAllAircraft(s, "altitude_m", v) },
  ]],
  ["time", [
    { id: "steps", label: "horizon (steps)", unit: "", min: 10, max: 3000, step: 10,
      get: (s) => s.time.steps, set: (s, v) => { s.time.steps = Math.round(v); } },
    { id: "step_s", label: "step T_s", unit: "s", min: 0.1, max: 5, step: 0.1,
      get: (s) => s.time.step_s, set: (s, v) => { s.time.step_s = v; } },
  ]],
];

function setFieldOfRegard(s, index, value) {
  const current = s.sensor.field_of_regard_deg ? [...s.sensor.field_of_regard_deg] : [-180, 180];
  current[index] = value;
  if (current[0] === -180 && current[1] === 180) delete s.sensor.field_of_regard_deg;
  else s.sensor.field_of_regard_deg = current;
}

const controls = {};  // id → {def, slider, box}

function sliderFrom(def, value) {
  if (!Number.isFinite(value)) return def.log ? Math.log10(def.max) : def.max;
  return def.log ? Math.log10(Math.max(def.min, Math.min(def.max, value))) : value;
}

function buildControls() {
  const aside = document.getElementById("controls");
  for (const [title, defs] of CONTROL_GROUPS) {
    const heading = document.createElement("h2");
    heading.textContent = title;
    aside.append(heading);
    for (const def of defs) {
      if (def.type === "derived") {
        const div = document.createElement("div");
        div.className = "derived";
        div.id = def.id;
        aside.append(div);
        continue;
      }
      const row = document.createElement("div");
      row.className = "control";
      const label = document.createElement("label");
      label.textContent = def.label;
      label.htmlFor = def.id;
      row.append(label);
      if (def.type) {
        const select = document.createElement("select");
        select.id = def.id;
        const options = def.type === "policy" ? explorer.policies.map((p) => [p.name, p.name + " — " + p.summary])
          : def.type === "start" ? [["file", "as in the scenario"], ["orbit", "on the orbit: θ₁ = 0, θᵢ = (i−1)γ_des"]]
            : [["constant_velocity", "constant velocity (4 states)"], ["static", "static (2 states)"]];
        for (const [value, text] of options) select.append(new Option(text, value));
        select.addEventListener("change", () => onSelect(def, select.value));
        row.append(select);
        controls[def.id] = { def, select };
      } else {
        const slider = document.createElement("input");
        slider.type = "range";
        slider.id = def.id;
        slider.min = def.log ? Math.log10(def.min) : def.min;
        slider.max = def.log ? Math.log10(def.max) : def.max;
        slider.step = def.log ? "any" : def.step;
        const box = document.createElement("input");
        box.type = "text";
        box.id = def.id + "_value";
        box.title = def.unit + (def.infinite ? " (inf: not measured / no limit)" : "");
        slider.addEventListener("input", () => {
          let value = def.log ? 10 ** Number(slider.value) : Number(slider.value);
          if (def.log) value = Number(value.toPrecision(3));
          if (def.infinite && Number(slider.value) >= Number(slider.max)) value = Infinity;
          box.value = format(value, 6);
          change(def, value);
        });
        box.addEventListener("change", () => {
          const text = box.value.trim().toLowerCase();
          const value = text === "inf" || text === "∞" ? Infinity : Number(text);
          slider.value = sliderFrom(def, value);
          change(def, value);
        });
        // The unit beside the box, not only in its tooltip.
        const unit = document.createElement("span");
        unit.className = "unit";
        unit.id = def.id + "_unit";
        unit.textContent = def.unit || "";
        row.append(slider, box, unit);
        controls[def.id] = { def, slider, box };
      }
      aside.append(row);
    }
  }
}

function showControls() {
  const s = explorer.scenario;
  const v = s.target.velocity_mps;
  if (Math.hypot(...v) > 0) ui.targetHeadingDeg = Number((Math.atan2(v[1], v[0]) / DEG).toPrecision(12));
  if (s.wind.from_deg !== undefined) ui.windFromDeg = s.wind.from_deg;
  else {
    const w = s.wind.velocity_mps;
    if (Math.hypot(...w) > 0) {
      let from = Math.atan2(-w[0], -w[1]) / DEG;
      if (from < 0) from += 360;
      ui.windFromDeg = Number(from.toPrecision(12));
    }
  }
  for (const { def, slider, box, select } of Object.values(controls)) {
    if (select) {
      select.value = def.type === "policy" ? s.policy.name
        : def.type === "start" ? (explorer.startOnOrbit ? "orbit" : "file") : s.estimation.target_model;
      continue;
    }
    const value = numberOf(def.get(s));
    slider.value = sliderFrom(def, value);
    box.value = format(value, 8);
  }
}

function change(def, value) {
  def.set(explorer.scenario, value);
  schedule();
}

function onSelect(def, value) {
  const s = explorer.scenario;
  if (def.type === "policy") {
    // Keep the shared keys and the values of keys both policies have; the new policy's other
    // keys take its defaults (a key the policy does not declare would be refused).
    const definition = explorer.policies.find((p) => p.name === value);
    const policy = { name: value, standoff_m: s.policy.standoff_m, separation_deg: s.policy.separation_deg };
    for (const key of definition.keys) policy[key.name] = s.policy[key.name] ?? key.default;
    s.policy = policy;
  } else if (def.type === "start") {
    explorer.startOnOrbit = value === "orbit";
  } else {
    const estimation = { target_model: value };
    if (value === "constant_velocity") {
      estimation.prior_position_sigma_m = s.estimation.prior_position_sigma_m ?? 1000;
      estimation.prior_velocity_sigma_mps = s.estimation.prior_velocity_sigma_mps ?? 100;
    }
    s.estimation = estimation;
  }
  schedule();
}

// ---- running ----------------------------------------------------------------------------------

let pending = false;
function schedule() {
  if (pending) return;
  pending = true;
  requestAnimationFrame(() => { pending = false; recompute(); });
}

function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted.length ? sorted[Math.floor(sorted.length / 2)] : NaN;
}

function recompute() {
  const text = JSON.stringify(scenarioToSend());
  const start = performance.now();
  const result = standoffModule.run(text, CURVE_POINTS);
  const computeMs = performance.now() - start;
  explorer.runs += 1;
  const views = document.getElementById("views");
  if (!result.ok) {
    explorer.error = result.error;
    document.getElementById("message").textContent = result.error;
    views.classList.add("stale");
    return;
  }
  explorer.error = "";
  document.getElementById("message").textContent = "";
  views.classList.remove("stale");
  explorer.computeMs.push(computeMs);
  const meta = JSON.parse(result.meta);
  explorer.result = result;
  explorer.meta = meta;
  const drawStart = performance.now();
  showNumbers(meta, computeMs);
  updateCharts(result, meta);
  prepareMap(result, meta);
  explorer.frame = Math.min(explorer.frame, result.time_s.length - 1);
  const scrub = document.getElementById("scrub");
  scrub.max = result.time_s.length - 1;
  drawFrame();
  document.getElementById("draw-ms").textContent = (performance.now() - drawStart).toFixed(1);
}

function showNumbers(meta, computeMs) {
  document.getElementById("final-epoch").textContent = String(meta.scenario.time.steps);
  document.getElementById("final-eta-hat").textContent = format(meta.final_eta_hat);
  document.getElementById("final-rho-max").textContent = format(meta.final_rho_max_m);
  document.getElementById("sigma-hat").textContent = format(meta.sigma_hat, 6);
  // Per aircraft, as run.json's measured_fraction of `standoff simulate`.
  document.getElementById("measured-fraction").textContent = (meta.measured_fraction || [])
    .map((f, i) => `${i + 1}: ${(100 * f).toFixed(0)} %`).join(", ");
  document.getElementById("sigma_hat_shown").textContent =
    "σ̂ = r_min σ_θ / σ_R = " + format(meta.sigma_hat, 6) +
    (numberOf(meta.sigma_hat) < 1 ? " (bearing-dominated)" : " (range-dominated)");
  document.getElementById("compute-ms").textContent = computeMs.toFixed(1);
  document.getElementById("compute-median-ms").textContent = median(explorer.computeMs).toFixed(1);
  document.getElementById("compute-count").textContent = String(explorer.computeMs.length);
  const t = meta.timing_ms;
  document.getElementById("compute-detail").textContent =
    `in C++: simulate ${t.simulate.toFixed(1)}, information ${t.information.toFixed(1)}, ` +
    `σ̂ curve ${t.curve.toFixed(1)}, parse ${t.parse.toFixed(1)}`;
  document.getElementById("warnings").textContent =
    meta.warnings.map((w) => "warning: " + w).join("\n") + (meta.curve_note ? "\nσ̂ curve: " + meta.curve_note : "");
}

// ---- charts (uPlot) ---------------------------------------------------------------------------

const charts = {};

// A plug-in drawing the animation's current time as a vertical line.
function timeMarker() {
  return {
    hooks: {
      draw: (u) => {
        if (!explorer.result || u.scales.x.distr === 3) return;
        const t = explorer.result.time_s[explorer.frame];
        const x = u.valToPos(t, "x", true);
        const ctx = u.ctx;
        ctx.save();
        ctx.strokeStyle = "#888";
        ctx.setLineDash([4, 4]);
        ctx.beginPath();
        ctx.moveTo(x, u.bbox.top);
        ctx.lineTo(x, u.bbox.top + u.bbox.height);
        ctx.stroke();
        ctx.restore();
      },
    },
  };
}

function makeChart(id, title, xLabel, yLabel, series, options = {}) {
  const element = document.getElementById(id);
  const chart = new uPlot({
    title, width: 420, height: 230,
    plugins: [timeMarker()],
    scales: { x: { time: false, ...(options.xLog ? { distr: 3 } : {}) }, y: options.yLog ? { distr: 3 } : {} },
    axes: [{ label: xLabel }, { label: yLabel, size: 60 }],
    series: [{}, ...series],
    legend: { show: true },
  }, [[0], ...series.map(() => [null])], element);
  charts[id] = chart;
  return chart;
}

function seriesFor(count, name, dash) {
  return Array.from({ length: count }, (_, i) => ({ label: `${name}${i + 1}`, stroke: COLORS[i % COLORS.length], width: 1.5, dash }));
}

function updateCharts(result, meta) {
  const n = meta.aircraft;
  const key = String(n);
  if (explorer.chartKey !== key) {
    for (const chart of Object.values(charts)) chart.destroy();
    for (const id of Object.keys(charts)) delete charts[id];
    makeChart("chart-range", "range to the target and the standoff", "t [s]", "r [m]",
      [...seriesFor(n, "r"), { label: "r_des", stroke: "#000", dash: [6, 4], width: 1 }]);
    makeChart("chart-gamma", "phase separation γ(t)", "t [s]", "γ [deg]",
      n === 2 ? [{ label: "γ", stroke: COLORS[2], width: 1.5 }, { label: "γ_des", stroke: "#000", dash: [6, 4], width: 1 }] : [{ label: "γ (two aircraft only)", stroke: "#ccc" }]);
    makeChart("chart-eta", "η̂(t) = det J / det J_ideal", "t [s]", "η̂", [{ label: "η̂", stroke: COLORS[0], width: 1.5 }]);
    makeChart("chart-rho", "ρ_max(t): largest 1σ position error", "t [s]", "ρ_max [m]", [{ label: "ρ_max", stroke: COLORS[1], width: 1.5 }], { yLog: true });
    makeChart("chart-curve", "η̂_final against σ̂ (this trajectory)", "σ̂", "η̂_final",
      [{ label: "η̂_final(σ̂)", stroke: COLORS[3], width: 1.5 }, { label: "current σ̂", stroke: "#000", points: { show: true, size: 8 }, width: 0 }],
      { xLog: true });
    explorer.chartKey = key;
  }
  const t = Array.from(result.time_s);
  const standoff = numberOf(meta.scenario.policy.standoff_m);
  charts["chart-range"].setData([t, ...result.range_m.map((r) => Array.from(r)), t.map(() => standoff)]);
  const gammaDes = numberOf(meta.scenario.policy.separation_deg);
  charts["chart-gamma"].setData(n === 2
    ? [t, Array.from(result.gamma_rad, (g) => g / DEG), t.map(() => gammaDes)]
    : [t, t.map(() => null)]);
  const epochs = Array.from(result.epoch_time_s);
  charts["chart-eta"].setData([epochs, Array.from(result.eta_hat)]);
  charts["chart-rho"].setData([epochs, Array.from(result.rho_max_m, (r) => (Number.isFinite(r) && r > 0 ? r : null))]);
  if (result.curve_sigma_hat) {
    const sigma = Array.from(result.curve_sigma_hat);
    const current = numberOf(meta.sigma_hat);
    const marked = Number.isFinite(current) && current > 0;  // a log axis: σ̂ = 0 has no place
    const xs = (marked ? [...sigma, current] : sigma).sort((a, b) => a - b);
    const curve = new Map(sigma.map((s, i) => [s, result.curve_eta_hat[i]]));
    charts["chart-curve"].setData([xs, xs.map((x) => (curve.has(x) ? curve.get(x) : null)),
      xs.map((x) => (marked && x === current ? numberOf(meta.curve_eta_hat_at_sigma_hat) : null))]);
  } else {
    charts["chart-curve"].setData([[1e-2, 1e2], [null, null], [null, null]]);
  }
}

// ---- map (canvas) -----------------------------------------------------------------------------

let mapView = null;

function niceFactor(value) {
  // The largest of 1, 2, 5 × 10^n not above value (at least 1), as the CLI's run plot.
  if (!(value > 1) || !Number.isFinite(value)) return 1;
  const exponent = Math.floor(Math.log10(value));
  for (const mantissa of [5, 2, 1]) if (mantissa * 10 ** exponent <= value) return mantissa * 10 ** exponent;
  return 10 ** exponent;
}

function semiAxes(pxx, pxy, pyy) {
  const mean = (pxx + pyy) / 2;
  const radius = Math.hypot((pxx - pyy) / 2, pxy);
  const angle = 0.5 * Math.atan2(2 * pxy, pxx - pyy);
  return [Math.sqrt(Math.max(mean + radius, 0)), Math.sqrt(Math.max(mean - radius, 0)), angle];
}

function prepareMap(result, meta) {
  let xmin = Infinity; let xmax = -Infinity; let ymin = Infinity; let ymax = -Infinity;
  const extend = (xs, ys) => {
    for (let i = 0; i < xs.length; ++i) {
      xmin = Math.min(xmin, xs[i]); xmax = Math.max(xmax, xs[i]);
      ymin = Math.min(ymin, ys[i]); ymax = Math.max(ymax, ys[i]);
    }
  };
  result.x_m.forEach((xs, i) => extend(xs, result.y_m[i]));
  extend(result.target_x_m, result.target_y_m);
  const pad = 0.06 * Math.max(xmax - xmin, ymax - ymin, 1);
  const extent = Math.max(xmax - xmin, ymax - ymin);
  // Ellipse magnification: the largest 1σ semi-axis after the first tenth of the run about 8 %
  // of the track's extent (the first epochs carry the prior's kilometres).
  let largest = 0;
  const epochs = result.p_xx_m2.length;
  for (let k = Math.floor(epochs / 10); k < epochs; ++k) {
    const [major] = semiAxes(result.p_xx_m2[k], result.p_xy_m2[k], result.p_yy_m2[k]);
    if (Number.isFinite(major)) largest = Math.max(largest, major);
  }
  const scale = largest > 0 ? niceFactor(0.08 * extent / largest) : 1;
  // The canvas takes the tracks' aspect (within limits), so that a long track is not a strip.
  const canvas = document.getElementById("map");
  // (Resized only when the size changes: resizing a canvas reallocates it.)
  const width = Math.max(600, Math.min(1400, document.getElementById("views").clientWidth - 40));
  const aspect = (ymax - ymin + 2 * pad) / (xmax - xmin + 2 * pad);
  const height = Math.round(Math.max(260, Math.min(620, (width - 50) * aspect + 30)));
  if (canvas.width !== width) canvas.width = width;
  if (canvas.height !== height) canvas.height = height;
  mapView = { xmin: xmin - pad, xmax: xmax + pad, ymin: ymin - pad, ymax: ymax + pad, scale,
    standoff: numberOf(meta.scenario.policy.standoff_m) };
  document.getElementById("map-legend").textContent =
    `ground tracks (x east, y north; metres) · target ■ and its path · dashed: standoff circle · ` +
    `1σ CRLB position ellipse ×${scale} at the current epoch (faint: every 50th) · thin lines: aircraft seeing the target`;
}

function drawFrame() {
  const result = explorer.result;
  if (!result || !mapView) return;
  const canvas = document.getElementById("map");
  const ctx = canvas.getContext("2d");
  const w = canvas.width; const h = canvas.height;
  const v = mapView;
  const metres = Math.min((w - 50) / (v.xmax - v.xmin), (h - 30) / (v.ymax - v.ymin));
  const ox = 40 + ((w - 50) - metres * (v.xmax - v.xmin)) / 2;
  const oy = 10 + ((h - 30) - metres * (v.ymax - v.ymin)) / 2;
  const X = (x) => ox + (x - v.xmin) * metres;
  const Y = (y) => oy + (v.ymax - y) * metres;
  ctx.clearRect(0, 0, w, h);
  ctx.fillStyle = "#fff";
  ctx.fillRect(0, 0, w, h);
  // Axes ticks: a scale bar.
  const bar = niceFactor((v.xmax - v.xmin) / 5);
  ctx.strokeStyle = "#333"; ctx.fillStyle = "#333"; ctx.lineWidth = 2;
  ctx.beginPath(); ctx.moveTo(45, h - 12); ctx.lineTo(45 + bar * metres, h - 12); ctx.stroke();
  ctx.font = "11px system-ui"; ctx.fillText(`${bar} m`, 50 + bar * metres, h - 8);
  const k = explorer.frame;
  const tx = result.target_x_m; const ty = result.target_y_m;
  // Target path and standoff circle about the current target position.
  ctx.lineWidth = 1; ctx.strokeStyle = "#999"; ctx.setLineDash([]);
  ctx.beginPath();
  for (let i = 0; i < tx.length; ++i) (i ? ctx.lineTo : ctx.moveTo).call(ctx, X(tx[i]), Y(ty[i]));
  ctx.stroke();
  ctx.setLineDash([6, 5]); ctx.strokeStyle = "#444";
  ctx.beginPath(); ctx.arc(X(tx[k]), Y(ty[k]), v.standoff * metres, 0, 2 * Math.PI); ctx.stroke();
  ctx.setLineDash([]);
  // Aircraft tracks: faint whole path, solid up to now; lines of sight when measured.
  result.x_m.forEach((xs, i) => {
    const ys = result.y_m[i];
    ctx.strokeStyle = COLORS[i % COLORS.length];
    ctx.globalAlpha = 0.18; ctx.lineWidth = 1;
    ctx.beginPath();
    for (let j = 0; j < xs.length; ++j) (j ? ctx.lineTo : ctx.moveTo).call(ctx, X(xs[j]), Y(ys[j]));
    ctx.stroke();
    ctx.globalAlpha = 1; ctx.lineWidth = 1.6;
    ctx.beginPath();
    for (let j = 0; j <= k; ++j) (j ? ctx.lineTo : ctx.moveTo).call(ctx, X(xs[j]), Y(ys[j]));
    ctx.stroke();
    if (result.measured[i][k]) {
      ctx.globalAlpha = 0.35; ctx.lineWidth = 0.8;
      ctx.beginPath(); ctx.moveTo(X(xs[k]), Y(ys[k])); ctx.lineTo(X(tx[k]), Y(ty[k])); ctx.stroke();
      ctx.globalAlpha = 1;
    }
    // The aircraft: a triangle along its heading (screen y points down).
    const psi = result.heading_rad[i][k];
    const cx = X(xs[k]); const cy = Y(ys[k]);
    ctx.fillStyle = COLORS[i % COLORS.length];
    ctx.beginPath();
    ctx.moveTo(cx + 9 * Math.cos(psi), cy - 9 * Math.sin(psi));
    ctx.lineTo(cx + 5 * Math.cos(psi + 2.5), cy - 5 * Math.sin(psi + 2.5));
    ctx.lineTo(cx + 5 * Math.cos(psi - 2.5), cy - 5 * Math.sin(psi - 2.5));
    ctx.closePath(); ctx.fill();
  });
  // CRLB ellipses: epoch k uses row k (row 0 is not sensed).
  const ellipse = (epoch, alpha) => {
    if (epoch < 0) return;
    const [a, b, angle] = semiAxes(result.p_xx_m2[epoch], result.p_xy_m2[epoch], result.p_yy_m2[epoch]);
    if (!Number.isFinite(a)) return;
    ctx.globalAlpha = alpha; ctx.strokeStyle = "#000"; ctx.lineWidth = 1.2;
    ctx.beginPath();
    ctx.ellipse(X(tx[epoch + 1]), Y(ty[epoch + 1]), Math.max(a * v.scale * metres, 0.5),
      Math.max(b * v.scale * metres, 0.5), -angle, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.globalAlpha = 1;
  };
  for (let epoch = 49; epoch < k - 1; epoch += 50) ellipse(epoch, 0.25);
  ellipse(k - 1, 1);
  ctx.fillStyle = "#000";
  ctx.fillRect(X(tx[k]) - 4, Y(ty[k]) - 4, 8, 8);
  document.getElementById("clock").textContent = `t = ${format(result.time_s[k], 6)} s`;
  document.getElementById("scrub").value = k;
  for (const chart of Object.values(charts)) chart.redraw(false, false);
}

// ---- animation --------------------------------------------------------------------------------

let playing = true;
let lastTick = 0;
let carry = 0;
function tick(now) {
  if (playing && explorer.result) {
    const dt = lastTick ? (now - lastTick) / 1000 : 0;
    const stepS = numberOf(explorer.meta.scenario.time.step_s);
    carry += dt * Number(document.getElementById("play-speed").value) / stepS;
    const advance = Math.floor(carry);
    if (advance > 0) {
      carry -= advance;
      explorer.frame = (explorer.frame + advance) % explorer.result.time_s.length;
      drawFrame();
    }
  }
  lastTick = now;
  requestAnimationFrame(tick);
}

function setPlaying(value) {
  playing = value;
  document.getElementById("play").textContent = playing ? "Pause" : "Play";
}

// ---- load and download ------------------------------------------------------------------------

// A TOML scenario read by the C++ reader: the CLI's messages, located "<file>:<line>:<col>: ".
function loadToml(text, sourceName) {
  const parsed = JSON.parse(standoffModule.parseToml(text, sourceName));
  if (!parsed.ok) {
    explorer.error = parsed.error;
    explorer.runs += 1;
    document.getElementById("message").textContent = parsed.error;
    document.getElementById("views").classList.add("stale");
    return false;
  }
  explorer.scenario = parsed.scenario;
  explorer.startOnOrbit = false;
  showControls();
  recompute();
  return true;
}

function scenarioTomlText() {
  const header = "standoff scenario written by the explorer (standoff " + (standoffModule.version ? standoffModule.version() : "") +
    ")\nrun: standoff simulate scenario.toml --out out/explorer";
  const written = JSON.parse(standoffModule.scenarioToml(JSON.stringify(scenarioToSend()), header));
  if (!written.ok) throw new Error(written.error);
  return written.toml;
}
explorer.scenarioTomlText = scenarioTomlText;
explorer.loadToml = loadToml;

function download() {
  let text;
  try {
    text = scenarioTomlText();
  } catch (error) {
    document.getElementById("message").textContent = "cannot download: " + error.message;
    return;
  }
  const link = document.createElement("a");
  link.href = URL.createObjectURL(new Blob([text], { type: "application/toml" }));
  link.download = "scenario.toml";
  document.body.append(link);
  link.click();
  link.remove();
}

async function readFile(file) {
  if (loadToml(await file.text(), file.name)) {
    // The preset list no longer names what is shown: the loaded file does.
    const preset = document.getElementById("preset");
    let own = preset.querySelector("option[data-file]");
    if (!own) {
      own = new Option("", "");
      own.dataset.file = "1";
      preset.prepend(own);
    }
    own.textContent = "file: " + file.name;
    own.value = "file:" + file.name;
    preset.value = own.value;
  }
}

// ---- start ------------------------------------------------------------------------------------

let standoffModule = null;  // the WebAssembly module (createStandoff of standoff.js)
createStandoff().then((module) => {
  standoffModule = module;
  explorer.module = module;
  explorer.policies = JSON.parse(module.policies());
  buildControls();
  const preset = document.getElementById("preset");
  for (const name of Object.keys(window.STANDOFF_EXAMPLES)) preset.append(new Option(name, name));
  preset.value = "fig3_gvf";
  preset.addEventListener("change", () => {
    if (window.STANDOFF_EXAMPLES[preset.value] !== undefined) loadToml(window.STANDOFF_EXAMPLES[preset.value], preset.value + ".toml");
  });
  document.getElementById("download").addEventListener("click", download);
  document.getElementById("load-file").addEventListener("change", (event) => {
    if (event.target.files.length) readFile(event.target.files[0]);
    event.target.value = "";
  });
  document.addEventListener("dragover", (event) => { event.preventDefault(); document.body.classList.add("dragging"); });
  document.addEventListener("dragleave", (event) => { if (!event.relatedTarget) document.body.classList.remove("dragging"); });
  document.addEventListener("drop", (event) => {
    event.preventDefault();
    document.body.classList.remove("dragging");
    if (event.dataTransfer.files.length) readFile(event.dataTransfer.files[0]);
  });
  document.getElementById("play").addEventListener("click", () => setPlaying(!playing));
  document.getElementById("scrub").addEventListener("input", (event) => {
    setPlaying(false);
    explorer.frame = Number(event.target.value);
    drawFrame();
  });
  if (module.version) document.getElementById("version").textContent = module.version();
  loadToml(window.STANDOFF_EXAMPLES.fig3_gvf, "fig3_gvf.toml");
  explorer.setPlaying = setPlaying;
  explorer.ready = true;
  requestAnimationFrame(tick);
});
