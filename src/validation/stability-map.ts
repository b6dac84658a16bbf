import { findNeighbors } from '../reference/neighbors.ts';
import { computeDensity, createState } from '../reference/sph.ts';
import type { ParamValues } from '../params/schema.ts';
import { buildScene, sceneDefaults } from '../scenes/setup.ts';
import { Simulation } from '../sim/simulation.ts';
import { energies } from './energy.ts';
import { blowUpSpeed } from '../physics/timestep.ts';
import { readState, readStepState } from '../sim/probe.ts';

/**
 * The stability map of fixed stepping (issue: "say when a fixed setting is outside its stable
 * range"): a small dam break run at each (k, dt) for a fixed span of simulated time, classified
 * stable when it stays finite, slower than 10 (c + √(2gH)) and creates no energy (kinetic energy
 * within the potential and internal energy released, +5 %). And the cost of adaptive stepping at
 * each k, in steps per simulated second.
 */
export interface MapPoint {
  readonly k: number;
  readonly dt: number;
  readonly stable: boolean;
  readonly reason: string;
  readonly steps: number;
}

export interface AdaptivePoint {
  readonly k: number;
  readonly stepsPerSimSecond: number;
  readonly meanDt: number;
}

const SPAN = 0.05;
const MAX_STEPS = 500;

function values(k: number, dt: number | 'adaptive', particles: number): ParamValues {
  return { ...sceneDefaults('dam-break', 'wcsph'), particles, k, adaptive: dt === 'adaptive', dt: dt === 'adaptive' ? 1 / 30 : dt, viscosity: 0.001, av: 0.02 };
}

export async function runMapPoint(device: GPUDevice, k: number, dt: number, particles = 1000): Promise<MapPoint> {
  const setup = buildScene('dam-break', values(k, dt, particles));
  const p = setup.params;
  const sim = await Simulation.create(device, { params: p, positions: setup.positions });
  const m = sim.derived.particleMass;
  const initial = createState(setup.positions);
  const density0 = computeDensity(initial, findNeighbors(initial.position, initial.count, sim.derived.grid, p.smoothingRadius), sim.derived, p);
  const e0 = energies({ count: initial.count, stride: 3, positions: setup.positions, density: density0 }, p, m);
  const speedLimit = blowUpSpeed(p);
  const total = Math.min(MAX_STEPS, Math.ceil(SPAN / dt));
  let steps = 0, reason = 'stable';
  while (steps < total && reason === 'stable') {
    const n = Math.min(50, total - steps);
    sim.step(n);
    steps += n;
    const s = await readState(sim);
    const e = energies({ ...s, stride: 4 }, p, m);
    let maxSpeed = 0, finite = true;
    for (let i = 0; i < s.count; i++) {
      const v = Math.hypot(s.velocities[4 * i], s.velocities[4 * i + 1], s.velocities[4 * i + 2]);
      if (!Number.isFinite(v)) finite = false;
      else maxSpeed = Math.max(maxSpeed, v);
    }
    if (!finite) reason = 'NaN/Inf';
    else if (maxSpeed > speedLimit) reason = `speed ${maxSpeed.toPrecision(3)} m/s`;
    else if (e.kinetic > e0.potential - e.potential + e0.internal + 0.05 * (e0.potential + e0.internal)) reason = 'energy created';
  }
  sim.destroy();
  return { k, dt, stable: reason === 'stable', reason, steps };
}

export async function runAdaptivePoint(device: GPUDevice, k: number, particles = 1000): Promise<AdaptivePoint> {
  const setup = buildScene('dam-break', values(k, 'adaptive', particles));
  const sim = await Simulation.create(device, { params: setup.params, positions: setup.positions });
  let steps = 0, time = 0;
  while (time < SPAN && steps < 20 * MAX_STEPS) {
    sim.step(50);
    steps += 50;
    time = (await readStepState(sim)).time;
  }
  sim.destroy();
  return { k, stepsPerSimSecond: steps / time, meanDt: time / steps };
}

/** The spacing-derived h of the map's runs (for drawing the CFL bound). */
export function mapSmoothingRadius(particles = 1000): number {
  return buildScene('dam-break', values(200, 1e-4, particles)).params.smoothingRadius;
}
