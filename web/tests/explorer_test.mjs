// The explorer in headless Chromium (puppeteer-core), against the CLI.
//   node web/tests/explorer_test.mjs PAGE_DIR STANDOFF_CLI ARTIFACT_DIR
// Serves PAGE_DIR on 127.0.0.1 (a port of the system's choosing), refuses every request to any
// other origin, and checks: the page loads offline; moving a control changes the plots; the
// η̂_final and ρ_max shown for the Table 1 scenario (examples/fig3_gvf.toml) equal those of
// `standoff simulate` on the same file; the downloaded scenario reproduces the page's numbers
// through the CLI; a loaded file gets the CLI's own error message. Prints one line per check and
// "web: N passed, M failed"; exits 1 on any failure. Saves ARTIFACT_DIR/explorer.png.
import { execFileSync, spawn, spawnSync } from "node:child_process";
import fs from "node:fs";
import http from "node:http";
import os from "node:os";
import path from "node:path";
import puppeteer from "puppeteer-core";

const [pageDir, cli, artifactDir] = process.argv.slice(2);
const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), "../..");
const chromium = process.env.STANDOFF_CHROMIUM || "/usr/bin/chromium";
const scratch = fs.mkdtempSync(path.join(os.tmpdir(), "standoff-web-"));
let passed = 0;
let failed = 0;

function check(name, ok, detail = "") {
  if (ok) passed += 1; else failed += 1;
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? ": " + detail : ""}`);
}

// The CLI's final η̂ and ρ_max of a scenario file (the last row of information.csv).
function cliFinal(scenarioPath) {
  const out = fs.mkdtempSync(path.join(scratch, "sim-"));
  execFileSync(cli, ["simulate", scenarioPath, "--out", out, "--force"], { stdio: ["ignore", "ignore", "pipe"] });
  const lines = fs.readFileSync(path.join(out, "information.csv"), "utf8").trim().split("\n");
  const header = lines[0].split(",");
  const last = lines[lines.length - 1].split(",");
  return { eta: Number(last[header.indexOf("eta_hat")]), rho: Number(last[header.indexOf("rho_max_m")]) };
}

const relative = (a, b) => Math.abs(a - b) / Math.max(Math.abs(b), 1e-300);

const types = { ".html": "text/html", ".js": "text/javascript", ".css": "text/css", ".png": "image/png" };
const server = http.createServer((request, response) => {
  const name = decodeURIComponent(new URL(request.url, "http://x").pathname);
  const file = path.join(path.resolve(pageDir), name === "/" ? "index.html" : name);
  if (!file.startsWith(path.resolve(pageDir)) || !fs.existsSync(file)) {
    response.writeHead(404); response.end(); return;
  }
  response.writeHead(200, { "Content-Type": types[path.extname(file)] || "application/octet-stream" });
  fs.createReadStream(file).pipe(response);
});
await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
const origin = `http://127.0.0.1:${server.address().port}`;

const pageErrors = [];
const browser = await puppeteer.launch({
  executablePath: chromium, headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run"],
});
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1600, height: 1250 });
  const foreign = [];
  page.on("pageerror", (error) => pageErrors.push(error.message));
  page.on("console", (message) => { if (message.type() === "error") pageErrors.push("console: " + message.text()); });
  await page.setRequestInterception(true);
  page.on("request", (request) => {
    const url = request.url();
    if (url.startsWith(origin) || url.startsWith("data:") || url.startsWith("blob:")) request.continue();
    else { foreign.push(url); request.abort(); }
  });

  // 1. Loads offline and runs the Table 1 scenario.
  await page.goto(origin + "/", { waitUntil: "load" });
  await page.waitForFunction(() => window.explorer && window.explorer.ready && window.explorer.runs >= 1, { timeout: 30000 });
  check("page loads with no request outside the page's own folder", foreign.length === 0, foreign.join(" "));
  check("no script errors", pageErrors.length === 0, pageErrors.join(" | "));
  const shown = await page.evaluate(() => ({
    eta: Number(document.getElementById("final-eta-hat").textContent),
    rho: Number(document.getElementById("final-rho-max").textContent),
    error: window.explorer.error,
    curveAtSigmaHat: Number(JSON.parse(window.explorer.result.meta).curve_eta_hat_at_sigma_hat),
  }));
  check("Table 1 scenario runs without error", shown.error === "", shown.error);
  const table1 = cliFinal(path.join(root, "examples/fig3_gvf.toml"));
  // 1e-9 relative: the page shows 12 significant digits (5e-13 rounding) of the same C++ code
  // compiled by a different compiler for a different machine (wasm32; a few ulps of drift over
  // 450 steps of the loop and the recursion at most).
  check("η̂_final shown equals the CLI's to 1e-9", relative(shown.eta, table1.eta) <= 1e-9,
    `page ${shown.eta}, CLI ${table1.eta}`);
  check("ρ_max shown equals the CLI's to 1e-9", relative(shown.rho, table1.rho) <= 1e-9,
    `page ${shown.rho}, CLI ${table1.rho}`);
  // Second derivation in the page: the Fig. 11 curve (information basis, fact 2) at the current
  // σ̂ against the filter's η̂_final; both are sums of the same terms in a different order.
  check("σ̂ curve at the current σ̂ equals η̂_final (basis vs filter) to 1e-9",
    relative(shown.curveAtSigmaHat, shown.eta) <= 1e-9, `${shown.curveAtSigmaHat} vs ${shown.eta}`);

  // 2. Moving a control changes the plots (pixels of the map and of the γ and η̂ charts).
  const snapshot = () => page.evaluate(() => {
    window.explorer.setPlaying(false);
    window.explorer.frame = 200;
    const canvases = ["#map", "#chart-gamma canvas", "#chart-eta canvas", "#chart-curve canvas"];
    return { runs: window.explorer.runs, pixels: canvases.map((s) => document.querySelector(s).toDataURL()) };
  });
  const moveSlider = async (id, value) => {
    const before = await page.evaluate(() => window.explorer.runs);
    await page.evaluate((controlId, v) => {
      const slider = document.getElementById(controlId);
      slider.value = v;
      slider.dispatchEvent(new Event("input", { bubbles: true }));
    }, id, value);
    await page.waitForFunction((n) => window.explorer.runs > n, { timeout: 10000 }, before);
  };
  await page.evaluate(() => { window.explorer.setPlaying(false); window.explorer.frame = 200; });
  await moveSlider("standoff_m", 300);  // same value: redraws at frame 200
  const before = await snapshot();
  await moveSlider("separation_deg", 45);
  await page.evaluate(() => document.getElementById("scrub").dispatchEvent(new Event("input")));
  const after = await snapshot();
  const changed = before.pixels.map((p, i) => p !== after.pixels[i]);
  check("moving γ_des re-simulates and changes the map, γ(t), η̂(t) and the σ̂ curve", changed.every(Boolean),
    `changed: ${changed.join(", ")}`);
  const moved = await page.evaluate(() => ({
    eta: Number(document.getElementById("final-eta-hat").textContent),
    rho: Number(document.getElementById("final-rho-max").textContent),
    error: window.explorer.error,
  }));
  check("η̂_final moves with γ_des", moved.error === "" && moved.eta !== shown.eta, `${shown.eta} → ${moved.eta}`);

  // Compute time per change, measured in the page: 20 slider moves of σ_R and the standoff.
  for (let i = 0; i < 10; ++i) {
    await moveSlider("standoff_m", 300 + 10 * i);
    await moveSlider("range_sigma_m", Math.log10(20 + 10 * i));
  }
  const timing = await page.evaluate(() => ({
    median: Number(document.getElementById("compute-median-ms").textContent),
    count: window.explorer.computeMs.length,
    detail: document.getElementById("compute-detail").textContent,
    draw: document.getElementById("draw-ms").textContent,
  }));
  console.log(`info compute time per change (Module.run, 450 steps, 2 aircraft, σ̂ curve of 81 points): ` +
    `median ${timing.median} ms over ${timing.count} runs; last: ${timing.detail}; drawing the last: ${timing.draw} ms`);

  // 3. Download scenario: the file the button writes, through the CLI, gives the page's numbers.
  const downloads = path.join(scratch, "downloads");
  fs.mkdirSync(downloads);
  const session = await page.createCDPSession();
  await session.send("Browser.setDownloadBehavior", { behavior: "allow", downloadPath: downloads });
  await moveSlider("separation_deg", 60);
  const runsBefore = await page.evaluate(() => window.explorer.runs);
  await page.evaluate(() => { document.getElementById("start").value = "orbit"; document.getElementById("start").dispatchEvent(new Event("change")); });
  await page.waitForFunction((n) => window.explorer.runs > n, { timeout: 10000 }, runsBefore);
  const orbitError = await page.evaluate(() => window.explorer.error);
  check("the on-orbit start at γ_des = 60° runs", orbitError === "", orbitError);
  const current = await page.evaluate(() => ({
    eta: Number(JSON.parse(window.explorer.result.meta).final_eta_hat),
    rho: Number(JSON.parse(window.explorer.result.meta).final_rho_max_m),
  }));
  await page.click("#download");
  const downloaded = path.join(downloads, "scenario.toml");
  for (let i = 0; i < 100 && !fs.existsSync(downloaded); ++i) await new Promise((r) => setTimeout(r, 50));
  check("Download scenario writes scenario.toml", fs.existsSync(downloaded));
  if (fs.existsSync(downloaded)) {
    fs.copyFileSync(downloaded, path.join(artifactDir, "downloaded_scenario.toml"));
    const reproduced = cliFinal(downloaded);
    // Round-off: the file holds shortest round-trip numbers of the resolved scenario, so the
    // CLI runs the same doubles; what is left is native vs wasm32 arithmetic (as above).
    check("standoff simulate of the downloaded file reproduces the page's η̂_final and ρ_max (1e-9)",
      relative(reproduced.eta, current.eta) <= 1e-9 && relative(reproduced.rho, current.rho) <= 1e-9,
      `page ${current.eta} / ${current.rho}, CLI ${reproduced.eta} / ${reproduced.rho}`);
  }

  // 4. Load scenario: a broken file gets the CLI's message; a good one replaces the controls.
  const broken = path.join(scratch, "broken_speed_limits.toml");
  fs.writeFileSync(broken, fs.readFileSync(path.join(root, "examples/fig3_gvf.toml"), "utf8")
    .replace("speed_limits_mps = [15, 25]", "speed_limits_mps = [25, 15]"));
  const cliRun = spawnSync(cli, ["simulate", path.basename(broken), "--out", path.join(scratch, "never")],
    { cwd: scratch, encoding: "utf8" });
  const cliMessage = cliRun.stderr.trim().replace(/^standoff: /, "");
  const input = await page.$("#load-file");
  await input.uploadFile(broken);
  await page.waitForFunction(() => window.explorer.error !== "", { timeout: 10000 });
  const pageMessage = await page.evaluate(() => document.getElementById("message").textContent);
  check("a loaded file with a mistake gets the CLI's message (exit 2 there)", cliRun.status === 2 && pageMessage === cliMessage,
    `page "${pageMessage}" | CLI (${cliRun.status}) "${cliMessage}"`);
  const wind = path.join(root, "examples/wind_gvf.toml");
  await input.uploadFile(wind);
  await page.waitForFunction(() => window.explorer.error === "" && window.explorer.scenario.estimation.target_model === "static", { timeout: 10000 });
  const loaded = await page.evaluate(() => ({
    eta: Number(document.getElementById("final-eta-hat").textContent),
    rho: Number(document.getElementById("final-rho-max").textContent),
    model: document.getElementById("target_model").value,
    wind: Number(document.getElementById("wind_speed_mps_value").value),
  }));
  const windCli = cliFinal(wind);
  check("a loaded file sets the controls and gives the CLI's numbers (1e-9)",
    loaded.model === "static" && loaded.wind === 5 && relative(loaded.eta, windCli.eta) <= 1e-9 && relative(loaded.rho, windCli.rho) <= 1e-9,
    `model ${loaded.model}, wind ${loaded.wind} m/s, page ${loaded.eta} / ${loaded.rho}, CLI ${windCli.eta} / ${windCli.rho}`);

  const afterLoad = await page.evaluate(() => ({
    preset: document.getElementById("preset").value,
    unit: document.getElementById("range_sigma_m_unit").textContent,
  }));
  check("a loaded file replaces the preset's name, and each box shows its unit",
    afterLoad.preset === "file:wind_gvf.toml" && afterLoad.unit === "m", JSON.stringify(afterLoad));
  // A bearings-only file: σ_R is inf, shown as "inf" (it once showed NaN).
  await input.uploadFile(path.join(root, "examples/bearings_only_gvf.toml"));
  await page.waitForFunction(() => window.explorer.error === "" && document.getElementById("preset").value === "file:bearings_only_gvf.toml", { timeout: 10000 });
  const sigmaBox = await page.evaluate(() => document.getElementById("range_sigma_m_value").value);
  check("an infinite σ_R shows as inf", sigmaBox === "inf", sigmaBox);

  // An invalid control value: the reader's message, the plots kept but marked stale.
  await page.evaluate(() => {
    const box = document.getElementById("turn_rate_limit_radps_value");
    box.value = "11.5";
    box.dispatchEvent(new Event("change"));
  });
  await page.waitForFunction(() => window.explorer.error !== "", { timeout: 10000 });
  const slip = await page.evaluate(() => window.explorer.error);
  check("an implausible control value is refused with the reader's message", /turn_rate_limit_radps = 11\.5.*deg\/s/.test(slip), slip);

  // 5. Screenshot (the Table 1 scenario, mid-run) as the test's artifact.
  await page.evaluate(() => { document.getElementById("preset").value = "fig3_gvf"; document.getElementById("preset").dispatchEvent(new Event("change")); });
  await page.waitForFunction(() => window.explorer.error === "", { timeout: 10000 });
  await page.evaluate(() => { window.explorer.setPlaying(false); window.explorer.frame = 300; document.getElementById("scrub").value = 300; document.getElementById("scrub").dispatchEvent(new Event("input")); });
  const shot = path.join(artifactDir, "explorer.png");
  await page.screenshot({ path: shot, fullPage: true });
  check("screenshot saved", fs.statSync(shot).size > 10000, shot);

  // 6. `standoff explore --no-build` serves this page on 127.0.0.1 at the port it prints.
  const explore = spawn(cli, ["explore", "--no-build"], {
    env: { ...process.env, STANDOFF_WEB_BUILD_DIR: path.dirname(path.resolve(pageDir)) },
    stdio: ["ignore", "pipe", "pipe"],
  });
  const url = await new Promise((resolve) => {
    let printed = "";
    const timer = setTimeout(() => resolve(""), 15000);
    explore.stdout.on("data", (chunk) => {
      printed += chunk;
      const match = printed.match(/open (http:\/\/127\.0\.0\.1:\d+\/)/);
      if (match) { clearTimeout(timer); resolve(match[1]); }
    });
    explore.on("exit", () => { clearTimeout(timer); resolve(""); });
  });
  let served = "";
  for (let i = 0; url && i < 50 && !served; ++i) {
    served = await fetch(url).then((r) => (r.ok ? r.text() : "")).catch(() => "");
    if (!served) await new Promise((r) => setTimeout(r, 100));
  }
  explore.kill();
  check("standoff explore prints its 127.0.0.1 port and serves the page there", served.includes("standoff explorer"), url || "no URL printed");
} catch (error) {
  check("browser session", false, (error.stack || String(error)) + (pageErrors.length ? "\npage errors: " + pageErrors.join(" | ") : ""));
} finally {
  await browser.close();
  server.close();
  fs.rmSync(scratch, { recursive: true, force: true });
}
console.log(`web: ${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
