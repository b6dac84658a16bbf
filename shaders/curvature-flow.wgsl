// Curvature-flow smoothing of the depth (van der Laan, Green & Sainz 2009, "Screen Space Fluid
// Rendering with Curvature Flow"), one explicit step per dispatch, ping-ponging two textures.
//
// With the pixel-to-view-space factors Cx = 2/(Vx·Px), Cy = 2/(Vy·Py) (Px, Py the projection's
// focal terms), the surface normal of the depth field z(x, y) is
//   n = (−Cy z_x, −Cx z_y, Cx Cy z) / √D,   D = Cy² z_x² + Cx² z_y² + Cx² Cy² z²,
// and its mean curvature  2H = ∇·n = (Cy E_x + Cx E_y) / D^{3/2}, with
//   E_x = ½ z_x D_x − z_xx D,   E_y = ½ z_y D_y − z_yy D.
// Here z is the positive distance from the camera, for which moving z against H flattens bumps:
// z ← z − Δt H. For small slopes this is diffusion z_t ≈ (z_xx/Cx + z_yy/Cy)/(2z), stable for
// Δt ≤ z Cx Cy/(Cx + Cy); each pixel takes flowStep (< 1) times its own limit, so the flow is
// stable at every depth and resolution.
//
// The flow runs on its own grid of render.flowSize pixels over the rectangle rect.flowOrigin/flowSize:
// the G-buffer itself, or a coarser grid on which a particle spans a fixed number of pixels
// (flow-resample.wgsl), so that the same number of steps smooths the same fraction of a particle.
//
// Background pixels (z = 0) are copied untouched. A neighbour that is background or further than
// depthThreshold in depth is not the same surface: derivatives then use the other side only, and
// second derivatives across it are zero, so silhouettes stay sharp and nothing bleeds outwards.

@group(0) @binding(1) var depthIn: texture_2d<f32>;
@group(0) @binding(2) var depthOut: texture_storage_2d<r32float, write>;
@group(0) @binding(3) var<storage, read> rect: ScreenRect;

fn depthAt(p: vec2i) -> f32 {
  let size = vec2i(render.flowSize);
  if (any(p < vec2i(0)) || any(p >= size)) { return 0.0; }
  return textureLoad(depthIn, p, 0).r;
}

fn sameSurface(z: f32, neighbour: f32) -> bool {
  return neighbour > 0.0 && abs(neighbour - z) < render.depthThreshold;
}

@compute @workgroup_size(8, 8)
fn main(@builtin(global_invocation_id) gid: vec3u) {
  if (any(gid.xy >= rect.flowSize)) { return; }
  let p = vec2i(rect.flowOrigin + gid.xy);
  let z = depthAt(p);
  if (z <= 0.0) {
    textureStore(depthOut, p, vec4f(z));
    return;
  }
  let zl = depthAt(p + vec2i(-1, 0));
  let zr = depthAt(p + vec2i(1, 0));
  let zd = depthAt(p + vec2i(0, -1));
  let zu = depthAt(p + vec2i(0, 1));
  let okL = sameSurface(z, zl);
  let okR = sameSurface(z, zr);
  let okD = sameSurface(z, zd);
  let okU = sameSurface(z, zu);

  // First derivatives: central where both sides are the same surface, else one-sided, else 0.
  var zx = 0.0;
  if (okL && okR) { zx = 0.5 * (zr - zl); } else if (okR) { zx = zr - z; } else if (okL) { zx = z - zl; }
  var zy = 0.0;
  if (okD && okU) { zy = 0.5 * (zu - zd); } else if (okU) { zy = zu - z; } else if (okD) { zy = z - zd; }
  let zxx = select(0.0, zr - 2.0 * z + zl, okL && okR);
  let zyy = select(0.0, zu - 2.0 * z + zd, okD && okU);
  var zxy = 0.0;
  if (okL && okR && okD && okU) {
    let a = depthAt(p + vec2i(1, 1));
    let b = depthAt(p + vec2i(1, -1));
    let c = depthAt(p + vec2i(-1, 1));
    let d = depthAt(p + vec2i(-1, -1));
    if (sameSurface(z, a) && sameSurface(z, b) && sameSurface(z, c) && sameSurface(z, d)) { zxy = 0.25 * (a - b - c + d); }
  }

  let cx = 2.0 / (render.flowSize.x * render.projection[0][0]);
  let cy = 2.0 / (render.flowSize.y * render.projection[1][1]);
  let cx2 = cx * cx;
  let cy2 = cy * cy;
  let D = cy2 * zx * zx + cx2 * zy * zy + cx2 * cy2 * z * z;
  let Dx = 2.0 * (cy2 * zx * zxx + cx2 * zy * zxy + cx2 * cy2 * z * zx);
  let Dy = 2.0 * (cy2 * zx * zxy + cx2 * zy * zyy + cx2 * cy2 * z * zy);
  let Ex = 0.5 * zx * Dx - zxx * D;
  let Ey = 0.5 * zy * Dy - zyy * D;
  let H = (cy * Ex + cx * Ey) / (2.0 * D * sqrt(D));
  let dt = render.flowStep * z * cx * cy / (cx + cy);
  textureStore(depthOut, p, vec4f(z - dt * H));
}
