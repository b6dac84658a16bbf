import os from 'node:os';
import { launchBrowser } from '../../scripts/headless/browser.ts';
import { startDevServer } from '../../scripts/headless/server.ts';

export interface HeadlessRun<T> {
  readonly result: T;
  readonly browserVersion: string;
}

const JOBS_MODULE = '/scripts/headless/page-jobs.ts';
/** The longest a single protocol call waits for a page job [s]. */
const POLL_S = 10;
/** The longest a page job may run without a console line before the run ends with that reason [s]. */
const SILENCE_S = 900;

/** Calls `exportName(arg)` of a module in the open page. */
export type PageCall = <T>(modulePath: string, exportName: string, arg: unknown) => Promise<T>;

/**
 * Serves the app, opens `pagePath` in headless Chromium (SwiftShader, or the real GPU with `gpu`)
 * and hands `body` a function that calls exports of modules in the page, one call at a time (a call
 * may run for hours: it is waited for in short polls, each a protocol call of its own). Console lines from the page are
 * echoed as progress; page errors abort the run. Everything is closed afterwards.
 */
export async function withHeadlessPage<R>(
  options: { pagePath: string; gpu?: boolean; pollSeconds?: number; silenceSeconds?: number },
  body: (call: PageCall, browserVersion: string) => Promise<R>,
): Promise<R> {
  const server = await startDevServer();
  const browser = await launchBrowser({ gpu: options.gpu });
  try {
    const page = await browser.newPage();
    const failures: string[] = [];
    // Every line from the page is progress: a job that writes none for silenceSeconds is stuck.
    let lastSign = Date.now();
    page.on('console', (m) => {
      if (m.type() === 'error') failures.push(m.text());
      console.log(m.text());
      lastSign = Date.now();
    });
    page.on('pageerror', (e) => failures.push(e instanceof Error ? e.message : String(e)));
    await page.goto(new URL(options.pagePath, server.url).href);
    const { pollSeconds = POLL_S, silenceSeconds = SILENCE_S } = options;
    const evaluate = <T>(modulePath: string, exportName: string, ...args: unknown[]) =>
      page.evaluate(`import(${JSON.stringify(modulePath)}).then((m) => m[${JSON.stringify(exportName)}](...${JSON.stringify(args)}))`) as Promise<T>;
    // Each call is a job in the page, waited for in polls of pollSeconds (scripts/headless/page-jobs.ts):
    // no protocol call lasts long enough to time out, and a job that shows no progress (no console
    // line) for silenceSeconds is ended with that reason rather than waited for without end.
    const call: PageCall = async <T>(modulePath: string, exportName: string, arg: unknown) => {
      const id = await evaluate<number>(JOBS_MODULE, 'startJob', modulePath, exportName, arg);
      lastSign = Date.now();
      for (;;) {
        const state = await evaluate<{ done: boolean; result?: T; error?: string }>(JOBS_MODULE, 'pollJob', id, pollSeconds);
        if (failures.length > 0) throw new Error(`the page reported errors:\n${failures.join('\n')}`);
        if (state.error !== undefined) throw new Error(`${exportName} failed in the page: ${state.error}`);
        if (state.done) return state.result as T;
        if (Date.now() - lastSign > 1000 * silenceSeconds)
          throw new Error(`${exportName} has shown no progress for ${silenceSeconds} s (no line from the page): the page is stuck or the GPU has stopped answering`);
      }
    };
    return await body(call, await browser.version());
  } finally {
    await browser.close().catch(() => undefined);
    await server.close();
  }
}

/** One call in a fresh headless page (see withHeadlessPage). */
export async function runInHeadlessPage<T>(options: {
  pagePath: string;
  modulePath: string;
  exportName: string;
  arg: unknown;
  gpu?: boolean;
}): Promise<HeadlessRun<T>> {
  return withHeadlessPage(options, async (call, browserVersion) => ({
    result: await call<T>(options.modulePath, options.exportName, options.arg),
    browserVersion,
  }));
}

/** What a results file says about where it was measured. */
export function machineDescription(): Record<string, unknown> {
  return {
    platform: `${os.platform()} ${os.release()} ${os.arch()}`,
    cpu: os.cpus()[0]?.model ?? 'unknown',
    cores: os.cpus().length,
    memoryGiB: Math.round(os.totalmem() / 2 ** 30),
    node: process.version,
  };
}

export function slug(text: string): string {
  return text.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '').slice(0, 60);
}

/** Minimal argv parser: --name value and --flag. */
export function parseArgs(argv: string[]): Map<string, string | true> {
  const args = new Map<string, string | true>();
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (!a.startsWith('--')) throw new Error(`unexpected argument ${a}`);
    const next = argv[i + 1];
    if (next !== undefined && !next.startsWith('--')) {
      args.set(a.slice(2), next);
      i++;
    } else args.set(a.slice(2), true);
  }
  return args;
}
