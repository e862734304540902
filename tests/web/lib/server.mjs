// A real `glgrade serve` for one test file: its own data folder, a free port on loopback, its
// own sandbox slots (several test files run at once), stopped and removed at the end.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

export const ADMIN_PASSWORD = 'admin-pass-for-tests';

export const repo = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../../..');

function serverBinary() {
  const b = process.env.GLGRADE_SERVER || path.join(repo, 'build/server/glgrade-server');
  if (!fs.existsSync(b)) throw new Error(`no glgrade-server at ${b}: build first (ninja -C build), or set GLGRADE_SERVER`);
  return b;
}

// start({slot: 3000}) -> {url, stop(), data}
export async function start({ slot, workers = 2, extra = [] } = {}) {
  const data = fs.mkdtempSync(path.join(os.tmpdir(), 'glgrade-web-'));
  const args = ['serve', '--listen', '127.0.0.1:0', '--data', data, '--workers', String(workers),
    '--slot-base', String(slot), '--submit-burst', '1000', '--submit-every', '0',
    '--requests-per-second', '1000', ...extra];
  const child = spawn(serverBinary(), args, {
    env: { ...process.env, GLGRADE_ADMIN_PASSWORD: ADMIN_PASSWORD },
    stdio: ['ignore', 'ignore', 'pipe'],
  });
  let log = '';
  const url = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`glgrade serve did not start in 60 s:\n${log}`)), 60000);
    child.stderr.on('data', (d) => {
      log += d;
      const m = log.match(/listening on (http:\/\/[0-9.]+:\d+)/);
      if (m) {
        clearTimeout(timer);
        resolve(m[1]);
      }
    });
    child.on('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`glgrade serve exited (${code}) before listening:\n${log}`));
    });
  });
  return {
    url,
    data,
    log: () => log,
    async stop() {
      if (child.exitCode === null) {
        const gone = new Promise((r) => child.once('exit', r));
        child.kill('SIGTERM');
        const timer = setTimeout(() => child.kill('SIGKILL'), 15000);
        await gone;
        clearTimeout(timer);
      }
      fs.rmSync(data, { recursive: true, force: true });
    },
  };
}
