import type { GpuProfiler } from '../../gpu/profiler.ts';
import type { StepFeatures } from '../features.ts';
import { KernelVariants } from '../variants.ts';
import { PbfBuffers, pbfOf } from '../solvers/pbf-buffers.ts';
import { computePass, type SimResources, type SimStage } from '../stage.ts';

type WallFlags = { GHOST_WALLS: boolean; PISTON: boolean };
type LambdaFlags = WallFlags & { FIRST_ITERATION: boolean };
type CorrectFlags = WallFlags & { ARTIFICIAL_PRESSURE: boolean };

/**
 * PBF 2–3, the density constraint (Macklin & Müller 2013, Algorithm 1, lines 8–19): `iterations`
 * times the multipliers λ (shaders/pbf-lambda.wgsl) then the position corrections
 * (shaders/pbf-correct.wgsl), at the predicted positions' neighbour list. The iterations alternate
 * between two position buffers (PbfBuffers.buffersOf); a fixed count, as in the paper: nothing to
 * check, nothing read back.
 */
export class PbfSolvePass implements SimStage {
  readonly label = 'pbf constraint';
  private resources?: SimResources;
  private readonly lambda: KernelVariants<LambdaFlags>;
  /** The first iteration's, which starts the step's sum of λ. */
  private readonly firstLambda: KernelVariants<LambdaFlags>;
  private readonly correct: KernelVariants<CorrectFlags>;
  /** Constraint iterations per step (PbfSettings.iterations; set by the simulation). */
  iterations = 1;

  private constructor(device: GPUDevice, searchRadius: number) {
    const constants = { SEARCH_RADIUS: searchRadius };
    this.lambda = new KernelVariants(device, { label: 'pbf lambda', shader: 'pbf-lambda', constants });
    this.firstLambda = new KernelVariants(device, { label: 'pbf lambda', shader: 'pbf-lambda', constants });
    this.correct = new KernelVariants(device, { label: 'pbf correct', shader: 'pbf-correct', constants });
  }

  static async create(device: GPUDevice, features: StepFeatures, searchRadius: number): Promise<PbfSolvePass> {
    const pass = new PbfSolvePass(device, searchRadius);
    await pass.setFeatures(features);
    return pass;
  }

  setFeatures(f: StepFeatures): Promise<void> {
    const walls = { GHOST_WALLS: f.ghostWalls, PISTON: f.piston, BODIES: f.bodies };
    return Promise.all([
      this.firstLambda.select({ ...walls, FIRST_ITERATION: true }),
      this.lambda.select({ ...walls, FIRST_ITERATION: false }),
      this.correct.select({ ...walls, ARTIFICIAL_PRESSURE: f.artificialPressure }),
    ]).then(() => undefined);
  }

  bind(r: SimResources): void {
    this.resources = r;
    const p = r.particles;
    const b = pbfOf(r);
    const loop = { params: r.params, cellStart: r.grid.cellStart, neighbourList: p.neighbourList, state: r.stepState, pbf: b.params };
    // Bind group g reads sorted.positions (g = 0), a (1) or b (2); the correction writes the other.
    const sources = [p.sorted.positions, b.positions[0], b.positions[1]];
    const targets = [b.positions[0], b.positions[1], b.positions[0]];
    for (const lambda of [this.firstLambda, this.lambda]) {
      lambda.bind(...sources.map((positions) => ({ ...loop, positions, multipliers: b.multipliers, predictedDensity: p.density })));
      lambda.bindWalls(r.walls);
      lambda.bindBodies(r.bodies?.group);
    }
    this.correct.bind(...sources.map((positions, g) => ({ ...loop, positions, multipliers: b.multipliers, positionsOut: targets[g] })));
    this.correct.bindWalls(r.walls);
    this.correct.bindBodies(r.bodies?.group);
  }

  encode(encoder: GPUCommandEncoder, profiler?: GpuProfiler): void {
    const n = this.resources!.particles.count;
    computePass(encoder, this.label, profiler, (pass) => {
      for (let k = 0; k < this.iterations; k++) {
        const group = PbfBuffers.buffersOf(k).read + 1;
        (k === 0 ? this.firstLambda : this.lambda).dispatch(pass, n, group);
        this.correct.dispatch(pass, n, group);
      }
    });
  }
}
