import { defineConfig } from 'vite';
import { resolve } from 'node:path';

const root = import.meta.dirname;

export default defineConfig({
  // Relative base: the static build works from any sub-path of a course site.
  base: './',
  build: {
    target: 'es2022',
    rollupOptions: {
      input: {
        index: resolve(root, 'index.html'),
      },
    },
  },
  server: { host: '127.0.0.1' },
});
