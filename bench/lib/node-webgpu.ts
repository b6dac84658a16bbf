/**
 * WebGPU in Node through Dawn (the `webgpu` npm package): the same simulation passes as in the
 * page, without a browser. SwiftShader's Vulkan driver comes with Chromium; Dawn needs its Vulkan
 * loader and ICD file, which must be in the environment before the process starts (the dynamic
 * loader reads LD_LIBRARY_PATH only then), so `ensureVulkanEnvironment` re-runs the command with
 * them set.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, realpathSync } from 'node:fs';
import { createRequire, register } from 'node:module';
import { dirname, join } from 'node:path';
import { findBrowser } from '../../scripts/headless/browser.ts';
import { installWebGpuGlobals } from './webgpu-globals.ts';

/** Where Chromium keeps libvulkan.so.1 and vk_swiftshader_icd.json (Debian: /usr/lib/chromium). */
function swiftShaderDirectory(): string {
  const candidates = ['/usr/lib/chromium'];
  try {
    candidates.push(dirname(realpathSync(findBrowser())));
  } catch {
    // no browser found: only the usual place is tried
  }
  const dir = candidates.find((d) => existsSync(join(d, 'vk_swiftshader_icd.json')));
  if (!dir) throw new Error(`SwiftShader's Vulkan driver (vk_swiftshader_icd.json) not found in ${candidates.join(' or ')}; install Chromium (apt-get install -y chromium).`);
  return dir;
}

/**
 * For SwiftShader (no `gpu`): returns when the environment is set; otherwise runs this same
 * command again with it and exits with its status.
 */
export function ensureVulkanEnvironment(gpu: boolean): void {
  if (gpu || process.env.VK_ICD_FILENAMES) return;
  const dir = swiftShaderDirectory();
  const env = {
    ...process.env,
    VK_ICD_FILENAMES: join(dir, 'vk_swiftshader_icd.json'),
    LD_LIBRARY_PATH: [dir, process.env.LD_LIBRARY_PATH].filter(Boolean).join(':'),
  };
  const child = spawnSync(process.execPath, [...process.execArgv, ...process.argv.slice(1)], { env, stdio: 'inherit' });
  process.exit(child.status ?? 1);
}

/**
 * Installs `navigator.gpu` (Dawn) and the WebGPU globals, and the `?raw` import hook for the WGSL
 * sources. Returns a description of the runtime for the results file.
 */
export async function installNodeWebGpu(): Promise<string> {
  register('./raw-loader.mjs', import.meta.url);
  const version = (createRequire(import.meta.url)('webgpu/package.json') as { version: string }).version;
  const userAgent = `Node ${process.version}, Dawn (webgpu ${version})`;
  installWebGpuGlobals(await import('webgpu'), userAgent);
  return userAgent;
}
