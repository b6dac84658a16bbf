// 1.0 Grid insert: the voxel of each particle.
//   countCells (counting sort): voxel id, and the particle's rank among the particles of its voxel
//                                (an atomic counter per voxel, zeroed before the pass).
//   writeKeys  (bitonic sort):   (voxel id, particle index) pairs, padded to 2^k with sentinel keys.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> positions: array<vec4f>;
@group(0) @binding(2) var<storage, read_write> cellOfParticle: array<u32>;
@group(0) @binding(3) var<storage, read_write> rankInCell: array<u32>;
@group(0) @binding(4) var<storage, read_write> cellCounts: array<atomic<u32>>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn countCells(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let cell = cellIndex(cellCoords(positions[i].xyz));
  cellOfParticle[i] = cell;
  rankInCell[i] = atomicAdd(&cellCounts[cell], 1u);
}
