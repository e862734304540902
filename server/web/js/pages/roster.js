// Roster import for a course's instructors: a CSV of username,display_name[,email], pasted or
// chosen as a file; the accounts made are shown once with their passwords.
import { h, fill, uid } from '../dom.js';
import { call } from '../api.js';
import { t } from '../i18n.js';
import { heading, errorBox, message, scroller } from '../ui.js';

function rowsOf(text) {
  return text.split(/\r?\n/).filter((l) => l.trim() && !/^\uFEFF?username\s*,/i.test(l)).length;
}

export async function rosterPage(ctx) {
  const [course] = ctx.params;
  const areaId = uid('csv');
  const fileId = uid('csvfile');
  const out = h('div', { 'aria-live': 'polite' });
  const count = h('p', { class: 'hint', 'aria-live': 'polite' });
  const area = h('textarea', { id: areaId, spellcheck: 'false', 'aria-describedby': `${areaId}-hint`,
    placeholder: 'username,display_name\nana.pop,Ana Pop' });
  const send = h('button', { type: 'submit' }, t('roster.submit'));
  const update = () => { count.textContent = t('roster.rows', { n: rowsOf(area.value) }); };
  area.addEventListener('input', update);
  const fileInput = h('input', { type: 'file', id: fileId, accept: '.csv,text/csv' });
  fileInput.addEventListener('change', async () => {
    const f = fileInput.files[0];
    if (!f) return;
    if (f.size > 1 << 20) {
      fill(out, message('error', h('p', {}, t('roster.too_big'))));
      return;
    }
    area.value = await f.text();
    update();
  });
  const form = h('form', {},
    h('label', { for: fileId }, t('roster.file')), fileInput,
    h('label', { for: areaId }, t('roster.text')),
    h('p', { class: 'hint', id: `${areaId}-hint` }, t('roster.hint')),
    area, count,
    h('div', { class: 'actions' }, send), out);
  form.addEventListener('submit', async (ev) => {
    ev.preventDefault();
    if (!area.value.trim()) {
      fill(out, message('error', h('p', {}, t('roster.empty'))));
      return;
    }
    send.disabled = true;
    try {
      const r = await call(`/api/v1/courses/${encodeURIComponent(course)}/roster`, {
        method: 'POST', body: area.value, headers: { 'Content-Type': 'text/csv' } });
      fill(out, message('ok', h('p', {}, t('roster.done', { made: r.created.length, enrolled: r.enrolled.length, n: r.students }))),
        r.created.length ? [h('h2', {}, t('roster.passwords')), h('p', {}, t('roster.passwords_once')),
          scroller('table-wrap', t('roster.passwords'), {}, h('table', { class: 'passwords' },
            h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, t('login.username')), h('th', { scope: 'col' }, t('login.password')))),
            h('tbody', {}, r.created.map((c) => h('tr', {}, h('td', { class: 'mono' }, c.username), h('td', { class: 'mono' }, c.password))))))] : null);
    } catch (e) {
      fill(out, errorBox(e));
    } finally {
      send.disabled = false;
    }
  });
  fill(ctx.main, heading(t('roster.title'), course), form);
}
