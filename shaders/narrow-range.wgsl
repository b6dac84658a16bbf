// The narrow-range filter of the depth (Truong & Yuksel 2018, "A Narrow-Range Filter for
// Screen-Space Fluid Rendering"): a Gaussian over the screen whose neighbours count only within a
// narrow range of depths around the pixel's own, z_i' = Σ_j w_ij f(z_j) / Σ_j w_ij, with (z the
// positive distance from the camera, δ the range, μ the clamp)
//   w_ij = 0                if z_j < z_i − δ  (a surface in front: left out)
//        = G(|p_i − p_j|, σ_i) otherwise,
//   f(z_j) = z_i + μ        if z_j > z_i + δ  (a surface behind: clamped to just behind this one)
//          = z_j            otherwise.
// σ_i is FILTER_RADII particle radii projected at z_i, so the filter follows the particles' size on
// screen. Separable approximation: one horizontal, then one vertical pass (HORIZONTAL), each over
// the fluid's rectangle. Background pixels (z = 0) stay background and are never neighbours. Here
// δ = depthThreshold (the curvature flow's "same surface" range) and μ = one particle radius; the
// paper's further bias correction and dynamic range adjustment are not done.

override HORIZONTAL: bool = true;

@group(0) @binding(1) var depthIn: texture_2d<f32>;
@group(0) @binding(2) var depthOut: texture_storage_2d<r32float, write>;
@group(0) @binding(3) var<storage, read> rect: ScreenRect;

const FILTER_RADII: f32 = 1.5;
// The kernel's half-width is 2σ, at most this many pixels (a cost bound for huge particles).
const MAX_HALF_WIDTH: i32 = 48;

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3u) {
  if (any(gid.xy >= rect.size)) { return; }
  let p = vec2i(rect.origin + gid.xy);
  let size = vec2i(render.gbufferSize);
  let z = textureLoad(depthIn, p, 0).r;
  if (z <= 0.0) {
    textureStore(depthOut, p, vec4f(z));
    return;
  }
  let radiusPixels = render.particleRadius * render.projection[1][1] * render.gbufferSize.y / (2.0 * z);
  let sigma = max(FILTER_RADII * radiusPixels, 0.5);
  let halfWidth = min(i32(ceil(2.0 * sigma)), MAX_HALF_WIDTH);
  let step = select(vec2i(0, 1), vec2i(1, 0), HORIZONTAL);
  let delta = render.depthThreshold;
  var sum = 0.0;
  var weight = 0.0;
  for (var j = -halfWidth; j <= halfWidth; j++) {
    let q = p + j * step;
    if (any(q < vec2i(0)) || any(q >= size)) { continue; }
    var zj = textureLoad(depthIn, q, 0).r;
    if (zj <= 0.0 || zj < z - delta) { continue; }
    if (zj > z + delta) { zj = z + render.particleRadius; }
    let w = exp(-f32(j * j) / (2.0 * sigma * sigma));
    sum += w * zj;
    weight += w;
  }
  textureStore(depthOut, p, vec4f(sum / weight));
}
