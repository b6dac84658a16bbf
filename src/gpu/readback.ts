/**
 * Reads a 2-D texture back to the CPU (tests, screenshots; never in the frame loop): the rows are
 * copied with the 256-byte row alignment WebGPU requires and packed tightly again.
 */
export async function readTexture(device: GPUDevice, texture: GPUTexture, bytesPerPixel: number): Promise<Uint8Array> {
  const { width, height } = texture;
  const rowBytes = width * bytesPerPixel;
  const paddedRow = Math.ceil(rowBytes / 256) * 256;
  const buffer = device.createBuffer({ label: 'texture readback', size: paddedRow * height, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
  const encoder = device.createCommandEncoder({ label: 'texture readback' });
  encoder.copyTextureToBuffer({ texture }, { buffer, bytesPerRow: paddedRow }, { width, height });
  device.queue.submit([encoder.finish()]);
  await buffer.mapAsync(GPUMapMode.READ);
  const padded = new Uint8Array(buffer.getMappedRange());
  const out = new Uint8Array(rowBytes * height);
  for (let y = 0; y < height; y++) out.set(padded.subarray(y * paddedRow, y * paddedRow + rowBytes), y * rowBytes);
  buffer.unmap();
  buffer.destroy();
  return out;
}

/**
 * The contents of a mappable staging buffer once the GPU has written it: mapped, copied out and
 * unmapped again, so that the buffer can take the next copy (the frame's readbacks reuse theirs).
 */
export async function stagedBytes(staging: GPUBuffer): Promise<ArrayBuffer> {
  await staging.mapAsync(GPUMapMode.READ);
  const bytes = staging.getMappedRange().slice(0);
  staging.unmap();
  return bytes;
}

/** Base64 of bytes (to hand binary results from a page to Node). */
export function toBase64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}
