import type { GpuProfiler } from '../../gpu/profiler.ts';
import type { StepFeatures } from '../features.ts';
import { KernelVariants } from '../variants.ts';
import { PbfBuffers, pbfOf } from '../solvers/pbf-buffers.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

type VelocityFlags = { XSPH: boolean };

/**
 * PBF 4: velocities from the step's displacement, XSPH, and the new state written to `current` in
 * sorted order (shaders/pbf-velocity.wgsl); the sorted ids are copied after it, as the force pass does.
 */
export class PbfVelocityPass implements SimStage {
  readonly label = 'pbf velocity';
  private resources?: SimResources;
  private readonly kernels: KernelVariants<VelocityFlags>;
  /** The constraint iterations of the step (which position buffer holds their result). */
  iterations = 1;

  private constructor(device: GPUDevice, searchRadius: number) {
    this.kernels = new KernelVariants(device, { label: 'pbf velocity', shader: 'pbf-velocity', constants: { SEARCH_RADIUS: searchRadius } });
  }

  static async create(device: GPUDevice, features: StepFeatures, searchRadius: number): Promise<PbfVelocityPass> {
    const pass = new PbfVelocityPass(device, searchRadius);
    await pass.setFeatures(features);
    return pass;
  }

  setFeatures(f: StepFeatures): Promise<void> {
    return this.kernels.select({ XSPH: f.xsph });
  }

  bind(r: SimResources): void {
    this.resources = r;
    const p = r.particles;
    const b = pbfOf(r);
    const common = {
      params: r.params, predicted: p.sorted.positions, predictedVelocities: p.sorted.velocities, cellStart: r.grid.cellStart, neighbourList: p.neighbourList,
      state: r.stepState, multipliers: b.multipliers, pbf: b.params, positionsOut: p.current.positions, velocitiesOut: p.current.velocities,
    };
    this.kernels.bind(...b.positions.map((positions) => ({ ...common, positions })));
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    computePass(encoder, this.label, profiler, (pass) => this.kernels.dispatch(pass, r.particles.count, PbfBuffers.finalOf(this.iterations)));
    encoder.copyBufferToBuffer(r.particles.sorted.ids, 0, r.particles.current.ids, 0, r.particles.count * 4);
  }
}
