import type { GpuProfiler } from '../../gpu/profiler.ts';
import type { StepFeatures } from '../features.ts';
import { KernelVariants } from '../variants.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

type DensityFlags = { GHOST_WALLS: boolean; PISTON: boolean; CUBIC_KERNEL: boolean; BODIES: boolean };

/** 2.0 Density by poly6 (the cubic spline with DFSPH, src/physics/kernels.ts) over the voxels within h of each particle (27 of h or 125 of h/2), plus the ghost walls when used. */
export class DensityPass implements SimStage {
  readonly label = 'density';
  private resources?: SimResources;
  private readonly kernels: KernelVariants<DensityFlags>;

  private constructor(device: GPUDevice, searchRadius: number) {
    this.kernels = new KernelVariants(device, {
      label: 'density',
      shader: 'density',
      constants: { SEARCH_RADIUS: searchRadius },
    });
  }

  /** searchRadius: voxels searched on each side (the grid's voxels per h). */
  static async create(device: GPUDevice, features: StepFeatures, searchRadius: number): Promise<DensityPass> {
    const pass = new DensityPass(device, searchRadius);
    await pass.setFeatures(features);
    return pass;
  }

  setFeatures(f: StepFeatures): Promise<void> {
    return this.kernels.select({ GHOST_WALLS: f.ghostWalls, PISTON: f.piston && f.ghostWalls, CUBIC_KERNEL: f.solver === 'dfsph', BODIES: f.bodies });
  }

  bind(r: SimResources): void {
    this.resources = r;
    const p = r.particles;
    this.kernels.bind({ params: r.params, positions: p.sorted.positions, cellStart: r.grid.cellStart, density: p.density, state: r.stepState, velocities: p.sorted.velocities, packedPositions: p.packedPositions, packedVelocities: p.packedVelocities, neighbourList: p.neighbourList });
    this.kernels.bindWalls(r.walls);
    this.kernels.bindBodies(r.bodies?.group);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    computePass(encoder, this.label, profiler, (pass) => this.kernels.dispatch(pass, r.particles.count));
  }
}
