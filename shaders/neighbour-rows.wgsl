// Shared by the neighbour loops (density, forces), which bind `cellStart`.
//
// A particle's search works in voxel units from the grid origin, set up once per particle, so that
// a row costs a square root, two floors and two loads — no division and no re-derived bounds (the
// rows had been a third of the density pass on SwiftShader; density ×0.8 with this set-up,
// bench/results/ab-row-search-*.md).
struct RowSearch {
  q: vec3f,       // the particle's position in voxels from the grid origin
  reach2: f32,    // (h / cellSize)²: the search radius in voxels, squared
  cell: vec3i,    // the particle's voxel
  xFirst: i32,    // the voxels of a row the search may visit: cell.x ± SEARCH_RADIUS within the grid
  xLast: i32,
}

fn rowSearch(p: vec3f) -> RowSearch {
  // The same division as cellCoords, so floor(q) is the particle's voxel.
  let q = (p - params.gridOrigin) / params.cellSize;
  let c = cellCoords(p);
  let reach = params.h / params.cellSize;
  return RowSearch(q, reach * reach, c, max(c.x - SEARCH_RADIUS, 0), min(c.x + SEARCH_RADIUS, i32(params.gridDims.x) - 1));
}

// Squared distance, in voxels, from coordinate v to the slab of voxels [k, k + 1) along one axis.
fn slabDistance2(v: f32, k: i32) -> f32 {
  let d = max(max(f32(k) - v, v - f32(k + 1)), 0.0);
  return d * d;
}

// The sorted slots [first, last) of the row of voxels (·, y, z) that can hold neighbours: the row
// is skipped when its y-z square lies farther than h, and otherwise cut to the voxels within
// √(h² − dy² − dz²) along x — the sphere, not the cube, of candidates. dz2 = slabDistance2(q.z, z),
// hoisted by the caller out of its y loop. (first = last: nothing to visit.)
fn rowRange(s: RowSearch, y: i32, z: i32, dz2: f32) -> vec2u {
  let rest = s.reach2 - slabDistance2(s.q.y, y) - dz2;
  if (rest <= 0.0) { return vec2u(0u); }
  let reach = sqrt(rest);
  let x0 = clamp(i32(floor(s.q.x - reach)), s.xFirst, s.xLast);
  let x1 = clamp(i32(floor(s.q.x + reach)), s.xFirst, s.xLast);
  let row = params.gridDims.x * (u32(y) + params.gridDims.y * u32(z));
  return vec2u(cellStart[row + u32(x0)], cellStart[row + u32(x1) + 1u]);
}
