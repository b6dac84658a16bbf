// 2.0 Density: ρ_i = Σ_j m W(|x_i − x_j|) over the voxels within h of particle i (self included),
// plus the ghost walls' density with GHOST_WALLS and with BODIES the bodies' boundary particles,
// Σ_b Ψ_b W(|x_i − x_b|) with Ψ_b = ρ0 V_b (Akinci et al. 2012, eq. 5; body-loop.wgsl); W is poly6, or with CUBIC_KERNEL the cubic
// spline DFSPH differentiates (src/physics/kernels.ts). The voxels of a row along x are
// contiguous in sorted order, so one range is read per row: 9 rows of 3 voxels of h, or 25 of 5
// voxels of h/2 (SEARCH_RADIUS).
//
// It also packs what the force loop needs of each particle into two vec4s, so that every
// neighbour there costs two loads and no division: (x, 1/ρ) and (v, p/(2ρ)).

override GHOST_WALLS: bool = false;
override CUBIC_KERNEL: bool = false;
override PISTON: bool = false;
override BODIES: bool = false;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> positions: array<vec4f>;   // sorted
@group(0) @binding(2) var<storage, read> cellStart: array<u32>;
@group(0) @binding(3) var<storage, read_write> density: array<f32>; // sorted
@group(0) @binding(4) var<storage, read_write> state: StepState;
@group(0) @binding(5) var<storage, read> velocities: array<vec4f>;      // sorted
@group(0) @binding(6) var<storage, read_write> packedPositions: array<vec4f>;  // (x, 1/ρ)
@group(0) @binding(7) var<storage, read_write> packedVelocities: array<vec4f>; // (v, p/(2ρ))
@group(0) @binding(8) var<storage, read_write> neighbourList: array<u32>;

// The density loop also writes each particle's neighbour list for the force pass (the sorted
// slots within h; not itself, whose pair terms are zero — one iteration fewer per particle there,
// forces ×0.92 measured), which then visits neighbours only: on SIMD hardware a loop over
// candidates runs its whole body for every candidate some lane accepts. The store needs no bounds
// branch: past the list's capacity every further index lands on one spare slot, and the count says
// the list overflowed.


struct Particle {
  x: vec3f,
}

struct BoundarySums {
  volumeShape: f32,  // Σ_b V_b · (the kernel's shape at q_ib)
}

fn addBoundary(sums: ptr<function, BoundarySums>, me: Particle, b: BoundaryNeighbour) {
  if (CUBIC_KERNEL) {
    (*sums).volumeShape += b.volume * cubicShape(sqrt(b.r2) * params.invH);
  } else {
    (*sums).volumeShape += b.volume * poly6Shape(b.r2 * params.invH * params.invH);
  }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let xi = positions[i].xyz;
  let search = rowSearch(xi);
  let c = search.cell;
  let dims = vec3i(params.gridDims);
  // Poly6 (Müller et al. 2003, eq. 20) in q = r/h: W = poly6Scaled (1 − q²)³ (or the cubic
  // spline's cubicScaled · cubicShape(q)). The loop sums the shape; the factor multiplies the sum
  // once, at the end.
  let h2 = params.h2;
  let invH2 = params.invH * params.invH;
  var sum = 0.0;
  let base = i * params.neighbourStride;
  let capacity = params.neighbourStride - 2u;
  var found = 0u;
  let R = SEARCH_RADIUS;
  for (var z = max(c.z - R, 0); z <= min(c.z + R, dims.z - 1); z++) {
    let dz2 = slabDistance2(search.q.z, z);
    if (dz2 >= search.reach2) { continue; }
    for (var y = max(c.y - R, 0); y <= min(c.y + R, dims.y - 1); y++) {
      let range = rowRange(search, y, z, dz2);
      for (var j = range.x; j < range.y; j++) {
        let d = xi - positions[j].xyz;
        let r2 = dot(d, d);
        if (r2 < h2) {
          if (CUBIC_KERNEL) {
            sum += cubicShape(sqrt(r2) * params.invH);
          } else {
            sum += poly6Shape(r2 * invH2);
          }
          if (j != i) {
            neighbourList[base + 1u + min(found, capacity)] = j;
            found++;
          }
        }
      }
    }
  }
  sum *= select(params.poly6Scaled, params.cubicScaled, CUBIC_KERNEL);
  if (GHOST_WALLS) {
    var xMin = params.domainMin.x;
    if (PISTON) { xMin = pistonPosition(state.pistonTime); }
    sum += ghostTerms(xi, xMin).density;
  }
  var boundary = 0.0;
  if (BODIES) {
    var bodySums = BoundarySums(0.0);
    forEachBoundaryNeighbour(&bodySums, Particle(xi), xi);
    boundary = params.restDensity * bodySums.volumeShape * select(params.poly6Scaled, params.cubicScaled, CUBIC_KERNEL);
  }
  // More neighbours than room: a count past the capacity tells the force pass to walk the grid.
  neighbourList[base] = found;
  let rho = params.mass * sum + boundary;
  density[i] = rho;
  let invRho = 1.0 / rho;
  packedPositions[i] = vec4f(xi, invRho);
  packedVelocities[i] = vec4f(velocities[i].xyz, 0.5 * pressureOf(rho) * invRho);
}
