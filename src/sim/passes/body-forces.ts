import type { GpuProfiler } from '../../gpu/profiler.ts';
import type { StepFeatures } from '../features.ts';
import { KernelVariants } from '../variants.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

const SOLVER_INDEX = { wcsph: 0, dfsph: 1, pbf: 2 } as const;

/** The fluid's pressure and friction force on each boundary particle of the bodies (shaders/body-forces.wgsl). */
export class BodyForcesPass implements SimStage {
  readonly label = 'body forces';
  private resources?: SimResources;
  private readonly kernels: KernelVariants<{ BODIES: boolean; FRICTION: boolean }>;

  private constructor(device: GPUDevice, features: StepFeatures, searchRadius: number) {
    this.kernels = new KernelVariants(device, { label: 'body forces', shader: 'body-forces', constants: { SOLVER: SOLVER_INDEX[features.solver], SEARCH_RADIUS: searchRadius } });
  }

  /** searchRadius: voxels of the fluid's grid searched on each side (its voxels per h). */
  static async create(device: GPUDevice, features: StepFeatures, searchRadius: number): Promise<BodyForcesPass> {
    const pass = new BodyForcesPass(device, features, searchRadius);
    await pass.kernels.select({ BODIES: true, FRICTION: features.solver !== 'pbf' });
    return pass;
  }

  bind(r: SimResources): void {
    this.resources = r;
    const b = r.bodies;
    if (!b) return;
    const p = r.particles;
    this.kernels.bind({ params: r.params, packedPositions: p.packedPositions, packedVelocities: p.packedVelocities, cellStart: r.grid.cellStart, state: r.stepState, pressureWords: b.pressure, forces: b.forces });
    this.kernels.bindBodies(b.group);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const b = this.resources?.bodies;
    if (!b) return;
    computePass(encoder, this.label, profiler, (pass) => this.kernels.dispatch(pass, b.particleCount));
  }
}
