// An assignment seen by its instructors: the class table (sortable, filterable), a histogram
// of the counted scores, how many lost each criterion and which pitfalls the class hits, the
// exports, and re-grading every submission.
import { h, fill, uid } from '../dom.js';
import { call, paths, download } from '../api.js';
import { t, pick, when, num } from '../i18n.js';
import { heading, errorBox, link, score, message, scroller } from '../ui.js';
import { historyTable } from './assignment.js';

const COLUMNS = [
  { key: 'student', num: false, get: (r) => (r.display_name || r.username).toLocaleLowerCase() },
  { key: 'submissions', num: true, get: (r) => r.submissions },
  { key: 'best', num: true, get: (r) => (r.best ? r.best.score : -1) },
  { key: 'last', num: true, get: (r) => (r.last ? r.last.score : -1) },
  { key: 'counted', num: true, get: (r) => (r.counted ? r.counted.score : -1) },
  { key: 'late', num: false, get: (r) => (r.late ? 1 : 0) },
];

const STATES = ['all', 'graded', 'missing', 'pending', 'late', 'not_full'];

function matches(r, text, stateFilter, max) {
  if (text) {
    const hay = `${r.username} ${r.display_name}`.toLocaleLowerCase();
    if (!hay.includes(text)) return false;
  }
  switch (stateFilter) {
    case 'graded': return !!r.counted;
    case 'missing': return r.submissions === 0;
    case 'pending': return r.pending > 0;
    case 'late': return r.late;
    case 'not_full': return !r.counted || r.counted.score < max;
    default: return true;
  }
}

export function histogram(hist, max) {
  const bins = (hist && hist.bins) || [];
  const W = 600;
  const H = 220;
  const pad = { l: 36, r: 12, t: 16, b: 36 };
  const top = Math.max(1, ...bins.map((b) => b.count));
  const bw = bins.length ? (W - pad.l - pad.r) / bins.length : 0;
  const y = (n) => H - pad.b - (n / top) * (H - pad.t - pad.b);
  const titleId = uid('hist');
  const descId = uid('hdesc');
  const total = bins.reduce((n, b) => n + b.count, 0);
  const svg = h('svg:svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-labelledby': `${titleId} ${descId}` },
    h('svg:title', { id: titleId }, t('class.histogram')),
    h('svg:desc', { id: descId }, t('class.histogram_desc', { n: total, max: num(max) })),
    h('svg:line', { x1: pad.l, y1: H - pad.b, x2: W - pad.r, y2: H - pad.b, stroke: '#1b1b1f' }),
    bins.map((b, i) => {
      const x = pad.l + i * bw;
      return h('svg:g', {},
        h('svg:rect', { x: x + 2, y: y(b.count), width: Math.max(1, bw - 4), height: H - pad.b - y(b.count), 'data-count': b.count }),
        b.count ? h('svg:text', { x: x + bw / 2, y: y(b.count) - 3, 'text-anchor': 'middle' }, String(b.count)) : null,
        h('svg:text', { x, y: H - pad.b + 14, 'text-anchor': 'middle' }, num(b.from, 1)));
    }),
    bins.length ? h('svg:text', { x: pad.l + bins.length * bw, y: H - pad.b + 14, 'text-anchor': 'end' }, num(bins[bins.length - 1].to, 1)) : null,
    h('svg:text', { x: W - pad.r, y: H - 4, 'text-anchor': 'end' }, t('class.points_axis')));
  const table = h('details', {}, h('summary', {}, t('class.histogram_table')),
    h('table', {}, h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, t('class.range')), h('th', { scope: 'col', class: 'num' }, t('class.students')))),
      h('tbody', {}, bins.map((b) => h('tr', {}, h('td', {}, `${num(b.from)} – ${num(b.to)}`), h('td', { class: 'num' }, String(b.count)))))));
  return h('div', { class: 'histogram' }, svg, table);
}

function lostBars(criteria, graded) {
  const sorted = [...criteria].sort((a, b) => b.lost_by - a.lost_by);
  return h('ul', { class: 'bars' }, sorted.map((c) => {
    const share = graded ? c.lost_by / graded : 0;
    const fillEl = h('div', { class: 'fill' });
    fillEl.style.width = `${Math.round(share * 100)}%`;
    return h('li', { 'data-criterion': c.id },
      h('span', {}, pick(c.title) || c.id),
      h('div', { class: 'track', 'aria-hidden': 'true' }, fillEl),
      h('span', { class: 'num' }, t('class.lost_by', { n: c.lost_by, of: graded })));
  }));
}

export async function classPage(ctx) {
  const [course, lab, app] = ctx.params;
  const id = `${lab}/${app}`;
  const base = paths.assignment(course, id);
  const started = performance.now();
  const [a, first] = await Promise.all([
    call(base, { signal: ctx.signal }),
    call(`${base}/table`, { signal: ctx.signal }),
  ]);
  let table = first;
  const fetched = performance.now();
  const sort = { key: 'student', dir: 1 };
  let text = '';
  let stateFilter = 'all';

  const filterId = uid('filter');
  const stateId = uid('state');
  const count = h('p', { class: 'hint', 'aria-live': 'polite' });
  const tbody = h('tbody', {});
  const heads = COLUMNS.map((c) => h('th', { scope: 'col', class: c.num ? 'num' : null, 'data-col': c.key },
    h('button', { type: 'button', class: 'sort', onclick: () => {
      sort.dir = sort.key === c.key ? -sort.dir : 1;
      sort.key = c.key;
      rows();
    } }, t(`class.col_${c.key}`))));

  function cell(sub, max) {
    if (!sub) return '—';
    return link(`/s/${sub.id}`, score(sub.score, max));
  }
  function rows() {
    const col = COLUMNS.find((c) => c.key === sort.key);
    const shown = table.rows.filter((r) => matches(r, text, stateFilter, table.max_score));
    shown.sort((x, y) => {
      const a1 = col.get(x);
      const b1 = col.get(y);
      if (a1 < b1) return -sort.dir;
      if (a1 > b1) return sort.dir;
      return x.username < y.username ? -1 : 1;
    });
    for (const th of heads) {
      th.setAttribute('aria-sort', th.dataset.col === sort.key ? (sort.dir > 0 ? 'ascending' : 'descending') : 'none');
    }
    const frag = document.createDocumentFragment();
    for (const r of shown) {
      frag.append(h('tr', { 'data-user': r.username },
        h('th', { scope: 'row' }, link(`/i/${encodeURIComponent(course)}/students/${encodeURIComponent(r.username)}`, r.display_name || r.username),
          h('span', { class: 'hint mono' }, ` ${r.username}`)),
        h('td', { class: 'num' }, String(r.submissions), r.pending ? h('span', { class: 'hint' }, ` (${t('class.pending_n', { n: r.pending })})`) : null),
        h('td', { class: 'num' }, cell(r.best, table.max_score)),
        h('td', { class: 'num' }, cell(r.last, table.max_score)),
        h('td', { class: 'num', 'data-score': r.counted ? r.counted.score : '' }, cell(r.counted, table.max_score)),
        h('td', {}, r.late ? h('span', { class: 'badge st-late' }, t('common.late')) : '')));
    }
    tbody.replaceChildren(frag);
    count.textContent = t('class.showing', { n: shown.length, of: table.rows.length });
  }

  const summary = h('div', {});
  function showSummary() {
    const n = table.rows.filter((r) => r.counted).length;
    fill(summary, h('div', { class: 'grid2' },
      h('section', { 'aria-labelledby': 'hist-title' }, h('h2', { id: 'hist-title' }, t('class.histogram')),
        h('p', { class: 'hint' }, t('class.graded_of', { n, of: table.rows.length, policy: t(`policy.${table.policy}`) })),
        histogram(table.histogram, table.max_score)),
      h('section', { 'aria-labelledby': 'lost-title' }, h('h2', { id: 'lost-title' }, t('class.lost')),
        lostBars(table.criteria || [], n),
        table.pitfalls && table.pitfalls.length ? [h('h3', {}, t('class.pitfalls')),
          h('ul', {}, [...table.pitfalls].sort((x, y) => y.count - x.count).map((p) => h('li', {}, t('class.pitfall', { id: p.id, n: p.count }))))] : null)));
  }

  const out = h('div', { 'aria-live': 'polite' });
  const regrade = h('button', { type: 'button', class: 'secondary' }, t('class.regrade_all'));
  const confirmBox = h('span', { hidden: true },
    h('button', { type: 'button', onclick: async () => {
      confirmBox.hidden = true;
      try {
        const r = await call(`${base}/regrade`, { method: 'POST' });
        fill(out, message('ok', h('p', {}, t('staff.regrade_queued', { n: r.jobs }))));
        refresh();
      } catch (e) {
        fill(out, errorBox(e));
      }
      regrade.hidden = false;
      regrade.focus();
    } }, t('class.regrade_confirm')),
    ' ',
    h('button', { type: 'button', class: 'secondary', onclick: () => { confirmBox.hidden = true; regrade.hidden = false; regrade.focus(); } }, t('common.cancel')));
  regrade.addEventListener('click', () => {
    regrade.hidden = true;
    confirmBox.hidden = false;
    confirmBox.querySelector('button').focus();
  });
  const file = `${course}-${id.replace('/', '-')}`;
  let timer = null;
  async function refresh() {
    clearTimeout(timer);
    try {
      table = await call(`${base}/table`, { signal: ctx.signal });
    } catch (e) {
      if (e.name !== 'AbortError' && e.status !== 401) fill(out, errorBox(e));
      return;
    }
    rows();
    showSummary();
    // While anything is being graded the table follows it.
    if (table.rows.some((r) => r.pending > 0) && !ctx.signal.aborted) timer = setTimeout(refresh, 2000);
  }
  ctx.signal.addEventListener('abort', () => clearTimeout(timer));

  const allSubs = h('div', {});
  const allDetails = h('details', {}, h('summary', {}, t('class.all_submissions')), allSubs);
  allDetails.addEventListener('toggle', async () => {
    if (!allDetails.open || allSubs.childNodes.length) return;
    try {
      fill(allSubs, historyTable(await call(`${base}/submissions`, { signal: ctx.signal }), { withUser: true }));
    } catch (e) {
      fill(allSubs, errorBox(e));
    }
  });

  fill(ctx.main,
    heading(`${pick(a.title)}`, t('class.sub', { course, id, max: num(table.max_score) })),
    h('dl', { class: 'kv' },
      h('dt', {}, t('asg.deadline')), h('dd', {}, a.deadline_ms ? when(a.deadline_ms) : t('asg.no_deadline')),
      h('dt', {}, t('asg.policy')), h('dd', {}, t(`policy.${table.policy}`))),
    h('div', { class: 'actions' },
      h('button', { type: 'button', onclick: () => download(`${base}/export.csv`, `${file}.csv`).catch((e) => fill(out, errorBox(e))) }, t('class.csv')),
      h('button', { type: 'button', class: 'secondary', onclick: () => download(`${base}/export/gradescope`, `${file}-gradescope.json`).catch((e) => fill(out, errorBox(e))) }, t('class.gradescope')),
      regrade, confirmBox,
      link(`/a/${encodeURIComponent(course)}/${id}`, t('class.as_student'), { class: 'button secondary' })),
    out,
    summary,
    h('section', { 'aria-labelledby': 'table-title' },
      h('h2', { id: 'table-title' }, t('class.table')),
      h('div', { class: 'filters' },
        h('div', {}, h('label', { for: filterId }, t('class.filter')),
          h('input', { type: 'search', id: filterId, oninput: (e) => { text = e.target.value.trim().toLocaleLowerCase(); rows(); } })),
        h('div', {}, h('label', { for: stateId }, t('class.state')),
          h('select', { id: stateId, onchange: (e) => { stateFilter = e.target.value; rows(); } },
            STATES.map((st) => h('option', { value: st }, t(`class.state_${st}`)))))),
      count,
      scroller('table-wrap', t('class.table'), {}, h('table', { class: 'class-table' },
        h('caption', { class: 'visually-hidden' }, t('class.table')),
        h('thead', {}, h('tr', {}, heads)),
        tbody))),
    allDetails);
  showSummary();
  rows();
  performance.mark('glgrade:table-rendered');
  performance.measure('glgrade:table-build', { start: fetched, end: performance.now() });
  performance.measure('glgrade:table-total', { start: started, end: performance.now() });
  if (table.rows.some((r) => r.pending > 0)) timer = setTimeout(refresh, 2000);
}
