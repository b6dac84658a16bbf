import { defineConfig } from 'vite';
import { resolve } from 'node:path';

const root = import.meta.dirname;
const LOCAL_ORIGIN = /^https?:\/\/(?:(?:[^:]+\.)?localhost|127\.0\.0\.1|\[::1\])(?::\d+)?$/;

export default defineConfig({
  // Relative base: the static build works from any sub-path of a course site.
  base: './',
  build: {
    target: 'es2022',
    rollupOptions: {
      input: {
        index: resolve(root, 'index.html'),
        embed: resolve(root, 'embed.html'),
        course: resolve(root, 'course-example.html'),
        coursePipeline: resolve(root, 'course-pipeline.html'),
        bench: resolve(root, 'bench.html'),
      },
    },
  },
  // Vite's own default (pages served from this machine) plus the opaque origin "null": embed.html in
  // an <iframe sandbox="allow-scripts"> loads its module scripts with CORS from origin null.
  server: { host: '127.0.0.1', cors: { origin: [LOCAL_ORIGIN, 'null'] } },
  preview: { cors: { origin: [LOCAL_ORIGIN, 'null'] } },
  resolve: {
    // lil-gui injects its CSS into document.head, which cannot style the inside of <sph-fluid>'s
    // shadow root; the element adopts the same stylesheet itself.
    alias: [{ find: /^lil-gui-style/, replacement: resolve(root, 'node_modules/lil-gui/dist/lil-gui.css') }],
  },
});
