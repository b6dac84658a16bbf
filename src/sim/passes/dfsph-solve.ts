import type { GpuProfiler } from '../../gpu/profiler.ts';
import { MIN_DENSITY_ITERATIONS, MIN_DIVERGENCE_ITERATIONS } from '../../physics/dfsph.ts';
import type { StepFeatures } from '../features.ts';
import { ComputeKernel } from '../kernel.ts';
import { KernelVariants } from '../variants.ts';
import { SOLVE_CONTROL_BYTES, dfsphOf } from '../solvers/dfsph-buffers.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

type ErrorFlags = { GHOST_WALLS: boolean; PISTON: boolean; BODIES: boolean };

/**
 * One of DFSPH's two solves (Bender & Koschier 2017, Algorithms 2 and 3), on the GPU without a
 * readback, armed by the factor pass (dfsph-factor.wgsl, which also applies the divergence solve's
 * warm start): the density solve's warm start, then `iterations` times
 * (src/sim/solvers/dfsph-budget.ts: what the recent steps needed, at most the user's maximum)
 *   error (dfsph-error.wgsl) → check (dfsph-check.wgsl) → correction (dfsph-apply.wgsl),
 * and a last error and check. The error and correction passes are dispatched indirectly from the
 * solve's control, which the check zeroes once the mean error is below the tolerance: the
 * iterations left do nothing.
 * - 'divergence': Dρ/Dt → 0 on the velocities at the start of the step (packedVelocities);
 * - 'density': ρ* → ρ0 on the predicted velocities v* (current.velocities, written by the force
 *   pass in DFSPH's non-pressure mode).
 */
export class DfsphSolvePass implements SimStage {
  readonly label: string;
  private resources?: SimResources;
  private readonly error: KernelVariants<ErrorFlags>;
  private readonly apply: KernelVariants<{ BODIES: boolean }>;
  /** The density solve's warm start (the divergence solve's is the factor pass's). */
  private readonly warm?: KernelVariants<{ BODIES: boolean }>;

  private constructor(
    device: GPUDevice,
    readonly solve: 'divergence' | 'density',
    searchRadius: number,
    private readonly check: ComputeKernel,
  ) {
    this.label = `${solve} solve`;
    const density = solve === 'density' ? 1 : 0;
    this.error = new KernelVariants(device, {
      label: `${solve} error`,
      shader: 'dfsph-error',
      constants: { SEARCH_RADIUS: searchRadius, DENSITY_SOLVE: density },
    });
    const correction = (warm: number) =>
      new KernelVariants<{ BODIES: boolean }>(device, {
        label: warm ? `${solve} warm start` : `${solve} correction`,
        shader: 'dfsph-apply',
        constants: { SEARCH_RADIUS: searchRadius, DENSITY_SOLVE: density, WARM_START: warm },
      });
    this.apply = correction(0);
    if (solve === 'density') this.warm = correction(1);
  }

  static async create(device: GPUDevice, solve: 'divergence' | 'density', features: StepFeatures, searchRadius: number): Promise<DfsphSolvePass> {
    const constants = { DENSITY_SOLVE: solve === 'density' ? 1 : 0, MIN_ITERATIONS: solve === 'density' ? MIN_DENSITY_ITERATIONS : MIN_DIVERGENCE_ITERATIONS };
    const options = { shader: 'dfsph-check', constants } as const;
    const check = await ComputeKernel.create(device, { ...options, label: `${solve} check`, entryPoint: 'check' });
    const pass = new DfsphSolvePass(device, solve, searchRadius, check);
    await pass.setFeatures(features);
    return pass;
  }

  setFeatures(f: StepFeatures): Promise<void> {
    const bodies = { BODIES: f.bodies };
    return Promise.all([this.error.select({ GHOST_WALLS: f.ghostWalls, PISTON: f.piston && f.ghostWalls, ...bodies }), this.apply.select(bodies), this.warm?.select(bodies)]).then(() => undefined);
  }

  /** Corrections encoded per step (re-read at every encode, so a new budget needs no rebuild). */
  iterations = 0;

  bind(r: SimResources): void {
    this.resources = r;
    const p = r.particles;
    const d = dfsphOf(r);
    const velocities = this.solve === 'divergence' ? p.packedVelocities : p.current.velocities;
    const loop = { params: r.params, packedPositions: p.packedPositions, cellStart: r.grid.cellStart, neighbourList: p.neighbourList };
    this.error.bind({ ...loop, state: r.stepState, factors: d.factors, velocities, stiffness: d.stiffness, errors: d.errors, dfsph: d.params, accumulated: d.accumulated });
    this.error.bindWalls(r.walls);
    for (const kernels of [this.error, this.apply, this.warm]) kernels?.bindBodies(r.bodies?.group);
    const correction = { ...loop, factors: d.factors, stiffness: d.stiffness, velocities, accumulated: d.accumulated };
    this.apply.bind(correction);
    this.warm?.bind(correction);
    this.check.bind({ params: r.params, dfsph: d.params, errors: d.errors, control: d.control, state: r.stepState });
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const r = this.resources!;
    const control = dfsphOf(r).control;
    const offset = this.solve === 'density' ? SOLVE_CONTROL_BYTES : 0;
    const n = r.particles.count;
    computePass(encoder, this.label, profiler, (pass) => {
      this.warm?.dispatch(pass, n);
      for (let k = 0; k <= this.iterations; k++) {
        this.error.dispatchIndirect(pass, control, offset);
        this.check.dispatch(pass, 1);
        if (k < this.iterations) this.apply.dispatchIndirect(pass, control, offset);
      }
    });
  }
}
