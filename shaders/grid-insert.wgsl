// 1.0 Grid insert (counting sort): each particle's voxel id, and its rank among the particles of
// its voxel (an atomic counter per voxel, zeroed before the pass). It also counts the particles of
// each chunk of CHUNK voxels, the prefix sum's first level of totals: the sum then needs neither a
// pass that totals the voxel counts nor one that adds the chunk offsets back (prefix-sum.wgsl).

override CHUNK: u32 = 128u;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> positions: array<vec4f>;
@group(0) @binding(2) var<storage, read_write> cellOfParticle: array<u32>;
@group(0) @binding(3) var<storage, read_write> rankInCell: array<u32>;
@group(0) @binding(4) var<storage, read_write> cellCounts: array<atomic<u32>>;
@group(0) @binding(5) var<storage, read_write> chunkCounts: array<atomic<u32>>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn countCells(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let cell = cellIndex(cellCoords(positions[i].xyz));
  cellOfParticle[i] = cell;
  rankInCell[i] = atomicAdd(&cellCounts[cell], 1u);
  atomicAdd(&chunkCounts[cell / CHUNK], 1u);
}
