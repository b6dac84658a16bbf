import type { SphParameters } from '../physics/parameters.ts';
import { cflFactor, freeFallSpeed } from '../physics/timestep.ts';
import { median } from '../validation/statistics.ts';
import { FEWEST_OFFERED } from './slow-device.ts';

/**
 * The default particle count fitted to the device: where the user has not set `particles`, the
 * page measures a few frames at the scene's default count and moves to the largest count of a
 * ladder that keeps 30 fps with real-time stepping (never under FEWEST_OFFERED), once, then checks
 * that count once more and stops. A user who sets `particles` ends it. DOM-free.
 */
export const PARTICLE_LADDER = [4096, 8192, 16384, 32768, 65536, 131072, 262144, 524288, 1048576] as const;

/** Frames per second the fitted count keeps with real-time stepping. */
export const FIT_FPS = 30;

/**
 * Frames measured before a decision (their medians: one slow frame does not decide), after the
 * first two are skipped (pipelines still warming up). Few: on the slowest devices, the ones the
 * fit helps most, a frame of the default count takes a second or more.
 */
const SAMPLES = 3;
const WARM_UP = 2;

/** One frame's timings at a count. */
export interface FitSample {
  /** The count asked for (the `particles` value in force). */
  readonly particles: number;
  /** GPU time of one step and of the frame's rendering [ms]. */
  readonly stepMs: number;
  readonly renderMs: number;
  /** The time step real-time stepping would take [s]: the current dt, no longer than at the scene's flow speed. */
  readonly dt: number;
}

/**
 * The GPU time of a frame at `target` particles that keeps real time at FIT_FPS, predicted from
 * timings at `sample.particles` [ms]: a step costs about linearly more with the count (the
 * per-particle-step figures of docs/performance.md are flat within ~15 % from 4,096 to 262,144); the
 * spacing, and with it the CFL step, shrinks as N^(−1/3), so a frame needs N^(1/3) more steps; the
 * rendering grows at most as N^(1/3) (the spheres' total area at a fixed size on screen shrinks as
 * the spacing does, their number grows as N).
 */
export function predictedFrameMs(sample: FitSample, target: number): number {
  const ratio = target / sample.particles;
  const dt = sample.dt / Math.cbrt(ratio);
  const steps = Math.max(1, Math.ceil(1 / FIT_FPS / dt));
  return sample.renderMs * Math.max(1, Math.cbrt(ratio)) + steps * sample.stepMs * ratio;
}

/** The largest count of the ladder whose predicted frame fits 1/FIT_FPS, or the ladder's floor. */
export function fittedParticles(sample: FitSample): number {
  const budget = 1000 / FIT_FPS;
  let best: number = PARTICLE_LADDER[0];
  for (const count of PARTICLE_LADDER) if (predictedFrameMs(sample, count) <= budget) best = count;
  return Math.max(best, FEWEST_OFFERED);
}

/**
 * The step real-time stepping will take once the fluid moves: the CFL step λc h/|v| at the
 * free-fall speed across the tank (a fluid at rest at the start lets DFSPH and PBF take their
 * largest step, which would promise far too cheap a second).
 */
export function flowTimeStep(p: SphParameters): number {
  const speed = freeFallSpeed(p);
  return speed > 0 ? (cflFactor(p) * p.smoothingRadius) / speed : Infinity;
}

/** What the fit decided: the count to move to, or that the count in force stays. */
export type FitDecision = { readonly particles: number } | 'keep';

export class DeviceFit {
  private samples: FitSample[] = [];
  private seen = 0;
  private rounds = 0;
  private stopped = false;

  /** Whether it still measures (it stops after its second decision, or when the user sets `particles`). */
  get active(): boolean {
    return !this.stopped;
  }

  stop(): void {
    this.stopped = true;
  }

  /** The count changed (a refit, a new scene): its samples are of the old one. */
  restart(): void {
    this.samples = [];
    this.seen = 0;
  }

  /**
   * Takes one frame's timings; once enough are in, decides: the first decision may move by any
   * number of rungs, the second (a check at the new count) only down one, and then it stops.
   */
  add(sample: FitSample): FitDecision | undefined {
    if (this.stopped || ++this.seen <= WARM_UP) return undefined;
    if (this.samples.length > 0 && this.samples[0].particles !== sample.particles) this.samples = [];
    this.samples.push(sample);
    if (this.samples.length < SAMPLES) return undefined;
    const measured: FitSample = {
      particles: sample.particles,
      stepMs: median(this.samples.map((s) => s.stepMs)),
      renderMs: median(this.samples.map((s) => s.renderMs)),
      dt: median(this.samples.map((s) => s.dt)),
    };
    this.samples = [];
    this.rounds++;
    let target = fittedParticles(measured);
    if (this.rounds >= 2) {
      this.stopped = true;
      // The check only corrects a count that turned out too slow, by one rung.
      const rung = PARTICLE_LADDER.findIndex((c) => c >= sample.particles);
      const below = PARTICLE_LADDER[Math.max(0, rung - 1)];
      target = target < sample.particles ? Math.max(below, FEWEST_OFFERED) : sample.particles;
    }
    return target === sample.particles ? 'keep' : { particles: target };
  }
}
