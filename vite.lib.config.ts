import { defineConfig, mergeConfig } from 'vite';
import { resolve } from 'node:path';
import base from './vite.config.ts';

const root = import.meta.dirname;

/**
 * npm run build:lib: one ES module with everything bundled (gl-matrix, lil-gui, and mediabunny,
 * which the pages load only when a clip is recorded), plus .d.ts files.
 */
export default mergeConfig(
  base,
  defineConfig({
    publicDir: false,
    build: {
      outDir: 'dist-lib',
      emptyOutDir: true,
      lib: { entry: resolve(root, 'src/lib.ts'), formats: ['es'], fileName: () => 'sph-fluid.js' },
      rollupOptions: { input: resolve(root, 'src/lib.ts'), output: { inlineDynamicImports: true } },
    },
  }),
);
