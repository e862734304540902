// Log in. A session that lapsed comes back here with the page it was on kept (api.js), and
// goes back to it after.
import { h, fill, uid } from '../dom.js';
import { call, session } from '../api.js';
import { t } from '../i18n.js';
import { heading, errorBox, message } from '../ui.js';

export async function loginPage(ctx) {
  const user = uid('user');
  const pass = uid('pass');
  const out = h('div', { 'aria-live': 'polite' });
  const button = h('button', { type: 'submit' }, t('login.submit'));
  const form = h('form', { class: 'narrow', novalidate: true },
    h('label', { for: user }, t('login.username')),
    h('input', { type: 'text', id: user, name: 'username', autocomplete: 'username', required: true,
      autocapitalize: 'none', spellcheck: 'false' }),
    h('label', { for: pass }, t('login.password')),
    h('input', { type: 'password', id: pass, name: 'password', autocomplete: 'current-password', required: true }),
    h('div', { class: 'actions' }, button),
    out);
  form.addEventListener('submit', async (ev) => {
    ev.preventDefault();
    const username = form.elements.username.value.trim();
    const password = form.elements.password.value;
    if (!username || !password) {
      fill(out, message('error', h('p', {}, t('login.both'))));
      return;
    }
    button.disabled = true;
    try {
      const r = await call('/api/v1/login', { method: 'POST', json: { username, password }, login: true });
      session.set(r.token);
      ctx.setMe(await call('/api/v1/me'));
      ctx.go(session.takeNext());
    } catch (e) {
      fill(out, e.status === 401 ? message('error', h('p', {}, t('login.wrong'))) : errorBox(e));
      button.disabled = false;
      form.elements.password.select();
    }
  });
  fill(ctx.main,
    heading(t('login.title'), t('login.sub')),
    ctx.query.get('expired') ? message('info', h('p', {}, t('login.expired'))) : null,
    form);
  if (session.token && ctx.me) ctx.go('/');
  form.elements.username.focus();
}
