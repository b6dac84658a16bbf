// 1.1 Grid sort, counting path: each particle goes to cellStart[voxel] + its rank in the voxel.
// The ranks come from atomics, so their order inside a voxel depends on scheduling; stabilise then
// sorts each voxel's short run by particle index, which makes the result a stable sort by voxel —
// the same permutation the bitonic path gives, and the same on every run (reproducible frames).

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> cellOfParticle: array<u32>;
@group(0) @binding(2) var<storage, read> rankInCell: array<u32>;
@group(0) @binding(3) var<storage, read> cellStart: array<u32>;
@group(0) @binding(4) var<storage, read_write> sortedKeys: array<u32>;
@group(0) @binding(5) var<storage, read_write> sortedSource: array<u32>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn scatter(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let cell = cellOfParticle[i];
  let slot = cellStart[cell] + rankInCell[i];
  sortedKeys[slot] = cell;
  sortedSource[slot] = i;
}

// One thread per voxel: insertion sort of its run (a few particles: ~(h/spacing)³ ≈ 5-8).
// Worst case, every particle in one voxel, is O(N²) on one thread — correct, only slow.
@compute @workgroup_size(WORKGROUP_SIZE)
fn stabilise(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let cell = threadIndex(gid, workgroups);
  if (cell >= params.cellCount) { return; }
  let begin = cellStart[cell];
  let end = cellStart[cell + 1u];
  for (var a = begin + 1u; a < end; a++) {
    let v = sortedSource[a];
    var b = a;
    while (b > begin && sortedSource[b - 1u] > v) {
      sortedSource[b] = sortedSource[b - 1u];
      b--;
    }
    sortedSource[b] = v;
  }
}
