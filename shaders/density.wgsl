// 2.0 Density: ρ_i = Σ_j m W_poly6(|x_i − x_j|) over the 27 voxels around particle i (self included),
// plus the ghost walls' density with GHOST_WALLS. The three voxels x−1 .. x+1 of a row are
// contiguous in sorted order, so 9 ranges are read, not 27.

override GHOST_WALLS: bool = false;
override PISTON: bool = false;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> positions: array<vec4f>;   // sorted
@group(0) @binding(2) var<storage, read> cellStart: array<u32>;
@group(0) @binding(3) var<storage, read_write> density: array<f32>; // sorted
@group(0) @binding(4) var<storage, read_write> state: StepState;
@group(0) @binding(5) var<uniform> walls: WallTable;

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let xi = positions[i].xyz;
  let c = cellCoords(xi);
  let dims = vec3i(params.gridDims);
  var sum = 0.0;
  for (var z = max(c.z - 1, 0); z <= min(c.z + 1, dims.z - 1); z++) {
    for (var y = max(c.y - 1, 0); y <= min(c.y + 1, dims.y - 1); y++) {
      let first = cellStart[cellIndex(vec3i(max(c.x - 1, 0), y, z))];
      let last = cellStart[cellIndex(vec3i(min(c.x + 1, dims.x - 1), y, z)) + 1u];
      for (var j = first; j < last; j++) {
        let d = xi - positions[j].xyz;
        let r2 = dot(d, d);
        if (r2 < params.h2) { sum += poly6(r2); }
      }
    }
  }
  if (GHOST_WALLS) {
    var xMin = params.domainMin.x;
    if (PISTON) { xMin = pistonPosition(state.pistonTime); }
    sum += ghostTerms(xi, xMin).density;
  }
  density[i] = params.mass * sum;
}
