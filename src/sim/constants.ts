/**
 * Sizes shared by the shaders (as `override` constants) and the host (dispatch sizes): each number
 * is defined here only and handed to the pipeline's `constants`.
 */

/** Threads per workgroup of the 1-D simulation passes (WORKGROUP_SIZE in shaders/common.wgsl). */
export const WORKGROUP_SIZE = 64;

/** Values one thread scans serially in the prefix sum (CHUNK in shaders/prefix-sum.wgsl). */
export const SCAN_CHUNK = 128;

/**
 * Voxels per smoothing radius of the GPU grid (SEARCH_RADIUS in shaders/density.wgsl and
 * forces.wgsl): with voxels of h/2 the neighbour loops visit the 5 × 5 × 5 voxels around a
 * particle, 125·(h/2)³ = 15.6 h³ of candidates against 27 h³ with voxels of h (42 % fewer), for 8×
 * the voxels to count and scan. Chosen by measurement (docs/performance.md).
 */
export const CELLS_PER_H = 2;

/** Bytes per particle of each vec4 state buffer (position, velocity). */
export const VEC4_BYTES = 16;
