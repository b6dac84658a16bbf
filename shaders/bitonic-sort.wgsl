// 1.1 Grid sort, bitonic path (as in the slides): one compare-exchange stage of a bitonic merge
// sort over 2^m (key, value) pairs. The host dispatches every stage (k = 2, 4, …, 2^m; j = k/2, …, 1)
// with its (j, k) at a dynamic offset of one uniform buffer. Pairs compare by key, then by value,
// so equal voxels keep particle-index order and the result equals the counting path's.

struct BitonicStage {
  j: u32,     // distance between the two elements compared
  k: u32,     // size of the bitonic sequences being merged
}

@group(0) @binding(0) var<uniform> stage: BitonicStage;
@group(0) @binding(1) var<storage, read_write> keys: array<u32>;
@group(0) @binding(2) var<storage, read_write> values: array<u32>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  // One thread per compared pair: thread t handles i = the t-th index whose bit j is clear.
  let t = threadIndex(gid, workgroups);
  let n = arrayLength(&keys);
  let j = stage.j;
  let i = (t / j) * 2u * j + (t % j);
  let l = i + j;
  if (l >= n) { return; }
  let ascending = (i & stage.k) == 0u;
  let ki = keys[i];
  let kl = keys[l];
  let vi = values[i];
  let vl = values[l];
  let iAfterL = ki > kl || (ki == kl && vi > vl);
  if (iAfterL == ascending) {
    keys[i] = kl;
    keys[l] = ki;
    values[i] = vl;
    values[l] = vi;
  }
}
