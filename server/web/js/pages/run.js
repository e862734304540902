// A run's record (run.json, docs/run-json.md) for instructors: verdict, window, each capture's
// GL state and the calls made so far, the program's output, the compiler's messages, timing.
import { h, fill } from '../dom.js';
import { call, paths } from '../api.js';
import { t, num } from '../i18n.js';
import { heading, link, figure, scroller } from '../ui.js';

function value(v) {
  if (v === null || v === undefined) return '—';
  if (typeof v === 'number') return num(v, 4);
  if (typeof v === 'object') return JSON.stringify(v);
  return String(v);
}

function kv(obj) {
  const entries = Object.entries(obj || {});
  if (!entries.length) return h('p', { class: 'hint' }, t('run.nothing'));
  return h('dl', { class: 'kv mono' }, entries.map(([k, v]) => [h('dt', {}, k), h('dd', {}, value(v))]));
}

function calls(counts) {
  const rows = Object.entries(counts || {}).sort((a, b) => b[1] - a[1]);
  if (!rows.length) return h('p', { class: 'hint' }, t('run.nothing'));
  return scroller('table-wrap', t('run.calls'), {}, h('table', {},
    h('caption', { class: 'visually-hidden' }, t('run.calls')),
    h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, t('run.function')), h('th', { scope: 'col', class: 'num' }, t('run.count')))),
    h('tbody', {}, rows.map(([f, n]) => h('tr', {}, h('td', { class: 'mono' }, f), h('td', { class: 'num' }, String(n)))))));
}

export async function runPage(ctx) {
  const [id, scenario] = ctx.params;
  const base = paths.submission(id);
  const [s, rec] = await Promise.all([
    call(base, { signal: ctx.signal }),
    call(`${base}/runs/${encodeURIComponent(scenario)}`, { signal: ctx.signal }),
  ]);
  const trace = rec.trace || {};
  fill(ctx.main,
    heading(t('run.title', { scenario }), `#${s.id} · ${s.display_name} (${s.user}) · ${s.assignment}`),
    h('p', {}, link(`/s/${s.id}`, t('run.back'))),
    h('h2', {}, t('run.verdict')),
    h('dl', { class: 'kv' },
      h('dt', {}, t('run.verdict')), h('dd', {}, `${rec.verdict}${rec.verdict_detail ? ` — ${rec.verdict_detail}` : ''}`),
      h('dt', {}, t('run.outcome')), h('dd', {}, String(rec.outcome || '')),
      h('dt', {}, t('run.frames')), h('dd', {}, String(rec.frames_presented ?? '—')),
      h('dt', {}, t('run.virtual')), h('dd', {}, `${num(rec.virtual_ms ?? 0, 0)} ms`)),
    rec.window ? [h('h2', {}, t('run.window')), kv(rec.window)] : null,
    h('h2', {}, t('run.calls')), calls(trace.calls),
    trace.begin_modes ? [h('h3', {}, 'glBegin'), kv(trace.begin_modes)] : null,
    h('h2', {}, t('run.captures')),
    (rec.captures || []).map((c) => h('section', { class: 'capture' },
      h('h3', {}, `${c.name} · ${t('frames.at', { ms: num(c.virtual_ms ?? 0, 0) })}`),
      figure(`${base}/files/runs/${encodeURIComponent(scenario)}/${encodeURIComponent(c.name)}.png`, c.name, { width: c.width, height: c.height }),
      h('details', {}, h('summary', {}, t('run.state')), kv(c.state)),
      c.trace ? h('details', {}, h('summary', {}, t('run.calls_so_far')), calls(c.trace.calls || c.trace)) : null)),
    rec.compile ? [h('h2', {}, t('run.compile')), kv({ ...rec.compile, diagnostics: undefined }),
      rec.compile.diagnostics ? h('pre', {}, rec.compile.diagnostics) : null] : null,
    ['stdout', 'stderr'].map((k) => (rec[k] ? [h('h2', {}, t(`out.${k}`)), h('pre', {}, rec[k])] : null)),
    rec.logs && rec.logs.length ? [h('h2', {}, t('run.logs')), h('ul', {}, rec.logs.map((l) => h('li', {}, value(l))))] : null,
    rec.timing ? [h('h2', {}, t('run.timing')), kv(rec.timing)] : null);
}
