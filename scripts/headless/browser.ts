import { existsSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import puppeteer, { type Browser } from 'puppeteer-core';

/**
 * Finds and launches the headless Chromium that drives tests, benchmarks and screenshots.
 *
 * We never download a browser (npm 11 does not run puppeteer's download step, and CI has no network
 * beyond the package registries): the system's Chromium is used, found in this order:
 *   1. $CHROME_PATH
 *   2. /usr/bin/chromium, /usr/lib/chromium/chromium, /usr/bin/chromium-browser,
 *      /usr/bin/google-chrome, /usr/bin/google-chrome-stable, /opt/google/chrome/chrome
 *   3. `chromium`, `chromium-browser`, `google-chrome` on $PATH
 */
const CANDIDATES = [
  '/usr/bin/chromium',
  '/usr/lib/chromium/chromium',
  '/usr/bin/chromium-browser',
  '/usr/bin/google-chrome',
  '/usr/bin/google-chrome-stable',
  '/opt/google/chrome/chrome',
];

export const INSTALL_HINT =
  'No Chromium found. Install one (Debian/Ubuntu: `apt-get install -y chromium`) or set CHROME_PATH to a Chromium/Chrome executable.';

export function findBrowser(): string {
  const fromEnv = process.env.CHROME_PATH;
  if (fromEnv) {
    if (!existsSync(fromEnv)) throw new Error(`CHROME_PATH=${fromEnv} does not exist. ${INSTALL_HINT}`);
    return fromEnv;
  }
  for (const path of CANDIDATES) if (existsSync(path)) return path;
  for (const name of ['chromium', 'chromium-browser', 'google-chrome']) {
    try {
      const path = execFileSync('which', [name], { encoding: 'utf8' }).trim();
      if (path) return path;
    } catch {
      // not on PATH: try the next name
    }
  }
  throw new Error(INSTALL_HINT);
}

/**
 * Flags for WebGPU on SwiftShader (Vulkan on the CPU) in headless Chromium. Without
 * --use-angle=swiftshader and --use-vulkan=swiftshader, configuring a canvas fails ("A valid external
 * Instance reference no longer exists"). The developer-features flag turns off the 100 µs
 * quantisation of timestamp queries, so per-pass timings mean something.
 */
const COMMON_FLAGS = [
  '--headless=new',
  '--no-sandbox',
  '--enable-unsafe-webgpu',
  '--enable-features=Vulkan',
  '--enable-webgpu-developer-features',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-background-timer-throttling',
  '--disable-renderer-backgrounding',
  '--disable-backgrounding-occluded-windows',
];

export const SWIFTSHADER_FLAGS = [...COMMON_FLAGS, '--use-vulkan=swiftshader', '--use-webgpu-adapter=swiftshader', '--use-angle=swiftshader'];

/** Flags for a real GPU (bench on a machine that has one): Vulkan backend, no SwiftShader. */
export const GPU_FLAGS = [...COMMON_FLAGS, '--ignore-gpu-blocklist'];

export async function launchBrowser(options: { gpu?: boolean } = {}): Promise<Browser> {
  const executablePath = findBrowser();
  return puppeteer.launch({
    executablePath,
    args: options.gpu ? GPU_FLAGS : SWIFTSHADER_FLAGS,
    defaultViewport: { width: 800, height: 600, deviceScaleFactor: 1 },
    protocolTimeout: 600_000,
  });
}
