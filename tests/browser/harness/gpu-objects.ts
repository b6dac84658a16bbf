/** Installed before any script of the page: counts every GPU buffer and texture created and not destroyed. */
export function countGpuObjects(): void {
  if (typeof GPUDevice === 'undefined') return;
  const live = { buffers: new Set<GPUBuffer>(), textures: new Set<GPUTexture>() };
  (window as unknown as { __liveGpuObjects: typeof live }).__liveGpuObjects = live;
  const { createBuffer, createTexture } = GPUDevice.prototype;
  GPUDevice.prototype.createBuffer = function (this: GPUDevice, descriptor: GPUBufferDescriptor) {
    const buffer = createBuffer.call(this, descriptor);
    live.buffers.add(buffer);
    return buffer;
  };
  GPUDevice.prototype.createTexture = function (this: GPUDevice, descriptor: GPUTextureDescriptor) {
    const texture = createTexture.call(this, descriptor);
    live.textures.add(texture);
    return texture;
  };
  const destroyBuffer = GPUBuffer.prototype.destroy;
  GPUBuffer.prototype.destroy = function (this: GPUBuffer) {
    live.buffers.delete(this);
    return destroyBuffer.call(this);
  };
  const destroyTexture = GPUTexture.prototype.destroy;
  GPUTexture.prototype.destroy = function (this: GPUTexture) {
    live.textures.delete(this);
    return destroyTexture.call(this);
  };
}
