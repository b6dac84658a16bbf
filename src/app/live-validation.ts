import type { SphParameters } from '../physics/parameters.ts';
import type { SceneDescriptor } from '../scenes/types.ts';
import type { ParticleSnapshot, Simulation } from '../sim/simulation.ts';
import { SURGE_N2_2, MARTIN_MOYCE_A } from '../validation/martin-moyce.ts';
import { dimensionless, hydrostaticError, runSurgeFront, stillDepth } from '../validation/metrics.ts';
import { BodyReadouts, type BodyReadback } from '../sim/body-readouts.ts';

/** The live error of a scene that has a reference, for the stats overlay; `time` is the simulated time it was read at [s]. */
export type LiveError =
  | {
      readonly kind: 'dam-break';
      readonly time: number;
      readonly T: number;
      readonly Z: number;
      readonly experimentZ: number | null;
      /** The residual column's height: the highest particle within 2 spacings of the back wall [m]. */
      readonly columnHeight: number;
    }
  | {
      readonly kind: 'hydrostatic';
      readonly time: number;
      readonly pressureL2: number;
      readonly gradientRatio: number;
      readonly densityMax: number;
      readonly densityMean: number;
      readonly meanSpeed: number;
    }
  | LiveBodies;

/**
 * A scene with bodies: each body's force from the fluid (a fixed one's, the obstacle's load) or its
 * height and speed, and the history of the first body's |F| over the last BODY_HISTORY readings.
 */
export interface LiveBodies {
  readonly kind: 'bodies';
  readonly time: number;
  /** Each body's force and torque (about its centre) from the fluid [N, N·m], height [m] and speed [m/s]. */
  readonly bodies: readonly { readonly label: string; readonly fixed: boolean; readonly force: readonly number[]; readonly torque: readonly number[]; readonly height: number; readonly speed: number }[];
  readonly history: readonly number[];
  readonly peak: number;
}

/** Readings of the force history the overlay draws. */
export const BODY_HISTORY = 24;

/** Z of the experiment at T by linear interpolation (null outside the measured range). */
export function experimentAt(T: number): number | null {
  const data = SURGE_N2_2;
  if (T < data[0][0] || T > data[data.length - 1][0]) return null;
  const k = data.findIndex(([t]) => t >= T);
  if (k <= 0) return data[0][1];
  const [t0, z0] = data[k - 1], [t1, z1] = data[k];
  return z0 + ((z1 - z0) * (T - t0)) / (t1 - t0);
}

/**
 * Every `intervalMs`, the state is copied to a staging buffer in the frame's own command buffer
 * and read back when the GPU is done (never waited for); the scene's error measure — the same
 * code as the report's — then runs on the CPU. Only scenes with a reference pay for it.
 */
export class LiveValidation {
  private last = -Infinity;
  private bodyReadouts?: { sim: Simulation; readouts: BodyReadouts };
  private history: number[] = [];
  private peak = 0;

  constructor(private readonly intervalMs = 500) {}

  /** Encodes a snapshot when one is due; returns the function that yields the error after submit. */
  encode(encoder: GPUCommandEncoder, sim: Simulation, scene: SceneDescriptor, params: SphParameters, now: number): (() => Promise<LiveError | null>) | null {
    if (now - this.last < this.intervalMs) return null;
    if (scene.bodies && sim.gpu.bodies) return this.encodeBodies(encoder, sim, scene);
    if (!scene.reference) return null;
    const read = sim.readouts.encodeSnapshot(encoder);
    if (!read) return null;
    this.last = now;
    const mass = sim.derived.particleMass;
    return async () => measure(await read(), scene, params, mass);
  }

  reset(): void {
    this.last = -Infinity;
    this.history = [];
    this.peak = 0;
  }

  private encodeBodies(encoder: GPUCommandEncoder, sim: Simulation, scene: SceneDescriptor): (() => Promise<LiveError | null>) | null {
    if (this.bodyReadouts?.sim !== sim) this.bodyReadouts = { sim, readouts: new BodyReadouts((descriptor) => sim.buffers.create(descriptor)) };
    const read = this.bodyReadouts.readouts.encode(encoder, sim.gpu.bodies!, sim.gpu.stepState);
    if (!read) return null;
    this.last = performance.now();
    const labels = (scene.bodies ?? []).map((b) => b.label);
    return async () => {
      const { bodies, step } = await read();
      return this.measureBodies(bodies, labels, step.time);
    };
  }

  private measureBodies(bodies: readonly BodyReadback[], labels: readonly string[], time: number): LiveBodies {
    const first = bodies[0];
    const load = first ? Math.hypot(...first.force) : 0;
    this.history = [...this.history, load].slice(-BODY_HISTORY);
    this.peak = Math.max(this.peak, load);
    return {
      kind: 'bodies',
      time,
      bodies: bodies.map((b, k) => ({ label: labels[k] ?? `body ${k + 1}`, fixed: b.mass === 0, force: b.force, torque: b.torque, height: b.position[1], speed: Math.hypot(...b.velocity) })),
      history: this.history,
      peak: this.peak,
    };
  }
}

function measure(s: ParticleSnapshot, scene: SceneDescriptor, p: SphParameters, mass: number): LiveError | null {
  const g = Math.hypot(...p.gravity);
  const sample = { count: s.count, stride: 4, positions: s.positions, velocities: s.velocities, density: s.density };
  if (scene.reference === 'martin-moyce-1952') {
    const { T, Z } = dimensionless(s.step.time, runSurgeFront(sample, p, s.step.time) - p.domain.min[0], g, MARTIN_MOYCE_A);
    return { kind: 'dam-break', time: s.step.time, T, Z, experimentZ: experimentAt(T), columnHeight: columnHeight(sample, p) };
  }
  if (scene.reference === 'hydrostatic') {
    const depth = stillDepth(p, s.count, mass);
    const e = hydrostaticError(sample, p, depth);
    return { kind: 'hydrostatic', time: s.step.time, pressureL2: e.pressureL2, gradientRatio: e.gradientRatio, densityMax: e.densityMax, densityMean: e.densityMean, meanSpeed: e.meanSpeed };
  }
  return null;
}

/** The height of the column left at the back wall: its highest particle within two spacings of it [m] (Martin & Moyce's H). */
export function columnHeight(s: { readonly count: number; readonly stride: number; readonly positions: ArrayLike<number> }, p: SphParameters): number {
  const back = p.domain.min[0] + 2 * p.particleSpacing;
  let top = p.domain.min[1];
  for (let i = 0; i < s.count; i++) if (s.positions[i * s.stride] <= back) top = Math.max(top, s.positions[i * s.stride + 1]);
  return top - p.domain.min[1];
}
