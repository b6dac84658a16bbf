import type { GpuProfiler } from '../../gpu/profiler.ts';
import { ComputeKernel } from '../kernel.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

/** Advances the GPU-side piston clock at the end of a step (only in scenes with a piston). */
export class AdvanceTimePass implements SimStage {
  readonly label = 'advance-time';

  private constructor(private readonly kernel: ComputeKernel) {}

  static async create(device: GPUDevice): Promise<AdvanceTimePass> {
    return new AdvanceTimePass(await ComputeKernel.create(device, { label: 'advance-time', shader: 'advance-time', bindings: ['uniform', 'storage'] }));
  }

  bind(r: SimResources): void {
    this.kernel.bind([r.params, r.stepState]);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    computePass(encoder, this.label, profiler, (pass) => this.kernel.dispatch(pass, 1));
  }
}
