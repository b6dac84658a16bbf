import type { GpuProfiler } from '../../gpu/profiler.ts';
import type { StepFeatures } from '../features.ts';
import { ComputeKernel } from '../kernel.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';
import { pbfOf } from '../solvers/pbf-buffers.ts';

/**
 * PBF 5, vorticity confinement (shaders/pbf-vorticity.wgsl): the curl of the step's velocities,
 * then the confinement's velocity change. Encoded only while the feature is on (ε > 0): off, the
 * step has no such pass at all.
 */
export class PbfVorticityPass implements SimStage {
  readonly label = 'pbf vorticity';
  private resources?: SimResources;
  private enabled = false;

  private constructor(
    private readonly curl: ComputeKernel,
    private readonly confine: ComputeKernel,
  ) {}

  static async create(device: GPUDevice, features: StepFeatures, searchRadius: number): Promise<PbfVorticityPass> {
    const options = { label: 'pbf vorticity', shader: 'pbf-vorticity' } as const;
    const [curl, confine] = await Promise.all([
      ComputeKernel.create(device, { ...options, entryPoint: 'curl', constants: { SEARCH_RADIUS: searchRadius, CONFINE: 0 } }),
      ComputeKernel.create(device, { ...options, entryPoint: 'confine', constants: { SEARCH_RADIUS: searchRadius, CONFINE: 1 } }),
    ]);
    const pass = new PbfVorticityPass(curl, confine);
    await pass.setFeatures(features);
    return pass;
  }

  setFeatures(f: StepFeatures): Promise<void> {
    this.enabled = f.vorticity;
    return Promise.resolve();
  }

  bind(r: SimResources): void {
    this.resources = r;
    const p = r.particles;
    const b = pbfOf(r);
    const buffers = {
      params: r.params, positions: p.current.positions, velocities: p.current.velocities, cellStart: r.grid.cellStart, neighbourList: p.neighbourList,
      state: r.stepState, multipliers: b.multipliers, pbf: b.params, vorticity: b.vorticity,
    };
    this.curl.bind(buffers);
    this.confine.bind(buffers);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    if (!this.enabled) return;
    const n = this.resources!.particles.count;
    computePass(encoder, this.label, profiler, (pass) => {
      this.curl.dispatch(pass, n);
      this.confine.dispatch(pass, n);
    });
  }
}
