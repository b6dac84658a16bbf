/**
 * The bodies' physics checks (docs/bodies.md; tests/browser/bodies.test.ts and npm run bench:bodies
 * run them): Archimedes on a floating box, the hydrostatic force on a held box, linear momentum in
 * zero gravity, and the fluid left inside bodies. Each builds its tank, steps the GPU simulation in
 * bounded submissions and reads back what it measures.
 */
import { buildSceneFrom, sceneDefaults } from '../scenes/setup.ts';
import type { SceneDescriptor } from '../scenes/types.ts';
import type { ParamValues } from '../params/schema.ts';
import type { Solver } from '../physics/solvers.ts';
import { deriveConstants } from '../physics/parameters.ts';
import { Simulation } from '../sim/simulation.ts';
import { readBodies, readState, type BodyReadback } from '../sim/probe.ts';
import { MARTIN_MOYCE_A as a } from './martin-moyce.ts';
import { SCENES } from '../scenes/catalog.ts';
import { insideAnyBody } from '../reference/bodies.ts';

/** Steps a simulation `steps` times in submissions of 20, calling `every` after each (for averages). */
async function advance(sim: Simulation, steps: number, every?: (done: number) => Promise<void>): Promise<void> {
  for (let done = 0; done < steps; ) {
    const n = Math.min(20, steps - done);
    sim.step(n);
    done += n;
    await sim.gpu.device.queue.onSubmittedWorkDone();
    await every?.(done);
  }
}

/**
 * The water level away from a box centred at `centre` (BOX_HALF): the mean height of the top layer
 * of the particles farther than 2h from it sideways, plus s/2 (the fluid's surface lies half a
 * spacing above its top centres, as at the walls).
 */
function waterLevel(state: { count: number; positions: Float32Array }, centre: readonly number[], s: number, h: number): number {
  const far: number[] = [];
  for (let i = 0; i < state.count; i++) {
    const dx = Math.abs(state.positions[4 * i] - centre[0]) - BOX_HALF[0];
    const dz = Math.abs(state.positions[4 * i + 2] - centre[2]) - BOX_HALF[2];
    if (Math.max(dx, dz) > 2 * h) far.push(state.positions[4 * i + 1]);
  }
  const top = far.reduce((m, y) => Math.max(m, y), -Infinity);
  const layer = far.filter((y) => y > top - s / 2);
  return layer.reduce((sum, y) => sum + y, 0) / layer.length + s / 2;
}

/** A tank of still water (2a × 1.6a × 2a, water 0.8a deep) with the given bodies. */
export function poolWith(bodies: SceneDescriptor['bodies'], depth = 0.8 * a, options: { domain?: SceneDescriptor['domain'] } = {}): SceneDescriptor {
  return {
    id: 'hydrostatic', title: 'pool', description: '', interaction: false, camera: { yaw: 0, pitch: 0 }, defaults: {},
    domain: options.domain ?? { min: [0, 0, 0], max: [2 * a, 1.6 * a, 2 * a] },
    fluid: [{ kind: 'box', min: [0, 0, 0], max: [(options.domain?.max[0] ?? 2 * a), depth, (options.domain?.max[2] ?? 2 * a)] }],
    bodies,
  };
}

export interface FloatingBox {
  solver: Solver;
  density: number;
  /** (level − bottom) / height over the last third of the run, the box's and the level's means. */
  submergedFraction: number;
  expected: number;
  /** The box's vertical speed at the end [m/s] and its tilt from upright [rad]. */
  speed: number;
  tilt: number;
  insideBodies: number;
  particles: number;
}

const BOX_HALF = [0.3 * a, 0.2 * a, 0.3 * a] as const;

/**
 * A box of `density` floating in the pool: put in at its expected draught (Archimedes: the
 * submerged fraction ρ_b/ρ0 of its height), let go, then measured over the last third of `time`:
 * the water level (the top layer of the particles farther than 2h from the box, plus s/2: the
 * fluid's surface lies half a spacing above its top centres, as at the walls) and the box's bottom.
 */
export async function floatingBox(device: GPUDevice, options: { solver: Solver; density: number; particles?: number; time?: number; viscosity?: number }): Promise<FloatingBox> {
  const depth = 0.8 * a;
  const expected = options.density / 1000;
  // The level rises by the volume the box displaces spread over the pool's floor.
  const rise = (8 * BOX_HALF[0] * BOX_HALF[1] * BOX_HALF[2] * expected) / (4 * a * a);
  const centre = depth + rise + BOX_HALF[1] * (1 - 2 * expected);
  const descriptor = poolWith([{ label: 'box', shape: { kind: 'box', halfExtents: BOX_HALF }, position: [a, centre, a], density: options.density }], depth);
  const values = { ...sceneDefaults('hydrostatic', options.solver), particles: options.particles ?? 8192, viscosity: options.viscosity ?? 0.05 };
  const setup = buildSceneFrom(descriptor, values);
  const params = setup.params;
  const sim = await Simulation.create(device, { params, positions: setup.positions });
  const time = options.time ?? 0.6;
  const levels: number[] = [];
  const bottoms: number[] = [];
  let last: BodyReadback | undefined;
  let inside = 0;
  const s = params.particleSpacing;
  const h = params.smoothingRadius;
  for (let t = 0; t < time; ) {
    await advance(sim, 20);
    const state = await readState(sim);
    t = state.step.time;
    inside = state.step.insideBodies;
    const body = (await readBodies(sim)).bodies[0];
    last = body;
    if (t < (2 * time) / 3) continue;
    levels.push(waterLevel(state, body.position, s, h));
    bottoms.push(body.position[1] - BOX_HALF[1]);
  }
  const count = sim.particleCount;
  sim.destroy();
  const mean = (xs: number[]) => xs.reduce((sum, x) => sum + x, 0) / xs.length;
  const q = last!.orientation;
  // The angle between the box's y axis and the world's: cos = 1 − 2(x² + z²).
  const tilt = Math.acos(Math.min(1, Math.abs(1 - 2 * (q[0] * q[0] + q[2] * q[2]))));
  return { solver: options.solver, density: options.density, submergedFraction: (mean(levels) - mean(bottoms)) / (2 * BOX_HALF[1]), expected, speed: Math.abs(last!.velocity[1]), tilt, insideBodies: inside, particles: count };
}

export interface HeldBoxForce {
  solver: Solver;
  where: 'submerged' | 'floor';
  /** The fluid's force on the fixed box averaged over the last third of the run [N]. */
  force: [number, number, number];
  /** The hydrostatic expectation [N]: submerged, buoyancy ρ0 g V up; on the floor, the top face's ρ0 g (H − top) A down (H the measured level). */
  expected: [number, number, number];
  insideBodies: number;
}

/**
 * A fixed box in the still pool, either submerged in the middle or standing on the floor (the
 * obstacle at rest), the fluid's force on it averaged once the water has settled.
 */
export async function heldBoxForce(device: GPUDevice, options: { solver: Solver; where: 'submerged' | 'floor'; particles?: number; time?: number; viscosity?: number }): Promise<HeldBoxForce> {
  // Submerged, the box has 0.4a of water above and below it: more than 2h at these counts, so the
  // floor's ghost walls and the box's particles never act on the same fluid.
  const depth = options.where === 'floor' ? 0.8 * a : 1.2 * a;
  const y = options.where === 'floor' ? BOX_HALF[1] : 0.6 * a;
  const descriptor = poolWith([{ label: 'box', shape: { kind: 'box', halfExtents: BOX_HALF }, position: [a, y, a], density: 'fixed' }], depth);
  const values = { ...sceneDefaults('hydrostatic', options.solver), particles: options.particles ?? 8192, viscosity: options.viscosity ?? 0.5 };
  const setup = buildSceneFrom(descriptor, values);
  const params = setup.params;
  const sim = await Simulation.create(device, { params, positions: setup.positions });
  const time = options.time ?? 0.4;
  const forces: [number, number, number][] = [];
  const levels: number[] = [];
  let inside = 0;
  for (let t = 0; t < time; ) {
    await advance(sim, 20);
    const state = await readState(sim);
    t = state.step.time;
    inside = state.step.insideBodies;
    if (t < (2 * time) / 3) continue;
    forces.push((await readBodies(sim)).bodies[0].force);
    levels.push(waterLevel(state, [a, y, a], params.particleSpacing, params.smoothingRadius));
  }
  sim.destroy();
  const g = 9.81, rho = 1000;
  const volume = 8 * BOX_HALF[0] * BOX_HALF[1] * BOX_HALF[2];
  const level = levels.reduce((sum, l) => sum + l, 0) / levels.length;
  const expected: [number, number, number] = options.where === 'submerged' ? [0, rho * g * volume, 0] : [0, -rho * g * (level - 2 * BOX_HALF[1]) * 4 * BOX_HALF[0] * BOX_HALF[2], 0];
  const force = [0, 1, 2].map((k) => forces.reduce((sum, f) => sum + f[k], 0) / forces.length) as [number, number, number];
  return { solver: options.solver, where: options.where, force, expected, insideBodies: inside };
}

export interface MomentumRun {
  solver: Solver;
  insideBodies: number;
  /** |P(t) − P(0)| / |P(0)| of fluid plus body over the run, at its largest. */
  maxChange: number;
  /** How much momentum the body took from the fluid, at its largest, relative to |P(0)|. */
  bodyShare: number;
  time: number;
}

/**
 * Zero gravity: a ball of water at 0.3 m/s strikes a free box (500 kg/m³) in a tank too large for
 * either to reach a wall in the run; the total linear momentum Σ m v + M V is read every 20 steps.
 */
export async function momentumZeroGravity(device: GPUDevice, options: { solver: Solver; time?: number; particles?: number }): Promise<MomentumRun> {
  const descriptor: SceneDescriptor = {
    id: 'hydrostatic', title: 'momentum', description: '', interaction: false, camera: { yaw: 0, pitch: 0 }, defaults: {},
    domain: { min: [0, 0, 0], max: [6 * a, 3 * a, 3 * a] },
    fluid: [{ kind: 'ball', center: [1.4 * a, 1.5 * a, 1.5 * a], radius: 0.7 * a }],
    bodies: [{ label: 'box', shape: { kind: 'box', halfExtents: [0.3 * a, 0.4 * a, 0.4 * a] }, position: [2.6 * a, 1.5 * a, 1.5 * a], density: 500 }],
  };
  const values = { ...sceneDefaults('hydrostatic', options.solver), particles: options.particles ?? 4096, gravity: 0, viscosity: 0.05 };
  const setup = buildSceneFrom(descriptor, values);
  const params = setup.params;
  const count = setup.positions.length / 3;
  const velocities = new Float32Array(3 * count);
  for (let i = 0; i < count; i++) velocities[3 * i] = 0.3;
  const sim = await Simulation.create(device, { params, positions: setup.positions, velocities });
  const mass = deriveConstants(params).particleMass;
  const bodyMass = sim.boundaries.bodies!.bodies[0].mass;
  const p0 = mass * count * 0.3;
  let maxChange = 0, bodyShare = 0, time = 0, insideBodies = 0;
  const time0 = options.time ?? 0.5;
  while (time < time0) {
    await advance(sim, 20);
    const state = await readState(sim);
    time = state.step.time;
    insideBodies = state.step.insideBodies;
    const total = [0, 0, 0];
    for (let i = 0; i < state.count; i++) for (let k = 0; k < 3; k++) total[k] += mass * state.velocities[4 * i + k];
    const body = (await readBodies(sim)).bodies[0];
    for (let k = 0; k < 3; k++) total[k] += bodyMass * body.velocity[k];
    maxChange = Math.max(maxChange, Math.hypot(total[0] - p0, total[1], total[2]) / p0);
    bodyShare = Math.max(bodyShare, (bodyMass * Math.hypot(...body.velocity)) / p0);
  }
  sim.destroy();
  return { solver: options.solver, insideBodies, maxChange, bodyShare, time };
}

export interface InsideCount {
  solver: Solver;
  case: string;
  steps: number;
  time: number;
  /** Fluid centres found inside a body and put back, summed over the steps (StepState.insideBodies). */
  insideBodies: number;
  /** … and left inside at the end (0: the contact put every one back). */
  insideAtEnd: number;
  nonFinite: number;
}

/** The obstacle scene (or `scene`) at `values` for `steps` steps: the fluid that entered its bodies. */
export async function insideCount(device: GPUDevice, options: { solver: Solver; case: string; values: Partial<ParamValues>; steps: number; scene?: SceneDescriptor }): Promise<InsideCount> {
  const scene = options.scene ?? SCENES.obstacle;
  const values = { ...sceneDefaults(scene.id, options.solver), ...options.values };
  const setup = buildSceneFrom(scene, values);
  const sim = await Simulation.create(device, { params: setup.params, positions: setup.positions });
  await advance(sim, options.steps);
  const state = await readState(sim);
  const { bodies } = await readBodies(sim);
  const prepared = sim.boundaries.bodies!.bodies;
  sim.destroy();
  const poses = bodies.map((b) => ({ position: b.position, orientation: b.orientation, velocity: b.velocity, angularMomentum: b.angularMomentum }));
  let insideAtEnd = 0;
  // Inside by more than a thousandth of a spacing: the contact puts centres back onto the surface
  // itself, which float32 rounds to either side of it.
  const margin = 1e-3 * setup.params.particleSpacing;
  for (let i = 0; i < state.count; i++) if (insideAnyBody([state.positions[4 * i], state.positions[4 * i + 1], state.positions[4 * i + 2]], prepared, poses, margin)) insideAtEnd++;
  return { solver: options.solver, case: options.case, steps: state.step.steps, time: state.step.time, insideBodies: state.step.insideBodies, insideAtEnd, nonFinite: state.step.nonFinite };
}

export interface SinkingBall {
  solver: Solver;
  /** The ball's lowest point above the floor at the end, in fluid spacings, and its speed [m/s]. */
  clearance: number;
  speed: number;
  time: number;
}

/** A ball of 1500 kg/m³ let go just under the pool's surface: it sinks and comes to rest on the floor (0.8 s). */
export async function sinkingBall(device: GPUDevice, options: { solver: Solver; time?: number; particles?: number }): Promise<SinkingBall> {
  const radius = 0.2 * a;
  const descriptor = poolWith([{ label: 'ball', shape: { kind: 'ball', radius }, position: [a, 0.55 * a, a], density: 1500 }], 0.8 * a);
  // Water's own viscosity (0.001 Pa·s): the ball sinks as fast as water lets it.
  const values = { ...sceneDefaults('hydrostatic', options.solver), particles: options.particles ?? 8192, viscosity: 0.001 };
  const setup = buildSceneFrom(descriptor, values);
  const sim = await Simulation.create(device, { params: setup.params, positions: setup.positions });
  let time = 0;
  let ball: BodyReadback | undefined;
  while (time < (options.time ?? 0.8)) {
    await advance(sim, 20);
    time = (await readState(sim)).step.time;
    ball = (await readBodies(sim)).bodies[0];
  }
  sim.destroy();
  return { solver: options.solver, clearance: (ball!.position[1] - radius) / setup.params.particleSpacing, speed: Math.hypot(...ball!.velocity), time };
}

export interface StepCost {
  solver: Solver;
  bodies: boolean;
  particles: number;
  boundaryParticles: number;
  /** Wall time per step [ms] and per fluid particle and step [ns], median of the timed submissions. */
  msPerStep: number;
  nsPerParticleStep: number;
}

/**
 * The obstacle scene's first steps at its defaults, timed with its box and without it (the same
 * fluid: the box stands where there is none at t = 0, and the column has not reached it yet).
 */
export async function stepCost(device: GPUDevice, options: { solver: Solver; bodies: boolean; particles?: number; steps?: number }): Promise<StepCost> {
  const scene = options.bodies ? SCENES.obstacle : { ...SCENES.obstacle, bodies: undefined };
  const values = { ...sceneDefaults('obstacle', options.solver), particles: options.particles ?? 16384 };
  const setup = buildSceneFrom(scene, values);
  const sim = await Simulation.create(device, { params: setup.params, positions: setup.positions, interaction: false });
  sim.step(4);
  await device.queue.onSubmittedWorkDone();
  const times: number[] = [];
  for (let k = 0; k < (options.steps ?? 40) / 10; k++) {
    const start = performance.now();
    sim.step(10);
    await device.queue.onSubmittedWorkDone();
    times.push((performance.now() - start) / 10);
  }
  const boundaryParticles = sim.gpu.bodies?.particleCount ?? 0;
  const count = sim.particleCount;
  sim.destroy();
  times.sort((x, y) => x - y);
  const ms = times[Math.floor(times.length / 2)];
  return { solver: options.solver, bodies: options.bodies, particles: count, boundaryParticles, msPerStep: ms, nsPerParticleStep: (ms * 1e6) / count };
}
