// The API from the test's side (setting things up, checking what a page showed against it).
import fs from 'node:fs';
import path from 'node:path';
import { ADMIN_PASSWORD } from './server.mjs';

export class Api {
  constructor(base, token = null) {
    this.base = base;
    this.token = token;
  }

  async req(method, p, { json, body, headers = {}, ok = true } = {}) {
    const h = { ...headers };
    if (this.token) h.Authorization = `Bearer ${this.token}`;
    if (json !== undefined) {
      h['Content-Type'] = 'application/json';
      body = JSON.stringify(json);
    }
    const res = await fetch(this.base + p, { method, headers: h, body });
    const type = res.headers.get('content-type') || '';
    const out = type.includes('json') ? await res.json() : await res.text();
    if (ok && !res.ok) throw new Error(`${method} ${p}: ${res.status} ${JSON.stringify(out)}`);
    return ok ? out : { status: res.status, body: out };
  }

  get(p, o) { return this.req('GET', p, o); }
  post(p, o) { return this.req('POST', p, o); }

  async login(username, password) {
    const r = await new Api(this.base).post('/api/v1/login', { json: { username, password } });
    return new Api(this.base, r.token);
  }

  static async admin(base) {
    return new Api(base).login('admin', ADMIN_PASSWORD);
  }

  // A student (or instructor) account in the course, with a known password.
  async user(username, display, role = 'student', course = 'sgc') {
    const password = `pw-${username}-1234`;
    await this.post('/api/v1/users', { json: { username, display_name: display, role: role === 'instructor' ? 'instructor' : 'student', password } });
    await this.post(`/api/v1/courses/${course}/members`, { json: { username, role } });
    return { username, password, display };
  }

  // Submits files (paths, or {name, content}) and returns the submission's id.
  async submit(assignment, files, course = 'sgc') {
    const form = new FormData();
    form.append('assignment', assignment);
    form.append('course', course);
    for (const f of files) {
      if (typeof f === 'string') form.append('files', new Blob([fs.readFileSync(f)]), path.basename(f));
      else form.append('files', new Blob([f.content]), f.name);
    }
    const r = await this.post('/api/v1/submissions', { body: form });
    return r.id;
  }

  async waitGraded(id, seconds = 180) {
    const until = Date.now() + seconds * 1000;
    for (;;) {
      const s = await this.get(`/api/v1/submissions/${id}`);
      if (s.status === 'graded' || s.status === 'failed') return s;
      if (Date.now() > until) throw new Error(`submission ${id} still ${s.status} after ${seconds} s`);
      await new Promise((r) => setTimeout(r, 300));
    }
  }
}
