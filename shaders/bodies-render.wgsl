// The bodies in the water (after body-shapes.wgsl), ray-traced per pixel against each body's
// signed distance in its own frame (sphere tracing from its bounding sphere; the full-screen view rays of render-common.wgsl), lit as the floor is
// (Blinn-Phong under the scene's light). Drawn twice in the final view:
//   fsBehind: into the environment texture, which the water then refracts (a body seen through it)
//             and the shading pass copies where there is no water;
//   fsOver:   over the shaded water where a body is nearer than the water's smoothed depth (a body
//             above the surface, or between the water and the eye).

@group(0) @binding(1) var<uniform> bodyTable: BodyTable;
@group(0) @binding(2) var smoothDepth: texture_2d<f32>;

struct Hit {
  t: f32,       // along the ray; −1: nothing
  body: u32,
  normal: vec3f,
}

// The nearest body along the ray from the eye.
fn traceBodies(eye: vec3f, dir: vec3f) -> Hit {
  var hit = Hit(-1.0, 0u, vec3f(0.0));
  for (var k = 0u; k < bodyTable.header.x; k++) {
    let body = bodyTable.bodies[k];
    let conj = vec4f(-body.orientation.xyz, body.orientation.w);
    let o = toBodyFrame(body, eye);
    let d = rotateByQuat(conj, dir);
    let radius = length(body.size);
    let b = dot(o, d);
    let disc = b * b - (dot(o, o) - radius * radius);
    if (disc < 0.0) { continue; }
    let root = sqrt(disc);
    var t = max(-b - root, 0.0);
    let exit = -b + root;
    for (var i = 0; i < 64 && t < exit; i++) {
      let p = o + t * d;
      let distance = shapeDistance(body, p);
      if (distance < 1e-4 * radius) {
        if (hit.t < 0.0 || t < hit.t) { hit = Hit(t, k, rotateByQuat(body.orientation, shapeNormal(body, p))); }
        break;
      }
      t += distance;
    }
  }
  return hit;
}

// A body's colour: an obstacle is concrete grey, the others painted wood, red and yellow in turn.
fn bodyColor(k: u32) -> vec3f {
  if (bodyTable.bodies[k].inverseMass == 0.0) { return vec3f(0.62, 0.62, 0.6); }
  let palette = array<vec3f, 3>(vec3f(0.78, 0.55, 0.32), vec3f(0.8, 0.18, 0.14), vec3f(0.95, 0.75, 0.2));
  return palette[k % 3u];
}

fn shadeBody(hit: Hit, dir: vec3f) -> vec3f {
  let l = render.worldLight;
  let n = hit.normal;
  let v = -dir;
  let diffuse = max(dot(n, l), 0.0);
  let specular = pow(max(dot(n, normalize(l + v)), 0.0), 40.0);
  let sky = 0.3 + 0.2 * n.y;
  return bodyColor(hit.body) * (sky + 0.7 * diffuse) + vec3f(0.25 * specular);
}

@fragment
fn fsBehind(in: ViewRayOut) -> @location(0) vec4f {
  let dir = viewRayDirection(in.ndc);
  let hit = traceBodies(render.inverseView[3].xyz, dir);
  if (hit.t < 0.0) { discard; }
  return vec4f(shadeBody(hit, dir), 1.0);
}

@fragment
fn fsOver(in: ViewRayOut) -> @location(0) vec4f {
  let dir = viewRayDirection(in.ndc);
  let eye = render.inverseView[3].xyz;
  let hit = traceBodies(eye, dir);
  if (hit.t < 0.0) { discard; }
  let world = eye + hit.t * dir;
  let depth = -(render.view * vec4f(world, 1.0)).z;
  let p = vec2i(in.clip.xy * render.gbufferSize / render.outputSize);
  let water = loadDepth(smoothDepth, p);
  if (water > 0.0 && water < depth) { discard; }
  return vec4f(shadeBody(hit, dir), 1.0);
}
