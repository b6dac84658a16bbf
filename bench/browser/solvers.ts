/** In-page half of `npm run bench:solvers`: one scene at its defaults, for a solver, timed. */
import { acquireGpu } from '../../src/gpu/device.ts';
import type { Solver } from '../../src/physics/solvers.ts';
import { buildScene, sceneDefaults } from '../../src/scenes/setup.ts';
import type { SceneId } from '../../src/scenes/types.ts';
import { Simulation } from '../../src/sim/simulation.ts';
import { readStepState } from '../../src/sim/probe.ts';

export interface SceneRun {
  readonly scene: SceneId;
  readonly solver: Solver;
  readonly particles: number;
  readonly simTime: number;
  readonly stepsPerSimSecond: number;
  /** Simulated seconds per wall second of stepping (1: real time). */
  readonly realTime: number;
  readonly stable: boolean;
}

/** Simulated time each scene runs for: long enough to leave the start's first steps behind. */
const SCENE_TIME = 0.02;

let device: GPUDevice | undefined;

export async function runScene(input: { scene: SceneId; solver: Solver }): Promise<SceneRun> {
  device ??= (await acquireGpu(navigator.gpu)).device;
  const values = sceneDefaults(input.scene, input.solver);
  const setup = buildScene(input.scene, values);
  const sim = await Simulation.create(device, { params: setup.params, positions: setup.positions, interaction: false });
  // The first steps compile nothing (pipelines are built by create) but warm the caches: not timed.
  sim.step(2);
  await device.queue.onSubmittedWorkDone();
  const t0 = (await readStepState(sim)).time;
  const steps0 = (await readStepState(sim)).steps;
  let wall = 0;
  let state = await readStepState(sim);
  while (state.time - t0 < SCENE_TIME && state.nonFinite === 0) {
    const chunk = Math.max(1, Math.min(50, Math.ceil(0.005 / state.dt)));
    const start = performance.now();
    sim.step(chunk);
    await device.queue.onSubmittedWorkDone();
    wall += (performance.now() - start) / 1000;
    state = await readStepState(sim);
  }
  const simTime = state.time - t0;
  const result: SceneRun = {
    scene: input.scene,
    solver: input.solver,
    particles: sim.particleCount,
    simTime,
    stepsPerSimSecond: (state.steps - steps0) / simTime,
    realTime: simTime / wall,
    stable: state.nonFinite === 0,
  };
  sim.destroy();
  return result;
}
