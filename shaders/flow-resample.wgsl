// The curvature flow on a coarser grid, for particles that span many pixels: one explicit flow step
// moves a fixed number of pixels, so on the G-buffer a large particle needs ever more steps to be
// smoothed (their number grows with the square of its radius in pixels). The renderer picks the
// grid on which a particle's radius spans a fixed number of pixels (render.flowSize); there the
// same steps smooth the same fraction of a particle at any particle count, zoom or resolution.
//   downsample: each flow pixel from its G-buffer footprint (up to 4 × 4 samples): the mean of the
//               samples on the nearest surface, background where no sample has fluid
//   upsample:   each G-buffer pixel with fluid from the 4 × 4 nearest flow pixels, cubic B-spline
//               weights times "same surface as this pixel's own depth" (edge-aware: the far side
//               of a silhouette does not blend in); its own depth where no flow pixel qualifies
// Silhouettes therefore stay those of the full-resolution spheres.

@group(0) @binding(1) var depthIn: texture_2d<f32>;
@group(0) @binding(2) var depthOut: texture_storage_2d<r32float, write>;
@group(0) @binding(3) var<storage, read> rect: ScreenRect;
@group(0) @binding(4) var rawDepth: texture_2d<f32>;

const MAX_SAMPLES: u32 = 4u;

fn loadIn(p: vec2i, size: vec2f) -> f32 {
  if (any(p < vec2i(0)) || any(p >= vec2i(size))) { return 0.0; }
  return textureLoad(depthIn, p, 0).r;
}

@compute @workgroup_size(8, 8)
fn downsample(@builtin(global_invocation_id) gid: vec3u) {
  if (any(gid.xy >= rect.flowSize)) { return; }
  let q = rect.flowOrigin + gid.xy;
  let footprint = render.gbufferSize / render.flowSize;
  let n = min(MAX_SAMPLES, u32(ceil(max(footprint.x, footprint.y))));
  var samples: array<f32, 16>;
  var nearest = 3.0e38;
  for (var j = 0u; j < n; j++) {
    for (var i = 0u; i < n; i++) {
      let at = (vec2f(q) + (vec2f(f32(i), f32(j)) + 0.5) / f32(n)) * footprint;
      let z = loadIn(vec2i(floor(at)), render.gbufferSize);
      samples[j * n + i] = z;
      if (z > 0.0) { nearest = min(nearest, z); }
    }
  }
  var sum = 0.0;
  var count = 0.0;
  for (var k = 0u; k < n * n; k++) {
    let z = samples[k];
    if (z > 0.0 && z - nearest < render.depthThreshold) {
      sum += z;
      count += 1.0;
    }
  }
  textureStore(depthOut, vec2i(q), vec4f(select(0.0, sum / count, count > 0.0)));
}

// The uniform cubic B-spline's four weights at fraction t of the way between the middle two taps.
fn bSpline(t: f32) -> vec4f {
  let t2 = t * t;
  let t3 = t2 * t;
  let u = 1.0 - t;
  return vec4f(u * u * u, 3.0 * t3 - 6.0 * t2 + 4.0, -3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0, t3) / 6.0;
}

@compute @workgroup_size(8, 8)
fn upsample(@builtin(global_invocation_id) gid: vec3u) {
  if (any(gid.xy >= rect.size)) { return; }
  let p = vec2i(rect.origin + gid.xy);
  let own = textureLoad(rawDepth, p, 0).r;
  if (own <= 0.0) {
    textureStore(depthOut, p, vec4f(0.0));
    return;
  }
  let q = (vec2f(p) + 0.5) * render.flowSize / render.gbufferSize - 0.5;
  let q0 = vec2i(floor(q));
  let t = q - floor(q);
  // Cubic B-spline weights of the 4 × 4 flow pixels around q: the upsampled depth is C² across
  // the flow pixels, so the normals taken from it are smooth. Bilinear weights give a depth whose
  // slope jumps at every flow pixel: on a close-up, where one flow pixel spans many G-buffer
  // pixels, the shading showed them as facets.
  let wx = bSpline(t.x);
  let wy = bSpline(t.y);
  var sum = 0.0;
  var weight = 0.0;
  for (var j = 0; j < 4; j++) {
    for (var i = 0; i < 4; i++) {
      let z = loadIn(q0 + vec2i(i - 1, j - 1), render.flowSize);
      let w = wx[i] * wy[j];
      if (z > 0.0 && abs(z - own) < render.depthThreshold) {
        sum += w * z;
        weight += w;
      }
    }
  }
  textureStore(depthOut, p, vec4f(select(own, sum / weight, weight > 1e-4)));
}
