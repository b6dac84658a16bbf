/**
 * Sizes shared by the shaders (as `override` constants) and the host (dispatch sizes): each number
 * is defined here only and handed to the pipeline's `constants`.
 */

/** Threads per workgroup of the 1-D simulation passes (WORKGROUP_SIZE in shaders/common.wgsl). */
export const WORKGROUP_SIZE = 64;

/** Values one thread scans serially in the prefix sum (CHUNK in shaders/prefix-sum.wgsl). */
export const SCAN_CHUNK = 128;

/** Bytes per particle of each vec4 state buffer (position, velocity). */
export const VEC4_BYTES = 16;
