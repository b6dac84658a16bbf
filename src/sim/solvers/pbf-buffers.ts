import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import { VEC4_BYTES } from '../constants.ts';
import { PBF_PARAMS } from '../uniforms.ts';
import type { SimResources } from '../stage.ts';

const STORAGE = GPUBufferUsage.STORAGE;

/**
 * What only PBF uses (built for PBF scenes only): the constraint iterations' positions, two
 * buffers they alternate between (each iteration reads one and writes the other), per particle in
 * sorted order the last multiplier, its density and the step's sum of multipliers (λ, ρ, Σλ), and
 * the uniforms.
 */
export class PbfBuffers {
  readonly positions: readonly [GPUBuffer, GPUBuffer];
  readonly multipliers: GPUBuffer;
  /** (ω, |ω|) per particle for the vorticity confinement (16 bytes a particle, made with the solver). */
  readonly vorticity: GPUBuffer;
  readonly params: GPUBuffer;

  constructor(
    private readonly registry: BufferRegistry,
    readonly count: number,
  ) {
    const positions = (which: string) => registry.create({ label: `pbf positions ${which}`, size: count * VEC4_BYTES, usage: STORAGE | GPUBufferUsage.COPY_SRC });
    this.positions = [positions('a'), positions('b')];
    // Also a vertex buffer: the pressure colour reads the step's pressure from its w.
    this.multipliers = registry.create({ label: 'pbf multipliers', size: count * VEC4_BYTES, usage: STORAGE | GPUBufferUsage.COPY_SRC | GPUBufferUsage.VERTEX });
    this.vorticity = registry.create({ label: 'pbf vorticity', size: count * VEC4_BYTES, usage: STORAGE });
    this.params = registry.create({ label: 'pbf params', size: PBF_PARAMS.size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
  }

  /**
   * Which of `positions` iteration k (0-based) reads and writes, for `iterations` in all: the
   * first reads the predicted positions (−1, the sorted state), then they alternate, a, b, a, …
   */
  static buffersOf(iteration: number): { read: -1 | 0 | 1; write: 0 | 1 } {
    const write = (iteration % 2) as 0 | 1;
    return { read: iteration === 0 ? -1 : ((1 - write) as 0 | 1), write };
  }

  /** The buffer (0: a, 1: b) that holds the positions after `iterations` iterations. */
  static finalOf(iterations: number): 0 | 1 {
    return PbfBuffers.buffersOf(iterations - 1).write;
  }

  destroy(): void {
    for (const b of [...this.positions, this.multipliers, this.vorticity, this.params]) this.registry.destroy(b);
  }
}

/** The PBF buffers of `r`, for a PBF pass (which the simulation binds only with them). */
export function pbfOf(r: SimResources): PbfBuffers {
  if (!(r.solver instanceof PbfBuffers)) throw new Error('a PBF pass was bound without the PBF buffers');
  return r.solver;
}
