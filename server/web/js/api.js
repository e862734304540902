// The pages' one way to the API (docs/api.md): the token of this tab, errors as ApiError with
// a message in words, pictures fetched with the token (an <img> cannot send it) and shown
// from blob: addresses, and a lapsed session sent back to the log-in page with the page the
// person was on kept for afterwards.
import { t } from './i18n.js';

const TOKEN = 'glgrade.token';
const NEXT = 'glgrade.next';
const ME = 'glgrade.me';

export class ApiError extends Error {
  constructor(status, code, message, extra = {}) {
    super(message);
    this.status = status;
    this.code = code;
    this.problems = extra.problems || [];
    this.retryAfter = extra.retryAfter || 0;
    this.check = extra.check || null;
  }
  // What to tell the person: our words for the kind of refusal, then the server's own.
  words() {
    const lead = t(`err.${this.code}`);
    if (!this.message || lead === this.message) return lead;
    return lead.startsWith('err.') ? this.message : `${lead} (${this.message})`;
  }
}

// The session of this tab. A tab's storage, not the browser's: a lab machine is shared, and
// closing the browser logs out.
export const session = {
  get token() {
    return sessionStorage.getItem(TOKEN);
  },
  set(token) {
    sessionStorage.setItem(TOKEN, token);
  },
  // The caller's own /api/v1/me, kept beside the token so that a reload shows the page at
  // once (and checked again in the background).
  get me() {
    try {
      return this.token ? JSON.parse(sessionStorage.getItem(ME)) : null;
    } catch {
      return null;
    }
  },
  keepMe(me) {
    sessionStorage.setItem(ME, JSON.stringify(me));
  },
  clear() {
    sessionStorage.removeItem(TOKEN);
    sessionStorage.removeItem(ME);
    for (const u of images.values()) u.then((x) => URL.revokeObjectURL(x)).catch(() => {});
    images.clear();
  },
  // Where to go after logging in again (a route like /a/sgc/lab02/app1).
  keepNext(route) {
    if (route && !route.startsWith('/login')) sessionStorage.setItem(NEXT, route);
  },
  takeNext() {
    const r = sessionStorage.getItem(NEXT);
    sessionStorage.removeItem(NEXT);
    return r && r.startsWith('/') && !r.startsWith('//') ? r : '/';
  },
};

let onExpired = () => {};
export function whenExpired(f) {
  onExpired = f;
}

const CODES = {
  400: 'bad_request', 401: 'unauthenticated', 403: 'forbidden', 404: 'not_found',
  405: 'method_not_allowed', 409: 'conflict', 413: 'too_large', 415: 'unsupported_media_type',
  422: 'invalid', 429: 'rate_limited', 500: 'internal', 503: 'unavailable',
};

// call('/api/v1/me') -> parsed JSON; {as: 'text'|'blob'|'response'} for other answers.
export async function call(path, opts = {}) {
  const headers = new Headers(opts.headers || {});
  if (session.token) headers.set('Authorization', `Bearer ${session.token}`);
  let body = opts.body;
  if (opts.json !== undefined) {
    headers.set('Content-Type', 'application/json');
    body = JSON.stringify(opts.json);
  }
  let res;
  try {
    res = await fetch(path, { method: opts.method || 'GET', headers, body, signal: opts.signal });
  } catch (e) {
    if (e.name === 'AbortError') throw e;
    throw new ApiError(0, 'network', t('err.network'));
  }
  if (!res.ok) {
    let err = { status: res.status, code: CODES[res.status] || 'error', message: '' };
    try {
      const j = await res.json();
      if (j && j.error) err = { ...err, ...j.error };
    } catch {
      // not JSON (a proxy's page): our words alone
    }
    const e = new ApiError(res.status, err.code, err.message, {
      problems: err.problems,
      check: err.check,
      retryAfter: Number(res.headers.get('Retry-After')) || 0,
    });
    if (res.status === 401 && !opts.login) onExpired(e);
    throw e;
  }
  if (opts.as === 'response') return res;
  if (opts.as === 'text') return res.text();
  if (opts.as === 'blob') return res.blob();
  if (res.status === 204) return null;
  return res.json();
}

// A picture of the API as a blob: address, fetched once per session (frames do not change
// for a submission; a re-grade makes new names only for new evidence, and 5 minutes of
// caching is what the server allows anyway).
const images = new Map();
export function image(path) {
  if (!images.has(path)) {
    const p = (async () => {
      for (let attempt = 0; ; attempt++) {
        try {
          return URL.createObjectURL(await call(path, { as: 'blob' }));
        } catch (e) {
          if (e.status !== 429 || attempt >= 3) throw e;
          await new Promise((r) => setTimeout(r, 1000 * Math.max(1, e.retryAfter)));
        }
      }
    })();
    p.catch(() => images.delete(path));
    images.set(path, p);
  }
  return images.get(path);
}

// Saves an answer of the API as a file of the person's (CSV, JSON exports).
export async function download(path, filename) {
  const blob = await call(path, { as: 'blob' });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

// Path pieces of the API, each escaped once here.
export const paths = {
  assignment: (course, id) => `/api/v1/courses/${enc(course)}/assignments/${id.split('/').map(enc).join('/')}`,
  submission: (id) => `/api/v1/submissions/${enc(id)}`,
};
function enc(s) {
  return encodeURIComponent(String(s));
}
