import { VEC4_BYTES } from './constants.ts';

/** The device cannot hold what was asked for; the message names the limit and the largest size that fits. */
export class CapacityError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'CapacityError';
  }
}

const MiB = (bytes: number) => `${(bytes / 2 ** 20).toFixed(0)} MiB`;

/** The largest storage buffer this device can create and bind. */
function largestBuffer(limits: GPUSupportedLimits): number {
  return Math.min(limits.maxStorageBufferBindingSize, limits.maxBufferSize);
}

/** Largest particle count whose buffers fit this device: the vec4 state buffers are the largest, 16 bytes a particle. */
export function maxParticleCount(limits: GPUSupportedLimits): number {
  return Math.floor(largestBuffer(limits) / VEC4_BYTES);
}

export function checkCapacity(limits: GPUSupportedLimits, particleCount: number, cellCount: number): void {
  if (!Number.isInteger(particleCount) || particleCount < 1)
    throw new CapacityError(`particle count must be a whole number ≥ 1, got ${particleCount}`);
  const limit = largestBuffer(limits);
  const which = limits.maxStorageBufferBindingSize <= limits.maxBufferSize ? 'maxStorageBufferBindingSize' : 'maxBufferSize';
  if (particleCount * VEC4_BYTES > limit)
    throw new CapacityError(
      `${particleCount.toLocaleString('en')} particles need ${MiB(particleCount * VEC4_BYTES)} per position buffer, ` +
        `but this device's ${which} is ${MiB(limit)}: at most ${maxParticleCount(limits).toLocaleString('en')} particles fit.`,
    );
  if ((cellCount + 1) * 4 > limit || cellCount >= 0xffffffff)
    throw new CapacityError(
      `the grid has ${cellCount.toLocaleString('en')} voxels (domain / smoothing radius), more than this device's ${which} ` +
        `of ${MiB(limit)} can index: use a larger smoothing radius or a smaller domain.`,
    );
}
