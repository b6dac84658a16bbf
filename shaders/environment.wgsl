// The world around the water, drawn before it into its own texture, which the water then refracts:
//   fsEnvironment: per pixel, the view ray's world direction: the floor (y = the tank's floor) where
//                  it hits it, the sky elsewhere (environmentColor in render-common.wgsl, which the
//                  water's reflection evaluates too), and on the floor the shadow of the water: the
//                  light's path through it, absorbed by Beer–Lambert (the light-thickness map)
//   vsBox/fsGlass: the tank's walls as glass, a Fresnel reflection of the environment over what lies
//                  behind. Drawn twice: the far walls (front faces culled) here, the near walls over
//                  the water in the shading pass.

override SHADOW: bool = false;

@group(0) @binding(1) var lightThickness: texture_2d<f32>;
@group(0) @binding(2) var environmentSampler: sampler;

@fragment
fn fsEnvironment(in: ViewRayOut) -> @location(0) vec4f {
  let dir = viewRayDirection(in.ndc);
  let eye = render.inverseView[3].xyz;
  let t = floorDistance(eye, dir);
  // A pixel's size on the floor, in tiles.
  let footprint = length(fwidth((eye + max(t, 0.0) * dir).xz)) / floorTile();
  var color = environmentColor(eye, dir, footprint);
  if (SHADOW && t > 0.0) {
    // The floor point in the light's orthographic view; outside the map there is no water.
    let light = render.lightViewProjection * vec4f(eye + t * dir, 1.0);
    let uv = vec2f(light.x * 0.5 + 0.5, 0.5 - light.y * 0.5);
    if (all(uv > vec2f(0.0)) && all(uv < vec2f(1.0))) {
      let thickness = textureSampleLevel(lightThickness, environmentSampler, uv, 0.0).r;
      // Light reaching the floor through the water, plus the sky's light from around it.
      color *= mix(vec3f(1.0), exp(-render.absorption * thickness * (vec3f(1.0) - render.particleColor)), 0.75);
    }
  }
  return vec4f(color, 1.0);
}

// The 6 faces of the tank as 12 triangles (36 vertices), counter-clockwise seen from outside.
const FACE_CORNERS = array<vec4u, 6>(
  vec4u(0u, 4u, 6u, 2u), vec4u(1u, 3u, 7u, 5u), // x = min, x = max
  vec4u(0u, 1u, 5u, 4u), vec4u(2u, 6u, 7u, 3u), // y = min, y = max
  vec4u(0u, 2u, 3u, 1u), vec4u(4u, 5u, 7u, 6u), // z = min, z = max
);
const FACE_NORMALS = array<vec3f, 6>(vec3f(-1.0, 0.0, 0.0), vec3f(1.0, 0.0, 0.0), vec3f(0.0, -1.0, 0.0), vec3f(0.0, 1.0, 0.0), vec3f(0.0, 0.0, -1.0), vec3f(0.0, 0.0, 1.0));
const TRIANGLE = array<u32, 6>(0u, 1u, 2u, 0u, 2u, 3u);

struct BoxOut {
  @builtin(position) clip: vec4f,
  @location(0) world: vec3f,
  @location(1) @interpolate(flat) normal: vec3f,
}

@vertex
fn vsBox(@builtin(vertex_index) vertex: u32) -> BoxOut {
  let face = vertex / 6u;
  let c = FACE_CORNERS[face][TRIANGLE[vertex % 6u]];
  let corner = select(render.domainMin, render.domainMax, vec3<bool>((c & 1u) != 0u, (c & 2u) != 0u, (c & 4u) != 0u));
  var out: BoxOut;
  out.clip = render.viewProjection * vec4f(corner, 1.0);
  out.world = corner;
  out.normal = FACE_NORMALS[face];
  return out;
}

@fragment
fn fsGlass(in: BoxOut) -> @location(0) vec4f {
  let eye = render.inverseView[3].xyz;
  let v = normalize(eye - in.world);
  // Seen from inside (a far wall), the wall's normal faces the eye the other way.
  let n = select(in.normal, -in.normal, dot(in.normal, v) < 0.0);
  let cosine = max(dot(n, v), 0.0);
  let fresnel = 0.04 + 0.96 * pow(1.0 - cosine, 5.0);
  let reflected = environmentColor(in.world, reflect(-v, n), 0.25);
  // A faint greenish tint (the glass's own absorption) plus the reflection.
  return vec4f(mix(vec3f(0.75, 0.85, 0.82), reflected, 0.6), 0.06 + 0.6 * fresnel);
}
