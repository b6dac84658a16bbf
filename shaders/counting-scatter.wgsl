// 1.1 Grid sort, counting path: each particle goes to cellStart[voxel] + its rank in the voxel.
// The ranks come from atomics, so their order inside a voxel depends on scheduling; stabilise then
// puts each voxel's particles in particle-index order, which makes the result a stable sort by
// voxel — the same permutation the bitonic path gives, and the same on every run (reproducible
// frames).

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> cellOfParticle: array<u32>;
@group(0) @binding(2) var<storage, read> rankInCell: array<u32>;
@group(0) @binding(3) var<storage, read> cellStart: array<u32>;
@group(0) @binding(4) var<storage, read_write> sortedKeys: array<u32>;
@group(0) @binding(5) var<storage, read_write> sortedSource: array<u32>;
@group(0) @binding(6) var<storage, read_write> scatteredSource: array<u32>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn scatter(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let cell = cellOfParticle[i];
  let slot = cellStart[cell] + rankInCell[i];
  sortedKeys[slot] = cell;
  scatteredSource[slot] = i;
}

// One thread per particle (not per voxel: most voxels of a fine grid are empty, and a thread for
// each would cost more than the particles): its place in its voxel's run is the number of the run's
// particles with a smaller index — a few (~(h/spacing)³/8 at voxels of h/2) comparisons. Worst case,
// every particle in one voxel, is O(N) per thread, O(N²) in all: correct, only slow.
@compute @workgroup_size(WORKGROUP_SIZE)
fn stabilise(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let slot = threadIndex(gid, workgroups);
  if (slot >= params.particleCount) { return; }
  let cell = sortedKeys[slot];
  let begin = cellStart[cell];
  let end = cellStart[cell + 1u];
  let v = scatteredSource[slot];
  var rank = 0u;
  for (var k = begin; k < end; k++) {
    rank += select(0u, 1u, scatteredSource[k] < v);
  }
  sortedSource[begin + rank] = v;
}
