// A density slice (src/render/passes/density-slice.ts): the vertical plane z = slice.z through the
// tank, drawn over the finished image, each fragment the SPH density at its point,
//   ρ(x) = Σ_j m W(|x − x_j|, h)   (the solver's kernel: poly6, or DFSPH's cubic spline),
// summed over the particles of the voxels within h (the grid's voxel offsets and the particles in
// their sorted order), on the colour map of ρ/ρ0 − 1 in ± slice.range; transparent where the density
// is below a tenth of ρ0 (outside the water).

// Host layout: DENSITY_SLICE in src/render/uniforms.ts, reflected from this declaration.
struct DensitySlice {
  origin: vec3f,      // the grid's corner [m]
  cellSize: f32,
  dims: vec3u,
  h: f32,
  lo: vec2f,          // the slice's rectangle in x, y [m]
  hi: vec2f,
  z: f32,
  kernelScale: f32,   // m · poly6Scaled (or m · cubicScaled): ρ = kernelScale · Σ shape(q)
  cubic: u32,         // 1: DFSPH's cubic spline
  reach: i32,         // voxels searched on each side
  range: f32,         // ρ/ρ0 − 1 at the ends of the colour map
}

@group(1) @binding(0) var<uniform> slice: DensitySlice;
@group(1) @binding(1) var<storage, read> cellStart: array<u32>;
@group(1) @binding(2) var<storage, read> positions: array<vec4f>;  // in the order of the offsets

struct SliceOut {
  @builtin(position) clip: vec4f,
  @location(0) world: vec3f,
}

@vertex
fn vsSlice(@builtin(vertex_index) vertex: u32) -> SliceOut {
  let corner = vec2f(f32(vertex & 1u), f32(vertex >> 1u));
  let p = vec3f(mix(slice.lo, slice.hi, corner), slice.z);
  var out: SliceOut;
  out.clip = render.viewProjection * vec4f(p, 1.0);
  out.world = p;
  return out;
}

@fragment
fn fsSlice(in: SliceOut) -> @location(0) vec4f {
  let x = in.world;
  let c = vec3i(floor((x - slice.origin) / slice.cellSize));
  let d = vec3i(slice.dims);
  let h2 = slice.h * slice.h;
  var sum = 0.0;
  for (var z = max(c.z - slice.reach, 0); z <= min(c.z + slice.reach, d.z - 1); z++) {
    for (var y = max(c.y - slice.reach, 0); y <= min(c.y + slice.reach, d.y - 1); y++) {
      // The voxels x − reach … x + reach of a row are contiguous in the sorted order.
      let row = u32(d.x) * (u32(y) + u32(d.y) * u32(z));
      let first = cellStart[row + u32(max(c.x - slice.reach, 0))];
      let last = cellStart[row + u32(min(c.x + slice.reach, d.x - 1)) + 1u];
      for (var j = first; j < last; j++) {
        let r = x - positions[j].xyz;
        let r2 = dot(r, r);
        if (r2 < h2) {
          let q2 = r2 / h2;
          sum += select(poly6Shape(q2), cubicShape(sqrt(q2)), slice.cubic == 1u);
        }
      }
    }
  }
  let rho = slice.kernelScale * sum;
  if (rho < 0.1 * render.restDensity) { discard; }
  return vec4f(colorMap(0.5 + 0.5 * (rho / render.restDensity - 1.0) / slice.range), 0.85);
}
