import type { GpuProfiler } from '../../gpu/profiler.ts';
import { KernelVariants } from '../variants.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';
import { BODY_TABLE_BYTES } from '../uniforms.ts';

/**
 * The bodies' step (shaders/body-integrate.wgsl, one workgroup): force and torque summed per body,
 * integration, contact; then the new table is copied into the uniform the fluid's passes read.
 */
export class BodyIntegratePass implements SimStage {
  readonly label = 'body integrate';
  private resources?: SimResources;
  private readonly kernels: KernelVariants<{ BODIES: boolean }>;

  private constructor(device: GPUDevice) {
    this.kernels = new KernelVariants(device, { label: 'body integrate', shader: 'body-integrate' });
  }

  static async create(device: GPUDevice): Promise<BodyIntegratePass> {
    const pass = new BodyIntegratePass(device);
    await pass.kernels.select({ BODIES: true });
    return pass;
  }

  bind(r: SimResources): void {
    this.resources = r;
    const b = r.bodies;
    if (!b) return;
    this.kernels.bind({ params: r.params, state: r.stepState, forces: b.forces, bodyStates: b.states });
    this.kernels.bindBodies(b.group);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const b = this.resources?.bodies;
    if (!b) return;
    // One workgroup: WORKGROUP_SIZE threads.
    computePass(encoder, this.label, profiler, (pass) => this.kernels.dispatch(pass, 1));
    encoder.copyBufferToBuffer(b.states, 0, b.table, 0, BODY_TABLE_BYTES);
  }
}
