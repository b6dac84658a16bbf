import { describe, expect, it } from 'vitest';
import { PARAMS } from '../../src/params/schema.ts';
import { usePage } from './harness/page.ts';
import { recordLongTasks, type startUp } from './fixtures/main-thread.ts';

/**
 * The page's main thread while the demo starts at the largest particle count the schema accepts:
 * the lattice fill and the upload run in slices that pause into the event loop (src/physics/sliced.ts),
 * so no task holds it longer than the reliability requirement allows, however many particles.
 */
const FIXTURE = '/tests/browser/fixtures/main-thread.ts';
const MAX = PARAMS.particles.max;
/** The longest a task may hold the main thread [ms]: the page stays responsive (input, the card's progress). */
const LONGEST_TASK_MS = 200;

describe('the main thread during a start and a reset', () => {
  const page = usePage();

  it(`is never held more than ${LONGEST_TASK_MS} ms at a time at ${MAX.toLocaleString('en')} particles, starting and resetting`, async () => {
    const p = page();
    await p.page.evaluateOnNewDocument(recordLongTasks);
    // Paused: the start is measured, not the steps after it.
    await p.goto(`/index.html?particles=${MAX}&paused=1`);
    const r = await p.run<Awaited<ReturnType<typeof startUp>>>(FIXTURE, 'startUp', '#fluid', true);
    const startTasks = r.longTasks.filter((t) => t.start < r.readyMs);
    const longest = Math.max(0, ...startTasks.map((t) => t.duration));
    const tasks = startTasks.map((t) => `${t.duration.toFixed(0)} ms at ${(t.start / 1000).toFixed(2)} s`).join(', ');
    if (r.particles === null) {
      // A device that cannot hold them says so instead; the start up to that message is what is measured.
      expect(r.card).toMatch(/Too many particles for this GPU/);
      expect(p.errors.splice(0).every((e) => e.includes('Too many particles'))).toBe(true);
      console.log(`main thread: ${MAX} particles do not fit this device ("${r.card}"); until that message, after ${(r.readyMs / 1000).toFixed(1)} s, the longest task was ${longest.toFixed(0)} ms (${tasks || 'none over 50 ms'})`);
    } else {
      expect(r.particles).toBeGreaterThan(0.9 * MAX);
      console.log(`main thread: ${r.particles} particles started in ${(r.readyMs / 1000).toFixed(1)} s from the page's start; longest task ${longest.toFixed(0)} ms (${tasks || 'none over 50 ms'})`);
    }
    expect(longest, tasks).toBeLessThanOrEqual(LONGEST_TASK_MS);
    if (!r.reset) return;
    // A reset refills as the start fills (src/app/app-core.ts, refill): in slices, never in one task.
    const { startMs, endMs } = r.reset;
    const resetTasks = r.longTasks.filter((t) => t.start + t.duration > startMs && t.start < endMs);
    const longestReset = Math.max(0, ...resetTasks.map((t) => t.duration));
    console.log(`main thread: the reset of ${r.reset.particles} particles took ${((endMs - startMs) / 1000).toFixed(1)} s; longest task ${longestReset.toFixed(0)} ms (${resetTasks.map((t) => `${t.duration.toFixed(0)} ms`).join(', ') || 'none over 50 ms'})`);
    expect(r.reset.particles).toBe(r.particles);
    expect(longestReset).toBeLessThanOrEqual(LONGEST_TASK_MS);
  });
});
