import { describe, expect, it } from 'vitest';
import { RollingMedian } from '../../src/app/median.ts';
import { FEWEST_OFFERED, STEP_BUDGET_MS, slowDeviceSuggestion } from '../../src/app/slow-device.ts';

describe('frame time in the overlay', () => {
  it('one 10 s frame among 70 ms ones does not move the median', () => {
    const m = new RollingMedian(15);
    for (let i = 0; i < 14; i++) m.push(70 + (i % 3));
    m.push(10182.9);
    expect(m.value).toBe(71);
    for (let i = 0; i < 15; i++) m.push(20);
    expect(m.value).toBe(20); // the window forgets
  });
});

describe('a smaller count for a slow device', () => {
  it('waits for five steps, then suggests N·budget/t rounded down to a power of two', () => {
    expect(slowDeviceSuggestion(32768, [80, 80, 80, 80])).toBeUndefined();
    const s = slowDeviceSuggestion(32768, [80, 75, 500, 72, 78])!;
    // median 78 ms: 32,768 · 33.3/78 = 14,000 → 8,192.
    expect(s.particles).toBe(8192);
    expect(s.message).toMatch(/78 ms per step at 32,768 particles.*8,192/);
  });

  it('says nothing when the step fits the budget or no smaller count would', () => {
    expect(slowDeviceSuggestion(32768, Array(5).fill(STEP_BUDGET_MS))).toBeNull();
    expect(slowDeviceSuggestion(64, Array(5).fill(1000))).toBeNull();
    expect(slowDeviceSuggestion(FEWEST_OFFERED, Array(5).fill(1000))).toBeNull();
  });

  it('never offers fewer than 4,096 particles: a device too slow for them is offered 4,096, with its expected step', () => {
    // The default dam break on a device at 1 s per step: 17,576 · 33.3/1000 = 586 would "fit", a scene of nothing worth seeing.
    const s = slowDeviceSuggestion(17576, Array(5).fill(1000))!;
    expect(s.particles).toBe(FEWEST_OFFERED);
    expect(s.message).toMatch(/1000 ms per step at 17,576 particles.*4,096, the fewest offered, would take about 233 ms/);
  });
});
