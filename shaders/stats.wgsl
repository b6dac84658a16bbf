// Statistics of the particle state, reduced on the GPU (for the overlay and the NaN guard):
//   partial: each thread reduces CHUNK particles serially into one entry (no barriers);
//   final:   one thread reduces the entries into FluidStats.
// Read back asynchronously by the host, never waited for inside a frame.

override CHUNK: u32 = 256u;

struct Partial {
  maxSpeed: f32,
  maxCompression: f32,  // max (ρ/ρ0 − 1)
  sumDeviation: f32,    // Σ |ρ/ρ0 − 1|
  nonFinite: u32,       // particles with a NaN or Inf in position, velocity or density
}

struct FluidStats {
  maxSpeed: f32,
  maxCompression: f32,
  meanDeviation: f32,
  nonFinite: u32,
}

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> positions: array<vec4f>;
@group(0) @binding(2) var<storage, read> velocities: array<vec4f>;
@group(0) @binding(3) var<storage, read> density: array<f32>;
@group(0) @binding(4) var<storage, read_write> partials: array<Partial>;
@group(0) @binding(5) var<storage, read_write> stats: FluidStats;

@compute @workgroup_size(WORKGROUP_SIZE)
fn reducePartials(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let t = threadIndex(gid, workgroups);
  let begin = t * CHUNK;
  if (begin >= params.particleCount) { return; }
  var out = Partial(0.0, 0.0, 0.0, 0u);
  for (var i = begin; i < min(begin + CHUNK, params.particleCount); i++) {
    let p = positions[i].xyz;
    let v = velocities[i].xyz;
    let rho = density[i];
    let speed = length(v);
    if (!(finite(p.x) && finite(p.y) && finite(p.z) && finite(speed) && finite(rho))) {
      out.nonFinite += 1u;
      continue;
    }
    let deviation = rho / params.restDensity - 1.0;
    out.maxSpeed = max(out.maxSpeed, speed);
    out.maxCompression = max(out.maxCompression, deviation);
    out.sumDeviation += abs(deviation);
  }
  partials[t] = out;
}

@compute @workgroup_size(1)
fn reduceFinal() {
  let entries = (params.particleCount + CHUNK - 1u) / CHUNK;
  var out = FluidStats(0.0, 0.0, 0.0, 0u);
  var sum = 0.0;
  for (var e = 0u; e < entries; e++) {
    let p = partials[e];
    out.maxSpeed = max(out.maxSpeed, p.maxSpeed);
    out.maxCompression = max(out.maxCompression, p.maxCompression);
    sum += p.sumDeviation;
    out.nonFinite += p.nonFinite;
  }
  out.meanDeviation = sum / f32(max(params.particleCount - out.nonFinite, 1u));
  stats = out;
}
