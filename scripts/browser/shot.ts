/** The in-page half of `npm run shot`: simulate a scene for a fixed number of steps, render one still. */
import { acquireGpu, adapterLabel } from '../../src/gpu/device.ts';
import { readTexture, toBase64 } from '../../src/gpu/readback.ts';
import type { ParamValues } from '../../src/params/schema.ts';
import { OrbitCamera, framingPose, type OrbitPose } from '../../src/render/camera.ts';
import { Renderer } from '../../src/render/renderer.ts';
import { renderSettings } from '../../src/app/render-settings.ts';
import { buildScene } from '../../src/scenes/setup.ts';
import { Simulation } from '../../src/sim/simulation.ts';

export interface ShotRequest {
  values: ParamValues;
  steps: number;
  width: number;
  height: number;
  camera: Partial<OrbitPose>;
}

export interface ShotResult {
  rgba: string;
  particles: number;
  simTime: number;
  adapter: string;
}

export async function renderShot(request: ShotRequest): Promise<ShotResult> {
  const gpu = await acquireGpu(navigator.gpu);
  const { device } = gpu;
  const v = request.values;
  const setup = buildScene(v.scene, v);
  const sim = await Simulation.create(device, { params: setup.params, positions: setup.positions, sort: v.sort });
  const batch = 50;
  for (let done = 0; done < request.steps; ) {
    const n = Math.min(batch, request.steps - done);
    sim.step(n);
    await device.queue.onSubmittedWorkDone();
    done += n;
    console.log(`shot: step ${done}/${request.steps}`);
  }
  const format: GPUTextureFormat = 'rgba8unorm';
  const renderer = await Renderer.create(device, format, renderSettings(v, setup));
  renderer.resize(request.width, request.height);
  const target = device.createTexture({ size: [request.width, request.height], format, usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC });
  const { domain } = setup.scene;
  const pose = { ...framingPose(domain.min, domain.max, setup.scene.camera.yaw, setup.scene.camera.pitch), ...request.camera };
  const encoder = device.createCommandEncoder();
  renderer.encode(encoder, target.createView(), {
    particles: sim.state,
    camera: new OrbitCamera(pose).matrices(request.width / request.height),
    domain: setup.params.domain,
    restDensity: setup.params.restDensity,
  });
  device.queue.submit([encoder.finish()]);
  const rgba = toBase64(await readTexture(device, target, 4));
  const result = { rgba, particles: sim.particleCount, simTime: request.steps * setup.params.timeStep, adapter: adapterLabel(gpu.adapterDescription) };
  target.destroy();
  renderer.destroy();
  sim.destroy();
  device.destroy();
  return result;
}
