import { afterAll, afterEach, beforeAll, expect, inject } from 'vitest';
import puppeteer, { type Browser, type Page } from 'puppeteer-core';

/**
 * A page of the app under test, with every error it raises collected: console errors, uncaught
 * exceptions, failed requests and WebGPU errors (each device the page creates gets an
 * `uncapturederror` listener and a device-lost watcher before any app code runs).
 */
export interface TestPage {
  readonly page: Page;
  /** Errors since the last check. */
  readonly errors: string[];
  /** Calls `exportName(...args)` of a module served by the app (a path like '/tests/browser/fixtures/x.ts'). */
  run<T>(modulePath: string, exportName: string, ...args: unknown[]): Promise<T>;
  goto(path: string): Promise<void>;
}

/** Installed in every page before its scripts: reports WebGPU errors through console.error. */
function watchWebGpuErrors(): void {
  const gpu = (navigator as Navigator & { gpu?: GPU }).gpu;
  if (!gpu || typeof GPUAdapter === 'undefined') return;
  const requestDevice = GPUAdapter.prototype.requestDevice;
  GPUAdapter.prototype.requestDevice = async function (this: GPUAdapter, descriptor?: GPUDeviceDescriptor) {
    const device = await requestDevice.call(this, descriptor);
    device.addEventListener('uncapturederror', (event) => {
      console.error(`WebGPU uncaptured error: ${(event as GPUUncapturedErrorEvent).error.message}`);
    });
    void device.lost.then((info) => {
      if (info.reason !== 'destroyed') console.error(`WebGPU device lost: ${info.reason} ${info.message}`);
    });
    return device;
  };
}

export async function openPage(browser: Browser, appUrl: string, path: string): Promise<TestPage> {
  const page = await browser.newPage();
  const errors: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(`console.error: ${message.text()}`);
  });
  page.on('pageerror', (error) => errors.push(`page error: ${error instanceof Error ? error.message : String(error)}`));
  page.on('requestfailed', (request) => errors.push(`request failed: ${request.url()} ${request.failure()?.errorText}`));
  page.on('response', (response) => {
    if (response.status() >= 400) errors.push(`HTTP ${response.status()}: ${response.url()}`);
  });
  await page.evaluateOnNewDocument(watchWebGpuErrors);
  const goto = async (to: string) => {
    // Generous: on a loaded machine a page with an iframe and module scripts can take over the
    // default 30 s to reach 'load'; a page that never loads still fails.
    await page.goto(new URL(to, appUrl).href, { waitUntil: 'load', timeout: 120_000 });
  };
  await goto(path);
  return {
    page,
    errors,
    goto,
    run: <T>(modulePath: string, exportName: string, ...args: unknown[]) =>
      page.evaluate(
        `import(${JSON.stringify(modulePath)}).then((m) => m[${JSON.stringify(exportName)}](...${JSON.stringify(args)}))`,
      ) as Promise<T>,
  };
}

/**
 * Opens one page for the tests of a file (`describe` or top level) and fails each test that leaves
 * an error behind. The page and the connection are closed after the file, whatever happened.
 */
export function usePage(path = '/tests/browser/pages/blank.html'): () => TestPage {
  let browser: Browser | undefined;
  let testPage: TestPage | undefined;
  beforeAll(async () => {
    browser = await puppeteer.connect({ browserWSEndpoint: inject('browserWSEndpoint'), protocolTimeout: 600_000 });
    testPage = await openPage(browser, inject('appUrl'), path);
  });
  afterEach(() => {
    if (!testPage) return;
    const errors = testPage.errors.splice(0);
    expect(errors, 'errors raised in the page').toEqual([]);
  });
  afterAll(async () => {
    await testPage?.page.close().catch(() => undefined);
    await browser?.disconnect();
  });
  return () => {
    if (!testPage) throw new Error('the page is opened in beforeAll; use it inside a test');
    return testPage;
  };
}
