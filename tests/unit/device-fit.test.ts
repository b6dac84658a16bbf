import { describe, expect, it } from 'vitest';
import { DeviceFit, FIT_FPS, PARTICLE_LADDER, fittedParticles, flowTimeStep, predictedFrameMs } from '../../src/app/device-fit.ts';
import { sceneParameters, sceneDefaults } from '../../src/scenes/setup.ts';

describe('the default count fitted to the device', () => {
  // A GPU that steps 16,384 particles in 2 ms and renders a frame in 4 ms, at a 1 ms step.
  const fast = { particles: 16_384, stepMs: 2, renderMs: 4, dt: 1e-3 };

  it('predicts a frame from the per-particle step cost, the CFL step shrinking as N^(-1/3), and the rendering', () => {
    // At the measured count: 34 steps of 1 ms for 1/30 s, and the rendering.
    expect(predictedFrameMs(fast, 16_384)).toBeCloseTo(4 + 34 * 2, 10);
    // Eight times the particles: half the spacing, twice the steps, each eight times the cost; the rendering twice.
    expect(predictedFrameMs(fast, 131_072)).toBeCloseTo(8 + 67 * 2 * 8, 10);
  });

  it('picks the largest rung that keeps 30 fps, never under 4,096, and may go above the default', () => {
    const budget = 1000 / FIT_FPS;
    const quick = { particles: 16_384, stepMs: 0.05, renderMs: 2, dt: 2e-3 };
    const fitted = fittedParticles(quick);
    expect(fitted).toBeGreaterThan(16_384);
    expect(predictedFrameMs(quick, fitted)).toBeLessThanOrEqual(budget);
    const next = PARTICLE_LADDER[PARTICLE_LADDER.indexOf(fitted as (typeof PARTICLE_LADDER)[number]) + 1];
    if (next !== undefined) expect(predictedFrameMs(quick, next)).toBeGreaterThan(budget);
    // A CPU renderer, 60 ms a step: the floor.
    expect(fittedParticles({ particles: 16_384, stepMs: 60, renderMs: 120, dt: 2e-3 })).toBe(4096);
  });

  it('decides after a warm-up of two frames and three more, checks once at the new count (down one rung at most), then stops', () => {
    const fit = new DeviceFit();
    const slow = { particles: 16_384, stepMs: 60, renderMs: 120, dt: 2e-3 };
    const decisions = Array.from({ length: 5 }, () => fit.add(slow));
    expect(decisions.slice(0, 4)).toEqual(Array(4).fill(undefined));
    expect(decisions[4]).toEqual({ particles: 4096 });
    // At 4,096 it is still too slow, but that is the floor: it keeps it and stops.
    fit.restart();
    const check = Array.from({ length: 8 }, () => fit.add({ ...slow, particles: 4096, stepMs: 15 }));
    expect(check.filter((d) => d !== undefined)).toEqual(['keep']);
    expect(fit.active).toBe(false);
    expect(fit.add(slow)).toBeUndefined();
  });

  it('the check moves down one rung where the first guess was too fast', () => {
    const fit = new DeviceFit();
    const first = Array.from({ length: 5 }, () => fit.add({ particles: 16_384, stepMs: 0.05, renderMs: 2, dt: 2e-3 }));
    expect(first[4]).not.toBe('keep');
    // The app refills at the new count (its 'reset' restarts the fit's frames); there the frame is much slower than predicted.
    fit.restart();
    const decisions = Array.from({ length: 8 }, () => fit.add({ particles: 131_072, stepMs: 20, renderMs: 10, dt: 1e-3 })).filter((d) => d !== undefined);
    expect(decisions).toEqual([{ particles: 65_536 }]);
    expect(fit.active).toBe(false);
  });

  it('takes the flow\'s CFL step, not the largest step of a fluid at rest', () => {
    const p = sceneParameters('dam-break', sceneDefaults('dam-break'));
    const dt = flowTimeStep(p);
    // λc h / √(2 g H): a few milliseconds for the lab tank, below DFSPH's largest step of 5 ms.
    expect(dt).toBeGreaterThan(2e-4);
    expect(dt).toBeLessThan(p.timeStep);
    expect(flowTimeStep({ ...p, gravity: [0, 0, 0] })).toBe(Infinity);
  });
});
