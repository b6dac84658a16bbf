/** The in-page half of `npm run shot`: simulate a scene for a fixed number of steps or up to a simulated time, render one still. */
import { acquireGpu, adapterLabel } from '../../src/gpu/device.ts';
import { readTexture, toBase64 } from '../../src/gpu/readback.ts';
import type { ParamValues } from '../../src/params/schema.ts';
import { OrbitCamera, framingPose, type OrbitPose } from '../../src/render/camera.ts';
import { Renderer } from '../../src/render/renderer.ts';
import { renderSettings } from '../../src/scenes/render-settings.ts';
import { buildScene } from '../../src/scenes/setup.ts';
import { Simulation } from '../../src/sim/simulation.ts';
import { frameInputs } from '../../src/app/frame-inputs.ts';
import { readStepState } from '../../src/sim/probe.ts';
import { exportParticles } from '../../src/app/particle-export.ts';
import type { ParticleFileFormat } from '../../src/app/particle-files.ts';

export interface ShotRequest {
  values: ParamValues;
  /** Steps to run, or with `time` the most steps to run. */
  steps: number;
  /** Simulated time to run to [s] (the GPU's clock, adaptive dt included), instead of a step count. */
  time?: number;
  width: number;
  height: number;
  camera: Partial<OrbitPose>;
  /** Also the particles of the last step as a file (src/app/particle-files.ts). */
  export?: ParticleFileFormat;
}

export interface ShotResult {
  rgba: string;
  particles: number;
  simTime: number;
  steps: number;
  adapter: string;
  /** The exported file, base64, when one was asked for. */
  exported?: string;
}

/** A shot in progress in the page, between the page calls that advance it. */
interface ShotRun {
  readonly request: ShotRequest;
  readonly gpu: Awaited<ReturnType<typeof acquireGpu>>;
  readonly setup: ReturnType<typeof buildScene>;
  readonly sim: Simulation;
  clock: Awaited<ReturnType<typeof readStepState>>;
  done: number;
}

let current: ShotRun | undefined;

/** Where a shot stands after a page call: whether its steps are done, and how far it got. */
export interface ShotProgress {
  readonly finished: boolean;
  readonly steps: number;
  readonly simTime: number;
}

/** Builds the scene and its simulation for `request` (the steps follow in advanceShot calls). */
export async function startShot(request: ShotRequest): Promise<ShotProgress> {
  current?.sim.destroy();
  const gpu = await acquireGpu(navigator.gpu);
  const v = request.values;
  const setup = buildScene(v.scene, v);
  const sim = await Simulation.create(gpu.device, { params: setup.params, positions: setup.positions, sort: v.sort, index: v.index });
  // --inspect: the inspect pass runs in each batch's last step, and the frame draws its overlay.
  if (v.inspect >= 0) await sim.setInspected(v.inspect);
  current = { request, gpu, setup, sim, clock: await readStepState(sim), done: 0 };
  return progress(current);
}

function progress(run: ShotRun): ShotProgress {
  const { request, clock, done } = run;
  const finished = done >= request.steps || (request.time !== undefined && clock.time >= request.time);
  return { finished, steps: done, simTime: clock.time };
}

/**
 * Steps the shot for at most `seconds` of wall time (whole batches, each waited for), so that no
 * page call runs long enough for a protocol timeout: a long run is many calls, each with progress.
 */
export async function advanceShot(seconds: number): Promise<ShotProgress> {
  const run = current;
  if (!run) throw new Error('advanceShot: no shot started (startShot first)');
  const { request, setup, sim } = run;
  const batch = 50;
  const until = performance.now() + 1000 * seconds;
  while (!progress(run).finished && performance.now() < until) {
    let n = Math.min(batch, request.steps - run.done);
    if (request.time !== undefined)
      // No step is longer than `dt` (the fixed step, or the adaptive one's maximum), so this many
      // cannot pass the target; the last is a single step: the run ends less than one step past it.
      n = Math.min(n, Math.max(1, Math.floor((request.time - run.clock.time) / setup.params.timeStep)));
    sim.step(n);
    run.clock = await readStepState(sim);
    run.done += n;
    console.log(request.time !== undefined ? `shot: t = ${run.clock.time.toFixed(4)}/${request.time} s (${run.done} steps)` : `shot: step ${run.done}/${request.steps}`);
  }
  return progress(run);
}

/** Renders the shot's one frame (and its export, if asked for) and frees everything. */
export async function finishShot(): Promise<ShotResult> {
  const run = current;
  if (!run) throw new Error('finishShot: no shot started (startShot first)');
  current = undefined;
  const { request, gpu, setup, sim, clock } = run;
  const { device } = gpu;
  const v = request.values;
  const format: GPUTextureFormat = 'rgba8unorm';
  const renderer = await Renderer.create(device, format, renderSettings(v, setup));
  renderer.resize(request.width, request.height);
  const target = device.createTexture({ size: [request.width, request.height], format, usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC });
  const { domain } = setup.scene;
  const pose = { ...framingPose(domain.min, domain.max, setup.scene.camera.yaw, setup.scene.camera.pitch), ...request.camera };
  const encoder = device.createCommandEncoder();
  renderer.encode(encoder, target.createView(), frameInputs(sim, setup.params, new OrbitCamera(pose).matrices(request.width / request.height)));
  device.queue.submit([encoder.finish()]);
  const rgba = toBase64(await readTexture(device, target, 4));
  const exported = request.export ? toBase64(new Uint8Array(await (await exportParticles(sim, v, request.export)).arrayBuffer())) : undefined;
  const result = { rgba, particles: sim.particleCount, simTime: clock.time, steps: sim.steps, adapter: adapterLabel(gpu.adapterDescription), exported };
  target.destroy();
  renderer.destroy();
  sim.destroy();
  device.destroy();
  return result;
}

/** The whole shot in one call (tests, which run short ones). */
export async function renderShot(request: ShotRequest): Promise<ShotResult> {
  await startShot(request);
  while (!(await advanceShot(30)).finished);
  return finishShot();
}
