// The bridge web page under load (run_load_bench.sh): N browser contexts (each its own session
// and storage, as separate browsers) connected to `sas bridge --web`, a stand-in roll advisor
// publishing risk updates at a fixed rate over DDS. Checks that every page got every update once,
// in order, and reports the server's memory over the run and the arrival-to-drawn latency.
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

const args = { browsers: '20', 'rate-hz': '10', 'duration-s': '60' };
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
const browsers = Number(args.browsers), rateHz = Number(args['rate-hz']), durationS = Number(args['duration-s']);
const children = [];

function fail(text) { throw new Error(text); }
function start(command, argv) {
  const child = spawn(command, argv, { stdio: ['ignore', 'pipe', 'pipe'] });
  child.text = '';
  child.stdout.on('data', (c) => { child.text += c; });
  child.stderr.on('data', (c) => { child.text += c; });
  child.done = new Promise((resolve) => child.on('exit', (code) => resolve(code)));
  children.push(child);
  return child;
}
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
function rssMb(pid) {
  const match = /VmRSS:\s+(\d+) kB/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'));
  return match ? Number(match[1]) / 1024 : NaN;
}
function percentile(values, p) {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))] : NaN;
}

async function main() {
  const bridge = start(join(args.bin, 'sas'), ['bridge', '--web', '--listen', '127.0.0.1:0',
    '--domain', args.domain, '--transport', 'shm']);
  let url = null;
  for (let i = 0; i < 200 && !url; ++i) {
    const match = /bridge web: (http:\/\/127\.0\.0\.1:\d+\/)/.exec(bridge.text);
    url = match && match[1];
    if (!url) await sleep(100);
  }
  if (!url) fail(`sas bridge --web printed no address:\n${bridge.text}`);
  const browser = await chromium.launch({ executablePath: args.chromium,
    args: ['--no-sandbox', '--headless=new', '--disable-gpu'] });
  try {
    const pages = [];
    const errors = [];
    for (let i = 0; i < browsers; ++i) {
      const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
      const page = await context.newPage();
      page.on('pageerror', (error) => errors.push(String(error)));
      await page.goto(url);
      pages.push(page);
    }
    for (const page of pages) {
      for (let t = 0; t < 100 && !(await page.evaluate(() => window.sasBridge.connected)); ++t) await sleep(50);
    }
    const memory = [{ t_s: 0, rss_mb: rssMb(bridge.pid) }];
    const startedMs = Date.now();
    const publisher = start(join(args.bin, 'bridge_web_load_publisher'),
      ['--domain', args.domain, '--rate-hz', String(rateHz), '--duration-s', String(durationS)]);
    const sampler = setInterval(() => memory.push({ t_s: Math.round((Date.now() - startedMs) / 1000), rss_mb: rssMb(bridge.pid) }), 5000);
    const publisherCode = await publisher.done;
    clearInterval(sampler);
    if (publisherCode !== 0) fail(`the publisher failed:\n${publisher.text}`);
    const published = JSON.parse(publisher.text.trim().split('\n').pop()).published;
    await sleep(1500);  // the last updates on their way to the pages
    memory.push({ t_s: Math.round((Date.now() - startedMs) / 1000), rss_mb: rssMb(bridge.pid) });
    const perPage = [];
    const latencies = [];
    for (const page of pages) {
      const probe = await page.evaluate(() => window.sasBridge.probe);
      const lastRiskId = await page.evaluate(() => window.sasBridge.risk && window.sasBridge.risk.evaluation_id);
      perPage.push({ risk: probe.kinds.risk || 0, gaps: probe.gaps, duplicates: probe.duplicates,
        snapshots: probe.snapshots, snapshot_risk_id: probe.snapshotRiskId, last_risk_id: lastRiskId });
      latencies.push(...probe.latencyMs);
    }
    // Evaluation ids run 1..published: a page has every one after its snapshot's, once, and
    // its numbered updates have no gap.
    const lost = perPage.filter((p) => p.risk !== published - p.snapshot_risk_id ||
      p.last_risk_id !== published || p.gaps !== 0 || p.snapshots !== 1);
    const rss = memory.map((m) => m.rss_mb);
    // Memory after the first sample of the run against the last: the first 5 s take the
    // pages' queues and the allocator's arenas to their working size.
    const steady = memory.filter((m) => m.t_s >= 5).map((m) => m.rss_mb);
    const summary = {
      browsers, rate_hz: rateHz, duration_s: durationS, published,
      pages_complete_in_order: perPage.length - lost.length,
      risk_updates_per_page_min: Math.min(...perPage.map((p) => p.risk)),
      gaps_total: perPage.reduce((s, p) => s + p.gaps, 0),
      duplicates_total: perPage.reduce((s, p) => s + p.duplicates, 0),
      reconnects: perPage.reduce((s, p) => s + p.snapshots - 1, 0),
      latency_ms_p50: percentile(latencies, 0.5), latency_ms_p99: percentile(latencies, 0.99),
      latency_ms_max: Math.max(...latencies),
      server_rss_mb_start: rss[0], server_rss_mb_end: rss[rss.length - 1],
      server_rss_mb_max: Math.max(...rss),
      server_rss_mb_growth_after_5s: steady.length > 1 ? steady[steady.length - 1] - steady[0] : NaN,
      memory, page_errors: errors.length,
    };
    console.log(JSON.stringify(summary));
    if (lost.length) fail(`${lost.length} pages missed updates: ${JSON.stringify(lost)}`);
    if (errors.length) fail(`page errors: ${errors.join('; ')}`);
  } finally {
    await browser.close();
  }
}

let status = 0;
try {
  await main();
} catch (error) {
  console.error(`bridge_web_load: FAILED: ${error.message}`);
  status = 1;
} finally {
  for (const child of children) child.kill('SIGTERM');
}
process.exit(status);
