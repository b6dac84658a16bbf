// Spray: isolated or fast particles drawn white over the shaded water (in the spirit of Ihmsen et
// al. 2012's diffuse particles, without their separate simulation). A particle is spray by
//   isolated = smoothstep of ρ/ρ0 from 0.45 down to 0.3 (a lone droplet sums only its own W(0),
//              about 0.2 ρ0; the surface of a body of water, even a small ball, stays above ~0.45 ρ0),
//   fast     = smoothstep of |v| from 1.0 to 1.4 × colorRange (the scene's free-fall speed √(2gH)),
// its amount the larger of the two. Others give a degenerate quad. A soft white disc of the sphere's
// radius, hidden where the smoothed water surface lies in front of it.

@group(0) @binding(2) var smoothDepth: texture_2d<f32>;

struct SprayOut {
  @builtin(position) clip: vec4f,
  @location(0) corner: vec2f,
  @location(1) @interpolate(flat) amount: f32,
  @location(2) @interpolate(flat) depth: f32,
}

@vertex
fn vsSpray(@builtin(vertex_index) vertex: u32, @location(0) position: vec4f, @location(1) velocity: vec4f, @location(2) density: f32) -> SprayOut {
  let isolated = 1.0 - smoothstep(0.3, 0.45, density / render.restDensity);
  let fast = smoothstep(1.0, 1.4, length(velocity.xyz) / render.colorRange);
  var out: SprayOut;
  out.amount = max(isolated, fast);
  let corner = vec2f(f32(vertex & 1u), f32(vertex >> 1u)) * 2.0 - 1.0;
  let center = (render.view * vec4f(position.xyz, 1.0)).xyz;
  out.clip = select(vec4f(2.0, 2.0, 2.0, 1.0), render.projection * vec4f(center + vec3f(corner * render.particleRadius, 0.0), 1.0), out.amount > 0.0);
  out.corner = corner;
  out.depth = -center.z;
  return out;
}

@fragment
fn fsSpray(in: SprayOut) -> @location(0) vec4f {
  let r2 = dot(in.corner, in.corner);
  if (r2 > 1.0) { discard; }
  let p = vec2i(in.clip.xy * render.gbufferSize / render.outputSize);
  let surface = textureLoad(smoothDepth, p, 0).r;
  if (surface > 0.0 && in.depth > surface + 2.0 * render.particleRadius) { discard; }
  let light = 0.8 + 0.2 * max(render.lightDirection.z, 0.0);
  return vec4f(vec3f(0.95, 0.97, 1.0) * light, in.amount * 0.85 * (1.0 - r2));
}
