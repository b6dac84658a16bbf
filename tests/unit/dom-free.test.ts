import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { expect, it } from 'vitest';

/**
 * The simulation needs only a GPUDevice, so that the same passes run in a page, under Node with a
 * native WebGPU (Dawn's `webgpu` package) and in workers: no module of these folders may touch the
 * DOM. (WGSL comes in through Vite's `?raw` imports, which Vite's module runner serves under Node.)
 */
const DOM_FREE = ['src/sim', 'src/physics', 'src/reference', 'src/gpu', 'src/scenes', 'src/params'];
const DOM = /\b(document|window|navigator|HTMLElement|HTMLCanvasElement|requestAnimationFrame|customElements|localStorage)\b/;

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? files(path) : path.endsWith('.ts') ? [path] : [];
  });
}

it('the simulation and what it uses touch no DOM', () => {
  const root = new URL('../../', import.meta.url).pathname;
  const offenders: string[] = [];
  for (const dir of DOM_FREE)
    for (const file of files(join(root, dir))) {
      // Comments and string literals (messages may name navigator.gpu) are not code.
      const code = readFileSync(file, 'utf8')
        .replace(/\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, '')
        .replace(/'(?:[^'\\\n]|\\.)*'|"(?:[^"\\\n]|\\.)*"|`(?:[^`\\]|\\.)*`/g, "''");
      const m = DOM.exec(code);
      if (m) offenders.push(`${file.slice(root.length)}: ${m[0]}`);
    }
  expect(offenders).toEqual([]);
});
