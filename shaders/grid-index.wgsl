// 1.2 Grid index, bitonic path (the slides' method): the start of each voxel's run in the sorted
// keys, by binary search (lower bound), one thread per voxel. cellStart has cellCount + 1 entries;
// the last is the particle count, so voxel c's run is cellStart[c] .. cellStart[c + 1].

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> sortedKeys: array<u32>;
@group(0) @binding(2) var<storage, read_write> cellStart: array<u32>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let cell = threadIndex(gid, workgroups);
  if (cell > params.cellCount) { return; }
  var lo = 0u;
  var hi = params.particleCount;
  while (lo < hi) {
    let mid = (lo + hi) / 2u;
    if (sortedKeys[mid] < cell) { lo = mid + 1u; } else { hi = mid; }
  }
  cellStart[cell] = lo;
}
