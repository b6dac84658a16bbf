// Shared by the loops that run after the density pass over a particle's neighbours (forces, the
// DFSPH passes), which bind `neighbourList` and `cellStart`. Each such pass defines
//   struct Particle { x: vec3f, … }       what the pair terms need of particle i,
//   struct PairSums { … }                 what they add up,
//   fn addPair(sums: ptr<function, PairSums>, me: Particle, j: u32)
// and calls forEachNeighbour. addPair must test r < h and r > 0 itself: where the list overflowed
// (more neighbours than it holds, as in a strongly compressed start) the loop visits every
// candidate of the voxels within h, the particle itself included.

fn forEachNeighbour(sums: ptr<function, PairSums>, me: Particle, i: u32) {
  let base = i * params.neighbourStride;
  let listed = neighbourList[base];
  if (listed <= params.neighbourStride - 2u) {
    for (var k = 1u; k <= listed; k++) { addPair(sums, me, neighbourList[base + k]); }
    return;
  }
  let search = rowSearch(me.x);
  let c = search.cell;
  let dims = vec3i(params.gridDims);
  let R = SEARCH_RADIUS;
  for (var z = max(c.z - R, 0); z <= min(c.z + R, dims.z - 1); z++) {
    let dz2 = slabDistance2(search.q.z, z);
    for (var y = max(c.y - R, 0); y <= min(c.y + R, dims.y - 1); y++) {
      let range = rowRange(search, y, z, dz2);
      for (var j = range.x; j < range.y; j++) { addPair(sums, me, j); }
    }
  }
}
