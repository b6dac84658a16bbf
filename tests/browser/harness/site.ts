import { execFile } from 'node:child_process';
import type { AddressInfo } from 'node:net';
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, normalize } from 'node:path';
import type { AppServer } from '../../../scripts/headless/server.ts';
import { decodePng, type Image } from './png.ts';
import type { TestPage } from './page.ts';

/** This repository's root (where package.json and node_modules are). */
export const REPO_ROOT = new URL('../../../', import.meta.url).pathname;

const CONTENT_TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
};

/**
 * Serves a built folder as a static host would (files as they are, a 404 for anything missing,
 * which the page harness reports as an error) on 127.0.0.1 and a free port.
 */
export async function serveFolder(folder: string): Promise<AppServer> {
  const server = createServer((request, response) => {
    const path = normalize(join(folder, decodeURIComponent(new URL(request.url ?? '/', 'http://host').pathname)));
    const file = path.endsWith('/') ? join(path, 'index.html') : path;
    if (!file.startsWith(folder) || !existsSync(file) || !statSync(file).isFile()) {
      response.writeHead(404).end();
      return;
    }
    response.writeHead(200, { 'content-type': CONTENT_TYPES[extname(file)] ?? 'application/octet-stream' });
    createReadStream(file).pipe(response);
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const address = server.address() as AddressInfo;
  // close() alone waits for the browser's keep-alive connections to time out.
  const close = () =>
    new Promise<void>((resolve) => {
      server.close(() => resolve());
      server.closeAllConnections();
    });
  return { url: `http://127.0.0.1:${address.port}/`, close };
}

/** Runs a command to completion (printing how long it took); rejects with its output when it exits non-zero. */
export function runCommand(command: string, args: readonly string[], cwd: string, timeoutMs = 120_000): Promise<string> {
  const started = performance.now();
  return new Promise((resolve, reject) => {
    execFile(command, args, { cwd, timeout: timeoutMs, maxBuffer: 16 << 20, env: { ...process.env, NO_COLOR: '1' } }, (error, stdout, stderr) => {
      console.log(`${command === process.execPath ? 'node' : command} ${args.join(' ')}: ${((performance.now() - started) / 1000).toFixed(1)} s`);
      if (error) reject(new Error(`${command} ${args.join(' ')} (in ${cwd}) failed: ${error.message}\n${stdout}\n${stderr}`));
      else resolve(stdout + stderr);
    });
  });
}

/** Pixels that are water-blue: blue clearly above red and green (the background is grey). */
export function waterPixels(image: Image): number {
  let count = 0;
  for (let i = 0; i < image.data.length; i += 4) {
    const [r, g, b] = [image.data[i], image.data[i + 1], image.data[i + 2]];
    if (b > r + 40 && b > g + 10) count++;
  }
  return count;
}

/** Water-blue pixels in a screenshot of the element `selector`, or of the whole page. */
export async function screenWaterPixels(page: TestPage, selector?: string): Promise<number> {
  const target = selector ? await page.page.$(selector) : page.page;
  if (!target) throw new Error(`no element ${selector} to screenshot`);
  return waterPixels(decodePng(await target.screenshot()));
}

/**
 * Waits until the page (or `selector`) shows at least `minimum` water-blue pixels: a simulation
 * started and drew. The default 500 is far above what a page without water shows (0: the grey
 * background and the tank's lines are not blue) and far below any drawn fluid (the dam break's
 * column of 1,024 particles in a 320 × 200 element covers ~1,700; the counts are printed). Rejects
 * with the last count after `timeoutMs` (pipelines compile slowly on SwiftShader, so the wait is
 * generous; it ends as soon as the water is there).
 */
export async function waitForWater(page: TestPage, { selector, minimum = 500, timeoutMs = 90_000 }: { selector?: string; minimum?: number; timeoutMs?: number } = {}): Promise<number> {
  const started = Date.now();
  const deadline = started + timeoutMs;
  let count = 0;
  for (;;) {
    count = await screenWaterPixels(page, selector);
    if (count >= minimum) {
      console.log(`${page.page.url()}: ${count} water pixels after ${((Date.now() - started) / 1000).toFixed(1)} s`);
      return count;
    }
    if (page.errors.length > 0 || Date.now() > deadline) break;
    await new Promise((r) => setTimeout(r, 1000));
  }
  throw new Error(`expected ≥ ${minimum} water-blue pixels${selector ? ` in ${selector}` : ''}, saw ${count}; page errors: ${page.errors.join('; ') || 'none'}`);
}

/**
 * Waits until every <sph-fluid> of the page and of its iframes runs, then pauses each: it keeps
 * drawing, so screenshots show it, and SwiftShader is spared the steps (a running simulation can
 * hold a screenshot back for as long as its frame takes).
 */
export async function readyAndPaused(page: TestPage): Promise<number> {
  let count = 0;
  for (const frame of page.page.frames()) {
    await frame.waitForFunction(() => document.readyState === 'complete', { timeout: 60_000 });
    count += await frame.evaluate(async () => {
      const elements = [...document.querySelectorAll('sph-fluid')] as (Element & { whenReady?: Promise<void>; pause?: () => void })[];
      if (elements.length === 0) return 0;
      await customElements.whenDefined('sph-fluid');
      for (const element of elements) {
        await element.whenReady;
        element.pause?.();
      }
      return elements.length;
    });
  }
  return count;
}
