import type { GpuProfiler } from '../../gpu/profiler.ts';
import type { StepFeatures } from '../features.ts';
import { KernelVariants } from '../variants.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

type PredictFlags = { INTERACTION: boolean };

/** PBF 1: v* = v + dt (g + push), x* = x + dt v*, in `current`, before the grid is built (shaders/pbf-predict.wgsl). */
export class PbfPredictPass implements SimStage {
  readonly label = 'pbf predict';
  private resources?: SimResources;
  private readonly kernels: KernelVariants<PredictFlags>;

  private constructor(device: GPUDevice) {
    this.kernels = new KernelVariants(device, { label: 'pbf predict', shader: 'pbf-predict' });
  }

  static async create(device: GPUDevice, features: StepFeatures): Promise<PbfPredictPass> {
    const pass = new PbfPredictPass(device);
    await pass.setFeatures(features);
    return pass;
  }

  setFeatures(f: StepFeatures): Promise<void> {
    return this.kernels.select({ INTERACTION: f.interaction });
  }

  bind(r: SimResources): void {
    this.resources = r;
    const { current } = r.particles;
    this.kernels.bind({ params: r.params, positions: current.positions, velocities: current.velocities, state: r.stepState });
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    computePass(encoder, this.label, profiler, (pass) => this.kernels.dispatch(pass, r.particles.count));
  }
}
