// One student's submissions in a course, for its instructors.
import { h, fill } from '../dom.js';
import { call } from '../api.js';
import { t } from '../i18n.js';
import { heading } from '../ui.js';
import { historyTable } from './assignment.js';

export async function studentPage(ctx) {
  const [course, user] = ctx.params;
  const subs = await call(`/api/v1/courses/${encodeURIComponent(course)}/students/${encodeURIComponent(user)}/submissions`,
    { signal: ctx.signal });
  const name = subs.length ? `${subs[0].display_name} (${user})` : user;
  const byAssignment = new Map();
  for (const s of subs) {
    if (!byAssignment.has(s.assignment)) byAssignment.set(s.assignment, []);
    byAssignment.get(s.assignment).push(s);
  }
  fill(ctx.main,
    heading(t('student.title', { name }), course),
    byAssignment.size
      ? [...byAssignment].map(([a, list]) => h('section', {}, h('h2', {}, a), historyTable(list)))
      : h('p', {}, t('hist.empty')));
}
