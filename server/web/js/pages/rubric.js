// A course's instructors upload a rubric with its reference solution (and variants, masks,
// assets): the server checks it as `glgrade check` does, and the page shows the check's result
// and the reference's frames before anything goes live; publishing makes it live.
import { h, fill, uid } from '../dom.js';
import { call } from '../api.js';
import { t, num } from '../i18n.js';
import { heading, errorBox, message, figure, link, scroller } from '../ui.js';
import { filePicker } from '../files.js';

function checkSummary(check) {
  if (!check) return null;
  return h('dl', { class: 'kv' },
    h('dt', {}, t('rubric.check')), h('dd', {}, h('span', { class: `badge ${check.ok ? 'st-passed' : 'st-failed'}` }, check.ok ? t('rubric.ok') : t('rubric.not_ok'))),
    h('dt', {}, t('rubric.variants')), h('dd', {}, String(check.variants ?? 0)),
    h('dt', {}, t('rubric.seconds')), h('dd', {}, `${num(check.seconds ?? 0, 1)} s`));
}

function report(ctx, course, r) {
  const out = h('div', { 'aria-live': 'polite' });
  const publish = h('button', { type: 'button', onclick: async () => {
    publish.disabled = true;
    try {
      const a = await call(r.publish, { method: 'POST' });
      fill(out, message('ok', h('p', {}, t('rubric.published', { id: a.id })),
        h('p', {}, link(`/i/${encodeURIComponent(course)}/${a.id}`, t('asg.class_table')))));
    } catch (e) {
      fill(out, errorBox(e));
      publish.disabled = false;
    }
  } }, t('rubric.publish'));
  const check = r.check || {};
  return h('section', { class: 'draft', 'aria-labelledby': 'draft-title' },
    h('h2', { id: 'draft-title' }, t('rubric.draft', { id: r.assignment })),
    h('p', { class: 'hint mono' }, r.draft),
    r.replaces ? h('p', {}, t('rubric.replaces', { v: r.replaces.slice(0, 12) })) : h('p', {}, t('rubric.new')),
    checkSummary(check),
    (check.problems || []).length ? h('ul', { class: 'problems' }, check.problems.map((p) => h('li', {}, p))) : null,
    (check.golden || []).length ? message('info', h('p', {}, t('rubric.golden')), h('ul', {}, check.golden.map((p) => h('li', {}, p)))) : null,
    h('h3', {}, t('rubric.frames')),
    scroller('strip', t('rubric.frames'), {}, (r.frames || []).map((f) => figure(f.url, `${f.scenario} / ${f.capture}`))),
    h('div', { class: 'actions' }, publish), out);
}

export async function rubricPage(ctx) {
  const [course] = ctx.params;
  const limits = ctx.me.limits;
  const rubricId = uid('rubric');
  const out = h('div', { 'aria-live': 'polite' });
  const send = h('button', { type: 'submit', disabled: true }, t('rubric.submit'));
  const rubricInput = h('input', { type: 'file', id: rubricId, accept: '.json,application/json', required: true });
  const picker = filePicker({
    limits: { ...limits, extensions: null },
    label: t('rubric.files'),
    hint: t('rubric.files_hint'),
    changed: () => { send.disabled = !rubricInput.files.length || !picker.valid(); },
  });
  rubricInput.addEventListener('change', () => {
    const f = rubricInput.files[0];
    const bad = f && f.size > 256 * 1024;
    if (bad) {
      fill(out, message('error', h('p', {}, t('rubric.too_big'))));
      rubricInput.value = '';
    }
    send.disabled = !rubricInput.files.length || !picker.valid();
  });
  const form = h('form', {},
    h('label', { for: rubricId }, t('rubric.file')), rubricInput,
    picker.el,
    h('div', { class: 'actions' }, send), out);
  form.addEventListener('submit', async (ev) => {
    ev.preventDefault();
    if (!rubricInput.files.length) return;
    const body = new FormData();
    body.append('rubric', rubricInput.files[0], rubricInput.files[0].name);
    for (const f of picker.files()) body.append('files', f, f.name);
    send.disabled = true;
    fill(out, h('p', { role: 'status' }, t('rubric.checking')));
    try {
      const r = await call(`/api/v1/courses/${encodeURIComponent(course)}/rubrics`, { method: 'POST', body });
      fill(out, report(ctx, course, r));
      history.replaceState(null, '', `#/i/${encodeURIComponent(course)}/drafts/${r.draft}`);
    } catch (e) {
      fill(out, errorBox(e), e.check ? checkSummary(e.check) : null);
    } finally {
      send.disabled = !rubricInput.files.length || !picker.valid();
    }
  });
  fill(ctx.main, heading(t('rubric.title'), course), h('p', {}, t('rubric.intro')), form);
}

export async function draftPage(ctx) {
  const [course, draft] = ctx.params;
  const r = await call(`/api/v1/courses/${encodeURIComponent(course)}/drafts/${draft}`, { signal: ctx.signal });
  fill(ctx.main, heading(t('rubric.title'), course), report(ctx, course, r));
}
