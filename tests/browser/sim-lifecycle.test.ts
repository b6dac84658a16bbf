import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';

const FIXTURE = '/tests/browser/fixtures/sim-lifecycle.ts';

describe('simulation lifecycle', () => {
  const page = usePage();

  it('asking for more particles than the device holds is a clear error naming the limit', async () => {
    const { max, message } = await page().run<{ max: number; message: string }>(FIXTURE, 'tooManyParticles');
    expect(message).toMatch(/^CapacityError: /);
    expect(message).toMatch(/maxStorageBufferBindingSize|maxBufferSize/);
    expect(message).toMatch(/neighbour list/);
    expect(message).toContain(max.toLocaleString('en'));
  });

  it('changing the particle count rebuilds buffers and frees the old ones', async () => {
    const { live, bytes } = await page().run<{ live: number[]; bytes: number[] }>(FIXTURE, 'rebuildCounts');
    const afterDestroy = live.pop();
    expect(new Set(live).size).toBe(1);
    expect(new Set(bytes).size).toBe(1);
    expect(afterDestroy).toBe(0);
  });

  it('while a change of solver builds its passes there is no step to encode, and says so (the frame loop waits on it)', async () => {
    const r = await page().run<{ during: boolean[]; after: boolean[]; steps: number }>(FIXTURE, 'solverSwitchReadiness');
    expect(r.during).toEqual([false, false]);
    expect(r.after).toEqual([true, true]);
    expect(r.steps).toBe(2);
  });

  it('reports a GPU time for every pass of the step', async () => {
    const { labels, timed } = await page().run<{ labels: string[]; timed: { label: string; ms: number }[] | null }>(FIXTURE, 'passTimings');
    expect(labels).toEqual(['grid-insert', 'prefix-sum', 'counting-scatter', 'reorder', 'density', 'forces', 'timestep']);
    expect(timed).not.toBeNull(); // SwiftShader has timestamp-query
    expect(timed!.map((t) => t.label)).toEqual(labels);
    for (const t of timed!) expect(t.ms).toBeGreaterThan(0);
  });
});
