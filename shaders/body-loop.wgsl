// The boundary particles within h of a fluid particle (after bodies.wgsl). A pass that loops over
// neighbours defines, besides its fluid PairSums,
//   struct BoundarySums { … }
//   fn addBoundary(sums: ptr<function, BoundarySums>, me: Particle, b: BoundaryNeighbour)
// and calls forEachBoundaryNeighbour.

// What a loop reads of a boundary particle b within h of fluid particle i.
struct BoundaryNeighbour {
  d: vec3f,       // x_i − x_b, world
  r2: f32,        // |x_i − x_b|²
  v: vec3f,       // b's velocity, world: v + ω × (x_b − c)
  volume: f32,    // V_b [m³]: b stands for Ψ_b = ρ0 V_b of fluid
}

// Calls addBoundary for every boundary particle within h of x: each body's voxels of h in its own
// frame, the 27 around x's (a body farther than its grid's margin has none).
fn forEachBoundaryNeighbour(sums: ptr<function, BoundarySums>, me: Particle, x: vec3f) {
  for (var k = 0u; k < bodyTable.header.x; k++) {
    let body = bodyTable.bodies[k];
    let local = toBodyFrame(body, x);
    let q = (local - body.gridOrigin) / body.cellSize;
    let dims = vec3i(body.gridDims);
    if (any(q < vec3f(0.0)) || any(q >= vec3f(body.gridDims))) { continue; }
    let c = vec3i(floor(q));
    for (var z = max(c.z - 1, 0); z <= min(c.z + 1, dims.z - 1); z++) {
      for (var y = max(c.y - 1, 0); y <= min(c.y + 1, dims.y - 1); y++) {
        let row = body.firstCell + u32(dims.x * (y + dims.y * z));
        let first = boundaryCellStart(row + u32(max(c.x - 1, 0)));
        let last = boundaryCellStart(row + u32(min(c.x + 1, dims.x - 1)) + 1u);
        for (var t = first; t < last; t++) {
          let b = boundaryTexel(t);
          let dl = local - b.xyz;
          let r2 = dot(dl, dl);
          if (r2 >= params.h2) { continue; }
          let arm = rotateByQuat(body.orientation, b.xyz);
          addBoundary(sums, me, BoundaryNeighbour(rotateByQuat(body.orientation, dl), r2, body.velocity + cross(body.angularVelocity, arm), b.w));
        }
      }
    }
  }
}
