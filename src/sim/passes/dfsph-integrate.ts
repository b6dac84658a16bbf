import type { GpuProfiler } from '../../gpu/profiler.ts';
import type { StepFeatures } from '../features.ts';
import { KernelVariants } from '../variants.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';
import { dfsphOf } from '../solvers/dfsph-buffers.ts';

type IntegrateFlags = { PISTON: boolean; BODIES: boolean };

/** DFSPH 4.0: positions from the density solve's velocities, the walls, the warm start kept (shaders/dfsph-integrate.wgsl). */
export class DfsphIntegratePass implements SimStage {
  readonly label = 'dfsph integrate';
  private resources?: SimResources;
  private readonly kernels: KernelVariants<IntegrateFlags>;

  private constructor(device: GPUDevice) {
    this.kernels = new KernelVariants(device, {
      label: 'dfsph integrate',
      shader: 'dfsph-integrate',
    });
  }

  static async create(device: GPUDevice, features: StepFeatures): Promise<DfsphIntegratePass> {
    const pass = new DfsphIntegratePass(device);
    await pass.setFeatures(features);
    return pass;
  }

  setFeatures(f: StepFeatures): Promise<void> {
    return this.kernels.select({ PISTON: f.piston, BODIES: f.bodies });
  }

  bind(r: SimResources): void {
    this.resources = r;
    const p = r.particles;
    const d = dfsphOf(r);
    this.kernels.bind({ params: r.params, packedPositions: p.packedPositions, velocities: p.current.velocities, positionsOut: p.current.positions, state: r.stepState, accumulated: d.accumulated, warmStart: d.warmStart });
    this.kernels.bindBodies(r.bodies?.group);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    computePass(encoder, this.label, profiler, (pass) => this.kernels.dispatch(pass, r.particles.count));
  }
}
