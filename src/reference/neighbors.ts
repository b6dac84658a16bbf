import { cellCoord, cellId, type GridSpec } from '../physics/grid.ts';

/**
 * Uniform-grid neighbour search on the CPU, the same algorithm as the GPU passes of the same names:
 * gridInsert (voxel id per particle) → gridSort (counting sort by voxel id, ties by particle id)
 * → gridIndex (start of each voxel's run) → query the 3×3×3 voxels around each particle.
 */
export interface SortedGrid {
  /** Voxel id of each particle. */
  readonly cellOf: Int32Array;
  /** Particle ids sorted by voxel id (and by particle id inside a voxel). */
  readonly sortedIds: Int32Array;
  /** cellStart[c] .. cellStart[c + 1] is voxel c's run in sortedIds; length cellCount + 1. */
  readonly cellStart: Int32Array;
}

/** Neighbour lists in compressed-row form: particle i's neighbours are indices[offsets[i] .. offsets[i+1]]. */
export interface NeighborLists {
  readonly offsets: Int32Array;
  readonly indices: Int32Array;
}

export function gridInsert(position: Float64Array, count: number, grid: GridSpec): Int32Array {
  const cellOf = new Int32Array(count);
  for (let i = 0; i < count; i++) {
    cellOf[i] = cellId(
      cellCoord(position[3 * i], 0, grid),
      cellCoord(position[3 * i + 1], 1, grid),
      cellCoord(position[3 * i + 2], 2, grid),
      grid,
    );
  }
  return cellOf;
}

/** Counting sort by voxel id; scanning particles in id order makes it stable (ties by particle id). */
export function gridSort(cellOf: Int32Array, grid: GridSpec): SortedGrid {
  const cellStart = new Int32Array(grid.cellCount + 1);
  for (let i = 0; i < cellOf.length; i++) cellStart[cellOf[i] + 1]++;
  for (let c = 0; c < grid.cellCount; c++) cellStart[c + 1] += cellStart[c];
  const fill = cellStart.slice(0, grid.cellCount);
  const sortedIds = new Int32Array(cellOf.length);
  for (let i = 0; i < cellOf.length; i++) sortedIds[fill[cellOf[i]]++] = i;
  return { cellOf, sortedIds, cellStart };
}

/** Particles j with |x_i − x_j|² < radius² (i itself included), from the 27 voxels around i's own. */
export function findNeighbors(position: Float64Array, count: number, grid: GridSpec, radius: number): NeighborLists {
  const sorted = gridSort(gridInsert(position, count, grid), grid);
  const r2max = radius * radius;
  const [nx, ny, nz] = grid.dims;
  const offsets = new Int32Array(count + 1);
  const found: number[] = [];
  for (let i = 0; i < count; i++) {
    const xi = position[3 * i], yi = position[3 * i + 1], zi = position[3 * i + 2];
    const cx = cellCoord(xi, 0, grid), cy = cellCoord(yi, 1, grid), cz = cellCoord(zi, 2, grid);
    for (let z = Math.max(cz - 1, 0); z <= Math.min(cz + 1, nz - 1); z++)
      for (let y = Math.max(cy - 1, 0); y <= Math.min(cy + 1, ny - 1); y++) {
        // The voxels x−1 .. x+1 of one row are contiguous in the sorted list: one range, not three.
        const first = cellId(Math.max(cx - 1, 0), y, z, grid);
        const last = cellId(Math.min(cx + 1, nx - 1), y, z, grid);
        for (let s = sorted.cellStart[first]; s < sorted.cellStart[last + 1]; s++) {
          const j = sorted.sortedIds[s];
          const dx = xi - position[3 * j], dy = yi - position[3 * j + 1], dz = zi - position[3 * j + 2];
          if (dx * dx + dy * dy + dz * dz < r2max) found.push(j);
        }
      }
    offsets[i + 1] = found.length;
  }
  return { offsets, indices: Int32Array.from(found) };
}

/** O(N²) neighbour lists, the check for findNeighbors. */
export function bruteForceNeighbors(position: Float64Array, count: number, radius: number): NeighborLists {
  const r2max = radius * radius;
  const offsets = new Int32Array(count + 1);
  const found: number[] = [];
  for (let i = 0; i < count; i++) {
    for (let j = 0; j < count; j++) {
      const dx = position[3 * i] - position[3 * j];
      const dy = position[3 * i + 1] - position[3 * j + 1];
      const dz = position[3 * i + 2] - position[3 * j + 2];
      if (dx * dx + dy * dy + dz * dz < r2max) found.push(j);
    }
    offsets[i + 1] = found.length;
  }
  return { offsets, indices: Int32Array.from(found) };
}
