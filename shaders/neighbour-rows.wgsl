// Shared by the neighbour loops (density, forces), which bind `cellStart`.

// The sorted slots [first, last) of the row of voxels (·, y, z) that can hold neighbours of a
// particle at p: the row is skipped when its y-z square lies farther than h, and otherwise cut to
// the voxels within √(h² − dy² − dz²) of p along x — the sphere, not the cube, of candidates.
// (first = last: nothing to visit.)
fn rowRange(p: vec3f, y: i32, z: i32, cx: i32) -> vec2u {
  let cs = params.cellSize;
  let lo = params.gridOrigin + vec3f(0.0, f32(y) * cs, f32(z) * cs);
  let dy = max(max(lo.y - p.y, p.y - (lo.y + cs)), 0.0);
  let dz = max(max(lo.z - p.z, p.z - (lo.z + cs)), 0.0);
  let rest = params.h2 - dy * dy - dz * dz;
  if (rest <= 0.0) { return vec2u(0u); }
  let reach = sqrt(rest);
  let last = i32(params.gridDims.x) - 1;
  let x0 = clamp(i32(floor((p.x - reach - params.gridOrigin.x) / cs)), max(cx - SEARCH_RADIUS, 0), min(cx + SEARCH_RADIUS, last));
  let x1 = clamp(i32(floor((p.x + reach - params.gridOrigin.x) / cs)), max(cx - SEARCH_RADIUS, 0), min(cx + SEARCH_RADIUS, last));
  return vec2u(cellStart[cellIndex(vec3i(x0, y, z))], cellStart[cellIndex(vec3i(x1, y, z)) + 1u]);
}
