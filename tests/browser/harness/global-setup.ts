import type { TestProject } from 'vitest/node';
import { launchBrowser } from '../../../scripts/headless/browser.ts';
import { startDevServer } from '../../../scripts/headless/server.ts';

declare module 'vitest' {
  export interface ProvidedContext {
    browserWSEndpoint: string;
    appUrl: string;
  }
}

/**
 * One Vite dev server and one headless Chromium (SwiftShader WebGPU) for the whole browser suite.
 * Launch failures throw, so a missing browser fails the run with the install hint; the returned
 * teardown closes both even when tests fail.
 */
export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  const server = await startDevServer();
  let browser;
  try {
    browser = await launchBrowser();
  } catch (error) {
    await server.close();
    throw error;
  }
  const version = await browser.version();
  console.log(`browser tests: ${version} (${browser.process()?.spawnfile}), app at ${server.url}`);
  project.provide('browserWSEndpoint', browser.wsEndpoint());
  project.provide('appUrl', server.url);
  return async () => {
    await browser.close().catch(() => undefined);
    await server.close();
  };
}
