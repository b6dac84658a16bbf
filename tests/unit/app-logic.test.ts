import { describe, expect, it } from 'vitest';
import { StepScheduler } from '../../src/app/step-scheduler.ts';
import { StabilityGuard } from '../../src/app/stability-guard.ts';
import { CFL_WARNING, cflAboveBound, fixedTimeStepWarning } from '../../src/app/cfl-warning.ts';
import { blowUpMessage, blowUpReason, halvedTimeStep } from '../../src/app/blow-up.ts';
import { changedKeys, valuesAfter } from '../../src/app/param-changes.ts';
import { SpeedMeter } from '../../src/app/speed-meter.ts';
import { PARAMS } from '../../src/params/schema.ts';
import { sceneDefaults, SOLVER_DEFAULTS } from '../../src/scenes/setup.ts';
import type { FluidStats } from '../../src/sim/passes/stats.ts';
import { decodeStepState } from '../../src/sim/step-state.ts';
import { STEP_STATE } from '../../src/sim/uniforms.ts';
import { adaptiveTimeStep, blowUpSpeed, cflNumber, DFSPH_FORCE_FACTOR } from '../../src/physics/timestep.ts';
import { damBreakSetup } from '../support/fluid.ts';

describe('step scheduler', () => {
  /** Runs `frames` frames whose GPU time is `gpuMs(steps)`, as the app does; returns the steps of the last. */
  const run = (s: StepScheduler, frames: number, gpuMs: (steps: number) => number, dt = 1e-5): number => {
    let steps = 0;
    for (let f = 0; f < frames; f++) s.frameDone(gpuMs((steps = s.steps({ realtime: true, wallFrameMs: 16, dt }))), steps);
    return steps;
  };

  it('starts at one step, before any frame has been measured', () => {
    const s = new StepScheduler(200);
    expect(s.steps({ realtime: true, wallFrameMs: 16, dt: 1e-4 })).toBe(1);
    expect(s.maxFramesInFlight).toBe(1);
    // Without real time exactly maxSteps, whatever was measured.
    expect(s.steps({ realtime: false, wallFrameMs: 16, dt: 1e-4 })).toBe(200);
  });

  it('grows with the measured frame time up to what real time needs, at most doubling per frame', () => {
    const s = new StepScheduler(200, 33);
    const budgets: number[] = [];
    for (let f = 0; f < 12; f++) {
      const steps = s.steps({ realtime: true, wallFrameMs: 16, dt: 1e-4 });
      s.frameDone(0.1 * steps, steps); // a fast GPU: 0.1 ms per step
      budgets.push(s.currentBudget);
    }
    for (let f = 1; f < budgets.length; f++) expect(budgets[f]).toBeLessThanOrEqual(Math.max(budgets[f - 1] + 1, 2 * budgets[f - 1]));
    // Real time at a 16 ms frame interval and dt = 0.1 ms needs 160 steps; the GPU could do more.
    expect(s.steps({ realtime: true, wallFrameMs: 16, dt: 1e-4 })).toBe(160);
    // A frame after a pause does not try to catch up on more than 100 ms (capped by maxSteps here).
    expect(s.steps({ realtime: true, wallFrameMs: 5000, dt: 1e-3 })).toBe(100);
    expect(s.maxFramesInFlight).toBe(2);
  });

  it('settles where the frame (render cost plus steps) takes the target time, from below and from above', () => {
    const render = 10, step = 0.5, target = 33; // fixed point: 10 + 0.5 n = 33, n = 46
    const s = new StepScheduler(1000, target);
    const steps = run(s, 40, (n) => render + step * n);
    expect(render + step * steps).toBeGreaterThan(0.8 * target);
    expect(render + step * steps).toBeLessThanOrEqual(1.2 * target);
    // The device gets 2× slower (another tab, thermal throttling): the budget follows it down.
    const slower = run(s, 40, (n) => 2 * (render + step * n));
    expect(2 * (render + step * slower)).toBeGreaterThan(0.8 * target);
    expect(2 * (render + step * slower)).toBeLessThanOrEqual(1.2 * target);
  });

  it('stays at one step, with one frame in flight, when even one step takes longer than the target', () => {
    const s = new StepScheduler(200, 33);
    expect(run(s, 20, (n) => 300 + 70 * n)).toBe(1); // SwiftShader: 300 ms of rendering, 70 ms per step
    expect(s.maxFramesInFlight).toBe(1);
  });

  it('a frame queued before a cut does not cut again below what its own steps say', () => {
    const s = new StepScheduler(200, 33);
    run(s, 30, (n) => 0.1 * n); // grown to 200
    expect(s.currentBudget).toBe(200);
    s.frameDone(66, 200); // twice the target: 100 steps
    expect(s.currentBudget).toBe(100);
    s.frameDone(44, 200); // queued before the cut, ran 200 steps: 200 · 33/44 = 150 > 100, keep 100
    expect(s.currentBudget).toBe(100);
  });

  it('starts over at one step after restart() (a new particle count or scene)', () => {
    const s = new StepScheduler(200, 33);
    run(s, 30, (n) => 0.1 * n);
    s.restart();
    expect(s.currentBudget).toBe(1);
    expect(s.maxFramesInFlight).toBe(1);
  });
});

describe('CFL warning', () => {
  const { params } = damBreakSetup();
  const adaptive = { ...params, timeStepping: 'adaptive' as const, stiffness: 200, timeStep: 1 / 30 };

  it('an adaptive step at its own bound is not flagged, though its CFL number reads 0.40 or a rounding above', () => {
    for (const maxSpeed of [0, 0.37, 1.5, 4.2]) {
      const { dt, limitedBy } = adaptiveTimeStep(adaptive, maxSpeed, 9.81);
      expect(limitedBy).toBe('sound');
      // The GPU computes dt in float32: rounded up by a few ulps (2⁻²³ relative each), the CFL
      // number lands a hair above 0.4, where a plain "cfl > 0.4" fired.
      const cfl = cflNumber(adaptive, dt * (1 + 4 * 2 ** -23), maxSpeed);
      expect(cfl).toBeGreaterThan(CFL_WARNING);
      expect(cflAboveBound(cfl, true)).toBe(false);
    }
  });

  it('an adaptive step beyond its bound by more than rounding is flagged (the dt floor)', () => {
    expect(cflAboveBound(CFL_WARNING * 1.01, true)).toBe(true);
  });

  it('the page warns of a fixed dt above the bound at once, naming the bound; not of an adaptive one', () => {
    const fixed = { ...params, stiffness: 200, timeStepping: 'fixed' as const };
    const bound = (CFL_WARNING * fixed.smoothingRadius) / Math.sqrt(fixed.stiffness);
    expect(fixedTimeStepWarning({ ...fixed, timeStep: bound * 0.999 })).toBeNull();
    expect(fixedTimeStepWarning({ ...fixed, timeStep: bound * 2 })).toMatch(/above the stable limit 0\.4 h\/c = .*\(CFL number 0\.80 > 0\.4\)/);
    expect(fixedTimeStepWarning({ ...adaptive, timeStep: bound * 2 })).toBeNull();
  });

  it('a fixed dt is flagged as soon as it is above the bound, and not at or below it', () => {
    const fixed = { ...params, stiffness: 200 };
    const bound = (CFL_WARNING * fixed.smoothingRadius) / Math.sqrt(fixed.stiffness);
    expect(cflAboveBound(cflNumber(fixed, bound * 1.001), false)).toBe(true);
    expect(cflAboveBound(cflNumber(fixed, 0.0333), false)).toBe(true);
    expect(cflAboveBound(cflNumber(fixed, bound * 0.999), false)).toBe(false);
  });
});

describe('time-step limits by solver', () => {
  const { params } = damBreakSetup();
  const wcsph = { ...params, timeStepping: 'adaptive' as const, stiffness: 225, timeStep: 1 / 30 };
  const dfsph = { ...wcsph, solver: 'dfsph' as const };
  const height = params.domain.max[1] - params.domain.min[1];

  it('a blow-up is ten times the speed of sound, the free fall across the tank and the push (no sound for DFSPH)', () => {
    const fall = Math.sqrt(2 * 9.81 * height);
    const push = 15 / 10; // c/10 of k = 225
    expect(blowUpSpeed(wcsph)).toBeCloseTo(10 * (15 + fall + push), 10);
    expect(blowUpSpeed(dfsph)).toBeCloseTo(10 * (fall + push), 10);
    // Without gravity DFSPH's limit is the push's alone, not 0 (which flagged every moving state).
    expect(blowUpSpeed({ ...dfsph, gravity: [0, 0, 0] })).toBeCloseTo(10 * push, 10);
  });

  it('DFSPH still water is limited by the force limit with its own factor, moving water by the flow alone', () => {
    const still = adaptiveTimeStep(dfsph, 0, 9.81);
    expect(still.limitedBy).toBe('force');
    expect(still.dt).toBeCloseTo(DFSPH_FORCE_FACTOR * Math.sqrt(params.smoothingRadius / 9.81), 12);
    const fast = adaptiveTimeStep(dfsph, 3, 9.81);
    expect(fast.limitedBy).toBe('sound');
    expect(fast.dt).toBeCloseTo((0.4 * params.smoothingRadius) / 3, 12);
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

describe('blow-up policy', () => {
  const { params } = damBreakSetup();
  const p = { ...params, stiffness: 225 };
  const stats = (over: Partial<FluidStats>): FluidStats => ({
    maxSpeed: 1,
    maxCompression: 0.01,
    meanDeviation: 0.005,
    nonFinite: 0,
    step: decodeStepState(new ArrayBuffer(STEP_STATE.size)),
    ...over,
  });

  it('a state is blown up when it holds NaN/Inf or a particle is faster than the blow-up speed, not otherwise', () => {
    expect(blowUpReason(stats({}), p)).toBeNull();
    expect(blowUpReason(stats({ maxSpeed: 0.99 * blowUpSpeed(p) }), p)).toBeNull();
    expect(blowUpReason(stats({ nonFinite: 3 }), p)).toBe('NaN/Inf');
    expect(blowUpReason(stats({ maxSpeed: 1.01 * blowUpSpeed(p) }), p)).toMatch(/over [\d.]+ m\/s, ten times what sound, falling and the push give/);
  });

  it('the run goes on at half the dt, never below the schema\'s least, and the warning says which way it was handled', () => {
    expect(halvedTimeStep(1e-3)).toBe(5e-4);
    expect(halvedTimeStep(PARAMS.dt.min)).toBe(PARAMS.dt.min);
    expect(blowUpMessage('NaN/Inf', 0.25, 5e-4, 'restored')).toMatch(/\(NaN\/Inf\) near t = 0\.25 s\. The last good state was restored and dt halved to 0\.0005 s/);
    expect(blowUpMessage('NaN/Inf', 0.25, 5e-4, 'restarted')).toMatch(/before a good state was saved\. It was restarted/);
  });
});

describe('parameter changes', () => {
  const start = { ...sceneDefaults('dam-break'), view: 'thickness' as const, stats: false, k: 300 };

  it('a new scene starts from its own defaults, keeping the page\'s settings; values given with it win', () => {
    const next = valuesAfter(start, { scene: 'drop', particles: 5000 });
    expect(next).toEqual({ ...sceneDefaults('drop'), view: 'thickness', stats: false, controls: start.controls, paused: start.paused, color: start.color, iterations: start.iterations, smoothing: start.smoothing, scale: start.scale, interaction: start.interaction, particles: 5000 });
    expect(next.k).toBe(sceneDefaults('drop').k);
  });

  it('a new solver brings its defaults; any other change keeps every other value', () => {
    expect(valuesAfter(start, { solver: 'dfsph' })).toEqual({ ...start, ...SOLVER_DEFAULTS.dfsph, solver: 'dfsph' });
    expect(valuesAfter(start, { solver: 'dfsph', dt: 0.002 }).dt).toBe(0.002);
    expect(valuesAfter(start, { k: 100 })).toEqual({ ...start, k: 100 });
    expect(changedKeys(start, valuesAfter(start, { k: 100, view: 'thickness' }))).toEqual(['k']);
  });
});

describe('speed meter', () => {
  it('reads simulated seconds per wall second over the last span, 0 until two readbacks', () => {
    const m = new SpeedMeter(1000);
    m.note(0, 0);
    expect(m.speed).toBe(0);
    m.note(0.01, 500);
    expect(m.speed).toBeCloseTo(0.02, 12);
    for (let t = 1000; t <= 3000; t += 500) m.note(0.01 + (t - 500) * 1e-6, t); // slower now: 1e-3 sim s per wall s
    expect(m.speed).toBeCloseTo(1e-3, 12);
    m.clear();
    expect(m.speed).toBe(0);
  });
});
