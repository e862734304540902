// A student whose submission waits in a queue (no worker grades: the queue only grows) sees how
// many wait before it, in their language, and the page asks again no sooner than the server says.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import * as server from './lib/server.mjs';
import { Api } from './lib/api.mjs';
import { launch, person, login, shot, noViolations } from './lib/browser.mjs';

const reference = fs.readFileSync(path.join(server.repo, 'reference_labs/lab02/app1_patrat.c'), 'utf8');
let srv;
let chromium;
let bea;
let beaSubmission;

before(async () => {
  srv = await server.start({ slot: 700, workers: 0 });
  const admin = await Api.admin(srv.url);
  const ana = await admin.user('ana.pop', 'Ana Pop');
  bea = await admin.user('bea.pop', 'Bea Pop');
  const anaApi = await new Api(srv.url).login(ana.username, ana.password);
  for (const n of [1, 2]) await anaApi.submit('lab02/app1', [{ name: 'patrat.c', content: `${reference}// ${n}\n` }]);
  const beaApi = await new Api(srv.url).login(bea.username, bea.password);
  beaSubmission = await beaApi.submit('lab02/app1', [{ name: 'patrat.c', content: reference }]);
  chromium = await launch();
});
after(async () => {
  await chromium?.close();
  await srv?.stop();
});

test('a waiting submission shows how many wait before it and is asked about at the pace the server sets', async () => {
  const { page } = await person(chromium.browser, srv.url);
  const polls = [];
  page.on('request', (r) => {
    if (new URL(r.url()).pathname === `/api/v1/submissions/${beaSubmission}`) polls.push(Date.now());
  });
  await login(page, bea.username, bea.password);
  await page.goto(`/#/s/${beaSubmission}`);
  await page.locator('.queue-place', { hasText: 'Trimiteri care așteaptă înaintea acesteia: 2.' }).waitFor();
  assert.equal(await page.locator('.steps li.now').getAttribute('data-stage'), 'queued');
  await noViolations(page, 'queued');
  await shot(page, 'student-queued');
  // Nothing has been graded yet, so no pace: the server says 2 s; the page keeps to it.
  await page.waitForTimeout(4500);
  assert.ok(polls.length >= 2 && polls.length <= 4, `asked ${polls.length} times in ~4.5 s`);
  for (let i = 1; i < polls.length; ++i)
    assert.ok(polls[i] - polls[i - 1] >= 1900, `asked again after ${polls[i] - polls[i - 1]} ms`);
  await page.locator('.bar button[lang=en]').click();
  await page.locator('.queue-place', { hasText: 'Submissions waiting before this one: 2.' }).waitFor();
});
