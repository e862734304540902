// The pages' router: routes live after '#' (the server serves one index.html and the API; no
// page needs a server of its own), each a module of pages/ that renders into <main>.
import { h, fill } from './dom.js';
import { call, session, whenExpired } from './api.js';
import { t, getLang, setLang, onLang, setTimeZone } from './i18n.js';
import { errorBox, loading } from './ui.js';

// Each page's module is loaded when it is first shown: a result page does not wait for the
// instructor's pages (index.html preloads what every page shares).
const lazy = (file, name) => () => import(`./pages/${file}.js`).then((m) => m[name]);
const SEG = '([^/?#]+)';
const ROUTES = [
  [/^\/login$/, lazy('login', 'loginPage'), { public: true }],
  [/^\/$/, lazy('assignments', 'assignmentsPage')],
  [new RegExp(`^/a/${SEG}/(lab\\d{2})/${SEG}$`), lazy('assignment', 'assignmentPage')],
  [/^\/s\/(\d+)$/, lazy('submission', 'submissionPage')],
  [new RegExp(`^/s/(\\d+)/runs/${SEG}$`), lazy('run', 'runPage')],
  [new RegExp(`^/i/${SEG}/(lab\\d{2})/${SEG}$`), lazy('class', 'classPage')],
  [new RegExp(`^/i/${SEG}/students/${SEG}$`), lazy('student', 'studentPage')],
  [new RegExp(`^/i/${SEG}/rubrics$`), lazy('rubric', 'rubricPage')],
  [new RegExp(`^/i/${SEG}/drafts/([0-9a-f]{64})$`), lazy('rubric', 'draftPage')],
  [new RegExp(`^/i/${SEG}/roster$`), lazy('roster', 'rosterPage')],
];

const state = { me: session.me, controller: null, checked: false };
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

function setMe(me) {
  state.me = me;
  state.checked = true;
  session.keepMe(me);
  setTimeZone(me.tz);
}
if (state.me) setTimeZone(state.me.tz);

async function logout() {
  try {
    await call('/api/v1/logout', { method: 'POST', login: true });
  } catch {
    // already gone: logging out locally is what matters
  }
  session.clear();
  state.me = null;
  state.checked = false;
  go('/login');
}

whenExpired(() => {
  const here = current();
  session.keepNext(here.path + (here.query.toString() ? `?${here.query}` : ''));
  session.clear();
  state.me = null;
  state.checked = false;
  location.hash = '/login?expired=1';
});

async function render() {
  if (state.controller) state.controller.abort();
  const controller = new AbortController();
  state.controller = controller;
  const { path, query } = current();
  let load = null;
  let params = [];
  let opts = {};
  for (const [re, f, o] of ROUTES) {
    const m = path.match(re);
    if (m) {
      load = f;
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
    const pageModule = load ? load() : null;
    // The page that was is gone at once: nothing of it can be used while the next one loads.
    fill(main, loading());
    if (!opts.public && !state.me) {
      header();
      setMe(await call('/api/v1/me', { signal: controller.signal }));
    } else if (!opts.public && !state.checked) {
      // Who the caller is was kept from before a reload: the page goes on with it while the
      // server is asked again (a lapsed token sends the person to the log-in page from here).
      state.checked = true;
      call('/api/v1/me').then((me) => {
        const changed = JSON.stringify(me) !== JSON.stringify(state.me);
        setMe(me);
        if (changed) render();
      }).catch(() => {});
    }
    header();
    const page = pageModule ? await pageModule : null;
    if (!page) {
      fill(main, h('h1', { tabindex: '-1' }, t('common.no_page')),
        h('p', {}, h('a', { href: '#/' }, t('nav.assignments'))));
      return;
    }
    const ctx = { main, params, query, me: state.me, signal: controller.signal, go, rerender: render, setMe };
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
