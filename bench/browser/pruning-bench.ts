/**
 * In-page half of `npm run bench:pruning`: GPU ms per step and per frame of each scene at its
 * defaults, with the pruning on (what the scene does not use is left out) and off (every term and
 * pass compiled in and run at zero strength).
 */
import { acquireGpu, adapterLabel } from '../../src/gpu/device.ts';
import { GpuProfiler } from '../../src/gpu/profiler.ts';
import { OrbitCamera, framingPose } from '../../src/render/camera.ts';
import { Renderer } from '../../src/render/renderer.ts';
import { SCENES } from '../../src/scenes/catalog.ts';
import { buildScene, sceneDefaults } from '../../src/scenes/setup.ts';
import type { SceneId } from '../../src/scenes/types.ts';
import { Simulation } from '../../src/sim/simulation.ts';

export interface PruningPoint {
  scene: SceneId;
  particles: number;
  prune: boolean;
  stepMs: number;
  frameMs: number;
  passes: Record<string, number>;
}

const median = (v: number[]) => [...v].sort((a, b) => a - b)[v.length >> 1];

export async function runPruningBenchmark(config: { particles: number; width: number; height: number; samples: number }): Promise<{ adapter: string; points: PruningPoint[] }> {
  const gpu = await acquireGpu(navigator.gpu);
  const { device } = gpu;
  const profiler = new GpuProfiler(device);
  const target = device.createTexture({ size: [config.width, config.height], format: 'rgba8unorm', usage: GPUTextureUsage.RENDER_ATTACHMENT });
  const points: PruningPoint[] = [];
  for (const id of Object.keys(SCENES) as SceneId[]) {
    const v = { ...sceneDefaults(id), particles: config.particles };
    const setup = buildScene(id, v);
    for (const prune of [true, false]) {
      const sim = await Simulation.create(device, { params: setup.params, positions: setup.positions, interaction: SCENES[id].interaction && v.interaction, prune });
      const renderer = await Renderer.create(device, 'rgba8unorm', {
        view: v.view,
        colorMode: v.color,
        smoothingIterations: v.iterations,
        particleRadius: v.radius * setup.params.particleSpacing,
        absorption: v.absorption,
        prune,
      });
      renderer.resize(config.width, config.height);
      const { domain } = setup.scene;
      const camera = new OrbitCamera(framingPose(domain.min, domain.max, setup.scene.camera.yaw, setup.scene.camera.pitch)).matrices(config.width / config.height);
      sim.step(20);
      const steps: number[] = [], frames: number[] = [];
      const perPass = new Map<string, number[]>();
      for (let s = 0; s < config.samples; s++) {
        profiler.begin();
        const encoder = device.createCommandEncoder();
        sim.encodeStep(encoder, profiler);
        renderer.encode(encoder, target.createView(), { particles: sim.state, camera, domain: setup.params.domain, restDensity: setup.params.restDensity }, profiler);
        profiler.resolve(encoder);
        device.queue.submit([encoder.finish()]);
        const timings = (await profiler.collect()) ?? [];
        const stepLabels = new Set(sim.passLabels);
        steps.push(timings.filter((t) => stepLabels.has(t.label)).reduce((a, t) => a + t.ms, 0));
        frames.push(timings.reduce((a, t) => a + t.ms, 0));
        for (const t of timings) perPass.set(t.label, [...(perPass.get(t.label) ?? []), t.ms]);
      }
      const point = { scene: id, particles: sim.particleCount, prune, stepMs: median(steps), frameMs: median(frames), passes: Object.fromEntries([...perPass].map(([k, x]) => [k, median(x)])) };
      points.push(point);
      console.log(`bench: ${id} ${prune ? 'pruned' : 'full'}: step ${point.stepMs.toFixed(2)} ms, frame ${point.frameMs.toFixed(2)} ms`);
      renderer.destroy();
      sim.destroy();
    }
  }
  target.destroy();
  profiler.destroy();
  device.destroy();
  return { adapter: adapterLabel(gpu.adapterDescription), points };
}
