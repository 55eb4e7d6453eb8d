// The bridge web page in a real browser (Debian's Chromium, headless, driven by playwright-core)
// against a real roll_advisor replaying the bundled voyage with the ship's motions
// (config/voyages/c11_head_sea_measured.mcap, paused at 200 s, when the warning "Parametric roll
// developing" that the service raised from the measured roll at 113 s is unacknowledged; the
// other voyage's roll alert is a caution, which cannot be acknowledged).
// Checks, each with its own time limit:
//  1. the page loads with no console error (and none later);
//  2. a risk and an alert published by the service are drawn within 1 s of reaching the server;
//  3. Acknowledge changes the alert's state in the service (the service publishes it
//     acknowledged: only an acknowledgement does that);
//  4. the night palette applies (black background) and is kept across a reload;
//  5. after the service stops the page says "NO DATA since ..." and recovers when it restarts;
//  6. after the bridge server restarts on the same port the page reconnects by itself.
// Screenshots go to --out (test artefacts, not committed). Exits non-zero naming the failed check.
import { spawn } from 'node:child_process';
import { createWriteStream } from 'node:fs';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

const args = Object.fromEntries(
  process.argv.slice(2).reduce((pairs, value, i, all) => {
    if (value.startsWith('--')) pairs.push([value.slice(2), all[i + 1]]);
    return pairs;
  }, []));
const bin = args.bin, root = args.root, domain = args.domain, out = args.out;
const voyage = join(root, 'config/voyages/c11_head_sea_measured.mcap');
// The demo's service configuration, unless SAS_BRIDGE_TEST_SERVICE_CONFIG names another.
const serviceConfig = process.env.SAS_BRIDGE_TEST_SERVICE_CONFIG || join(root, 'config/service/demo.pbtxt');
const kPauseAtS = 200;  // 06:03:20: the measured-roll warning (from 113 s) unacknowledged
const children = new Set();
const results = {};

function log(text) { console.log(`bridge_web_browser: ${text}`); }
function fail(text) {
  console.error(`bridge_web_browser: FAILED: ${text}`);
  throw new Error(text);
}

function start(name, command, argv) {
  const logFile = join(out, `${name}.log`);
  const child = spawn(command, argv, { stdio: ['ignore', 'pipe', 'pipe'] });
  const sink = createWriteStream(logFile, { flags: 'a' });
  child.stdout.pipe(sink);
  child.stderr.pipe(sink);
  child.text = '';
  const collect = (chunk) => { child.text += chunk.toString(); };
  child.stdout.on('data', collect);
  child.stderr.on('data', collect);
  child.exited = new Promise((resolve) => child.on('exit', (code, signal) => {
    children.delete(child);
    resolve({ code, signal });
  }));
  child.on('error', (error) => { child.text += `\ncannot start ${command}: ${error.message}\n`; });
  children.add(child);
  child.label = name;
  return child;
}

async function stop(child) {
  if (!children.has(child)) return;
  child.kill('SIGTERM');
  const timer = setTimeout(() => child.kill('SIGKILL'), 10000);
  await child.exited;
  clearTimeout(timer);
}

async function until(what, limitMs, predicate, intervalMs = 50) {
  const startMs = Date.now();
  for (;;) {
    const value = await predicate();
    if (value) return { value, ms: Date.now() - startMs };
    if (Date.now() - startMs > limitMs) fail(`${what}: not within ${limitMs / 1000} s`);
    await new Promise((resolve) => setTimeout(resolve, intervalMs));
  }
}

function startService(extra = []) {
  return start('roll_advisor', join(bin, 'roll_advisor'),
    ['--config', serviceConfig, '--domain', domain, ...extra]);
}

async function serviceReady(service) {
  // The first run on a machine builds the C11 database into the sas cache (about 80 s).
  await until('roll_advisor ship model ready', 300000, () => {
    if (!children.has(service)) fail(`roll_advisor stopped:\n${service.text}`);
    return / ready, /.test(service.text);
  }, 200);
}

function startBridge(listen) {
  // --clock dds: commands carry the replay's time, as the service on that clock expects.
  return start('bridge_web', join(bin, 'sas'),
    ['bridge', '--web', '--listen', listen, '--domain', domain, '--transport', 'shm', '--clock', 'dds']);
}

async function bridgeUrl(bridge) {
  const { value } = await until('sas bridge --web prints its address', 20000, () => {
    if (!children.has(bridge)) fail(`sas bridge --web stopped:\n${bridge.text}`);
    const match = /bridge web: (http:\/\/127\.0\.0\.1:\d+\/)/.exec(bridge.text);
    return match && match[1];
  });
  return value;
}

async function main() {
  // The service on the replay's clock, as in the demo.
  let service = startService(['--clock', 'dds']);
  await serviceReady(service);
  let bridge = startBridge('127.0.0.1:0');
  const url = await bridgeUrl(bridge);
  const port = new URL(url).port;
  log(`page at ${url}, DDS domain ${domain}`);

  const browser = await chromium.launch({
    executablePath: args.chromium,
    args: ['--no-sandbox', '--headless=new', '--disable-gpu'],
  });
  try {
    const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
    const page = await context.newPage();
    const consoleErrors = [];
    let serverDown = false;  // Chromium logs each refused reconnection while the server is down
    const expectedErrors = [];
    page.on('console', (message) => {
      if (message.type() !== 'error') return;
      if (serverDown && /WebSocket connection to .* failed/.test(message.text())) {
        expectedErrors.push(message.text());
      } else {
        consoleErrors.push(message.text());
      }
    });
    page.on('pageerror', (error) => consoleErrors.push(String(error)));
    // Nothing may come from anywhere but the bridge server.
    const foreign = [];
    page.on('request', (request) => { if (!request.url().startsWith(url.replace(/\/$/, '')) && !request.url().startsWith('ws://127.0.0.1:' + port) && !request.url().startsWith('data:')) foreign.push(request.url()); });

    // 1. Loads without console errors.
    await page.goto(url);
    await until('page connected', 5000, () => page.evaluate(() => window.sasBridge.connected));
    if (consoleErrors.length) fail(`console errors on load: ${consoleErrors.join('; ')}`);
    log('1. page loaded, no console error');

    // 2. Risk and alert from the service on the page within 1 s of reaching the server.
    const replay = start('replay', join(bin, 'sas'),
      ['replay', voyage, '--as-fast-as-service', '--domain', domain, '--transport', 'shm',
        '--service-timeout-s', '600', '--pause-at-s', String(kPauseAtS)]);
    await until('a risk on the page', 120000, () => page.evaluate(() => window.sasBridge.risk !== null &&
      document.getElementById('risk-p95').textContent !== '--'));
    await until('an alert on the page', 120000, () => page.locator('.alert').count());
    const latency = await page.evaluate(() => window.sasBridge.probe.latencyMs);
    const maxLatency = Math.max(...latency);
    results.updates_drawn = latency.length;
    results.max_arrival_to_drawn_ms = maxLatency;
    if (!(maxLatency < 1000)) fail(`an update took ${maxLatency} ms from the server to the page (limit 1000 ms)`);
    log(`2. risk and alert drawn, ${latency.length} updates, at most ${maxLatency.toFixed(0)} ms after reaching the server`);

    // 3. Acknowledge: the service publishes the alarm acknowledged.
    await until('the replay pauses at the alarm', 180000, () => /paused/.test(replay.text), 200);
    const { value: row } = await until('an unacknowledged alarm or warning', 20000, async () => {
      const rows = page.locator('.alert[data-state="active_unacknowledged"]:not([data-priority="caution"])');
      return (await rows.count()) > 0 && rows.first();
    });
    // BAM: a caution's Acknowledge is disabled (and the server would refuse it by name).
    const cautions = page.locator('.alert[data-priority="caution"] button.acknowledge');
    for (let i = 0; i < await cautions.count(); ++i) {
      if (!(await cautions.nth(i).isDisabled())) fail('a caution offers Acknowledge');
    }
    results.cautions_checked = await cautions.count();
    const key = await row.getAttribute('data-key');
    await page.screenshot({ path: join(out, 'bridge_web_alarm.png'), fullPage: true });
    const seqBefore = await page.evaluate(() => window.sasBridge.lastSeq);
    await row.locator('button.acknowledge').click();
    const acknowledged = await until(`alert ${key} acknowledged by the service`, 10000, () => page.evaluate((k) => {
      const alert = window.sasBridge.alerts.get(k);
      return !alert || alert.state === 'active_acknowledged' || alert.state === 'normal';
    }, key));
    const commandText = await page.locator('#command-status').textContent();
    if (!/acknowledge sent for alert/.test(commandText)) fail(`the command status says "${commandText}"`);
    results.acknowledged_after_ms = acknowledged.ms;
    log(`3. acknowledged ${key}: the service's alert is acknowledged ${acknowledged.ms} ms after the click (seq ${seqBefore} before)`);

    // 4. Night palette, kept across a reload.
    await page.click('.palette button[data-palette="night"]');
    const background = () => page.evaluate(() => getComputedStyle(document.body).backgroundColor);
    if ((await background()) !== 'rgb(0, 0, 0)') fail(`night background is ${await background()}`);
    await page.reload();
    await until('page reconnected after reload', 5000, () => page.evaluate(() => window.sasBridge.connected));
    const palette = await page.evaluate(() => document.documentElement.dataset.palette);
    if (palette !== 'night' || (await background()) !== 'rgb(0, 0, 0)') fail(`after a reload the palette is ${palette}`);
    await until('the snapshot after the reload shows the alerts', 5000, () => page.locator('.alert').count());
    await page.screenshot({ path: join(out, 'bridge_web_night.png'), fullPage: true });
    log('4. night palette applied and kept across a reload');

    // 5. The service stops: "NO DATA since"; it restarts (system clock: the paused replay's clock
    //    does not move): the page recovers.
    await stop(service);
    const stale = await until('"NO DATA since" after the service stopped', 15000, async () =>
      (await page.getAttribute('#connection', 'data-state')) === 'stale' &&
      /NO DATA since/.test(await page.textContent('#connection')));
    log(`5a. service stopped: "${await page.textContent('#connection')}" after ${stale.ms} ms`);
    const healthSeen = await page.evaluate(() => window.sasBridge.probe.kinds.health || 0);
    service = startService();
    await serviceReady(service);
    const recovered = await until('the page recovers after the service restarted', 30000, async () =>
      (await page.getAttribute('#connection', 'data-state')) === 'ok' &&
      (await page.evaluate(() => window.sasBridge.probe.kinds.health || 0)) > healthSeen);
    results.recovered_after_restart_ms = recovered.ms;
    log(`5b. service restarted: page back to "${await page.textContent('#connection')}" after ${recovered.ms} ms`);

    // 6. The bridge server restarts on the same port: the page reconnects on its own.
    serverDown = true;
    await stop(bridge);
    await until('the page says the server is lost', 5000, async () =>
      (await page.getAttribute('#connection', 'data-state')) === 'lost');
    const snapshots = await page.evaluate(() => window.sasBridge.probe.snapshots);
    bridge = startBridge(`127.0.0.1:${port}`);
    await bridgeUrl(bridge);
    const reconnected = await until('the page reconnects to the restarted server', 15000, () =>
      page.evaluate((n) => window.sasBridge.connected && window.sasBridge.probe.snapshots > n, snapshots));
    serverDown = false;
    results.reconnected_after_ms = reconnected.ms;
    results.refused_reconnections_while_down = expectedErrors.length;
    log(`6. bridge server restarted: page reconnected after ${reconnected.ms} ms`);

    // Every update drawn on this page since the reload, each within the same 1 s.
    const all = await page.evaluate(() => window.sasBridge.probe.latencyMs);
    results.updates_drawn_after_reload = all.length;
    results.max_arrival_to_drawn_after_reload_ms = Math.max(...all);
    if (!(Math.max(...all) < 1000)) fail(`an update took ${Math.max(...all)} ms to the page (limit 1000 ms)`);
    const gaps = await page.evaluate(() => window.sasBridge.probe.gaps);
    if (gaps !== 0) fail(`${gaps} numbered updates lost`);
    if (consoleErrors.length) fail(`console errors: ${consoleErrors.join('; ')}`);
    if (foreign.length) fail(`requests beyond the bridge server: ${foreign.join(', ')}`);
    await stop(replay);
    console.log(JSON.stringify({ bridge_web_browser: 'passed', ...results }));
  } finally {
    await browser.close();
  }
}

let status = 0;
try {
  await main();
} catch (error) {
  if (!String(error.message).length) console.error(error);
  console.error(String(error.stack || error));
  status = 1;
} finally {
  for (const child of [...children]) await stop(child);
}
process.exit(status);
