// 1.2 Grid index, bitonic path: the start of each voxel's run in the sorted keys. cellStart has
// cellCount + 1 entries; the last is the particle count, so voxel c's run is
// cellStart[c] .. cellStart[c + 1], and an empty voxel's run is empty where the next run begins.
// Two methods give the same offsets (tests/browser/sort-paths.test.ts):
//
// slotStep: one thread per sorted slot s (and one for s = N): the voxels whose runs begin at s are
// those after the previous slot's voxel up to s's own, (key[s − 1], key[s]] — so each voxel is
// written once, by the slot where the keys step past it.
//
// binarySearch, the slides' stage 1.2: one thread per voxel c (and one for c = cellCount), the
// first slot whose key is ≥ c by binary search over the sorted keys — log2 N loads for every voxel
// of a grid that is mostly empty, hence slower (bench/results/ab-grid-index-*.md).

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> sortedKeys: array<u32>;
@group(0) @binding(2) var<storage, read_write> cellStart: array<u32>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn slotStep(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let s = threadIndex(gid, workgroups);
  let n = params.particleCount;
  if (s > n) { return; }
  let first = select(0u, sortedKeys[s - 1u] + 1u, s > 0u);
  let last = select(params.cellCount, sortedKeys[s], s < n);
  for (var c = first; c <= last; c++) { cellStart[c] = s; }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn binarySearch(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let c = threadIndex(gid, workgroups);
  if (c > params.cellCount) { return; }
  // The first s in [0, N] with key[s] ≥ c (N when no key is).
  var low = 0u;
  var high = params.particleCount;
  while (low < high) {
    let middle = (low + high) / 2u;
    if (sortedKeys[middle] < c) { low = middle + 1u; } else { high = middle; }
  }
  cellStart[c] = low;
}
