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

export async function renderShot(request: ShotRequest): Promise<ShotResult> {
  const gpu = await acquireGpu(navigator.gpu);
  const { device } = gpu;
  const v = request.values;
  const setup = buildScene(v.scene, v);
  const sim = await Simulation.create(device, { params: setup.params, positions: setup.positions, sort: v.sort, index: v.index });
  // --inspect: the inspect pass runs in each batch's last step, and the frame draws its overlay.
  if (v.inspect >= 0) await sim.setInspected(v.inspect);
  const batch = 50;
  let clock = await readStepState(sim);
  for (let done = 0; done < request.steps; ) {
    let n = Math.min(batch, request.steps - done);
    if (request.time !== undefined) {
      if (clock.time >= request.time) break;
      // No step is longer than `dt` (the fixed step, or the adaptive one's maximum), so this many
      // cannot pass the target; the last is a single step: the run ends less than one step past it.
      n = Math.min(n, Math.max(1, Math.floor((request.time - clock.time) / setup.params.timeStep)));
    }
    sim.step(n);
    clock = await readStepState(sim);
    done += n;
    console.log(request.time !== undefined ? `shot: t = ${clock.time.toFixed(4)}/${request.time} s (${done} steps)` : `shot: step ${done}/${request.steps}`);
  }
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
