import { describe, expect, it } from 'vitest';
import { StepScheduler } from '../../src/app/step-scheduler.ts';
import { StabilityGuard } from '../../src/app/stability-guard.ts';

describe('step scheduler', () => {
  it('keeps up with real time when the GPU can, and runs exactly maxSteps without realtime', () => {
    const s = new StepScheduler(200);
    expect(s.steps({ realtime: true, wallFrameMs: 16, dt: 1e-4 })).toBe(160);
    expect(s.steps({ realtime: false, wallFrameMs: 16, dt: 1e-4 })).toBe(200);
    // A frame after a pause does not try to catch up on more than 100 ms.
    expect(s.steps({ realtime: true, wallFrameMs: 5000, dt: 1e-3 })).toBe(100);
  });

  it('shrinks the budget while frames are slow and grows it back when they are fast', () => {
    const s = new StepScheduler(100, 33);
    for (let f = 0; f < 20; f++) s.frameDone(200, s.steps({ realtime: true, wallFrameMs: 16, dt: 1e-5 }));
    expect(s.currentBudget).toBe(1);
    for (let f = 0; f < 40; f++) s.frameDone(5, s.steps({ realtime: true, wallFrameMs: 16, dt: 1e-5 }));
    expect(s.currentBudget).toBe(100);
  });
});

describe('stability guard', () => {
  it('confirms a checkpoint only when its own frame came back clean, and restores it on NaN', () => {
    const g = new StabilityGuard(10);
    expect(g.checkpointSlot(0)).toBe(0);
    expect(g.checkpointSlot(1)).toBeNull(); // one pending at a time
    expect(g.report(0, false)).toBeUndefined(); // slot 0 is now good
    expect(g.checkpointSlot(5)).toBeNull(); // interval not reached
    expect(g.checkpointSlot(10)).toBe(1); // the other slot, so the good one survives
    expect(g.report(10, true)).toBe(0); // NaN before slot 1 was confirmed: back to slot 0
  });

  it('has nothing to restore before the first clean checkpoint', () => {
    const g = new StabilityGuard(10);
    expect(g.checkpointSlot(0)).toBe(0);
    expect(g.report(0, true)).toBeNull();
  });
});
