// The bridge display: a WebSocket to the server that served this page (/ws) gives a snapshot,
// then numbered updates (seq 1, 2, ...) and a heartbeat every second. The page draws the
// picture, sends Acknowledge and Silence, keeps its palette in localStorage and reconnects on its
// own. window.sasBridge exposes what the browser tests check (updates applied, gaps, latency).
'use strict';

const PALETTES = ['day', 'dusk', 'night'];
const PALETTE_KEY = 'sas.bridge.palette';
const RECONNECT_MS = [500, 1000, 2000, 5000];
const HEARTBEAT_LOST_MS = 3500;  // the server sends one a second

const view = {
  risk: null,
  polar: null,
  alerts: new Map(),  // key -> alert, normal ones removed
  health: new Map(),  // service -> report
  trend: [],
  lastSeq: 0,
  status: null,
  statusAt: 0,
  clockOffsetMs: 0,  // server clock - browser clock
  socket: null,
  connected: false,
  lostSinceMs: null,
  reconnects: 0,
  // For the tests: counts and the delay from the server's DDS arrival to the page's drawing.
  probe: {updates: 0, gaps: 0, duplicates: 0, snapshots: 0, latencyMs: [], kinds: {}},
};
window.sasBridge = view;

function $(id) { return document.getElementById(id); }
function serverNow() { return Date.now() + view.clockOffsetMs; }
function finite(x) { return typeof x === 'number' && Number.isFinite(x); }
function fixed(x, digits, unit) {
  if (!finite(x)) return 'n/a';
  return x.toFixed(digits) + (!unit ? '' : unit === '°' || unit === '%' ? unit : ' ' + unit);
}
function degrees(x) { return finite(x) ? String(Math.round(x) % 360).padStart(3, '0') + '°' : 'n/a'; }
function utcText(ms) {
  if (!finite(ms)) return '--:--:--';
  return new Date(ms).toISOString().substring(11, 19) + ' UTC';
}
function durationText(s) {
  if (!finite(s)) return 'n/a';
  if (s < 90) return Math.round(s) + ' s';
  if (s < 5400) return Math.round(s / 60) + ' min';
  return (s / 3600).toFixed(1) + ' h';
}

// ---- palettes -------------------------------------------------------------------------------
function applyPalette(name) {
  if (!PALETTES.includes(name)) name = 'day';
  document.documentElement.dataset.palette = name;
  for (const button of document.querySelectorAll('.palette button')) {
    button.classList.toggle('selected', button.dataset.palette === name);
  }
  try { localStorage.setItem(PALETTE_KEY, name); } catch (e) { /* private mode: not kept */ }
  drawPolar();
  drawTrend();
}
function storedPalette() {
  try { return localStorage.getItem(PALETTE_KEY) || 'day'; } catch (e) { return 'day'; }
}
function colour(name) {
  return getComputedStyle(document.documentElement).getPropertyValue('--' + name).trim();
}

// ---- connection -----------------------------------------------------------------------------
function connect() {
  const url = (location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws';
  const socket = new WebSocket(url);
  view.socket = socket;
  socket.onopen = () => {
    view.connected = true;
    view.reconnects = 0;
    view.lostSinceMs = null;
    view.statusAt = Date.now();
    drawConnection();
  };
  socket.onmessage = (event) => receive(JSON.parse(event.data));
  socket.onclose = () => {
    if (view.socket !== socket) return;
    view.connected = false;
    if (view.lostSinceMs === null) view.lostSinceMs = serverNow();
    drawConnection();
    const delay = RECONNECT_MS[Math.min(view.reconnects, RECONNECT_MS.length - 1)];
    view.reconnects += 1;
    setTimeout(connect, delay);
  };
  socket.onerror = () => socket.close();
}

function send(command) {
  if (!view.socket || view.socket.readyState !== WebSocket.OPEN) {
    showCommandStatus(false, 'not connected: command not sent');
    return;
  }
  view.socket.send(JSON.stringify(command));
}

// An update already in the snapshot is dropped; a gap in the numbers is counted as a loss.
function numbered(message) {
  if (message.seq <= view.lastSeq) {
    view.probe.duplicates += 1;
    return false;
  }
  if (message.seq !== view.lastSeq + 1) view.probe.gaps += message.seq - view.lastSeq - 1;
  view.lastSeq = message.seq;
  view.probe.updates += 1;
  view.probe.kinds[message.kind] = (view.probe.kinds[message.kind] || 0) + 1;
  return true;
}

// Drawing is coalesced: the updates that arrived together (a burst, or a backlog on a busy
// console) are drawn once, in the next task, and their latency noted after that drawing.
const dirty = new Set();
const pendingArrivals = [];
let drawScheduled = false;
function schedule(parts, arrivalMs) {
  for (const part of parts) dirty.add(part);
  if (finite(arrivalMs)) pendingArrivals.push(arrivalMs);
  if (drawScheduled) return;
  drawScheduled = true;
  setTimeout(flush, 0);
}
function flush() {
  drawScheduled = false;
  if (dirty.has('alerts')) drawAlerts();
  if (dirty.has('risk')) drawRisk();
  if (dirty.has('trend')) drawTrend();
  if (dirty.has('polar')) drawPolar();
  if (dirty.has('health')) drawHealth();
  dirty.clear();
  for (const arrivalMs of pendingArrivals.splice(0)) noteLatency(arrivalMs);
}

function noteLatency(arrivalMs) {
  if (!finite(arrivalMs)) return;
  // Measured after drawing: DDS arrival at the server to the picture on the page (the tests
  // run browser and server on one machine, one clock).
  const latency = Date.now() - arrivalMs;
  view.probe.latencyMs.push(latency);
  if (view.probe.latencyMs.length > 1000) view.probe.latencyMs.shift();
}

function receive(message) {
  switch (message.kind) {
    case 'snapshot':
      view.probe.snapshots += 1;
      view.probe.snapshotSeq = message.seq;
      view.probe.snapshotRiskId = message.risk ? message.risk.evaluation_id : 0;
      view.lastSeq = message.seq;
      view.risk = message.risk || null;
      view.polar = message.polar || null;
      view.alerts = new Map((message.alerts || []).map((a) => [a.key, a]));
      view.health = new Map((message.health || []).map((h) => [h.service, h]));
      view.trend = message.trend || [];
      drawAll();
      break;
    case 'risk':
      if (!numbered(message)) break;
      view.risk = message.risk;
      view.trend.push(message.trend_point);
      if (view.trend.length > 60) view.trend.shift();
      schedule(['risk', 'trend', 'polar'], message.risk.arrival_utc_ms);
      break;
    case 'alert':
      if (!numbered(message)) break;
      if (message.alert.state === 'normal') {
        view.alerts.delete(message.alert.key);
      } else {
        view.alerts.set(message.alert.key, message.alert);
      }
      schedule(['alerts'], message.alert.arrival_utc_ms);
      break;
    case 'polar':
      if (!numbered(message)) break;
      view.polar = message.polar;
      schedule(['polar']);
      break;
    case 'health':
      if (!numbered(message)) break;
      view.health.set(message.health.service, message.health);
      schedule(['health']);
      break;
    case 'status':
      view.status = message;
      view.statusAt = Date.now();
      if (finite(message.server_time_utc_ms)) view.clockOffsetMs = message.server_time_utc_ms - Date.now();
      $('clock').textContent = utcText(serverNow());
      drawConnection();
      break;
    case 'command_result':
      showCommandStatus(message.ok, message.text);
      break;
    default:
      break;
  }
}

// ---- drawing --------------------------------------------------------------------------------
function drawAll() {
  drawConnection();
  drawAlerts();
  drawRisk();
  drawPolar();
  drawTrend();
  drawHealth();
}

function drawConnection() {
  const element = $('connection');
  let text = 'connected';
  let kind = 'ok';
  if (!view.connected) {
    text = view.lostSinceMs === null ? 'connecting to the bridge server'
      : 'bridge server lost since ' + utcText(view.lostSinceMs) + ', reconnecting';
    kind = 'lost';
  } else if (Date.now() - view.statusAt > HEARTBEAT_LOST_MS) {
    text = 'bridge server silent since ' + utcText(view.statusAt + view.clockOffsetMs);
    kind = 'lost';
  } else if (view.status && view.status.data_stale) {
    text = view.status.last_data_utc_ms
      ? 'NO DATA since ' + utcText(view.status.last_data_utc_ms)
      : 'NO DATA: no roll advisor heard yet';
    kind = 'stale';
  } else if (view.status && !view.status.service_matched) {
    text = 'roll advisor not matched';
    kind = 'stale';
  }
  element.textContent = text;
  element.className = 'connection ' + kind;
  element.dataset.state = kind;
}

function symbolText(alert) {
  // Text equivalents of the BAM icons: priority letter and state.
  const letter = {emergency_alarm: 'E', alarm: 'A', warning: 'W', caution: 'C'}[alert.priority] || '?';
  return letter;
}

function drawAlerts() {
  const list = $('alert-list');
  list.replaceChildren();
  const order = {emergency_alarm: 0, alarm: 1, warning: 2, caution: 3};
  const alerts = [...view.alerts.values()].sort((a, b) =>
    (order[a.priority] - order[b.priority]) ||
    ((b.state.endsWith('unacknowledged') ? 1 : 0) - (a.state.endsWith('unacknowledged') ? 1 : 0)) ||
    ((b.last_change_utc_ms || 0) - (a.last_change_utc_ms || 0)));
  if (alerts.length === 0) {
    const none = document.createElement('p');
    none.className = 'none';
    none.textContent = 'No active alerts';
    list.append(none);
    return;
  }
  for (const alert of alerts) {
    const row = document.createElement('div');
    row.className = 'alert ' + alert.priority + ' ' + alert.state;
    row.dataset.key = alert.key;
    row.dataset.state = alert.state;
    row.dataset.priority = alert.priority;
    const symbol = document.createElement('span');
    symbol.className = 'symbol';
    symbol.textContent = symbolText(alert);
    symbol.title = alert.priority_text + ' ' + alert.state_text;
    const label = document.createElement('span');
    label.className = 'label';
    label.textContent = alert.priority_text;
    const state = document.createElement('span');
    state.className = 'state';
    state.textContent = alert.state_text;
    label.append(state);
    const body = document.createElement('span');
    body.className = 'body';
    body.textContent = alert.text;
    const meta = document.createElement('span');
    meta.className = 'meta';
    meta.textContent = ' ' + utcText(alert.last_change_utc_ms) + ', ' + alert.origin + ', cat ' +
      alert.category + ', ' + alert.key;
    body.append(document.createElement('br'), meta);
    if (alert.escalation_count > 0) {
      const escalated = document.createElement('span');
      escalated.className = 'escalated';
      escalated.textContent = ' escalated ' + alert.escalation_count + '×';
      body.append(escalated);
    }
    const buttons = document.createElement('span');
    buttons.className = 'buttons';
    const acknowledge = document.createElement('button');
    acknowledge.type = 'button';
    acknowledge.className = 'acknowledge';
    acknowledge.textContent = 'Acknowledge';
    acknowledge.disabled = !alert.can_acknowledge;
    if (alert.priority === 'caution') acknowledge.title = 'A caution is not acknowledged (BAM)';
    acknowledge.onclick = () => send({command: 'acknowledge', id: alert.id, instance: alert.instance});
    const silence = document.createElement('button');
    silence.type = 'button';
    silence.className = 'silence';
    silence.textContent = 'Silence';
    silence.disabled = !alert.can_silence;
    silence.onclick = () => send({command: 'silence', id: alert.id, instance: alert.instance});
    buttons.append(acknowledge, silence);
    row.append(symbol, label, body, buttons);
    list.append(row);
  }
}

function showCommandStatus(ok, text) {
  const element = $('command-status');
  element.textContent = text;
  element.className = 'command-status' + (ok ? '' : ' refused');
}

function drawRisk() {
  const risk = view.risk;
  if (!risk) return;
  $('own-heading').textContent = degrees(risk.heading_deg);
  $('own-speed').textContent = fixed(risk.speed_kn, 1, 'kn');
  $('own-loading').textContent = risk.loading_name || 'n/a';
  $('own-gm').textContent = fixed(risk.gm_m, 2, 'm');
  $('own-roll-period').textContent = fixed(risk.natural_roll_period_s, 1, 's');
  $('sea-hs').textContent = fixed(risk.hs_m, 1, 'm');
  $('sea-tp').textContent = fixed(risk.tp_s, 1, 's');
  $('sea-from').textContent = degrees(risk.wave_from_deg);
  $('sea-relative').textContent = fixed(risk.relative_wave_heading_deg, 0, '°') +
    (finite(risk.relative_wave_heading_deg) ? ' (180° = head seas)' : '');
  $('sea-encounter').textContent = fixed(risk.encounter_period_s, 1, 's');
  $('risk-expected').textContent = fixed(risk.expected_max_roll_deg, 1, '°');
  $('risk-p95').textContent = fixed(risk.p95_max_roll_deg, 1, '°');
  $('risk-exceedance-label').textContent = 'P(> ' +
    (risk.exceedance || []).map((e) => Math.round(e.threshold_deg) + '°').join(' / ') + ')';
  $('risk-exceedance').textContent = (risk.exceedance || []).map((e) =>
    fixed(e.probability, 2) + (finite(e.standard_error) ? ' ±' + e.standard_error.toFixed(2) : '')).join(' / ');
  $('risk-onset').textContent = finite(risk.time_to_onset_s) ? 'in ' + durationText(risk.time_to_onset_s)
    : 'none within ' + durationText(risk.horizon_s);
  $('risk-ensemble').textContent = risk.ensemble_size + ' members, ' + risk.alternatives_evaluated +
    ' alternatives';
  $('risk-screening').textContent = risk.screening_text;
  $('advice').textContent = risk.advice_text;
  $('advice').dataset.advice = risk.advice;
  drawRiskAge();
}

function drawRiskAge() {
  const element = $('risk-age');
  if (!view.risk) return;
  const ageS = (serverNow() - view.risk.arrival_utc_ms) / 1000;
  element.textContent = 'evaluated ' + utcText(view.risk.stamp_utc_ms) + ', received ' +
    durationText(Math.max(0, ageS)) + ' ago';
  element.classList.toggle('stale', ageS > 60);
}

// The polar in true heading, north up, speed outwards: cells coloured by max roll against the
// threshold, not-recommended cells hatched; the present heading and speed a ring, the advised
// one a diamond.
function rollColour(rollDeg, thresholdDeg) {
  const low = colour('polar-low'), mid = colour('polar-mid'), high = colour('polar-high');
  if (!finite(rollDeg)) return null;
  const ratio = rollDeg / (thresholdDeg || 25);
  return ratio < 0.6 ? low : ratio < 1.0 ? mid : high;
}

function hatchPattern(context) {
  const tile = document.createElement('canvas');
  tile.width = 8;
  tile.height = 8;
  const t = tile.getContext('2d');
  t.strokeStyle = colour('hatch');
  t.lineWidth = 1.5;
  t.beginPath();
  t.moveTo(0, 8);
  t.lineTo(8, 0);
  t.stroke();
  return context.createPattern(tile, 'repeat');
}

function drawPolar() {
  const canvas = $('polar');
  const context = canvas.getContext('2d');
  const width = canvas.width, height = canvas.height;
  context.clearRect(0, 0, width, height);
  const polar = view.polar;
  if (!polar || !polar.speeds_kn || polar.speeds_kn.length === 0) return;
  const cx = width / 2, cy = height / 2, radius = Math.min(cx, cy) - 24;
  const speeds = polar.speeds_kn, headings = polar.headings_deg;
  const maxSpeed = Math.max(...speeds) || 1;
  const dSpeed = speeds.length > 1 ? (speeds[1] - speeds[0]) : maxSpeed;
  const sortedHeadings = [...headings].sort((a, b) => a - b);
  const dHeading = headings.length > 1 ? (sortedHeadings[1] - sortedHeadings[0]) : 360;
  const scale = radius / (maxSpeed + dSpeed / 2);
  const hatch = hatchPattern(context);
  // Screen angle of a true heading: north up, clockwise.
  const angle = (deg) => (deg - 90) * Math.PI / 180;
  for (let i = 0; i < speeds.length; ++i) {
    const inner = Math.max(0, speeds[i] - dSpeed / 2) * scale;
    const outer = (speeds[i] + dSpeed / 2) * scale;
    for (let j = 0; j < headings.length; ++j) {
      const cell = i * headings.length + j;
      const fill = rollColour(polar.max_roll_deg[cell], polar.roll_threshold_deg);
      const a0 = angle(headings[j] - dHeading / 2), a1 = angle(headings[j] + dHeading / 2);
      context.beginPath();
      context.arc(cx, cy, outer, a0, a1);
      context.arc(cx, cy, inner, a1, a0, true);
      context.closePath();
      if (fill) {
        context.fillStyle = fill;
        context.fill();
      }
      if (polar.not_recommended[cell]) {
        context.fillStyle = hatch;
        context.fill();
      }
    }
  }
  // Rings, cardinal points and the waves' direction.
  context.strokeStyle = colour('border');
  context.fillStyle = colour('muted');
  context.font = '12px sans-serif';
  context.textAlign = 'center';
  context.textBaseline = 'middle';
  for (const speed of speeds) {
    context.beginPath();
    context.arc(cx, cy, speed * scale, 0, 2 * Math.PI);
    context.stroke();
  }
  for (const [deg, name] of [[0, 'N'], [90, 'E'], [180, 'S'], [270, 'W']]) {
    context.fillText(name, cx + (radius + 12) * Math.cos(angle(deg)), cy + (radius + 12) * Math.sin(angle(deg)));
  }
  if (finite(polar.wave_from_deg)) {
    const a = angle(polar.wave_from_deg);
    context.strokeStyle = colour('accent');
    context.lineWidth = 2;
    context.beginPath();
    context.moveTo(cx + (radius + 2) * Math.cos(a), cy + (radius + 2) * Math.sin(a));
    context.lineTo(cx + (radius - 26) * Math.cos(a), cy + (radius - 26) * Math.sin(a));
    context.stroke();
    context.lineWidth = 1;
  }
  const marker = (headingDeg, speedKn, shape, style) => {
    if (!finite(headingDeg) || !finite(speedKn)) return;
    const x = cx + speedKn * scale * Math.cos(angle(headingDeg));
    const y = cy + speedKn * scale * Math.sin(angle(headingDeg));
    context.strokeStyle = style;
    context.lineWidth = 3;
    context.beginPath();
    if (shape === 'ring') {
      context.arc(x, y, 8, 0, 2 * Math.PI);
    } else {
      context.moveTo(x, y - 10); context.lineTo(x + 10, y); context.lineTo(x, y + 10); context.lineTo(x - 10, y);
      context.closePath();
    }
    context.stroke();
    context.lineWidth = 1;
  };
  if (view.risk) {
    marker(view.risk.heading_deg, view.risk.speed_kn, 'ring', colour('marker'));
    if (view.risk.recommendation) {
      marker(view.risk.recommendation.heading_deg, view.risk.recommendation.speed_kn, 'diamond', colour('advised'));
    }
  }
  $('polar-caption').textContent = 'Hs ' + fixed(polar.hs_m, 1, 'm') + ', Tp ' + fixed(polar.tp_s, 1, 's') +
    ', waves from ' + degrees(polar.wave_from_deg) + '; hatched: not recommended (max roll > ' +
    fixed(polar.roll_threshold_deg, 0, '°') + '); ring: present, diamond: advised';
}

function drawTrend() {
  const canvas = $('trend');
  const context = canvas.getContext('2d');
  const width = canvas.width, height = canvas.height;
  context.clearRect(0, 0, width, height);
  const points = view.trend.filter((p) => finite(p.p95_max_roll_deg) || finite(p.expected_max_roll_deg));
  const left = 36, bottom = height - 18, top = 8, right = width - 8;
  const maxRoll = Math.max(30, ...points.map((p) => p.p95_max_roll_deg).filter(finite)) * 1.1;
  const y = (deg) => bottom - (deg / maxRoll) * (bottom - top);
  context.strokeStyle = colour('border');
  context.fillStyle = colour('muted');
  context.font = '11px sans-serif';
  context.textAlign = 'right';
  for (let deg = 0; deg <= maxRoll; deg += 10) {
    context.beginPath();
    context.moveTo(left, y(deg));
    context.lineTo(right, y(deg));
    context.stroke();
    context.fillText(deg + '°', left - 4, y(deg) + 4);
  }
  if (points.length === 0) return;
  const x = (i) => points.length === 1 ? right : left + (i / (points.length - 1)) * (right - left);
  for (const [key, name] of [['expected_max_roll_deg', 'accent'], ['p95_max_roll_deg', 'alarm']]) {
    context.strokeStyle = colour(name);
    context.lineWidth = 2;
    context.beginPath();
    points.forEach((p, i) => {
      if (!finite(p[key])) return;
      if (i === 0) context.moveTo(x(i), y(p[key])); else context.lineTo(x(i), y(p[key]));
    });
    context.stroke();
    context.lineWidth = 1;
  }
}

function drawHealth() {
  const body = document.querySelector('#inputs tbody');
  body.replaceChildren();
  const lines = [];
  for (const report of view.health.values()) {
    lines.push(report.service + ': ' + report.state.toUpperCase() +
      (report.state_reason ? ' (' + report.state_reason + ')' : '') +
      ', load ' + fixed(100 * report.worker_load, 0, '%') + ', last evaluation ' +
      fixed(report.last_computation_time_s, 1, 's'));
    for (const input of report.inputs) {
      const row = document.createElement('tr');
      const bad = input.state !== 'ok' || input.flooding;
      const state = input.flooding ? 'FLOODING' : input.state.toUpperCase();
      const cells = [input.topic, state, fixed(input.age_s, input.age_s >= 100 ? 0 : 1, 's'), input.accepted,
        input.rejected + (input.last_rejection ? ' (' + input.last_rejection + ')' : '')];
      cells.forEach((text, k) => {
        const cell = document.createElement('td');
        cell.textContent = text;
        if (k === 1) cell.className = bad ? 'bad' : 'good';
        if (k === 4 && input.rejected > 0) cell.className = 'bad';
        row.append(cell);
      });
      body.append(row);
    }
  }
  const service = $('service-health');
  service.textContent = lines.length ? lines.join('; ') : 'No health report yet';
  const ok = [...view.health.values()].every((r) => r.state === 'ok');
  service.className = ok ? 'good' : 'bad';
}

// ---- start ----------------------------------------------------------------------------------
for (const button of document.querySelectorAll('.palette button')) {
  button.addEventListener('click', () => applyPalette(button.dataset.palette));
}
applyPalette(storedPalette());
setInterval(() => {
  $('clock').textContent = utcText(serverNow());
  drawConnection();
  drawRiskAge();
}, 1000);
connect();
