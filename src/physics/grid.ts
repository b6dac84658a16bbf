import type { Box } from './vec.ts';

/**
 * The uniform grid of the neighbour search: cubic voxels of edge `cellSize` (= h, so that every
 * neighbour within h lies in the 3×3×3 voxels around a particle's own), covering the domain box.
 * Voxel (x, y, z) has the linear id x + nx·(y + ny·z), so the three voxels of a row along x are
 * contiguous in a sorted particle list. Positions outside the box are clamped to the border voxels:
 * clamping is monotone, so a neighbour within h is still at most one voxel away.
 */
export interface GridSpec {
  readonly origin: readonly [number, number, number];
  readonly cellSize: number;
  readonly dims: readonly [number, number, number];
  readonly cellCount: number;
}

export function gridForDomain(domain: Box, cellSize: number): GridSpec {
  if (!(cellSize > 0)) throw new RangeError(`grid cell size must be positive, got ${cellSize}`);
  const dims = [0, 1, 2].map((a) => Math.max(1, Math.ceil((domain.max[a] - domain.min[a]) / cellSize - 1e-9))) as [
    number,
    number,
    number,
  ];
  return { origin: [domain.min[0], domain.min[1], domain.min[2]], cellSize, dims, cellCount: dims[0] * dims[1] * dims[2] };
}

/** Voxel coordinate along one axis, clamped into the grid. */
export function cellCoord(x: number, axis: 0 | 1 | 2, grid: GridSpec): number {
  const c = Math.floor((x - grid.origin[axis]) / grid.cellSize);
  return Math.min(Math.max(c, 0), grid.dims[axis] - 1);
}

export function cellId(cx: number, cy: number, cz: number, grid: GridSpec): number {
  return cx + grid.dims[0] * (cy + grid.dims[1] * cz);
}
