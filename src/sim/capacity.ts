import { VEC4_BYTES } from './constants.ts';

/** The device cannot hold what was asked for; the message names the limit and the largest size that fits. */
export class CapacityError extends Error {
  constructor(
    message: string,
    /** The most particles this device holds, where the particle count is what does not fit. */
    readonly fits?: number,
  ) {
    super(message);
    this.name = 'CapacityError';
  }
}

const MiB = (bytes: number) => `${(bytes / 2 ** 20).toFixed(0)} MiB`;

/** The largest storage buffer this device can create and bind. */
function largestBuffer(limits: GPUSupportedLimits): number {
  return Math.min(limits.maxStorageBufferBindingSize, limits.maxBufferSize);
}

/**
 * Bytes per particle of the largest per-particle buffer: the neighbour list (4 bytes × its stride)
 * or, with a short list, the vec4 state buffers (16 bytes).
 */
function largestPerParticle(neighbourStride: number): { bytes: number; what: string } {
  return 4 * neighbourStride > VEC4_BYTES ? { bytes: 4 * neighbourStride, what: 'neighbour list' } : { bytes: VEC4_BYTES, what: 'position buffer' };
}

/** Largest particle count whose buffers fit this device (with a neighbour list of this stride). */
export function maxParticleCount(limits: GPUSupportedLimits, neighbourStride = 1): number {
  return Math.floor(largestBuffer(limits) / largestPerParticle(neighbourStride).bytes);
}

export function checkCapacity(limits: GPUSupportedLimits, particleCount: number, cellCount: number, neighbourStride = 1): void {
  if (!Number.isInteger(particleCount) || particleCount < 1)
    throw new CapacityError(`particle count must be a whole number ≥ 1, got ${particleCount}`);
  const limit = largestBuffer(limits);
  const which = limits.maxStorageBufferBindingSize <= limits.maxBufferSize ? 'maxStorageBufferBindingSize' : 'maxBufferSize';
  const largest = largestPerParticle(neighbourStride);
  if (particleCount * largest.bytes > limit)
    throw new CapacityError(
      `${particleCount.toLocaleString('en')} particles need ${MiB(particleCount * largest.bytes)} for their ${largest.what}, ` +
        `but this device's ${which} is ${MiB(limit)}: at most ${maxParticleCount(limits, neighbourStride).toLocaleString('en')} particles fit ` +
        `(fewer at a larger smoothing radius, whose longer neighbour lists take more memory).`,
      maxParticleCount(limits, neighbourStride),
    );
  if ((cellCount + 1) * 4 > limit || cellCount >= 0xffffffff)
    throw new CapacityError(
      `the grid has ${cellCount.toLocaleString('en')} voxels (domain / smoothing radius), more than this device's ${which} ` +
        `of ${MiB(limit)} can index: use a larger smoothing radius or a smaller domain.`,
    );
}
