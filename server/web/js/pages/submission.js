// One submission: its progress while it is graded (polled, no reload), then the result: the
// score, every criterion with its points, feedback and pictures, the program's frames as a
// strip, the compiler's messages at the student's file:line. Instructors also get re-grade and
// the runs' records.
import { h, fill, append } from '../dom.js';
import { call, paths, download } from '../api.js';
import { t, pick, when, num } from '../i18n.js';
import { heading, errorBox, link, score, criterionStatus, figure, picture, message, scroller, loadWithin } from '../ui.js';
import { teaches } from '../roles.js';
import { diagnosticsList } from '../diagnostics.js';

const STAGES = ['queued', 'compiling', 'running', 'comparing', 'graded'];
const FINAL = new Set(['graded', 'failed']);

function sleep(ms, signal) {
  return new Promise((resolve) => {
    const timer = setTimeout(resolve, ms);
    signal.addEventListener('abort', () => { clearTimeout(timer); resolve(); }, { once: true });
  });
}

function progress(s) {
  const failed = s.status === 'failed';
  const at = failed ? -1 : Math.max(0, STAGES.indexOf(s.stage));
  return h('div', {},
    h('ol', { class: 'steps', 'aria-label': t('sub.progress') }, STAGES.map((st, i) => {
      let cls = '';
      if (s.stage === 'graded' || i < at) cls = 'done';
      else if (i === at) cls = 'now';
      return h('li', { class: cls, 'aria-current': i === at && s.stage !== 'graded' ? 'step' : null,
        'data-stage': st }, t(`stage.${st}`));
    }), failed ? h('li', { class: 'failed', 'aria-current': 'step', 'data-stage': 'failed' }, t('stage.failed')) : null),
    h('p', { role: 'status', class: 'stage-now' }, t('sub.stage_is', { stage: t(`stage.${s.stage}`) })),
    s.status === 'queued' && s.queue ? queuePlace(s.queue) : null,
    failed ? message('error', h('p', {}, t('sub.failed')), s.error ? h('p', { class: 'mono' }, s.error) : null) : null);
}

// Where a waiting submission stands (the server counts; the estimate is the last minute's pace).
function queuePlace(q) {
  const parts = [];
  if (q.ahead !== null && q.ahead !== undefined) parts.push(t('sub.queue_ahead', { n: num(q.ahead, 0) }));
  if (q.eta_s !== null && q.eta_s !== undefined) {
    const d = q.eta_s < 90 ? t('unit.seconds', { n: num(Math.max(1, q.eta_s), 0) })
      : t('unit.minutes', { n: num(Math.round(q.eta_s / 60), 0) });
    parts.push(t('sub.queue_eta', { t: d }));
  }
  return parts.length ? h('p', { class: 'queue-place' }, parts.join(' ')) : null;
}

// Reference, submission and difference side by side, and one picture that flips between the
// reference and the submission (a slider wipes across, a button swaps them).
function flipper(c, urls, fig) {
  const w = fig.width;
  const hgt = fig.height;
  const base = picture(urls.reference, t('ev.reference'), { width: w, height: hgt });
  const top = picture(urls.submission, t('ev.submission'), { width: w, height: hgt, class: 'top' });
  const rangeId = `wipe-${c.id}`;
  const range = h('input', { type: 'range', id: rangeId, min: '0', max: '100', value: '50',
    'aria-valuetext': t('ev.wipe_value', { n: 50 }) });
  const state = h('span', { class: 'hint', 'aria-live': 'polite' });
  const swap = h('button', { type: 'button', class: 'secondary quiet', 'aria-pressed': 'false' }, t('ev.show_reference'));
  function wipe(p) {
    // Left of the line: the submission; right of it: the reference.
    top.style.clipPath = `inset(0 ${100 - p}% 0 0)`;
    range.setAttribute('aria-valuetext', t('ev.wipe_value', { n: p }));
  }
  range.addEventListener('input', () => {
    swap.setAttribute('aria-pressed', 'false');
    wipe(Number(range.value));
  });
  swap.addEventListener('click', () => {
    const showRef = swap.getAttribute('aria-pressed') !== 'true';
    swap.setAttribute('aria-pressed', String(showRef));
    range.value = showRef ? '0' : '100';
    wipe(Number(range.value));
    state.textContent = showRef ? t('ev.now_reference') : t('ev.now_submission');
  });
  wipe(50);
  return h('div', { class: 'flip' },
    h('div', { class: 'stage' }, base, top),
    h('div', { class: 'controls' },
      h('label', { for: rangeId, class: 'inline' }, t('ev.wipe')), range, swap, state));
}

const ROLE_ORDER = ['reference', 'submission', 'diff', 'from', 'to', 'strip', 'frame'];

function evidence(c, frameOf) {
  const urls = c.evidence_urls || {};
  const roles = Object.keys(urls).sort((a, b) => ROLE_ORDER.indexOf(a) - ROLE_ORDER.indexOf(b));
  if (!roles.length) return null;
  const size = frameOf(c) || {};
  const parts = [];
  if (urls.reference && urls.submission) parts.push(flipper(c, urls, size));
  parts.push(h('div', { class: 'figs' }, roles.filter((r) => r !== 'strip').map((r) =>
    figure(urls[r], t(`ev.${r}`), { width: size.width, height: size.height }))));
  // An identical pair has no difference picture (nothing differs): said instead of shown.
  if (!urls.diff && (c.figures || {}).status === 'identical') parts.push(h('p', { class: 'hint identical' }, t('ev.identical')));
  if (urls.strip) parts.push(scroller('strip', t('ev.strip'), {}, figure(urls.strip, t('ev.strip'))));
  return parts;
}

function figuresList(f) {
  const entries = Object.entries(f || {}).filter(([, v]) => typeof v !== 'object' || v === null || Array.isArray(v));
  if (!entries.length) return null;
  return h('details', {}, h('summary', {}, t('crit.figures')),
    h('dl', { class: 'kv mono' }, entries.map(([k, v]) => [h('dt', {}, k),
      h('dd', {}, typeof v === 'number' ? num(v, 4) : Array.isArray(v) ? JSON.stringify(v) : String(v))])));
}

// Feedback names captures and keys in `backticks` (Markdown's code): those become <code>,
// the rest stays text.
function inlineCode(text) {
  return text.split('`').map((part, i) => (i % 2 ? h('code', {}, part) : part));
}

function criterion(c, frameOf) {
  const i18n = c.i18n || {};
  const feedback = pick(i18n.feedback) || c.feedback;
  return h('li', { class: `criterion st-${c.status}`, 'data-criterion': c.id },
    h('header', {},
      h('h3', {}, pick(i18n.title) || c.title),
      criterionStatus(c.status),
      h('span', { class: 'pts' }, t('crit.points', { p: num(c.points), max: num(c.max_points) }))),
    feedback ? h('p', {}, inlineCode(feedback)) : null,
    evidence(c, frameOf),
    figuresList(c.figures));
}

// The frames of each scenario in the order they were captured, as a strip; a button swaps the
// whole strip to the reference's frames.
function framesSection(g, records) {
  const byScenario = new Map();
  for (const f of g.frames || []) {
    if (!byScenario.has(f.scenario)) byScenario.set(f.scenario, []);
    byScenario.get(f.scenario).push(f);
  }
  if (!byScenario.size) return null;
  const blocks = [];
  for (const [scenario, frames] of byScenario) {
    const rec = records.get(scenario);
    const captures = rec && rec.captures ? rec.captures : [];
    const order = new Map(captures.map((c, i) => [c.name, i]));
    const info = new Map(captures.map((c) => [c.name, c]));
    frames.sort((a, b) => (order.get(a.capture) ?? 1e9) - (order.get(b.capture) ?? 1e9));
    const hasRef = frames.some((f) => f.reference_url);
    // Key presses take no virtual time: the times are worth showing for an animation only.
    const timed = captures.some((c) => c.virtual_ms > 0);
    const strip = scroller('strip', t('frames.scenario', { name: scenario }),
      { 'data-scenario': scenario, 'data-ordered': rec ? 'capture' : null });
    const draw = (ref) => fill(strip, frames.map((f) => {
      const c = info.get(f.capture);
      const when_ = c && timed ? ` · ${t('frames.at', { ms: num(c.virtual_ms, 0) })}` : '';
      const url = ref && f.reference_url ? f.reference_url : f.url;
      return figure(url, `${f.capture}${when_}${ref ? ` (${t('ev.reference')})` : ''}`,
        { width: f.width || (c && c.width), height: f.height || (c && c.height) });
    }));
    draw(false);
    const swap = hasRef ? h('button', { type: 'button', class: 'secondary quiet', 'aria-pressed': 'false',
      onclick: (e) => {
        const on = e.currentTarget.getAttribute('aria-pressed') !== 'true';
        e.currentTarget.setAttribute('aria-pressed', String(on));
        draw(on);
        loadWithin(strip);
      } }, t('frames.show_reference')) : null;
    blocks.push(h('section', { class: 'scenario' },
      h('h3', {}, t('frames.scenario', { name: scenario })),
      swap ? h('div', { class: 'actions' }, swap) : null,
      strip,
      rec ? output(rec) : null));
  }
  return h('section', { 'aria-labelledby': 'frames-title' }, h('h2', { id: 'frames-title' }, t('frames.title')), blocks);
}

// What the program printed (its own text, shown as text).
function output(rec) {
  const parts = [];
  for (const k of ['stdout', 'stderr']) {
    if (rec[k]) parts.push(h('details', {}, h('summary', {}, t(`out.${k}`)), h('pre', { class: `out-${k}` }, rec[k])));
  }
  return parts;
}

function result(g, s, records, me) {
  const i18n = g.i18n || {};
  const verdictText = pick(i18n.verdict_text) || g.verdict_text;
  const sizes = new Map((g.frames || []).map((f) => [f.capture, f]));
  const frameOf = (c) => {
    const f = c.figures || {};
    if (Array.isArray(f.reference_size)) return { width: f.reference_size[0], height: f.reference_size[1] };
    return sizes.get(f.capture) || null;
  };
  const notes = g.notes || [];
  return h('div', { class: 'result' },
    h('section', { 'aria-labelledby': 'score-title' },
      h('h2', { id: 'score-title' }, t('res.score')),
      h('p', { class: 'score', 'data-score': g.score }, score(g.score, g.max_score)),
      g.verdict && g.verdict !== 'ok' ? h('p', {}, h('span', { class: 'badge st-failed' }, t(`verdict.${g.verdict}`))) : null,
      verdictText ? h('p', {}, verdictText) : null,
      s.status !== 'graded' ? message('info', h('p', {}, t('res.previous'))) : null),
    notes.length ? h('section', {}, h('h2', {}, t('res.notes')),
      h('ul', {}, notes.map((n) => h('li', {}, pick(n.i18n) || n.text)))) : null,
    h('section', { 'aria-labelledby': 'crit-title' },
      h('h2', { id: 'crit-title' }, t('res.criteria')),
      h('ol', { class: 'criteria' }, (g.criteria || []).map((c) => criterion(c, frameOf)))),
    g.diagnostics ? h('section', { 'aria-labelledby': 'diag-title' },
      h('h2', { id: 'diag-title' }, t('res.diagnostics')),
      diagnosticsList(g.diagnostics, s)) : null,
    h('div', { class: 'frames-slot' }, framesSection(g, records)),
    h('p', { class: 'actions' },
      h('button', { type: 'button', class: 'secondary', onclick: () => download(`${paths.submission(s.id)}/feedback?lang=ro`, `feedback-${s.id}-ro.md`) }, t('res.feedback_ro')),
      h('button', { type: 'button', class: 'secondary', onclick: () => download(`${paths.submission(s.id)}/feedback?lang=en`, `feedback-${s.id}-en.md`) }, t('res.feedback_en')),
      teaches(me, s.course) ? h('button', { type: 'button', class: 'secondary', onclick: () => download(`${paths.submission(s.id)}/gradescope`, `gradescope-${s.id}.json`) }, t('res.gradescope')) : null));
}

async function fetchGrade(id, signal) {
  try {
    return await call(`${paths.submission(id)}/grade`, { signal });
  } catch (e) {
    if (e.status === 409) return null;
    throw e;
  }
}

export async function submissionPage(ctx) {
  const id = ctx.params[0];
  const { signal } = ctx;
  let s = await call(paths.submission(id), { signal });
  // Only a submission graded once has a grade to show (a re-grade keeps the previous one).
  let g = s.status === 'graded' || s.graded_at ? await fetchGrade(id, signal) : null;
  const staff = teaches(ctx.me, s.course);
  const prog = h('section', { 'aria-labelledby': 'prog-title' }, h('h2', { id: 'prog-title' }, t('sub.progress')));
  const body = h('div', {});
  const staffBox = h('div', {});
  const titleOf = () => (g ? (pick((g.i18n || {}).title) || g.title || s.assignment) : s.assignment);
  const records = new Map();
  let watched = false;

  function meta() {
    return h('dl', { class: 'kv' },
      h('dt', {}, t('sub.number')), h('dd', {}, `#${s.id}`),
      staff ? [h('dt', {}, t('class.student')), h('dd', {}, `${s.display_name} (${s.user})`)] : null,
      h('dt', {}, t('sub.assignment')), h('dd', {}, link(`/a/${encodeURIComponent(s.course)}/${s.assignment}`, s.assignment)),
      h('dt', {}, t('hist.when')), h('dd', {}, when(s.created_ms), s.late ? [' ', h('span', { class: 'badge st-late' }, t('common.late'))] : null),
      h('dt', {}, t('hist.files')), h('dd', {}, (s.files || []).map((f, i) => [i ? ', ' : '',
        h('button', { type: 'button', class: 'linkish mono', 'aria-label': t('sub.download_named', { name: f.name }),
          onclick: () => download(`${paths.submission(s.id)}/source/${encodeURIComponent(f.name)}`, f.name) }, f.name)])),
      s.graded_at ? [h('dt', {}, t('sub.graded_at')), h('dd', {}, when(s.graded_at))] : null);
  }
  const metaBox = h('div', {}, meta());

  function showProgress() {
    fill(prog, h('h2', { id: 'prog-title' }, t('sub.progress')), progress(s));
    // A result opened later needs no row of finished steps; one watched keeps it.
    if (!FINAL.has(s.status)) watched = true;
    prog.hidden = s.status === 'graded' && !!g && !watched;
  }
  function showResult() {
    if (g) fill(body, result(g, s, records, ctx.me));
    else fill(body);
  }
  async function loadRecords() {
    if (!g || !g.runs) return;
    // The runs' records give the frames' order and the program's output; they come after the
    // first paint, so the score and the criteria never wait for them.
    await Promise.all(g.runs.map(async (r) => {
      try {
        records.set(r.scenario, await call(r.url, { signal }));
      } catch {
        // a run without a record (it did not compile): its frames stay in the API's order
      }
    }));
    if (signal.aborted) return;
    const slot = body.querySelector('.frames-slot');
    if (slot) fill(slot, framesSection(g, records));
    if (staff) showStaff();
  }
  function showStaff() {
    if (!staff) return;
    const out = h('div', { 'aria-live': 'polite' });
    fill(staffBox, h('section', { 'aria-labelledby': 'staff-title' },
      h('h2', { id: 'staff-title' }, t('staff.title')),
      h('div', { class: 'actions' },
        h('button', { type: 'button', onclick: async (e) => {
          e.currentTarget.disabled = true;
          try {
            const r = await call(`${paths.submission(s.id)}/regrade`, { method: 'POST' });
            fill(out, message('ok', h('p', {}, t('staff.regrade_queued', { n: r.jobs }))));
            // Queued again (it may be graded before the next look: the loop looks once anyway).
            s = { ...s, status: 'queued', stage: 'queued' };
            watched = true;
            showProgress();
            poll();
          } catch (err) {
            fill(out, errorBox(err));
          }
        } }, t('staff.regrade')),
        link(`/i/${encodeURIComponent(s.course)}/students/${encodeURIComponent(s.user)}`, t('staff.history'), { class: 'button secondary' }),
        link(`/i/${encodeURIComponent(s.course)}/${s.assignment}`, t('asg.class_table'), { class: 'button secondary' })),
      g && g.runs && g.runs.length ? h('p', {}, t('staff.runs'), ' ',
        g.runs.map((r, i) => [i ? ', ' : '', link(`/s/${s.id}/runs/${encodeURIComponent(r.scenario)}`, r.scenario)])) : null,
      out));
  }
  let polling = false;
  async function poll() {
    if (polling) return;
    polling = true;
    try {
      while (!signal.aborted && !FINAL.has(s.status)) {
        // As soon as the server says to look again (docs/api.md): often while it runs, to show
        // each stage; while it waits in a long queue, seldom (a fifth of the expected wait).
        await sleep(s.poll_after_ms || (s.status === 'queued' ? 2000 : 500), signal);
        if (signal.aborted) return;
        const next = await call(paths.submission(id), { signal });
        const changed = next.stage !== s.stage || next.status !== s.status ||
          JSON.stringify(next.queue) !== JSON.stringify(s.queue);
        s = next;
        if (changed) showProgress();
      }
      if (signal.aborted) return;
      if (s.status === 'graded') {
        g = await fetchGrade(id, signal);
        if (g) setTitle(titleOf());
        fill(metaBox, meta());
        showProgress();
        showResult();
        announce(t('sub.done', { score: g ? score(g.score, g.max_score) : '' }));
        await loadRecords();
      }
    } catch (e) {
      if (e.name !== 'AbortError' && e.status !== 401) append(prog, errorBox(e));
    } finally {
      polling = false;
    }
  }
  const live = h('p', { class: 'visually-hidden', 'aria-live': 'assertive' });
  function announce(text) {
    live.textContent = text;
  }

  const head = heading(titleOf(), t('sub.heading', { id: s.id }));
  const setTitle = (text) => {
    head.querySelector('h1').textContent = text;
    document.title = `${text} — glgrade`;
  };
  const dataAt = performance.now();
  if (!g) {
    // Not graded yet: the assignment's title, from the assignment.
    call(paths.assignment(s.course, s.assignment), { signal })
      .then((a) => { if (!g) setTitle(pick(a.title)); }).catch(() => {});
  }
  fill(ctx.main, head, live, metaBox, prog, body, staffBox);
  showProgress();
  showResult();
  showStaff();
  if (g) {
    // The result is on the screen: what the speed check in tests/web measures.
    performance.mark('glgrade:result-rendered');
    performance.measure('glgrade:result-build', { start: dataAt, end: performance.now() });
    requestAnimationFrame(() => performance.mark('glgrade:result-painted'));
  }
  loadRecords();
  if (!FINAL.has(s.status)) poll();
}
