// One assignment: its statement (Romanian unless English was chosen), the upload form, and the
// caller's own submissions to it.
import { h, fill } from '../dom.js';
import { call, paths } from '../api.js';
import { t, pick, when, getLang, setLang } from '../i18n.js';
import { heading, errorBox, link, score, message, scroller } from '../ui.js';
import { filePicker, limitsText } from '../files.js';
import { teaches } from '../roles.js';

export function historyTable(subs, { withUser = false, caption } = {}) {
  if (!subs.length) return h('p', {}, t('hist.empty'));
  return scroller('table-wrap', caption || t('hist.title'), {}, h('table', {},
    h('caption', { class: 'visually-hidden' }, caption || t('hist.title')),
    h('thead', {}, h('tr', {},
      h('th', { scope: 'col' }, t('hist.number')),
      withUser ? h('th', { scope: 'col' }, t('class.student')) : null,
      h('th', { scope: 'col' }, t('hist.when')),
      h('th', { scope: 'col' }, t('hist.status')),
      h('th', { scope: 'col', class: 'num' }, t('hist.score')),
      h('th', { scope: 'col' }, t('hist.files')))),
    h('tbody', {}, subs.map((s) => h('tr', {},
      h('td', {}, link(`/s/${s.id}`, `#${s.id}`)),
      withUser ? h('td', {}, s.display_name || s.user) : null,
      h('td', {}, when(s.created_ms), s.late ? [' ', h('span', { class: 'badge st-late' }, t('common.late'))] : null),
      h('td', {}, t(`status.${s.status}`), s.verdict && s.verdict !== 'ok' ? ` (${t(`verdict.${s.verdict}`)})` : ''),
      h('td', { class: 'num' }, score(s.score, s.max_score)),
      h('td', { class: 'mono' }, (s.files || []).map((f) => f.name).join(', ')))))));
}

export async function assignmentPage(ctx) {
  const [course, lab, app] = ctx.params;
  const id = `${lab}/${app}`;
  const [a, subs] = await Promise.all([
    call(paths.assignment(course, id), { signal: ctx.signal }),
    call(`/api/v1/submissions?course=${encodeURIComponent(course)}&assignment=${encodeURIComponent(id)}`, { signal: ctx.signal }),
  ]);
  const limits = { ...ctx.me.limits, max_files: Math.min(ctx.me.limits.max_files, a.max_files || Infinity) };
  const out = h('div', { 'aria-live': 'polite' });
  const send = h('button', { type: 'submit', disabled: true }, t('up.submit'));
  const picker = filePicker({
    limits,
    label: t('up.choose'),
    hint: limitsText(limits, a.max_files),
    changed: () => { send.disabled = !picker.ok(); },
  });
  const form = h('form', { 'aria-labelledby': 'upload-title' },
    h('h2', { id: 'upload-title' }, t('up.title')),
    a.files && a.files.length ? h('p', {}, t('up.expected'), ' ', a.files.map((f) => h('code', {}, f)).flatMap((c, i) => (i ? [', ', c] : [c]))) : null,
    a.deadline_ms && Date.now() > a.deadline_ms ? message('info', h('p', {}, t('up.after_deadline'))) : null,
    picker.el,
    h('div', { class: 'actions' }, send),
    out);
  form.addEventListener('submit', async (ev) => {
    ev.preventDefault();
    if (!picker.ok()) return;
    const body = new FormData();
    body.append('assignment', id);
    body.append('course', course);
    for (const f of picker.files()) body.append('files', f, f.name);
    send.disabled = true;
    fill(out, h('p', { role: 'status' }, t('up.sending')));
    try {
      const r = await call('/api/v1/submissions', { method: 'POST', body });
      ctx.go(`/s/${r.id}`);
    } catch (e) {
      fill(out, errorBox(e));
      send.disabled = !picker.ok();
    }
  });
  const other = getLang() === 'ro' ? 'en' : 'ro';
  fill(ctx.main,
    heading(pick(a.title), `${a.course} · ${a.id}`),
    h('dl', { class: 'kv' },
      h('dt', {}, t('asg.deadline')), h('dd', {}, a.deadline_ms ? when(a.deadline_ms) : t('asg.no_deadline')),
      h('dt', {}, t('asg.points_label')), h('dd', {}, String(a.points)),
      h('dt', {}, t('asg.policy')), h('dd', {}, t(`policy.${a.policy}`)),
      h('dt', {}, t('asg.best')), h('dd', {}, a.mine && a.mine.best ? link(`/s/${a.mine.best.id}`, score(a.mine.best.score, a.points)) : t('asg.none'))),
    teaches(ctx.me, course) ? h('p', {}, link(`/i/${encodeURIComponent(course)}/${id}`, t('asg.class_table'))) : null,
    h('section', { 'aria-labelledby': 'statement-title' },
      h('div', { class: 'actions' },
        h('h2', { id: 'statement-title', style: null }, t('asg.statement')),
        h('button', { type: 'button', class: 'secondary quiet', lang: other, onclick: () => setLang(other) },
          other === 'en' ? 'Read it in English' : 'Citește în română')),
      h('div', { class: 'statement', lang: getLang() }, pick(a.statement)),
      a.criteria && a.criteria.length ? [
        h('h3', {}, t('asg.criteria')),
        h('ul', {}, a.criteria.map((c) => h('li', {}, pick(c.title), ' — ', t('asg.points', { n: c.points }))))] : null),
    form,
    h('section', { 'aria-labelledby': 'hist-title' },
      h('h2', { id: 'hist-title' }, t('hist.title')),
      historyTable(subs)));
}
