// The occupied voxels of the simulation's grid (src/render/passes/grid.ts): one instance per voxel,
// a line list of its 12 edges where the last step's voxel offsets give it particles, coloured by
// how many (colorMap: 1 blue … 4 or more red); empty voxels draw nothing. Over the finished
// image, without depth: the grid the insert filled and the sort indexed.

// Host layout: GRID_VIEW in src/render/uniforms.ts, reflected from this declaration.
struct GridView {
  origin: vec3f,
  cellSize: f32,
  dims: vec3u,
  fullCount: f32,  // particles in a voxel drawn at the top of the map
}

@group(1) @binding(0) var<uniform> grid: GridView;
@group(1) @binding(1) var<storage, read> cellStart: array<u32>;

struct VoxelOut {
  @builtin(position) clip: vec4f,
  @location(0) @interpolate(flat) color: vec4f,
}

@vertex
fn vsVoxel(@builtin(vertex_index) vertex: u32, @builtin(instance_index) cell: u32) -> VoxelOut {
  var out: VoxelOut;
  out.clip = vec4f(2.0, 2.0, 2.0, 1.0);
  let count = cellStart[cell + 1u] - cellStart[cell];
  if (count == 0u) { return out; }
  let d = grid.dims;
  let c = vec3f(f32(cell % d.x), f32((cell / d.x) % d.y), f32(cell / (d.x * d.y)));
  let lo = grid.origin + c * grid.cellSize;
  let world = boxEdge(lo, lo + vec3f(grid.cellSize), vertex / 2u, vertex % 2u);
  out.clip = render.viewProjection * vec4f(world, 1.0);
  out.color = vec4f(colorMap((f32(count) - 1.0) / max(grid.fullCount - 1.0, 1.0)), 0.55);
  return out;
}

@fragment
fn fsVoxel(in: VoxelOut) -> @location(0) vec4f {
  return in.color;
}
