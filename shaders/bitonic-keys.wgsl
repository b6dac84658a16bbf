// 1.0 Grid insert for the bitonic path: <voxel id, particle index> pairs (the slides' step 1.0),
// padded to the next power of two with sentinel keys that sort after every voxel.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> positions: array<vec4f>;
@group(0) @binding(2) var<storage, read_write> keys: array<u32>;
@group(0) @binding(3) var<storage, read_write> values: array<u32>;

const SENTINEL: u32 = 0xffffffffu;

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= arrayLength(&keys)) { return; }
  if (i < params.particleCount) {
    keys[i] = cellIndex(cellCoords(positions[i].xyz));
    values[i] = i;
  } else {
    keys[i] = SENTINEL;
    values[i] = SENTINEL;
  }
}
