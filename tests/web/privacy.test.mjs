// What one student may see of another: nothing. A result's address typed by another student
// shows the same "does not exist" as a made-up one, and the pages never ask for what is not
// the caller's. A student's own text (file names, output, compiler messages) is shown as text
// and never runs, with the pages' Content-Security-Policy and without it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import * as server from './lib/server.mjs';
import { Api } from './lib/api.mjs';
import { launch, person, login, shot } from './lib/browser.mjs';

const reference = fs.readFileSync(path.join(server.repo, 'reference_labs/lab02/app1_patrat.c'), 'utf8');
let srv;
let chromium;
let ana;
let ion;
let anaApi;
let anaSubmission;

before(async () => {
  srv = await server.start({ slot: 640 });
  const admin = await Api.admin(srv.url);
  ana = await admin.user('ana.pop', 'Ana Pop');
  ion = await admin.user('ion.ionescu', 'Ion Ionescu');
  anaApi = await new Api(srv.url).login(ana.username, ana.password);
  anaSubmission = await anaApi.submit('lab02/app1', [{ name: 'patrat.c', content: reference }]);
  await anaApi.waitGraded(anaSubmission);
  chromium = await launch();
});
after(async () => {
  await chromium?.close();
  await srv?.stop();
});

test("a student cannot open another student's result by its address", async () => {
  const { page } = await person(chromium.browser, srv.url);
  const asked = [];
  page.on('request', (r) => { if (r.url().includes('/api/')) asked.push(new URL(r.url()).pathname); });
  await login(page, ion.username, ion.password);
  await page.goto(`/#/s/${anaSubmission}`);
  await page.getByText('Nu există sau nu aveți acces').waitFor();
  const text = await page.locator('main').textContent();
  assert.ok(!text.includes('Ana Pop') && !text.includes('ana.pop'), 'nothing of Ana is shown');
  assert.ok(!text.includes('10 / 10'));
  await shot(page, 'privacy-other-students-result');
  // Its frames and run record are refused the same way, and the made-up address looks alike.
  const ionApi = await new Api(srv.url).login(ion.username, ion.password);
  for (const p of [`/api/v1/submissions/${anaSubmission}/grade`, `/api/v1/submissions/${anaSubmission}/runs/keys`,
    `/api/v1/submissions/${anaSubmission}/files/runs/keys/initial.png`, '/api/v1/submissions/999999']) {
    const r = await ionApi.get(p, { ok: false });
    assert.equal(r.status, 404, p);
  }
  // The pages asked only for the caller's own things (and the one address typed).
  const allowed = [/^\/api\/v1\/(login|me|assignments)$/, new RegExp(`^/api/v1/submissions/${anaSubmission}(/grade)?$`)];
  for (const p of asked) assert.ok(allowed.some((re) => re.test(p)), `the page asked for ${p}`);
  // An instructor's page of the course is refused to a student too.
  await page.goto('/#/i/sgc/lab02/app1');
  await page.locator('.msg-error').waitFor();
  assert.match(await page.locator('main').textContent(), /Nu aveți voie|Nu există/);
});

const HOSTILE = '<script>window.__pwned = 1</script><img src=x onerror="window.__pwned = 2">';

async function hostilePage(options) {
  const { page, errors } = await person(chromium.browser, srv.url, undefined, options);
  await login(page, ana.username, ana.password);
  return { page, errors };
}

async function notRun(page) {
  assert.equal(await page.evaluate(() => window.__pwned), undefined, 'a student\'s text ran as a script');
  assert.equal(await page.locator('main script, main img[src="x"], main iframe').count(), 0, 'markup of a student became elements');
}

for (const csp of [true, false]) {
  test(`HTML in file names, the program's output and compiler messages is shown as text (${csp ? 'with' : 'without'} the CSP)`, async () => {
    const { page } = await hostilePage(csp ? {} : { bypassCSP: true });
    const printing = reference.replace('#include "glos.h"', '#include "glos.h"\n#include <stdio.h>')
      .replace('void myinit(void)\n{', `void myinit(void)\n{\n    printf("%s\\n", ${JSON.stringify(HOSTILE)});\n    fflush(stdout);`);
    // Names of markup are shown as text: one with '/' in it is refused before sending (it
    // would be a folder), one without is the student's own name, taken and shown back as text.
    const header = '<img src=x onerror=window.__pwned=3>.h';
    const scripted = '<script>window.__pwned=4</script>.h';
    await page.goto('/#/a/sgc/lab02/app1');
    const pick = page.getByLabel('Alegeți fișierele');
    await pick.setInputFiles([{ name: scripted, mimeType: 'text/plain', buffer: Buffer.from('/* a header */\n') }]);
    assert.equal(await page.locator('.files li .name').textContent(), scripted);
    await page.locator('.files li', { hasText: 'redenumiți fișierul fără „/”' }).waitFor();
    await notRun(page);
    await page.locator('.files li').getByRole('button').click();
    await pick.setInputFiles([{ name: 'patrat.c', mimeType: 'text/plain', buffer: Buffer.from(printing) },
      { name: header, mimeType: 'text/plain', buffer: Buffer.from('/* a header */\n') }]);
    assert.deepEqual(await page.locator('.files li .name').allTextContents(), ['patrat.c', header]);
    await page.getByRole('button', { name: 'Trimite' }).click();
    await page.locator('.score').waitFor({ timeout: 180000 });
    assert.equal((await page.getByRole('button', { name: `Descarcă ${header}` }).textContent()).trim(), header, 'the file name is shown as text');
    const out = page.locator('pre.out-stdout');
    await out.waitFor({ state: 'attached' });
    assert.ok((await out.textContent()).includes(HOSTILE), 'the output is shown as it was printed');
    await page.getByText('Ce a afișat programul (stdout)').first().click();
    await notRun(page);
    if (csp) await shot(page, 'hostile-output');

    // A program that does not compile, its message carrying markup.
    const broken = reference.replace('void myinit(void)', `#error ${HOSTILE}\nvoid myinit(void)`);
    await page.goto('/#/a/sgc/lab02/app1');
    await page.getByLabel('Alegeți fișierele').setInputFiles([{ name: 'patrat.c', mimeType: 'text/plain', buffer: Buffer.from(broken) }]);
    await page.getByRole('button', { name: 'Trimite' }).click();
    await page.locator('.score').waitFor({ timeout: 180000 });
    const diag = page.locator('.diag li').first();
    await diag.waitFor();
    assert.match(await diag.locator('.where').textContent(), /^patrat\.c:\d+/, 'the message is at the student\'s file:line');
    assert.ok((await page.locator('.diag').textContent()).includes('<script>window.__pwned = 1</script>'));
    await diag.getByText('Arată linia').click();
    await diag.locator('mark').waitFor();
    assert.ok((await diag.locator('mark').textContent()).includes('#error <script>'), 'the line itself, as text');
    await notRun(page);
    if (csp) await shot(page, 'hostile-compile-error');
  });
}
