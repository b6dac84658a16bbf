// Shared by every compute pass: workgroup size and the linear thread index.

// Threads per workgroup of the 1-D passes; set from the host (WORKGROUP_SIZE in src/sim/constants.ts),
// which uses the same number for its dispatch sizes.
override WORKGROUP_SIZE: u32 = 64u;

// Linear thread index of a 1-D dispatch that the host may have folded into 2-D when it has more
// than maxComputeWorkgroupsPerDimension workgroups.
fn threadIndex(gid: vec3u, workgroups: vec3u) -> u32 {
  return gid.x + gid.y * workgroups.x * WORKGROUP_SIZE;
}
