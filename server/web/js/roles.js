// What the caller's role allows the pages to offer. The API decides; this only hides links a
// person could not use.

// Whether the caller teaches `course` (admins teach every course).
export function teaches(me, course) {
  return !!me && (me.role === 'admin'
    || (me.courses || []).some((c) => c.id === course && c.role === 'instructor'));
}
