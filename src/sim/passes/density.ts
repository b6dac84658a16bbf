import type { GpuProfiler } from '../../gpu/profiler.ts';
import type { StepFeatures } from '../features.ts';
import { KernelVariants } from '../variants.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

type DensityFlags = { GHOST_WALLS: boolean; PISTON: boolean };

/** 2.0 Density by poly6 over the 27 voxels around each particle (plus the ghost walls when used). */
export class DensityPass implements SimStage {
  readonly label = 'density';
  private resources?: SimResources;
  private readonly kernels: KernelVariants<DensityFlags>;

  private constructor(device: GPUDevice) {
    this.kernels = new KernelVariants(device, {
      label: 'density',
      shader: 'density',
      bindings: ['uniform', 'read-only-storage', 'read-only-storage', 'storage', 'storage', 'uniform'],
    });
  }

  static async create(device: GPUDevice, features: StepFeatures): Promise<DensityPass> {
    const pass = new DensityPass(device);
    await pass.setFeatures(features);
    return pass;
  }

  setFeatures(f: StepFeatures): Promise<void> {
    return this.kernels.select({ GHOST_WALLS: f.ghostWalls, PISTON: f.piston && f.ghostWalls });
  }

  bind(r: SimResources): void {
    this.resources = r;
    this.kernels.bind([r.params, r.particles.sorted.positions, r.grid.cellStart, r.particles.density, r.stepState, r.walls]);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    computePass(encoder, this.label, profiler, (pass) => this.kernels.dispatch(pass, r.particles.count));
  }
}
