// Builds .device/ (git-ignored), what a device machine without network needs for the step
// benchmark on its GPU: the bundled benchmark (bench/device/step.ts with the WGSL inlined, by Vite),
// the webgpu package's entry and Linux dawn.node, this machine's node binary (xz), and the Vulkan
// loader packages (apt-get download, amd64). Then `run` it with carry [".device"] and the
// command `bash bench/device/run.sh`.
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdirSync, rmSync, statSync } from 'node:fs';
import { build } from 'vite';

const root = new URL('../../', import.meta.url).pathname;
const out = `${root}.device`;
rmSync(out, { recursive: true, force: true });
mkdirSync(`${out}/webgpu/dist/linux-x64`, { recursive: true });
mkdirSync(`${out}/debs`, { recursive: true });

// Vite (the project's bundler) in SSR mode: one Node ES module, the WGSL `?raw` imports inlined
// as in the app, every import bundled (the webgpu entry is loaded at run time, see step.ts).
await build({
  configFile: false,
  root,
  logLevel: 'warn',
  publicDir: false,
  ssr: { noExternal: true },
  build: { ssr: 'bench/device/step.ts', outDir: out, emptyOutDir: false, target: 'node20', minify: false, rollupOptions: { output: { entryFileNames: 'step.mjs', inlineDynamicImports: true } } },
});
copyFileSync(`${root}node_modules/webgpu/index.js`, `${out}/webgpu/index.js`);
copyFileSync(`${root}node_modules/webgpu/package.json`, `${out}/webgpu/package.json`);
copyFileSync(`${root}node_modules/webgpu/dist/linux-x64/dawn.node`, `${out}/webgpu/dist/linux-x64/dawn.node`);
execFileSync('sh', ['-c', `xz -T0 -6 -c "$(readlink -f "$(command -v node)")" > "${out}/node.xz"`], { stdio: 'inherit' });
execFileSync('sh', ['-c', `cd "${out}/debs" && apt-get download libvulkan1 2>&1 | tail -1`], { stdio: 'inherit' });
const mb = (f) => (statSync(f).size / 2 ** 20).toFixed(1);
console.log(`device build: .device/ step.mjs ${mb(`${out}/step.mjs`)} MiB, dawn.node ${mb(`${out}/webgpu/dist/linux-x64/dawn.node`)} MiB, node.xz ${mb(`${out}/node.xz`)} MiB`);
