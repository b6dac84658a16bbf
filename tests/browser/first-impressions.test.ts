import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';

const FIXTURE = '/tests/browser/fixtures/first-impressions.ts';

/** How long after loading the page is sampled, and the longest a script call may wait for an answer. */
const WATCH_MS = 20_000;
const ANSWER_WITHIN_MS = 1000;

describe('the default scene, as a first visit on SwiftShader', () => {
  const page = usePage();

  it(`answers a script call within ${ANSWER_WITHIN_MS} ms throughout the first ${WATCH_MS / 1000} s, and shows no CFL warning for the adaptive step`, async () => {
    const p = page();
    const started = Date.now();
    await p.goto('/index.html');
    const waits: number[] = [];
    const overlays = new Set<string>();
    while (Date.now() - started < WATCH_MS) {
      const asked = Date.now();
      const { overlay } = await p.run<{ overlay: string }>(FIXTURE, 'progress');
      waits.push(Date.now() - asked);
      const cfl = /CFL [^\n]*/.exec(overlay.replace(/(particles|fps|step |t = |dt = |max speed|density error)/g, '\n$1'));
      if (cfl) overlays.add(cfl[0]);
      await new Promise((r) => setTimeout(r, 100));
    }
    const end = await p.run<{ overlay: string; steps: number; particles: number }>(FIXTURE, 'progress');
    console.log(`first ${WATCH_MS / 1000} s: ${waits.length} script calls, longest wait ${Math.max(...waits)} ms, median ${waits.sort((a, b) => a - b)[waits.length >> 1]} ms; ${end.steps} steps of ${end.particles} particles; CFL rows seen: ${[...overlays].join(' | ')}`);
    // Not vacuous: the default scene (17,576 particles) ran and reported stats meanwhile.
    expect(end.particles).toBe(17_576);
    expect(end.steps).toBeGreaterThan(0);
    expect(overlays.size).toBeGreaterThan(0);
    expect(Math.max(...waits)).toBeLessThan(ANSWER_WITHIN_MS);
    // The adaptive step sits at its own CFL bound: that is no reason to warn.
    for (const row of overlays) expect(row).not.toContain('⚠');
  });
});
