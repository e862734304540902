// The pages' router: routes live after '#' (the server serves one index.html and the API; no
// page needs a server of its own), each a module of pages/ that renders into <main>.
import { h, fill } from './dom.js';
import { call, session, whenExpired } from './api.js';
import { t, getLang, setLang, onLang, setTimeZone } from './i18n.js';
import { errorBox, loading } from './ui.js';
import { loginPage } from './pages/login.js';
import { assignmentsPage } from './pages/assignments.js';
import { assignmentPage } from './pages/assignment.js';
import { submissionPage } from './pages/submission.js';
import { runPage } from './pages/run.js';
import { classPage } from './pages/class.js';
import { studentPage } from './pages/student.js';
import { rubricPage, draftPage } from './pages/rubric.js';
import { rosterPage } from './pages/roster.js';

const SEG = '([^/?#]+)';
const ROUTES = [
  [/^\/login$/, loginPage, { public: true }],
  [/^\/$/, assignmentsPage],
  [new RegExp(`^/a/${SEG}/(lab\\d{2})/${SEG}$`), assignmentPage],
  [/^\/s\/(\d+)$/, submissionPage],
  [new RegExp(`^/s/(\\d+)/runs/${SEG}$`), runPage],
  [new RegExp(`^/i/${SEG}/(lab\\d{2})/${SEG}$`), classPage],
  [new RegExp(`^/i/${SEG}/students/${SEG}$`), studentPage],
  [new RegExp(`^/i/${SEG}/rubrics$`), rubricPage],
  [new RegExp(`^/i/${SEG}/drafts/([0-9a-f]{64})$`), draftPage],
  [new RegExp(`^/i/${SEG}/roster$`), rosterPage],
];

const state = { me: null, controller: null };
const main = document.getElementById('main');
const bar = document.getElementById('bar');

export function current() {
  const raw = location.hash.replace(/^#/, '') || '/';
  const q = raw.indexOf('?');
  return { path: q < 0 ? raw : raw.slice(0, q), query: new URLSearchParams(q < 0 ? '' : raw.slice(q + 1)) };
}

export function go(route) {
  if (location.hash === `#${route}`) render();
  else location.hash = route;
}

const skip = document.getElementById('skip');
skip.addEventListener('click', (e) => {
  // A plain #main would be read as a route.
  e.preventDefault();
  main.focus();
});

function header() {
  const me = state.me;
  skip.textContent = t('nav.skip');
  const langs = h('div', { class: 'langs', role: 'group', 'aria-label': t('nav.language') },
    ['ro', 'en'].map((l) => h('button', {
      type: 'button', lang: l, 'aria-pressed': String(getLang() === l),
      onclick: () => setLang(l),
    }, l === 'ro' ? 'Română' : 'English')));
  const who = me
    ? [h('span', { class: 'who' }, me.display_name || me.username),
      h('button', { type: 'button', class: 'quiet', onclick: logout }, t('nav.logout'))]
    : [];
  fill(bar,
    h('a', { class: 'brand', href: '#/' }, 'glgrade'),
    me ? h('nav', { 'aria-label': t('nav.main') }, h('a', { href: '#/' }, t('nav.assignments'))) : null,
    h('div', { class: 'spacer' }),
    langs, ...who);
}

async function logout() {
  try {
    await call('/api/v1/logout', { method: 'POST', login: true });
  } catch {
    // already gone: logging out locally is what matters
  }
  session.clear();
  state.me = null;
  go('/login');
}

whenExpired(() => {
  const here = current();
  session.keepNext(here.path + (here.query.toString() ? `?${here.query}` : ''));
  session.clear();
  state.me = null;
  location.hash = '/login?expired=1';
});

async function render() {
  if (state.controller) state.controller.abort();
  const controller = new AbortController();
  state.controller = controller;
  const { path, query } = current();
  let page = null;
  let params = [];
  let opts = {};
  for (const [re, f, o] of ROUTES) {
    const m = path.match(re);
    if (m) {
      page = f;
      params = m.slice(1).map(decodeURIComponent);
      opts = o || {};
      break;
    }
  }
  document.documentElement.lang = getLang();
  if (!opts.public && !session.token) {
    session.keepNext(path + (query.toString() ? `?${query}` : ''));
    location.hash = '/login';
    return;
  }
  try {
    if (!opts.public && !state.me) {
      header();
      fill(main, loading());
      state.me = await call('/api/v1/me', { signal: controller.signal });
      setTimeZone(state.me.tz);
    }
    header();
    if (!page) {
      fill(main, h('h1', { tabindex: '-1' }, t('common.no_page')),
        h('p', {}, h('a', { href: '#/' }, t('nav.assignments'))));
      return;
    }
    fill(main, loading());
    const ctx = { main, params, query, me: state.me, signal: controller.signal, go, rerender: render,
      setMe: (me) => { state.me = me; setTimeZone(me.tz); } };
    await page(ctx);
    if (controller.signal.aborted) return;
    const title = document.getElementById('page-title');
    if (title && !main.contains(document.activeElement)) title.focus({ preventScroll: true });
  } catch (e) {
    if (e.name === 'AbortError' || controller.signal.aborted) return;
    if (e.status === 401) return; // on its way to the log-in page
    fill(main, h('h1', { tabindex: '-1', id: 'page-title' }, t('common.error_title')), errorBox(e));
  }
}

onLang(async () => {
  await render();
  // Whoever changed the language keeps their place on its button.
  const pressed = bar.querySelector('.langs button[aria-pressed="true"]');
  if (pressed) pressed.focus();
});
window.addEventListener('hashchange', render);
render();
