// Speed of the pages in Debian's Chromium on loopback (issue 9's targets, reported, never
// asserted): the first meaningful paint of a result page with 20 criteria and 10 frames
// (<= 300 ms), and the class table of 300 students (<= 500 ms). Medians over N loads each,
// with a baseline measured in the same run: the log-in page's first paint (the pages' own
// start-up, no data) and the table of a 3-student course.
//   node bench/web/pages_bench.mjs [N=9]      (after ninja -C build and npm ci in tests/web)
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import * as server from '../../tests/web/lib/server.mjs';
import { Api } from '../../tests/web/lib/api.mjs';
import { launch, person, login } from '../../tests/web/lib/browser.mjs';

const N = Number(process.argv[2] || 9);
const lab = (f) => path.join(server.repo, 'reference_labs/lab02', f);
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };

// 10 captures, 20 criteria: runs, an image criterion per capture, a move between each two.
function bigRubric() {
  const keys = ['UP', 'UP', 'DOWN', 'DOWN', 'LEFT', 'LEFT', 'RIGHT', 'RIGHT', 'UP'];
  const steps = [{ capture: 'c0' }];
  keys.forEach((k, i) => steps.push({ key: k }, { capture: `c${i + 1}` }));
  steps.push({ key: 'ESCAPE' });
  const criteria = [{ id: 'runs', kind: 'runs', points: 1, title: { ro: 'Rulează', en: 'Runs' } }];
  for (let i = 0; i < 10; i++)
    criteria.push({ id: `frame_${i}`, kind: 'image', capture: `c${i}`, points: 1,
      title: { ro: `Cadrul ${i}`, en: `Frame ${i}` }, feedback: { ro: `Cadrul ${i} ca referința.`, en: `Frame ${i} as the reference.` } });
  keys.forEach((k, i) => criteria.push({ id: `move_${i}`, kind: 'behaviour', check: 'moved', from: `c${i}`, to: `c${i + 1}`,
    direction: k.toLowerCase(), min_px: 5, points: 1, title: { ro: `Mutarea ${i}`, en: `Move ${i}` } }));
  return { id: 'lab02/bench20', lab: 2, title: { ro: 'Banc de probă', en: 'Bench' },
    statement: { ro: 'Banc de probă.', en: 'Bench.' }, kind: 'glaux', submission: { files: ['patrat.c'] },
    reference: 'app1_patrat.c', points: 20, criteria,
    scenarios: [{ id: 'keys', script: { window: { width: 300, height: 200 }, steps } }] };
}

async function uploadRubric(api, rubric) {
  const form = new FormData();
  form.append('rubric', new Blob([JSON.stringify(rubric)]), 'bench20.json');
  form.append('files', new Blob([fs.readFileSync(lab('app1_patrat.c'))]), 'app1_patrat.c');
  const draft = await api.post('/api/v1/courses/sgc/rubrics', { body: form });
  await api.post(draft.publish);
}

// ms from the navigation's start to the page's mark (and the browser's first contentful paint).
async function load(page, url, mark) {
  await page.goto('about:blank');
  await page.goto(url);
  await page.waitForFunction((m) => performance.getEntriesByName(m).length > 0, mark, { timeout: 60000 });
  return page.evaluate((m) => ({
    mark: performance.getEntriesByName(m)[0].startTime,
    fcp: (performance.getEntriesByName('first-contentful-paint')[0] || {}).startTime ?? NaN,
    build: (performance.getEntriesByName('glgrade:table-build')[0] || performance.getEntriesByName('glgrade:result-build')[0] || {}).duration ?? NaN,
  }), mark);
}

const srv = await server.start({ slot: 800 });
const chromium = await launch();
try {
  const admin = await Api.admin(srv.url);
  const prof = await admin.user('prof', 'Prof', 'instructor');
  const profApi = await new Api(srv.url).login(prof.username, prof.password);
  await uploadRubric(profApi, bigRubric());
  // Every image criterion lost: the most pictures a result page has.
  const id = await profApi.submit('lab02/bench20', [lab('variants/app1/bug_moved_at_start.c')]);
  const sub = await profApi.waitGraded(id, 600);
  const grade = await profApi.get(`/api/v1/submissions/${id}/grade`);
  const pictures = grade.criteria.reduce((n, c) => n + Object.keys(c.evidence_urls).length, 0);

  const roster = ['username,display_name', ...Array.from({ length: 300 }, (_, i) => `s${String(i).padStart(3, '0')},Student ${i}`)];
  const made = await profApi.post('/api/v1/courses/sgc/roster', { body: roster.join('\n'), headers: { 'Content-Type': 'text/csv' } });
  await admin.post('/api/v1/courses', { json: { id: 'small', title: 'Small' } });
  await admin.post('/api/v1/courses/small/members', { json: { username: 'prof', role: 'instructor' } });
  for (const u of ['s000', 's001', 's002']) await admin.post('/api/v1/courses/small/members', { json: { username: u, role: 'student' } });
  // Some rows with scores (graded by the built-in rubric), the rest without submissions.
  for (const c of made.created.slice(0, 6)) {
    const st = await new Api(srv.url).login(c.username, c.password);
    await st.waitGraded(await st.submit('lab02/app1', [lab('app1_patrat.c')]));
  }

  const { page } = await person(chromium.browser, srv.url);
  await login(page, prof.username, prof.password);
  const anon = await person(chromium.browser, srv.url);

  const result = [];
  const baseline = [];
  const big = [];
  const small = [];
  for (let i = 0; i < N; i++) {
    // Interleaved, so that a busy moment of the machine touches every series alike.
    result.push(await load(page, `${srv.url}/#/s/${id}`, 'glgrade:result-painted'));
    await anon.page.goto('about:blank');
    await anon.page.goto(`${srv.url}/#/login`);
    await anon.page.locator('#page-title').waitFor();
    baseline.push(await anon.page.evaluate(() => performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? NaN));
    big.push(await load(page, `${srv.url}/#/i/sgc/lab02/app1`, 'glgrade:table-rendered'));
    small.push(await load(page, `${srv.url}/#/i/small/lab02/app1`, 'glgrade:table-rendered'));
  }
  const rows = await page.locator('table.class-table tbody tr').count();
  const out = {
    runs: N,
    result_page: { criteria: grade.criteria.length, frames: grade.frames.length, pictures, score: sub.score,
      first_meaningful_paint_ms: median(result.map((r) => r.mark)), first_contentful_paint_ms: median(result.map((r) => r.fcp)),
      render_after_data_ms: median(result.map((r) => r.build)) },
    load_average: os.loadavg()[0],
    baseline_login_fcp_ms: median(baseline),
    class_table_300: { navigation_to_rendered_ms: median(big.map((r) => r.mark)), render_after_data_ms: median(big.map((r) => r.build)) },
    class_table_3: { navigation_to_rendered_ms: median(small.map((r) => r.mark)), render_after_data_ms: median(small.map((r) => r.build)), rows },
  };
  out.result_page.ratio_to_login = +(out.result_page.first_meaningful_paint_ms / out.baseline_login_fcp_ms).toFixed(2);
  out.class_table_300.ratio_to_3 = +(out.class_table_300.navigation_to_rendered_ms / out.class_table_3.navigation_to_rendered_ms).toFixed(2);
  console.log(JSON.stringify(out, null, 2));
} finally {
  await chromium.close();
  await srv.stop();
}
