// Shared by the render passes: camera, G-buffer size and shading parameters.

// Host layout: RENDER_PARAMS in src/render/uniforms.ts (tested against this declaration).
struct RenderParams {
  view: mat4x4f,
  projection: mat4x4f,
  inverseProjection: mat4x4f,
  viewProjection: mat4x4f,
  lightDirection: vec3f,      // view space, unit, towards the light
  particleRadius: f32,        // impostor sphere radius [m]
  thicknessScale: f32,        // thickness splats are this many times the sphere radius
  absorption: f32,            // Beer-Lambert coefficient [1/m] of the thickness term
  _pad2: vec2f,
  backgroundTop: vec3f,
  depthThreshold: f32,        // depth jump [m] treated as a silhouette by the curvature flow
  backgroundBottom: vec3f,
  flowStep: f32,              // curvature-flow step as a fraction of its stability limit
  particleColor: vec3f,       // uniform particle colour
  colorRange: f32,            // speed [m/s] or density deviation (fraction) mapped to the top of the colour map
  gbufferSize: vec2f,         // G-buffer pixels
  outputSize: vec2f,          // output pixels
  restDensity: f32,
  cullToFluid: u32,           // 1: passes cover the fluid's screen rectangle only; 0: the whole screen
  _pad3: vec2f,
  domainMin: vec3f,
  _pad0: f32,
  domainMax: vec3f,
  _pad1: f32,
}

// The screen rectangle (G-buffer pixels) that holds all fluid pixels, found on the GPU each frame.
struct ScreenRect {
  origin: vec2u,
  size: vec2u,
  depthRange: vec2f,  // nearest and farthest view depth of the fluid's box [m] (debug depth views)
}

@group(0) @binding(0) var<uniform> render: RenderParams;

// View-space position of a G-buffer pixel centre at linear depth z (distance along −z).
fn viewPosition(pixel: vec2f, z: f32) -> vec3f {
  let ndc = vec2f(pixel.x / render.gbufferSize.x * 2.0 - 1.0, 1.0 - pixel.y / render.gbufferSize.y * 2.0);
  let h = render.inverseProjection * vec4f(ndc, 1.0, 1.0);
  let ray = h.xyz / h.w;
  return ray * (z / -ray.z);
}

// The analytic background (vertical gradient), also what the water refracts.
fn backgroundColor(uv: vec2f) -> vec3f {
  return mix(render.backgroundTop, render.backgroundBottom, clamp(uv.y, 0.0, 1.0));
}
