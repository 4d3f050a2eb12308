// Clients of ddsbot's Foxglove bridge that nobody here wrote: Foxglove's
// FoxgloveClient (@foxglove/ws-protocol) over `ws`, and its OMG IDL parser
// and CDR decoder. The script starts the run itself (`ddsbot launch --live`),
// so that it is connected while the run goes, and prints one JSON line for
// the test to assert on.
//   node check_bridge.mjs MODE --ddsbot BIN --config FILE --domain D --port P --trace-dir DIR
//   MODE full:  subscribe to every channel, decode what comes and compare it
//               with the traces; parameters; driving (allowed or refused)
//   MODE abuse: malformed and hostile frames, 1000 connections, a 100 MB
//               message; the bridge must answer and stay up
//   MODE slow:  subscribe to everything, then never read; the run must end
//               as it would without the client
//   MODE read:  subscribe to everything and read it all until the run ends
//   MODE page:  the live page in headless Chromium (puppeteer-core, Debian's
//               /usr/bin/chromium): its numbers against the traces, the
//               arrow key driving the robot, a screenshot that is not blank
//   MODE tls:   a bridge with TLS and a token (--ca CERT --token T): wss://
//               with the token works; without it, with a wrong one, or over
//               plain ws://, refused; the page over https likewise
import wsProtocol from "@foxglove/ws-protocol";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { spawn } from "node:child_process";
import { readFileSync } from "node:fs";
import https from "node:https";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;
import { compare, csv } from "../mcap_reader/traces.mjs";

const args = Object.fromEntries(
  process.argv.slice(3).reduce((pairs, v, i, all) => (i % 2 ? pairs : [...pairs, [v.replace(/^--/, ""), all[i + 1]]]), []),
);
const mode = process.argv[2];
const url = `ws://127.0.0.1:${args.port}`;
const TIMEOUT_MS = Number(args["timeout-ms"] ?? 60000);

const result = { mode, checks: {}, compared: {}, mismatches: [], errors: [] };
const fail = (what) => result.errors.push(what);

function startRun(extra = []) {
  const argv = ["launch", args.config, "--live", "--domain", args.domain, "--trace-dir", args["trace-dir"], ...extra];
  if (args.duration) argv.push("--duration", args.duration);
  const child = spawn(args.ddsbot, argv, { stdio: ["ignore", "pipe", "pipe"] });
  let output = "";
  child.stdout.on("data", (d) => (output += d));
  child.stderr.on("data", (d) => (output += d));
  const exited = new Promise((resolve) => child.on("exit", (code, signal) => resolve({ code, signal })));
  return { child, exited, output: () => output };
}

// A connection, tried again until the bridge listens (or the time is up).
// The client listens from the start: the bridge's serverInfo and advertise
// come the moment the connection opens.
async function connect(deadline, target = url, options = {}) {
  for (;;) {
    const ws = new WebSocket(target, [FoxgloveClient.SUPPORTED_SUBPROTOCOL], options);
    const client = new FoxgloveClient({ ws });
    const info = next(client, "serverInfo", "serverInfo");
    const channels = next(client, "advertise", "advertise");
    info.catch(() => {});
    channels.catch(() => {});
    try {
      await new Promise((resolve, reject) => {
        ws.once("open", resolve);
        ws.once("error", reject);
      });
      return { ws, client, info, channels };
    } catch (e) {
      if (Date.now() > deadline) throw new Error(`no bridge at ${target}: ${e.message}`);
      await new Promise((r) => setTimeout(r, 50));
    }
  }
}

// An event of the client, or an error after the timeout.
function next(client, event, what, ms = 10000) {
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no ${what} within ${ms} ms`)), ms);
    const listener = (value) => {
      clearTimeout(timer);
      client.off(event, listener);
      resolve(value);
    };
    client.on(event, listener);
  });
}

async function waitFor(predicate, what, ms = 20000) {
  const deadline = Date.now() + ms;
  while (!predicate()) {
    if (Date.now() > deadline) throw new Error(`${what} did not happen within ${ms} ms`);
    await new Promise((r) => setTimeout(r, 10));
  }
}

async function full() {
  const run = startRun(args.drive === "yes" ? ["--allow-drive"] : []);
  const deadline = Date.now() + TIMEOUT_MS;
  const { ws, client, info: infoPromise, channels: channelsPromise } = await connect(deadline);
  const statuses = [];
  client.on("status", (s) => statuses.push(s));
  const [info, channels] = await Promise.all([infoPromise, channelsPromise]);
  result.checks.capabilities = info.capabilities;
  result.checks.channels = channels.length;
  const readers = new Map();
  const decoded = {};
  const counts = {};
  let json = 0;
  for (const c of channels) {
    if (c.encoding === "cdr") {
      if (c.schemaEncoding !== "omgidl") fail(`${c.topic}: schema encoding ${c.schemaEncoding}`);
      readers.set(c.id, { topic: c.topic, reader: new MessageReader(c.schemaName, parseIDL(c.schema)) });
    } else if (c.encoding === "json") {
      readers.set(c.id, { topic: c.topic, json: true });
      ++json;
    } else {
      fail(`${c.topic}: encoding ${c.encoding}`);
    }
  }
  result.checks.json_channels = json;
  const bySubscription = new Map();
  for (const c of channels) bySubscription.set(client.subscribe(c.id), readers.get(c.id));
  const frames = { base_link: 0, truth: 0 };
  let newestTime = 0n;
  client.on("time", (t) => (newestTime = t.timestamp));
  client.on("message", ({ subscriptionId, data }) => {
    const r = bySubscription.get(subscriptionId);
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    if (r.json) {
      const m = JSON.parse(new TextDecoder().decode(bytes));
      if (m.child_frame_id) frames[m.child_frame_id] = (frames[m.child_frame_id] ?? 0) + 1;
      return;
    }
    const value = r.reader.readMessage(bytes);
    counts[r.topic] = (counts[r.topic] ?? 0) + 1;
    (decoded[r.topic] ??= []).push(value);
  });
  await waitFor(() => (counts["ddsbot/wheel/left/state"] ?? 0) >= 500 && (counts["ddsbot/odometry"] ?? 0) >= 200, "500 states and 200 estimates");
  result.checks.frames = frames;
  result.checks.time_ns = Number(newestTime);

  // Parameters: every effective key readable; a set is answered.
  client.getParameters([], "all");
  const all = await next(client, "parameterValues", "parameterValues");
  result.checks.parameters = all.parameters.length;
  result.checks.kp = all.parameters.find((p) => p.name === "controller.kp_v_s_per_rad")?.value;
  // A live-tunable gain set: it comes back through the graph (the bridge
  // reads the change like any topic), and the controllers apply it.
  client.setParameters([{ name: "controller.kp_v_s_per_rad", value: 3.0 }], "set");
  await next(client, "parameterValues", "parameterValues after a set");
  let kp = null;
  for (let i = 0; i < 200 && kp !== 3; ++i) {
    client.getParameters(["controller.kp_v_s_per_rad"], "poll");
    kp = (await next(client, "parameterValues", "parameterValues")).parameters[0]?.value;
    if (kp !== 3) await new Promise((r) => setTimeout(r, 20));
  }
  result.checks.kp_after_set = kp;
  // Out of its declared range, and not live-tunable: refused, with check's words.
  const refusals = statuses.length;
  client.setParameters([{ name: "controller.kp_v_s_per_rad", value: 5000 }], "bad");
  client.setParameters([{ name: "robot.wheel_base_m", value: 0.3 }], "bad2");
  await waitFor(() => statuses.length >= refusals + 2, "two refusals of bad sets");
  result.checks.set_refusals = statuses.slice(refusals).map((s) => [s.level, s.message]);

  // Driving: a forward command, and the odometry moves forward.
  const drive = client.advertise({ topic: "ddsbot/body/command", encoding: "json", schemaName: "ddsbot::msg::BodyCommand" });
  const statusesBeforeDrive = statuses.length;
  const x0 = decoded["ddsbot/odometry"].at(-1).x_m;
  const sent = Date.now();
  const timer = setInterval(
    () => client.sendMessage(drive, new TextEncoder().encode(JSON.stringify({ linear_m_s: 0.3, angular_rad_s: 0 }))),
    20,
  );
  if (args.drive === "yes") {
    await waitFor(() => decoded["ddsbot/odometry"].at(-1).x_m > x0 + 0.1, "the robot driving 10 cm forward");
    result.checks.drove_m = decoded["ddsbot/odometry"].at(-1).x_m - x0;
  } else {
    await waitFor(() => statuses.length > statusesBeforeDrive, "a refusal of the advertisement");
    result.checks.drive_refusal = statuses[statusesBeforeDrive].message;
  }
  clearInterval(timer);
  result.checks.drive_wait_ms = Date.now() - sent;

  ws.close();
  run.child.kill("SIGINT");
  const exit = await run.exited;
  result.checks.launcher_exit = exit.code;
  await compare(decoded, args["trace-dir"], result);
  result.checks.topics = counts;
}

async function expectStatus(client, statuses, send, what) {
  const before = statuses.length;
  send();
  await waitFor(() => statuses.length > before, `a status for ${what}`, 10000);
  return statuses[before];
}

async function abuse() {
  const run = startRun();
  const deadline = Date.now() + TIMEOUT_MS;
  const { ws, client, channels } = await connect(deadline);
  const statuses = [];
  client.on("status", (s) => statuses.push(s));
  await channels;
  const answers = {};
  answers.malformed_json = await expectStatus(client, statuses, () => ws.send("{not json"), "malformed JSON");
  answers.unknown_op = await expectStatus(client, statuses, () => ws.send(JSON.stringify({ op: "fly" })), "an unknown op");
  answers.no_op = await expectStatus(client, statuses, () => ws.send(JSON.stringify([1, 2, 3])), "a message without op");
  answers.short_binary = await expectStatus(client, statuses, () => ws.send(new Uint8Array([1, 2])), "a short binary frame");
  answers.bad_opcode = await expectStatus(client, statuses, () => ws.send(new Uint8Array([9, 0, 0, 0, 0])), "a bad opcode");
  answers.no_channel = await expectStatus(client, statuses, () => ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 7, channelId: 999999 }] })), "a subscription to no channel");
  answers.unadvertised_publish = await expectStatus(client, statuses, () => ws.send(new Uint8Array([1, 5, 0, 0, 0, 1, 2, 3])), "a publish on no channel");
  answers.forbidden_publish = await expectStatus(
    client, statuses,
    () => ws.send(JSON.stringify({ op: "advertise", channels: [{ id: 3, topic: "ddsbot/wheel/left/command", encoding: "cdr", schemaName: "x" }] })),
    "an advertisement of a wheel command",
  );
  result.checks.levels = Object.fromEntries(Object.entries(answers).map(([k, v]) => [k, v.level]));
  // Still answering: a request after all that.
  client.getParameters(["controller.kp_v_s_per_rad"], "still");
  result.checks.still_answers = (await next(client, "parameterValues", "parameters after the abuse")).parameters.length;

  // 1000 connections opened and closed.
  let opened = 0;
  for (let i = 0; i < 1000; ++i) {
    const c = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
    await new Promise((resolve) => {
      c.once("open", () => { ++opened; c.terminate(); resolve(); });
      c.once("error", resolve);
    });
  }
  result.checks.connections_opened = opened;
  // A 100 MB message: its connection is closed (1009, too big), the bridge stays.
  const { ws: big } = await connect(deadline);
  const closed = new Promise((resolve) => big.once("close", (code) => resolve(code)));
  big.send(new Uint8Array(100 * 1024 * 1024));
  result.checks.big_message_close_code = await closed;
  client.getParameters(["controller.kp_v_s_per_rad"], "after");
  result.checks.answers_after_big = (await next(client, "parameterValues", "parameters after the big message")).parameters.length;
  ws.close();
  run.child.kill("SIGINT");
  const exit = await run.exited;
  result.checks.launcher_exit = exit.code;
}

// The launcher's own speed line, for the benchmarks (scripts/bench-bridge.sh).
function speedOf(output) {
  const m = /sim\/wall ([0-9.]+)/.exec(output);
  return m ? Number(m[1]) : null;
}

// The plant's lockstep tick median, in us (the launcher prints the plant's line).
function tickOf(output) {
  const m = /lockstep tick: n=\d+ median (\d+) us/.exec(output);
  return m ? Number(m[1]) : null;
}

// Subscribed to everything and reading it all until the run ends.
async function read() {
  const run = startRun();
  const deadline = Date.now() + TIMEOUT_MS;
  const { client, channels: channelsPromise } = await connect(deadline);
  const channels = await channelsPromise;
  let seen = 0;
  client.on("message", () => ++seen);
  for (const c of channels) client.subscribe(c.id);
  const exit = await run.exited;
  result.checks.launcher_exit = exit.code;
  result.checks.messages = seen;
  result.checks.speed = speedOf(run.output());
  result.checks.tick_p50_us = tickOf(run.output());
}

async function slow() {
  const run = startRun();
  const deadline = Date.now() + TIMEOUT_MS;
  const { ws, client, channels: channelsPromise } = await connect(deadline);
  const channels = await channelsPromise;
  let seen = 0;
  let newest = 0n;
  client.on("time", (t) => (newest = t.timestamp > newest ? t.timestamp : newest));
  client.on("message", () => ++seen);
  for (const c of channels) client.subscribe(c.id);
  await waitFor(() => seen >= 10, "the first messages");
  // From here on nothing is read: the socket's data stays in the kernel.
  ws._socket.pause();
  result.checks.paused_at_ns = Number(newest);
  const exit = await run.exited;
  result.checks.launcher_exit = exit.code;
  result.checks.speed = speedOf(run.output());
  result.checks.tick_p50_us = tickOf(run.output());
  ws.terminate();
}

async function page() {
  const { default: puppeteer } = await import("puppeteer-core");
  const run = startRun(["--allow-drive"]);
  const deadline = Date.now() + TIMEOUT_MS;
  const { ws } = await connect(deadline);  // the bridge is up
  ws.close();
  const browser = await puppeteer.launch({
    executablePath: args.chromium ?? "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu"],
  });
  try {
    const tab = await browser.newPage();
    await tab.setViewport({ width: 1280, height: 720 });
    const outside = [];
    tab.on("request", (r) => { if (!r.url().startsWith(`http://127.0.0.1:${args.port}/`) && !r.url().startsWith("ws://")) outside.push(r.url()); });
    await tab.goto(`http://127.0.0.1:${args.port}/`, { waitUntil: "load" });
    const number = (id) => tab.$eval(`#${id}`, (e) => Number(e.textContent));
    await tab.waitForFunction(() => !Number.isNaN(Number(document.getElementById("x").textContent)), { timeout: 20000 });
    const x0 = await number("x");
    // Drive forward with the arrow key for a while, then let go.
    await tab.keyboard.down("ArrowUp");
    await tab.waitForFunction((x) => Number(document.getElementById("x").textContent) > x + 0.05, { timeout: 20000 }, x0);
    await tab.keyboard.up("ArrowUp");
    result.checks.page_drove_m = (await number("x")) - x0;
    result.checks.page_command = await tab.$eval("#command", (e) => e.textContent);
    // What it shows now, and a screenshot.
    // Read in one evaluation: the page writes x, y and φ together from one
    // odometry sample, and separate reads could straddle an update (seen
    // under load: x of one sample with φ of the next).
    const shown = await tab.evaluate(() =>
      Object.fromEntries(["x", "y", "phi", "kp"].map((id) => [id, Number(document.getElementById(id).textContent)])));
    result.checks.shown = shown;
    result.checks.path_pixels = await tab.$eval("#path", (c) => {
      const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 3; i < d.length; i += 4) if (d[i] > 0) ++n;
      return n;
    });
    // The gain, typed into the page and applied: the run's value follows.
    // Focused first, as a user's click does: the page refills an empty
    // field that is not focused with the run's value, once a second.
    await tab.focus("#kp-input");
    await tab.$eval("#kp-input", (e) => { e.value = ""; });
    await tab.type("#kp-input", "3.5");
    await tab.click("#tune-apply");
    await tab.waitForFunction(() => document.getElementById("kp").textContent === "3.50", { timeout: 20000 });
    result.checks.page_kp_after_set = await number("kp");
    await tab.focus("#kp-input");
    await tab.$eval("#kp-input", (e) => { e.value = ""; });
    await tab.type("#kp-input", "5000");
    await tab.click("#tune-apply");
    await tab.waitForFunction(() => document.getElementById("tune-status").textContent.includes("must be"), { timeout: 20000 });
    result.checks.page_refusal = await tab.$eval("#tune-status", (e) => e.textContent);
    if (args.screenshot) await tab.screenshot({ path: args.screenshot });
    result.checks.outside_requests = outside;
    // Ctrl-C; then the shown pose must be one the odometry wrote (to the
    // page's 3 decimals).
    run.child.kill("SIGINT");
    result.checks.launcher_exit = (await run.exited).code;
    const rows = await csv(`${args["trace-dir"]}/odometry.csv`);
    // Half a unit of the third decimal, plus a hair for binary rounding.
    const near = (a, b) => Math.abs(Number(a) - b) <= 0.0005 + 1e-9;
    result.checks.shown_pose_in_trace = rows.some((r) => near(r.x_m, shown.x) && near(r.y_m, shown.y) && near(r.phi_rad, shown.phi));
  } finally {
    await browser.close();
  }
}

// What a WebSocket handshake that should fail got: the HTTP status of the
// refusal, or "error" when no HTTP answer came at all (a TLS server asked
// in plain text).
function refusal(target, options = {}) {
  return new Promise((resolve) => {
    const ws = new WebSocket(target, [FoxgloveClient.SUPPORTED_SUBPROTOCOL], options);
    ws.on("unexpected-response", (_req, res) => { resolve(res.statusCode); ws.terminate(); });
    ws.on("open", () => { resolve("open"); ws.close(); });
    ws.on("error", () => resolve("error"));
  });
}

function getPage(path, ca) {
  return new Promise((resolve) => {
    // A connection of its own each time: the bridge closes one after its answer.
    https.get({ host: "127.0.0.1", port: Number(args.port), path, ca, agent: false }, (res) => {
      let body = "";
      res.on("data", (d) => (body += d));
      res.on("end", () => resolve({ status: res.statusCode, html: body.includes("<html") }));
    }).on("error", (e) => resolve({ status: "error", error: e.message }));
  });
}

async function tls() {
  const ca = readFileSync(args.ca);
  const run = startRun();
  const deadline = Date.now() + TIMEOUT_MS;
  const secure = `wss://127.0.0.1:${args.port}`;
  const { ws, client, info, channels: channelsPromise } = await connect(deadline, `${secure}/?token=${args.token}`, { ca });
  result.checks.server_name = (await info).name;
  const channels = await channelsPromise;
  let seen = 0;
  client.on("message", () => ++seen);
  for (const c of channels) client.subscribe(c.id);
  await waitFor(() => seen >= 10, "messages over wss");
  result.checks.messages = seen;
  // An Authorization header does as well as the query.
  result.checks.bearer = await refusal(`${secure}/`, { ca, headers: { Authorization: `Bearer ${args.token}` } });
  result.checks.no_token = await refusal(`${secure}/`, { ca });
  result.checks.wrong_token = await refusal(`${secure}/?token=${"x".repeat(args.token.length)}`, { ca });
  result.checks.plain_ws = await refusal(`ws://127.0.0.1:${args.port}/?token=${args.token}`);
  result.checks.page = await getPage(`/?token=${args.token}`, ca);
  result.checks.page_no_token = await getPage("/", ca);
  ws.close();
  run.child.kill("SIGINT");
  result.checks.launcher_exit = (await run.exited).code;
}

try {
  const timer = setTimeout(() => { fail(`the check took longer than ${TIMEOUT_MS} ms`); console.log(JSON.stringify(result)); process.exit(1); }, TIMEOUT_MS + 30000);
  if (mode === "full") await full();
  else if (mode === "abuse") await abuse();
  else if (mode === "slow") await slow();
  else if (mode === "read") await read();
  else if (mode === "page") await page();
  else if (mode === "tls") await tls();
  else throw new Error(`unknown mode ${mode}`);
  clearTimeout(timer);
} catch (e) {
  fail(String(e.message ?? e));
}
console.log(JSON.stringify(result));
process.exit(result.errors.length ? 1 : 0);
