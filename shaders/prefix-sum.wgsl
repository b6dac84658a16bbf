// Exclusive prefix sum of u32 values, in place, as a hierarchy of serial chunk scans.
//
// Each thread scans CHUNK consecutive values serially and writes its chunk's total to the next
// level; the host repeats this on the totals until one thread can scan them, then adds each level's
// scanned totals back down (addChunkOffsets). The voxel counts (level 0) arrive with their chunk
// totals already counted by the grid insert, so level 0 is scanned once, last, each chunk starting
// from its scanned total (scanChunksFromOffsets): one read and write per voxel instead of two.
// No workgroup barriers: on SwiftShader a barrier-based workgroup scan costs ~2 µs per element
// against ~60 ns for a serial one, and on a GPU the number of cells is small next to the particle
// work, so the simple scheme is not the bottleneck.

struct ScanLevel {
  count: u32,   // values at this level
}

override CHUNK: u32 = 128u;

@group(0) @binding(0) var<uniform> level: ScanLevel;
@group(0) @binding(1) var<storage, read_write> data: array<u32>;
@group(0) @binding(2) var<storage, read_write> chunkTotals: array<u32>;

// Replaces chunk `chunk` of this level by its exclusive prefix sums plus `start`; returns start
// plus the chunk's total.
fn scanChunk(chunk: u32, start: u32) -> u32 {
  let begin = chunk * CHUNK;
  let end = min(begin + CHUNK, level.count);
  var sum = start;
  for (var k = begin; k < end; k++) {
    let v = data[k];
    data[k] = sum;
    sum += v;
  }
  return sum;
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn scanChunks(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let chunk = threadIndex(gid, workgroups);
  if (chunk * CHUNK >= level.count) { return; }
  chunkTotals[chunk] = scanChunk(chunk, 0u);
}

// Level 0, after its chunk totals were scanned: the final exclusive sums, chunk by chunk.
@compute @workgroup_size(WORKGROUP_SIZE)
fn scanChunksFromOffsets(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let chunk = threadIndex(gid, workgroups);
  if (chunk * CHUNK >= level.count) { return; }
  scanChunk(chunk, chunkTotals[chunk]);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn addChunkOffsets(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let k = threadIndex(gid, workgroups);
  if (k >= level.count) { return; }
  data[k] += chunkTotals[k / CHUNK];
}
