import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';
import { decodePng, pixel } from './harness/png.ts';
import type { AdapterDescription } from '../../src/gpu/device.ts';

const FIXTURE = '/tests/browser/fixtures/smoke.ts';

describe('headless WebGPU (SwiftShader) smoke test', () => {
  const page = usePage();

  it('obtains an adapter and logs its info and limits', async () => {
    const { label, description } = await page().run<{ label: string; description: AdapterDescription }>(FIXTURE, 'adapterInfo');
    console.log(`adapter: ${label}\nfeatures: ${description.features.join(', ')}\nlimits: ${JSON.stringify(description.limits)}`);
    expect(label.length).toBeGreaterThan(0);
    expect(description.limits.maxStorageBufferBindingSize).toBeGreaterThan(0);
    expect(description.limits.maxComputeInvocationsPerWorkgroup).toBeGreaterThanOrEqual(256);
  });

  it('runs a compute pass and reads back the right result', async () => {
    const result = await page().run<{ mismatches: number; sample: number[] }>(FIXTURE, 'computeRoundTrip', 10_000);
    expect(result.sample).toEqual([7, 8, 11, 16]);
    expect(result.mismatches).toBe(0);
  });

  it('renders into a canvas that page.screenshot shows', async () => {
    await page().run(FIXTURE, 'startCanvas', 200, 100);
    const shot = decodePng(await page().page.screenshot({ clip: { x: 0, y: 0, width: 200, height: 100 } }));
    const left = pixel(shot, 50, 50);
    const right = pixel(shot, 150, 50);
    // Red left half, blue right half (the clear colour, green, must not show).
    expect(left[0]).toBeGreaterThan(200);
    expect(left[1]).toBeLessThan(40);
    expect(left[2]).toBeLessThan(40);
    expect(right[2]).toBeGreaterThan(200);
    expect(right[0]).toBeLessThan(40);
    expect(right[1]).toBeLessThan(40);
  });
});
