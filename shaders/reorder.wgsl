// Reorder: copy particle state into sorted order, so that the neighbour loops read contiguous
// memory (the particles of a row of voxels are adjacent). The force pass writes the new state in
// this order, so the next step's sort starts from an almost sorted list.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> sortedSource: array<u32>;
@group(0) @binding(2) var<storage, read> positionsIn: array<vec4f>;
@group(0) @binding(3) var<storage, read> velocitiesIn: array<vec4f>;
@group(0) @binding(4) var<storage, read> idsIn: array<u32>;
@group(0) @binding(5) var<storage, read_write> positionsOut: array<vec4f>;
@group(0) @binding(6) var<storage, read_write> velocitiesOut: array<vec4f>;
@group(0) @binding(7) var<storage, read_write> idsOut: array<u32>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let slot = threadIndex(gid, workgroups);
  if (slot >= params.particleCount) { return; }
  let source = sortedSource[slot];
  positionsOut[slot] = positionsIn[source];
  velocitiesOut[slot] = velocitiesIn[source];
  idsOut[slot] = idsIn[source];
}
