import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { expect, it } from 'vitest';
import type { OneStepErrors } from './fixtures/gpu-step.ts';

/**
 * The simulation without a browser: Node with Dawn's `webgpu` package on SwiftShader (which comes
 * with Chromium, hence this project) runs the same passes and matches the float64 reference with
 * the browser test's tolerances (see gpu-step.test.ts: same fixture, same particle set).
 */
it('one GPU step under Node (Dawn, no browser) matches the CPU reference', () => {
  const root = fileURLToPath(new URL('../../', import.meta.url));
  const tsx = fileURLToPath(new URL('../../node_modules/tsx/dist/cli.mjs', import.meta.url));
  const out = execFileSync(process.execPath, [tsx, 'tests/support/node-one-step.ts'], { cwd: root, encoding: 'utf8', timeout: 120_000 });
  const line = out.trim().split('\n').at(-1)!;
  const { runtime, errors } = JSON.parse(line) as { runtime: string; errors: OneStepErrors };
  console.log(`${runtime}: ${JSON.stringify(errors)}`);
  expect(runtime).toMatch(/Dawn/);
  expect(errors.count).toBeGreaterThan(1000);
  expect(errors.densityMaxRel).toBeLessThan(1e-4);
  expect(errors.accelerationMaxRel).toBeLessThan(1e-3);
  expect(errors.velocityMaxRel).toBeLessThan(1e-3);
});
